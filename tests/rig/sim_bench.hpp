// A small sequencer for the simulated-rig tests: the steps of METHOD.md §7 done with the
// simulated instruments through their interfaces and the engine's signal functions — the
// amplitude loop on a_ref, a plane characterisation with the vibrometer along x', y', z', a MEMS
// record fitted into phasors. Everything measured here comes from the instruments' records,
// never from the simulator's ground truth (which the tests compare it with).
#pragma once

#include <triaxcal/engine/signals.hpp>
#include <triaxcal/engine/sinefit.hpp>
#include <triaxcal/rig/sim/physics.hpp>
#include <triaxcal/rig/sim/simulated_rig.hpp>

#include <QTest>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace triaxcal::test {

struct Bench {
    rig::sim::SimulatedRig rig;
    std::unique_ptr<rig::Exciter> exciter;
    std::unique_ptr<rig::Daq> daq;
    std::unique_ptr<rig::Vibrometer> vibrometer;
    std::unique_ptr<rig::MemsBoard> board;
    std::unique_ptr<rig::Fixture> fixture;

    explicit Bench(rig::sim::SimulatedRig r)
        : rig(std::move(r)), exciter(rig.make_exciter()), daq(rig.make_daq()),
          vibrometer(rig.make_vibrometer()), board(rig.make_mems_board()),
          fixture(rig.make_fixture()) {}

    static Bench make(const rig::sim::SimConfig& config) {
        auto r = rig::sim::SimulatedRig::create(config);
        if (!r) {
            qFatal("%s", r.error().message.c_str());
        }
        return Bench(std::move(*r));
    }

    const rig::sim::ReferenceCertificate& certificate() const {
        return rig.config().reference.certificate;
    }
};

/// The reference channel's acceleration phasor (m/s² RMS, phase of the reference signal
/// corrected by the certificate's phase) and the relative u of its amplitude.
struct ReferenceReading {
    Complex a_ref;
    double u_rel = 0.0;
    engine::SineFit fit;
};

inline std::optional<ReferenceReading> read_reference(const Bench& b, const rig::DaqRecord& rec,
                                                      double f) {
    const auto fit = engine::fit_sine3(rec.channels[0], rec.sample_rate_hz, f);
    const auto s = b.certificate().sensitivity_at(f);
    if (!fit || !s) {
        return std::nullopt;
    }
    return ReferenceReading{fit->phasor_rms() / *s, fit->u_amplitude_peak / fit->amplitude_peak,
                            *fit};
}

/// The amplitude loop of METHOD.md §7: drive until a_ref is within `tolerance` of the target.
/// Returns the last a_ref reading (after the last change and a settling wait).
inline std::optional<ReferenceReading> set_level(Bench& b, double f, double target_rms,
                                                 double tolerance = 0.002) {
    if (!b.exciter->set_frequency(f) || !b.exciter->set_enabled(true)) {
        return std::nullopt;
    }
    double drive = b.exciter->state().drive > 0.0 ? b.exciter->state().drive : 0.1;
    for (int iteration = 0; iteration < 8; ++iteration) {
        if (!b.exciter->set_drive(drive)) {
            return std::nullopt;
        }
        b.rig.wait(0.3);
        const auto rec = b.daq->acquire(0.5, {});
        if (!rec) {
            return std::nullopt;
        }
        const auto r = read_reference(b, *rec, f);
        if (!r) {
            return std::nullopt;
        }
        const double a = std::abs(r->a_ref);
        if (std::abs(a / target_rms - 1.0) <= tolerance) {
            return r;
        }
        drive *= target_rms / a;
    }
    return std::nullopt;
}

/// The vibrometer range with the best resolution that still holds `velocity_peak`.
inline std::size_t pick_range(const rig::Vibrometer& v, double velocity_peak) {
    const auto ranges = v.ranges();
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        if (ranges[i].max_velocity_mps > 2.0 * velocity_peak) {
            return i;
        }
    }
    return ranges.size() - 1;
}

/// One axis of a plane characterisation: the acceleration along `axis` relative to a_ref,
/// and its standard uncertainty from the two fits (absolute, on the relative phasor).
struct PlaneAxisReading {
    Complex relative;
    double u = 0.0;
    bool overload = false;
};

