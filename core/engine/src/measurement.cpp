// From records to model inputs, with the quality gates of METHOD.md §4.
#include <triaxcal/engine/measurement.hpp>

#include "text.hpp"

#include <cmath>
#include <numbers>

namespace triaxcal::engine {

namespace {

constexpr double rad_per_deg = std::numbers::pi / 180.0;
constexpr const char* axis_names[3] = {"x", "y", "z"};

// Axes whose output is below this fraction of the largest carry transverse and cross-axis
// response only: their THD estimate is noise over a small fundamental, not distortion.
constexpr double small_axis_fraction = 0.1;

std::optional<std::string> clipping_reason(const QualityFigures& q, const char* what,
                                           const char* remedy) {
    if (q.clipped) {
        return std::string(what) + " clipped (" + std::to_string(q.clipped_samples) +
               " samples at full scale): " + remedy;
    }
    return std::nullopt;
}

} // namespace

Result<ReferenceAnalysis> analyse_reference(const ReferenceRecord& record, double frequency_hz,
                                            const QualityLimits& limits) {
    if (!(record.sensitivity_v_per_ms2 > 0.0) || !std::isfinite(record.sensitivity_v_per_ms2)) {
        return make_error("reference channel: the reference sensitivity at " +
                          detail::format_number(frequency_hz) +
                          " Hz is not a positive number; check the reference sensor's table");
    }
    auto fit = fit_sine3(record.volts, record.sample_rate_hz, frequency_hz);
    if (!fit) {
        return make_error("reference channel: " + fit.error().message);
    }
    auto quality = assess_record(record.volts, record.sample_rate_hz, *fit, record.range_v, limits);
    if (!quality) {
        return make_error("reference channel: " + quality.error().message);
    }
    ReferenceAnalysis a;
    a.fit = *fit;
    a.quality = *quality;
    a.a_ref_rms = fit->amplitude_rms() / record.sensitivity_v_per_ms2;
    a.u_a_ref_rel = fit->amplitude_peak > 0.0 ? fit->u_amplitude_peak / fit->amplitude_peak : 0.0;
    a.acceleration = fit->phasor_rms() / std::polar(record.sensitivity_v_per_ms2,
                                                    record.phase_deg * rad_per_deg);
    if (record.overload) {
        a.rejection = "reference channel overloaded: lower the drive or choose a larger DAQ range";
    } else if (auto clip = clipping_reason(a.quality, "reference channel",
                                           "lower the drive or choose a larger DAQ range")) {
        a.rejection = clip;
    } else if (auto reason = rejection_reason(a.quality, limits)) {
        a.rejection = "reference channel: " + *reason;
    }
    return a;
}

Result<PositionAnalysis> analyse_position(const ReferenceRecord& reference,
                                          const MemsAxesRecord& mems, double frequency_hz,
                                          const PositionSpec& position,
                                          const QualityLimits& limits) {
    auto ref = analyse_reference(reference, frequency_hz, limits);
    if (!ref) {
        return ref.error();
    }
    auto phasors = mems_axis_phasors(mems.x, mems.y, mems.z, mems.odr_nominal_hz, frequency_hz);
    if (!phasors) {
        return make_error("MEMS record: " + phasors.error().message);
    }
    PositionAnalysis a;
    a.reference = *ref;
    a.mems = *phasors;
    const std::span<const double> axes[3] = {mems.x, mems.y, mems.z};
    for (int k = 0; k < 3; ++k) {
        if (std::abs(a.mems.outputs_rms[k]) > std::abs(a.mems.outputs_rms[a.main_axis])) {
            a.main_axis = k;
        }
    }
    for (int k = 0; k < 3; ++k) {
        auto q = assess_record(axes[k], mems.odr_nominal_hz, a.mems.fits[static_cast<std::size_t>(k)],
                               mems.full_scale_lsb, limits);
        if (!q) {
            return make_error(std::string("MEMS ") + axis_names[k] + " axis: " + q.error().message);
        }
        a.mems_quality[static_cast<std::size_t>(k)] = *q;
        a.mems_quality[static_cast<std::size_t>(k)].gaps = mems.missing_samples;
    }

    // The first reason, in the order an operator would fix them.
    if (ref->rejection) {
        a.rejection = ref->rejection;
    } else if (mems.fault) {
        a.rejection = "MEMS record ended early: " + *mems.fault;
    } else if (mems.missing_samples > 0) {
        a.rejection = "MEMS record has " + std::to_string(mems.missing_samples) +
                      " samples missing in gaps; re-measure (check the cable and the baud rate "
                      "if it happens again)";
    } else {
        for (int k = 0; k < 3 && !a.rejection; ++k) {
            a.rejection = clipping_reason(a.mems_quality[static_cast<std::size_t>(k)],
                                          (std::string("MEMS ") + axis_names[k] + " axis").c_str(),
                                          "choose a larger MEMS range or a lower level");
        }
        if (!a.rejection) {
            if (auto reason = rejection_reason(a.mems_quality[static_cast<std::size_t>(a.main_axis)],
                                               limits)) {
                a.rejection = std::string("MEMS ") + axis_names[a.main_axis] + " axis: " + *reason;
            }
        }
    }

    PositionMeasurement& m = a.measurement;
    m.plane_id = position.plane_id;
    m.rotation_deg = position.rotation_deg;
    m.axes = position.axes;
    m.id = position.id;
    m.a_ref_rms = ref->a_ref_rms;
    m.u_a_ref_fit_rel = ref->u_a_ref_rel;
    const std::size_t n_mems = mems.x.size();
    const std::size_t n_min = std::min(reference.volts.size(), n_mems);
    m.dof_fit = n_min > 4 ? static_cast<double>(n_min - 4) : 1.0;
    m.thd_ref_percent = ref->quality.thd_percent;
    m.outputs_rms = a.mems.outputs_rms;
    m.u_outputs_fit = a.mems.u_outputs_rms;
    m.u_phase_fit_rad = a.mems.u_phase_rad;
    const double main = std::abs(a.mems.outputs_rms[a.main_axis]);
    const double main_thd = a.mems_quality[static_cast<std::size_t>(a.main_axis)].thd_percent;
    for (int k = 0; k < 3; ++k) {
        m.u_quantisation[k] = quantisation_u_rms(n_mems);
        const bool small = std::abs(a.mems.outputs_rms[k]) < small_axis_fraction * main;
        m.thd_outputs_percent[k] =
            small ? main_thd : a.mems_quality[static_cast<std::size_t>(k)].thd_percent;
    }
    return a;
}

Result<PlaneAxisAnalysis> analyse_plane_axis(const ReferenceRecord& reference,
                                             const VibrometerRecord& vibrometer,
                                             double frequency_hz, const QualityLimits& limits,
                                             const PlaneUncertaintyFloor& floor) {
    if (!(vibrometer.scale_mps_per_v > 0.0)) {
        return make_error("vibrometer channel: the vibrometer scale (m/s per V) must be positive; "
                          "check the vibrometer's range setting");
    }
    auto ref = analyse_reference(reference, frequency_hz, limits);
    if (!ref) {
        return ref.error();
    }
    auto fit = fit_sine3(vibrometer.volts, vibrometer.sample_rate_hz, frequency_hz);
    if (!fit) {
        return make_error("vibrometer channel: " + fit.error().message);
    }
    auto quality = assess_record(vibrometer.volts, vibrometer.sample_rate_hz, *fit,
                                 vibrometer.range_v, limits);
    if (!quality) {
        return make_error("vibrometer channel: " + quality.error().message);
    }
    PlaneAxisAnalysis a;
    a.reference = *ref;
    a.fit = *fit;
    a.quality = *quality;
    const Complex velocity = fit->phasor_rms() * vibrometer.scale_mps_per_v;
    const Complex acceleration =
        velocity_to_acceleration(velocity, frequency_hz, vibrometer.decoder_delay_s);
    a.relative = acceleration / ref->acceleration;
    const double omega = 2.0 * std::numbers::pi * frequency_hz;
    const double u_fit_ms2 = fit->u_amplitude_peak / std::numbers::sqrt2 *
                             vibrometer.scale_mps_per_v * omega;
    a.u_amplitude_ms2 = std::hypot(u_fit_ms2, floor.amplitude_ms2);
    const double u_phase_fit_deg = std::hypot(fit->u_phase_rad, ref->fit.u_phase_rad) / rad_per_deg;
    a.u_phase_deg = std::hypot(u_phase_fit_deg, floor.phase_deg);
    if (ref->rejection) {
        a.rejection = ref->rejection;
    } else if (vibrometer.overload) {
        a.rejection = "vibrometer channel overloaded: choose a larger vibrometer range or DAQ range";
    } else if (auto clip = clipping_reason(a.quality, "vibrometer channel",
                                           "choose a larger vibrometer range or DAQ range")) {
        a.rejection = clip;
    }
    return a;
}

} // namespace triaxcal::engine
