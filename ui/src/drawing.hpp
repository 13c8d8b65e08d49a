// Small painting helpers the illustrations share (the mounting drawing and the aiming drawing):
// an arrow for an axis or a beam, with its label beyond the head.
#pragma once

#include <QColor>
#include <QPainter>
#include <QPainterPath>
#include <QPointF>
#include <QString>

#include <cmath>

namespace triaxcal::ui {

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
