// Small painting helpers the illustrations share (the mounting drawing and the aiming drawing):
// an arrow for an axis or a beam, with its label beyond the head, and the side view of an
// inclined plane oriented as the engine's frames have it.
#pragma once

#include <QColor>
#include <QPainter>
#include <QPainterPath>
#include <QPointF>
#include <QString>

#include <cmath>

namespace triaxcal::ui {

/// The side view of a plane tilted by `tilt_rad` standing on the table, in screen coordinates
/// (x′ to the right, z′ up, so screen y grows downwards), as METHOD.md §2 orients it: the
/// sensor's z is the plane's normal z_M = (sin α, 0, cos α), leaning towards +x′, so the plane is
/// high on the left and its surface descends along +x′, the way the sensor's x runs at ω = 0
/// (x_M = (cos α, 0, −sin α)). A drawing rising towards +x′ would tell the operator to mount the
/// plane the other way round from the model, and the corrections would take X with the wrong
/// sign (tests/gui/test_gui_planes checks this against engine::rotation_matrix).
struct WedgeSide {
    QPointF crest;  ///< the high end of the surface (left)
    QPointF foot;   ///< the low end, on the table (right)
    QPointF corner; ///< under the crest, on the table
    QPointF down;   ///< unit vector down the surface (towards +x′)
    QPointF normal; ///< unit outward normal of the surface (up, leaning towards +x′)
};

/// The wedge whose surface is 2·`half` long, centred horizontally on `base` (a point of the
/// table line).
inline WedgeSide wedge_side(QPointF base, double half, double tilt_rad) {
    WedgeSide w;
    w.down = QPointF(std::cos(tilt_rad), std::sin(tilt_rad));
    w.normal = QPointF(std::sin(tilt_rad), -std::cos(tilt_rad));
    w.foot = QPointF(base.x() + half * std::cos(tilt_rad), base.y());
    w.crest = w.foot - 2 * half * w.down;
    w.corner = QPointF(w.crest.x(), base.y());
    return w;
}

/// An arrow from `from` to `to` in `colour`, its head `head` pixels long, `label` (may be
/// empty) just past the head.
inline void draw_arrow(QPainter& p, QPointF from, QPointF to, const QColor& colour,
                       const QString& label, double width = 2.0, double head = 10.0) {
    p.setPen(QPen(colour, width));
    p.drawLine(from, to);
    const QPointF d = to - from;
    const double len = std::hypot(d.x(), d.y());
    if (len < 1e-6) {
        return;
    }
    const QPointF u = d / len, n(-u.y(), u.x());
    QPainterPath tip;
    tip.moveTo(to);
    tip.lineTo(to - head * u + 0.5 * head * n);
    tip.lineTo(to - head * u - 0.5 * head * n);
    tip.closeSubpath();
    p.fillPath(tip, colour);
    if (!label.isEmpty()) {
        p.drawText(to + (0.7 * head) * u + QPointF(-4, 4), label);
    }
}

} // namespace triaxcal::ui