inline std::optional<PlaneAxisReading> measure_axis(Bench& b, rig::TableAxis axis, double f,
                                                    double expected_relative, double a_ref) {
    const double velocity_peak =
        std::sqrt(2.0) * expected_relative * a_ref / (2.0 * std::numbers::pi * f);
    if (!b.vibrometer->set_range(pick_range(*b.vibrometer, velocity_peak)) ||
        !b.vibrometer->set_aim(axis)) {
        return std::nullopt;
    }
    b.rig.wait(0.05);
    const auto rec = b.daq->acquire(2.0, {});
    if (!rec) {
        return std::nullopt;
    }
    const auto ref = read_reference(b, *rec, f);
    const auto vfit = engine::fit_sine3(rec->channels[1], rec->sample_rate_hz, f);
    if (!ref || !vfit) {
        return std::nullopt;
    }
    const rig::VibrometerSettings s = b.vibrometer->settings();
    const Complex velocity = vfit->phasor_rms() * s.scale_mps_per_v;
    const Complex accel = engine::velocity_to_acceleration(velocity, f, s.decoder_delay_s);
    PlaneAxisReading out;
    out.relative = accel / ref->a_ref;
    const double rel_amp = vfit->u_amplitude_peak / vfit->amplitude_peak;
    out.u = std::abs(out.relative) *
            std::sqrt(rel_amp * rel_amp + vfit->u_phase_rad * vfit->u_phase_rad +
                      ref->u_rel * ref->u_rel + ref->fit.u_phase_rad * ref->fit.u_phase_rad);
    out.overload = rec->overload[0] || rec->overload[1];
    return out;
}

/// The plane's three phasors (x', y', z' relative to a_ref) at f, vibrometer along each axis.
struct PlaneReading {
    Vector3c relative;
    Eigen::Vector3d u;
    bool overload = false;
};

inline std::optional<PlaneReading> characterise_plane(Bench& b, const std::string& plane,
                                                      double tilt_deg, double f,
                                                      double a_ref = 10.0) {
    rig::MountingState m{plane, tilt_deg, 0.0, "x,y,z", false};
    if (!b.fixture->set_mounting(m) || !set_level(b, f, a_ref)) {
        return std::nullopt;
    }
    PlaneReading out;
    const rig::TableAxis axes[3] = {rig::TableAxis::x, rig::TableAxis::y, rig::TableAxis::z};
    // Horizontal motion is expected below ~10 %, the vertical near 1: ranges chosen for those.
    const double expected[3] = {0.1, 0.1, 1.1};
    for (int k = 0; k < 3; ++k) {
        const auto r = measure_axis(b, axes[k], f, expected[k], a_ref);
        if (!r) {
            return std::nullopt;
        }
        out.relative(k) = r->relative;
        out.u(k) = r->u;
        out.overload = out.overload || r->overload;
    }
    return out;
}

/// A MEMS record split into its axes (in LSB, as doubles for the fits).
struct MemsAxes {
    std::vector<double> x, y, z;
};

inline MemsAxes split_axes(const rig::MemsRecord& rec) {
    MemsAxes a;
    const std::size_t n = rec.sample_count();
    a.x.resize(n);
    a.y.resize(n);
    a.z.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        a.x[i] = rec.samples[3 * i];
        a.y[i] = rec.samples[3 * i + 1];
        a.z[i] = rec.samples[3 * i + 2];
    }
    return a;
}

/// A DAQ record and a MEMS record taken at the same time on two threads, as a sequencer does.
struct SimultaneousRecord {
    Result<rig::DaqRecord> daq = make_error("not recorded");
    Result<rig::MemsRecord> mems = make_error("not recorded");
};

inline SimultaneousRecord record_both(Bench& b, double seconds) {
    SimultaneousRecord out;
    {
        std::jthread daq_thread([&] { out.daq = b.daq->acquire(seconds, {}); });
        std::jthread mems_thread([&] { out.mems = b.board->record(seconds, {}); });
    }
    return out;
}

} // namespace triaxcal::test
