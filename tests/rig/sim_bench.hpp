// The simulated bench of the simulated-rig tests, built and driven the way the program does it:
// rig::Rig::create() from a rig configuration holding the SimConfig (every instrument on its own
// worker thread), the session's amplitude loop (session::settle_level) and synchronous records
// (session::record_point), and the engine's record analyses (engine/measurement.hpp) that the
// sequencer and `analyze` use. The tests therefore check that production code against the
// simulator's ground truth instead of a copy of it. Everything measured here comes from the
// instruments' records, never from the ground truth (which the tests compare it with).
//
// Bench::exciter, daq, vibrometer, board and fixture are handles whose calls run on the
// instrument's own thread and wait for it (InstrumentHost::call), so the tests read as direct
// instrument calls while every call goes through the hosts.
#pragma once

#include <triaxcal/engine/measurement.hpp>
#include <triaxcal/rig/rig.hpp>
#include <triaxcal/rig/sim/physics.hpp>
#include <triaxcal/rig/sim/simulated_rig.hpp>
#include <triaxcal/session/acquisition.hpp>

#include <QTest>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::test {

/// Calls on one instrument, each run on the instrument's thread through its host.
template <class T> class OnThread {
public:
    explicit OnThread(rig::InstrumentHost<T>& host) : host_(&host) {}
    /// Runs f(instrument) on its thread and returns what it returns.
    template <class F> auto run(F f) const {
        return host_->call([&f](T& instrument, std::stop_token) { return f(instrument); });
    }

private:
    rig::InstrumentHost<T>* host_;
};

struct ExciterCalls : OnThread<rig::Exciter> {
    using OnThread::OnThread;
    rig::ExciterLimits limits() const {
        return run([](rig::Exciter& e) { return e.limits(); });
    }
    rig::ExciterState state() const {
        return run([](rig::Exciter& e) { return e.state(); });
    }
    Result<bool> set_frequency(double f) const {
        return run([f](rig::Exciter& e) { return e.set_frequency(f); });
    }
    Result<bool> set_drive(double d) const {
        return run([d](rig::Exciter& e) { return e.set_drive(d); });
    }
    Result<bool> set_enabled(bool on) const {
        return run([on](rig::Exciter& e) { return e.set_enabled(on); });
    }
};

struct DaqCalls : OnThread<rig::Daq> {
    using OnThread::OnThread;
    rig::DaqSettings settings() const {
        return run([](rig::Daq& d) { return d.settings(); });
    }
    Result<bool> configure(const rig::DaqSettings& s) const {
        return run([&s](rig::Daq& d) { return d.configure(s); });
    }
    /// `stop` is the caller's: a record stopped from another thread returns what it took.
    Result<rig::DaqRecord> acquire(double seconds, std::stop_token stop) const {
        return run([seconds, stop](rig::Daq& d) { return d.acquire(seconds, stop); });
    }
};

struct VibrometerCalls : OnThread<rig::Vibrometer> {
    using OnThread::OnThread;
    std::vector<rig::VibrometerRange> ranges() const {
        return run([](rig::Vibrometer& v) { return v.ranges(); });
    }
    rig::VibrometerSettings settings() const {
        return run([](rig::Vibrometer& v) { return v.settings(); });
    }
    Result<bool> set_range(std::size_t i) const {
        return run([i](rig::Vibrometer& v) { return v.set_range(i); });
    }
    Result<bool> set_aim(rig::TableAxis axis) const {
        return run([axis](rig::Vibrometer& v) { return v.set_aim(axis); });
    }
};

struct BoardCalls : OnThread<rig::MemsBoard> {
    using OnThread::OnThread;
    Result<rig::MemsIdentity> identity() const {
        return run([](rig::MemsBoard& m) { return m.identity(); });
    }
    Result<double> set_range(double g) const {
        return run([g](rig::MemsBoard& m) { return m.set_range(g); });
    }
    Result<double> set_odr(double hz) const {
        return run([hz](rig::MemsBoard& m) { return m.set_odr(hz); });
    }
    Result<rig::MemsRecord> record(double seconds, std::stop_token stop) const {
        return run([seconds, stop](rig::MemsBoard& m) { return m.record(seconds, stop); });
    }
};

