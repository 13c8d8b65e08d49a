// Instruments a real bench has without a computer interface: the fixture (planes and mounting,
// set by the operator) and a vibrometer whose range and decoder delay are read off its front
// panel and typed in. They hold what the operator declared and check it is physically
// possible; the sequencer asks the operator before declaring anything.
#pragma once

#include <triaxcal/rig/instruments.hpp>

#include <QJsonObject>
#include <QString>

#include <memory>

namespace triaxcal::rig {

class ManualFixture final : public Fixture {
public:
    MountingState mounting() const override { return mounting_; }
    /// Refuses a tilt outside 0°-90°, a non-finite rotation, or an axis permutation that is not
    /// a signed permutation.
    Result<bool> set_mounting(const MountingState& mounting) override;

private:
    MountingState mounting_;
};

/// Options: {"identity": "Polytec OFV-505", "decoder_delay_s": 7.1e-6,
///           "ranges": [{"scale_mps_per_v": 0.005, "max_velocity_mps": 0.05}, ...],
///           "range_index": 0}
class ManualVibrometer final : public Vibrometer {
public:
    static Result<std::unique_ptr<ManualVibrometer>> create(const QJsonObject& options,
                                                            const QString& source);
    std::string identity() const override { return identity_; }
    std::vector<VibrometerRange> ranges() const override { return ranges_; }
    VibrometerSettings settings() const override { return settings_; }
    Result<bool> set_range(std::size_t range_index) override;
    Result<bool> set_aim(TableAxis axis) override;

private:
    std::string identity_;
    std::vector<VibrometerRange> ranges_;
    VibrometerSettings settings_;
};

} // namespace triaxcal::rig
