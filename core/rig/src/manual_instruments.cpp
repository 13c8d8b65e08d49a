// Operator-set instruments.
#include <triaxcal/rig/manual_instruments.hpp>

#include <triaxcal/engine/frames.hpp>

#include <QJsonArray>

#include <cmath>
#include <string>

namespace triaxcal::rig {

Result<bool> ManualFixture::set_mounting(const MountingState& mounting) {
    if (!std::isfinite(mounting.tilt_deg) || mounting.tilt_deg < 0.0 || mounting.tilt_deg > 90.0) {
        return make_error("mounting of plane \"" + mounting.plane_id + "\": tilt " +
                          std::to_string(mounting.tilt_deg) +
                          "° is not between 0° and 90°; check the plane's record");
    }
    if (!std::isfinite(mounting.rotation_deg)) {
        return make_error("mounting of plane \"" + mounting.plane_id +
                          "\": the rotation ω is not a number");
    }
    if (const auto axes = engine::parse_axis_permutation(mounting.axes); !axes) {
        return make_error("mounting of plane \"" + mounting.plane_id + "\": " + axes.error().message);
    }
    mounting_ = mounting;
    return true;
}

Result<std::unique_ptr<ManualVibrometer>> ManualVibrometer::create(const QJsonObject& options,
                                                                   const QString& source) {
    const std::string where = source.toStdString() + ": vibrometer.options.";
    auto v = std::make_unique<ManualVibrometer>();
    v->identity_ = options.value(QStringLiteral("identity"))
                       .toString(QStringLiteral("vibrometer (set by hand)"))
                       .toStdString();
    const QJsonValue delay = options.value(QStringLiteral("decoder_delay_s"));
    if (!delay.isDouble() || !std::isfinite(delay.toDouble()) || delay.toDouble() < 0.0 ||
        delay.toDouble() > 1e-2) {
        return make_error(where + "decoder_delay_s: expected the decoder's delay in seconds "
                                  "(0 to 0.01), from the vibrometer's data sheet");
    }
    const QJsonArray ranges = options.value(QStringLiteral("ranges")).toArray();
    if (ranges.isEmpty()) {
        return make_error(where + "ranges: expected at least one {\"scale_mps_per_v\": …, "
                                  "\"max_velocity_mps\": …}");
    }
    for (qsizetype i = 0; i < ranges.size(); ++i) {
        const QJsonObject r = ranges[i].toObject();
        const double scale = r.value(QStringLiteral("scale_mps_per_v")).toDouble(-1.0);
        const double max_v = r.value(QStringLiteral("max_velocity_mps")).toDouble(-1.0);
        if (!(scale > 0.0) || !(max_v > 0.0)) {
            return make_error(where + "ranges[" + std::to_string(i) +
                              "]: scale_mps_per_v and max_velocity_mps must be positive numbers");
        }
        v->ranges_.push_back({scale, max_v});
    }
    v->settings_.decoder_delay_s = delay.toDouble();
    const auto index = static_cast<std::size_t>(options.value(QStringLiteral("range_index")).toInt(0));
    if (auto ok = v->set_range(index); !ok) {
        return make_error(where + "range_index: " + ok.error().message);
    }
    return v;
}

Result<bool> ManualVibrometer::set_range(std::size_t range_index) {
    if (range_index >= ranges_.size()) {
        return make_error("vibrometer range " + std::to_string(range_index) + " does not exist; it has " +
                          std::to_string(ranges_.size()) + " ranges");
    }
    settings_.range_index = range_index;
    settings_.scale_mps_per_v = ranges_[range_index].scale_mps_per_v;
    return true;
}

Result<bool> ManualVibrometer::set_aim(TableAxis axis) {
    settings_.aim = axis;
    return true;
}

} // namespace triaxcal::rig