struct FixtureCalls : OnThread<rig::Fixture> {
    using OnThread::OnThread;
    Result<bool> set_mounting(const rig::MountingState& m) const {
        return run([&m](rig::Fixture& f) { return f.set_mounting(m); });
    }
};

class Bench {
    /// The handles' storage, on the heap so that they stay put when the Bench is moved.
    struct Calls {
        explicit Calls(rig::Rig& r)
            : exciter(r.exciter()), daq(r.daq()), vibrometer(r.vibrometer()), board(r.mems_board()),
              fixture(r.fixture()) {}
        ExciterCalls exciter;
        DaqCalls daq;
        VibrometerCalls vibrometer;
        BoardCalls board;
        FixtureCalls fixture;
    };

public:
    /// The program's bench: instruments on their threads, all simulated, one world.
    std::unique_ptr<rig::Rig> hosts;
    /// Its simulated world: ground truth, faults, the clock (wait(), now()).
    rig::sim::SimulatedRig& rig;

private:
    std::unique_ptr<Calls> calls_; // initialised before the handles below point into it

public:
    const ExciterCalls* exciter;
    const DaqCalls* daq;
    const VibrometerCalls* vibrometer;
    const BoardCalls* board;
    const FixtureCalls* fixture;

    /// The rig the program would build from a rig configuration holding `config`.
    static Bench make(const rig::sim::SimConfig& config) {
        rig::RigConfig rc;
        rc.simulation = rig::sim::to_json(config);
        auto r = rig::Rig::create(rc, QStringLiteral("test rig"));
        if (!r) {
            qFatal("%s", r.error().message.c_str());
        }
        return Bench(std::move(r).value());
    }

    Bench(Bench&&) = default;
    Bench& operator=(Bench&&) = delete;

    const rig::sim::ReferenceCertificate& certificate() const {
        return rig.config().reference.certificate;
    }

private:
    explicit Bench(std::unique_ptr<rig::Rig> r)
        : hosts(std::move(r)), rig(*hosts->simulation()), calls_(std::make_unique<Calls>(*hosts)),
          exciter(&calls_->exciter), daq(&calls_->daq), vibrometer(&calls_->vibrometer),
          board(&calls_->board), fixture(&calls_->fixture) {}
};

/// The amplitude loop of METHOD.md §7 (session::settle_level) with the certificate's
/// sensitivity at f, starting from the drive in force: a_ref within `tolerance` of the target.
inline Result<session::LevelResult> set_level(Bench& b, double f, double target_rms,
                                              double tolerance = 0.002) {
    const auto s = b.certificate().sensitivity_at(f);
    if (!s) {
        return make_error("the reference certificate does not cover the frequency");
    }
    session::MeasurementRules rules;
    rules.target_a_ref_rms = target_rms;
    rules.level_tolerance = tolerance;
    rules.max_level_tries = 8;
    rules.settle_s = 0.3;
    rules.level_check_s = 0.5;
    auto level =
        session::settle_level(*b.hosts, f, std::abs(*s), rules, b.exciter->state().drive, {});
    if (!level) {
        qWarning("set_level: %s", level.error().message.c_str());
    }
    return level;
}

/// The reference channel of a DAQ record as the engine reads it: its volts, the certificate's
/// sensitivity and phase at f, the channel's range for clipping and its overload flag.
inline std::optional<engine::ReferenceRecord>
reference_record(const Bench& b, const rig::DaqRecord& rec, double f) {
    const auto c = rec.channel_index(rig::DaqChannelRole::reference_accelerometer);
    const auto s = b.certificate().sensitivity_at(f);
    if (!c || !s) {
        return std::nullopt;
    }
    engine::ReferenceRecord r;
    r.volts = rec.channels[*c];
    r.sample_rate_hz = rec.sample_rate_hz;
    r.sensitivity_v_per_ms2 = std::abs(*s);
    r.phase_deg = std::arg(*s) * 180.0 / std::numbers::pi;
    const rig::DaqSettings settings = b.daq->settings();
    if (*c < settings.ranges_v.size()) {
        r.range_v = settings.ranges_v[*c];
    }
    r.overload = *c < rec.overload.size() && rec.overload[*c];
    return r;
}

