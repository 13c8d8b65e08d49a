// The live plots of a sweep (QCustomPlot): the last record's reference and MEMS signals over a
// few periods, the spectrum of its main MEMS axis, and each axis's output per unit reference
// acceleration versus frequency, growing point by point (log frequency axis). Repaints are
// queued, so a burst of points costs one repaint per event-loop turn.
#pragma once

#include "calibration_runner.hpp"

#include <QWidget>

class QCustomPlot;

namespace triaxcal::ui {

class LivePlots : public QWidget {
    Q_OBJECT

public:
    explicit LivePlots(QWidget* parent = nullptr);

    void add_point(const PointView& point);
    void clear();
    int points_shown() const { return points_; }

private:
    QCustomPlot* signals_ = nullptr;
    QCustomPlot* spectrum_ = nullptr;
    QCustomPlot* sensitivity_ = nullptr;
    int points_ = 0;
};

/// A QCustomPlot set up the application's way: the palette's colours, antialiasing, dragging
/// and zooming on the horizontal axis.
QCustomPlot* make_plot(QWidget* parent, const QString& object_name);

} // namespace triaxcal::ui
