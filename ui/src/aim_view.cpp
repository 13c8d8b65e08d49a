// The aiming illustration (aim_view.hpp).
#include "aim_view.hpp"

#include "drawing.hpp"

#include <QPainter>
#include <QPainterPath>

#include <cmath>
#include <numbers>

namespace triaxcal::ui {

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// "x′", "y′" or "z′", with the prime the drawings use.
QString axis_name(rig::TableAxis axis) {
    return axis == rig::TableAxis::x   ? QStringLiteral("x′")
           : axis == rig::TableAxis::y ? QStringLiteral("y′")
                                       : QStringLiteral("z′");
}

/// The vibrometer's head at `at`, its beam to `target` (a beam along the line of sight: a dot in
/// a circle at the target).
void laser(QPainter& p, QPointF at, QPointF target, bool towards_viewer, const QColor& beam,
           const QPalette& pal) {
    if (towards_viewer) {
        p.setPen(QPen(beam, 2.0));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(target, 9.0, 9.0);
        p.setBrush(beam);
        p.drawEllipse(target, 3.0, 3.0);
        return;
    }
    const QPointF d = target - at;
    const double len = std::hypot(d.x(), d.y());
    const QPointF u = d / len, n(-u.y(), u.x());
    QPolygonF head{at - 14.0 * u + 9.0 * n, at + 14.0 * u + 9.0 * n, at + 14.0 * u - 9.0 * n,
                   at - 14.0 * u - 9.0 * n};
    p.setPen(QPen(pal.color(QPalette::WindowText), 1.5));
    p.setBrush(pal.brush(QPalette::Dark));
    p.drawPolygon(head);
    draw_arrow(p, at + 14.0 * u, target, beam, QString(), 2.5);
}

} // namespace

AimView::AimView(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("aimView"));
    setMinimumSize(360, 180);
    setAccessibleName(tr("Laser aiming illustration"));
}

void AimView::set_aim(const QString& plane, double tilt_deg, rig::TableAxis axis) {
    plane_ = plane;
    tilt_deg_ = tilt_deg;
    axis_ = axis;
    setAccessibleDescription(
        tr("Plane %1 tilted %2°, laser along %3").arg(plane).arg(tilt_deg).arg(axis_name(axis)));
    update();
}

void AimView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette& pal = palette();
    const QColor ink = pal.color(QPalette::WindowText);
    const QColor grey = pal.color(QPalette::PlaceholderText);
    const QColor beam = pal.color(QPalette::Highlight);
    const double w = width() / 2.0, h = height();
    const double s = std::min(w, h) * 0.3;

    // Side view: the table, the wedge tilted by α descending along +x′ as the engine has it
    // (drawing.hpp), the target half way along its surface.
    const QPointF base(w * 0.55, h * 0.75);
    p.setPen(QPen(ink, 1.5));
    p.drawLine(QPointF(w * 0.05, base.y()), QPointF(w * 0.95, base.y()));
    const WedgeSide side = wedge_side(base, s, tilt_deg_ * deg);
    p.setBrush(pal.brush(QPalette::Button));
    p.drawPolygon(QPolygonF{side.crest, side.foot, side.corner});
    // The target at the MEMS position, half way along the surface; the beam along x′ reaches it
    // from the right, the open side of the slope.
    const QPointF target = side.crest + s * side.down;
    p.setBrush(pal.brush(QPalette::Mid));
    p.drawEllipse(target, 5.0, 5.0);
    const QPointF o(w * 0.1, h * 0.2);
    draw_arrow(p, o, o + QPointF(0.4 * s, 0), grey, QStringLiteral("x′"));
    draw_arrow(p, o, o + QPointF(0, -0.4 * s), grey, QStringLiteral("z′"));
    switch (axis_) {
    case rig::TableAxis::x:
        laser(p, target + QPointF(1.6 * s, 0), target, false, beam, pal);
        break;
    case rig::TableAxis::y:
        laser(p, target, target, true, beam, pal);
        break;
    case rig::TableAxis::z:
        laser(p, target - QPointF(0, 1.3 * s), target, false, beam, pal);
        break;
    }
    p.setPen(ink);
    p.drawText(QRectF(0, h - 22, w, 20), Qt::AlignCenter,
               tr("Side view of %1, tilt α = %2°").arg(plane_).arg(tilt_deg_));

    // Top view: the plane's outline, the target at the MEMS position in its middle; the beams
    // come from where the side view has them (along x′ from the open, low side).
    const QPointF c(w * 1.5, h * 0.45);
    p.setPen(QPen(ink, 1.5));
    p.setBrush(pal.brush(QPalette::Button));
    p.drawRect(QRectF(c.x() - s, c.y() - s * 0.7, 2 * s, 1.4 * s));
    p.setBrush(pal.brush(QPalette::Mid));
    p.drawEllipse(c, 5.0, 5.0);
    const QPointF ot(w * 1.06, h * 0.85);
    draw_arrow(p, ot, ot + QPointF(0.4 * s, 0), grey, QStringLiteral("x′"));
    draw_arrow(p, ot, ot + QPointF(0, -0.4 * s), grey, QStringLiteral("y′"));
    switch (axis_) {
    case rig::TableAxis::x:
        laser(p, c + QPointF(1.5 * s, 0), c, false, beam, pal);
        break;
    case rig::TableAxis::y:
        laser(p, c + QPointF(0, 1.1 * s), c, false, beam, pal);
        break;
    case rig::TableAxis::z:
        laser(p, c, c, true, beam, pal);
        break;
    }
    p.setPen(ink);
    p.drawText(QRectF(w, h - 22, w, 20), Qt::AlignCenter,
               tr("Top view: laser along %1").arg(axis_name(axis_)));
}

} // namespace triaxcal::ui