/// engine::analyse_reference of a DAQ record's reference channel.
inline Result<engine::ReferenceAnalysis> read_reference(const Bench& b, const rig::DaqRecord& rec,
                                                        double f) {
    const auto r = reference_record(b, rec, f);
    if (!r) {
        return make_error("no reference channel, or the certificate does not cover the frequency");
    }
    return engine::analyse_reference(*r, f);
}

/// The vibrometer range with the best resolution that still holds `velocity_peak`.
inline std::size_t pick_range(const Bench& b, double velocity_peak) {
    const auto ranges = b.vibrometer->ranges();
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        if (ranges[i].max_velocity_mps > 2.0 * velocity_peak) {
            return i;
        }
    }
    return ranges.size() - 1;
}

/// The plane's three phasors (x', y', z' relative to a_ref) at f, the vibrometer aimed along
/// each axis in turn, each record evaluated by engine::analyse_plane_axis with no uncertainty
/// floor (only what the two fits say).
struct PlaneReading {
    Vector3c relative;
    /// Standard u of each relative phasor (absolute, on the complex value) from the fits: the
    /// vibrometer's amplitude and phase and the reference's amplitude and phase.
    Eigen::Vector3d u;
    bool overload = false;
    std::optional<std::string> rejection; ///< the first axis's reason, when one was rejected
};

inline std::optional<PlaneReading> characterise_plane(Bench& b, const std::string& plane,
                                                      double tilt_deg, double f,
                                                      double a_ref = 10.0) {
    const rig::MountingState m{plane, tilt_deg, 0.0, "x,y,z", false};
    if (!b.fixture->set_mounting(m) || !set_level(b, f, a_ref)) {
        return std::nullopt;
    }
    PlaneReading out;
    const rig::TableAxis axes[3] = {rig::TableAxis::x, rig::TableAxis::y, rig::TableAxis::z};
    // Horizontal motion is expected below ~10 %, the vertical near 1: ranges chosen for those.
    const double expected[3] = {0.1, 0.1, 1.1};
    for (int k = 0; k < 3; ++k) {
        const double velocity_peak =
            std::sqrt(2.0) * expected[k] * a_ref / (2.0 * std::numbers::pi * f);
        if (!b.vibrometer->set_range(pick_range(b, velocity_peak)) ||
            !b.vibrometer->set_aim(axes[k])) {
            return std::nullopt;
        }
        b.rig.wait(0.05);
        const auto rec = b.daq->acquire(2.0, {});
        if (!rec) {
            return std::nullopt;
        }
        const auto ref = reference_record(b, *rec, f);
        const auto v = rec->channel_index(rig::DaqChannelRole::vibrometer);
        if (!ref || !v) {
            return std::nullopt;
        }
        const rig::VibrometerSettings vs = b.vibrometer->settings();
        engine::VibrometerRecord vib;
        vib.volts = rec->channels[*v];
        vib.sample_rate_hz = rec->sample_rate_hz;
        vib.scale_mps_per_v = vs.scale_mps_per_v;
        vib.decoder_delay_s = vs.decoder_delay_s;
        const rig::DaqSettings ds = b.daq->settings();
        if (*v < ds.ranges_v.size()) {
            vib.range_v = ds.ranges_v[*v];
        }
        vib.overload = *v < rec->overload.size() && rec->overload[*v];
        const auto a =
            engine::analyse_plane_axis(*ref, vib, f, {}, engine::PlaneUncertaintyFloor{0.0, 0.0});
        if (!a) {
            return std::nullopt;
        }
        out.relative(k) = a->relative;
        const double magnitude = std::abs(a->relative);
        // u_amplitude_ms2 is the fit's u of |relative|·a_ref; u_phase_deg combines both fits.
        out.u(k) = std::sqrt(std::pow(a->u_amplitude_ms2 / a->reference.a_ref_rms, 2) +
                             std::pow(magnitude * a->reference.u_a_ref_rel, 2) +
                             std::pow(magnitude * a->u_phase_deg * std::numbers::pi / 180.0, 2));
        out.overload = out.overload || ref->overload || vib.overload;
        if (a->rejection && !out.rejection) {
            out.rejection = *a->rejection;
        }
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

} // namespace triaxcal::test
