// The aiming illustration of a plane characterisation (METHOD.md §7.1): the plane seen from the
// side (x′ to the right, z′ up) and from above (x′ to the right, y′ up), the target at the MEMS
// position, and the laser vibrometer's head with its beam along the table axis to aim at (x′,
// y′ or z′; a beam towards the viewer is drawn as a dot in a circle). The table's axes in grey,
// the beam in the highlight colour.
#pragma once

#include <triaxcal/rig/instruments.hpp>

#include <QString>
#include <QWidget>

namespace triaxcal::ui {

class AimView : public QWidget {
    Q_OBJECT

public:
    explicit AimView(QWidget* parent = nullptr);

    void set_aim(const QString& plane, double tilt_deg, rig::TableAxis axis);
    rig::TableAxis aim() const { return axis_; }
    QSize sizeHint() const override { return {520, 240}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QString plane_;
    double tilt_deg_ = 0.0;
    rig::TableAxis axis_ = rig::TableAxis::z;
};

} // namespace triaxcal::ui
