// The mounting illustration of a position, drawn from α and ω (METHOD.md §2): on the left the
// plane seen from the side (the table, the plane tilted by α about the table's y', the sensor
// on it), on the right seen from above (the plane's rising direction x', the sensor turned by
// ω about the plane's normal, its x and y). The table's x', y', z' in grey, the sensor's x, y,
// z in red, green and blue, as in the plots.
#pragma once

#include <QString>
#include <QWidget>

namespace triaxcal::ui {

class MountingView : public QWidget {
    Q_OBJECT

public:
    explicit MountingView(QWidget* parent = nullptr);

    void set_position(const QString& plane, double tilt_deg, double rotation_deg);
    QSize sizeHint() const override { return {520, 260}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QString plane_;
    double tilt_deg_ = 0.0;
    double rotation_deg_ = 0.0;
};

} // namespace triaxcal::ui
