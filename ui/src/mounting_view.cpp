// The mounting illustration (mounting_view.hpp).
#include "mounting_view.hpp"

#include "drawing.hpp"

#include <QPainter>
#include <QPainterPath>

#include <cmath>
#include <numbers>

namespace triaxcal::ui {

namespace {

constexpr double deg = std::numbers::pi / 180.0;
const QColor x_colour(0xd6, 0x27, 0x28), y_colour(0x2c, 0xa0, 0x2c), z_colour(0x1f, 0x77, 0xb4);

} // namespace

MountingView::MountingView(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("mountingView"));
    setMinimumSize(360, 200);
    setAccessibleName(tr("Mounting illustration"));
}

void MountingView::set_position(const QString& plane, double tilt_deg, double rotation_deg) {
    plane_ = plane;
    tilt_deg_ = tilt_deg;
    rotation_deg_ = rotation_deg;
    setAccessibleDescription(
        tr("Plane %1 tilted %2°, sensor at ω = %3°").arg(plane).arg(tilt_deg).arg(rotation_deg));
    update();
}

void MountingView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette& pal = palette();
    const QColor ink = pal.color(QPalette::WindowText);
    const QColor grey = pal.color(QPalette::PlaceholderText);
    const double w = width() / 2.0, h = height();
    const double s = std::min(w, h) * 0.36; // the plane's half length

    // Side view: the table, the plane tilted by α, the sensor block on it.
    const QPointF base(w * 0.5, h * 0.78);
    p.setPen(QPen(ink, 1.5));
    p.drawLine(QPointF(w * 0.08, base.y()), QPointF(w * 0.92, base.y()));
    p.drawText(QRectF(0, h - 22, w, 20), Qt::AlignCenter,
               tr("Side view, tilt α = %1°").arg(tilt_deg_));
    // The wedge stands on the table, high on the left: its surface descends along +x′ and the
    // sensor's z leans towards +x′ (drawing.hpp, METHOD.md §2).
    const WedgeSide side = wedge_side(base, s, tilt_deg_ * deg);
    const QPointF down = side.down, normal = side.normal;
    QPolygonF wedge{side.crest, side.foot, side.corner};
    p.setBrush(pal.brush(QPalette::Button));
    p.drawPolygon(wedge);
    const QPointF centre = side.crest + s * down;
    QPolygonF block{centre - 0.18 * s * down, centre + 0.18 * s * down,
                    centre + 0.18 * s * down + 0.18 * s * normal,
                    centre - 0.18 * s * down + 0.18 * s * normal};
    // Down the slope is +x′ (and the sensor's x at ω = 0).
    draw_arrow(p, side.crest + 0.15 * s * down - 0.1 * s * normal,
               side.crest + 0.7 * s * down - 0.1 * s * normal, grey, QStringLiteral("x′"), 2.0,
               9.0);
    p.setBrush(pal.brush(QPalette::Mid));
    p.drawPolygon(block);
    // Table axes (grey) and the sensor's z (normal to the plane).
    const QPointF o(w * 0.14, h * 0.2);
    draw_arrow(p, o, o + QPointF(0.35 * s, 0), grey, QStringLiteral("x′"), 2.0, 9.0);
    draw_arrow(p, o, o + QPointF(0, -0.35 * s), grey, QStringLiteral("z′"), 2.0, 9.0);
    const QPointF top = centre + 0.18 * s * normal;
    draw_arrow(p, top, top + 0.55 * s * normal, z_colour, QStringLiteral("z"), 2.0, 9.0);

    // Top view: the plane's outline (x′ down its slope), the sensor turned by ω.
    const QPointF c(w * 1.5, h * 0.45);
    p.setPen(QPen(ink, 1.5));
    p.setBrush(pal.brush(QPalette::Button));
    p.drawRect(QRectF(c.x() - s, c.y() - s * 0.8, 2 * s, 1.6 * s));
    p.drawText(QRectF(w, h - 22, w, 20), Qt::AlignCenter,
               tr("Top view of %1, rotation ω = %2°").arg(plane_).arg(rotation_deg_));
    draw_arrow(p, c + QPointF(-s * 0.95, s * 0.7), c + QPointF(-s * 0.45, s * 0.7), grey,
               QStringLiteral("x′"), 2.0, 9.0);
    draw_arrow(p, c + QPointF(-s * 0.95, s * 0.7), c + QPointF(-s * 0.95, s * 0.2), grey,
               QStringLiteral("y′"), 2.0, 9.0);
    const double wr = rotation_deg_ * deg;
    const QPointF ex(std::cos(wr), -std::sin(wr)), ey(-std::sin(wr), -std::cos(wr));
    QPolygonF sensor{c - 0.25 * s * ex - 0.25 * s * ey, c + 0.25 * s * ex - 0.25 * s * ey,
                     c + 0.25 * s * ex + 0.25 * s * ey, c - 0.25 * s * ex + 0.25 * s * ey};
    p.setBrush(pal.brush(QPalette::Mid));
    p.drawPolygon(sensor);
    draw_arrow(p, c, c + 0.65 * s * ex, x_colour, QStringLiteral("x"), 2.0, 9.0);
    draw_arrow(p, c, c + 0.65 * s * ey, y_colour, QStringLiteral("y"), 2.0, 9.0);
}

} // namespace triaxcal::ui
