// The simulated exciter, DAQ, vibrometer and fixture (sim_instruments.hpp).
#include "sim_instruments.hpp"

#include "signal_gen.hpp"

#include <triaxcal/rig/sim/physics.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace triaxcal::rig::sim::detail {

std::string number(double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", value);
    return buf;
}

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

/// Longest record the simulated DAQ and board accept in one call (memory, not physics).
constexpr double max_record_s = 600.0;

Result<bool> check_record_length(const char* who, double seconds) {
    if (!(std::isfinite(seconds) && seconds > 0.0 && seconds <= max_record_s)) {
        return make_error(std::string(who) + ": a record of " + number(seconds) +
                          " s was asked for: give a duration above 0 and at most " +
                          number(max_record_s) + " s");
    }
    return true;
}

// ------------------------------------------------------------------------------------ exciter

/// Refuses a state whose armature acceleration or stroke the shaker cannot deliver.
Result<bool> check_exciter(const SimConfig& config, const ExciterState& s) {
    const ExciterLimits& lim = config.exciter.limits;
    const double f = s.frequency_hz;
    if (!(f >= lim.min_frequency_hz && f <= lim.max_frequency_hz)) {
        return make_error("exciter: " + number(f) + " Hz is outside its range " +
                          number(lim.min_frequency_hz) + "-" + number(lim.max_frequency_hz) +
                          " Hz: choose a frequency inside it");
    }
    if (!(s.drive >= 0.0 && s.drive <= lim.max_drive)) {
        return make_error("exciter: a drive of " + number(s.drive) + " V is outside 0-" +
                          number(lim.max_drive) + " V: lower the drive");
    }
    const double a = s.drive * std::abs(exciter_response(config.exciter, f));
    if (a > lim.max_acceleration_rms_ms2) {
        return make_error("exciter: " + number(s.drive) + " V at " + number(f) + " Hz would give " +
                          number(a) + " m/s² RMS, above its limit of " +
                          number(lim.max_acceleration_rms_ms2) + " m/s²: lower the drive");
    }
    const double pp = 2.0 * std::numbers::sqrt2 * a / ((two_pi * f) * (two_pi * f));
    if (pp > lim.max_displacement_pp_m) {
        return make_error("exciter: " + number(s.drive) + " V at " + number(f) + " Hz would need " +
                          number(pp * 1e3) + " mm peak to peak of stroke, more than its " +
                          number(lim.max_displacement_pp_m * 1e3) +
                          " mm: lower the drive or raise the frequency");
    }
    return true;
}

class SimExciter final : public Exciter {
public:
    explicit SimExciter(std::shared_ptr<World> world) : world_(std::move(world)) {}
    std::string identity() const override { return world_->config().exciter.identity; }
    ExciterLimits limits() const override { return world_->config().exciter.limits; }
    ExciterState state() const override { return world_->state().exciter; }
    Result<bool> set_frequency(double frequency_hz) override {
        return change([&](ExciterState& s) { s.frequency_hz = frequency_hz; });
    }
    Result<bool> set_drive(double drive) override {
        return change([&](ExciterState& s) { s.drive = drive; });
    }
    Result<bool> set_enabled(bool enabled) override {
        return change([&](ExciterState& s) { s.enabled = enabled; });
    }

private:
    template <class F> Result<bool> change(F&& f) {
        const SimConfig& config = world_->config();
        return world_->command([&](WorldState& next) -> Result<bool> {
            f(next.exciter);
            return check_exciter(config, next.exciter);
        });
    }
    std::shared_ptr<World> world_;
};

// ---------------------------------------------------------------------------------------- DAQ

class SimDaq final : public Daq {
public:
    explicit SimDaq(std::shared_ptr<World> world)
        : world_(std::move(world)), cursor_(world_->add_cursor()), noise_(*world_) {}

    std::string identity() const override { return world_->config().daq.identity; }
    DaqCapabilities capabilities() const override {
        const DaqModel& d = world_->config().daq;
        return DaqCapabilities{d.sample_rates_hz, d.ranges_v, d.resolution_bits, true};
    }
    std::vector<DaqChannelInfo> channels() const override {
        const DaqSettings s = world_->daq_settings();
        return {{"reference", DaqChannelRole::reference_accelerometer, s.ranges_v[0]},
                {"vibrometer", DaqChannelRole::vibrometer, s.ranges_v[1]}};
    }
    DaqSettings settings() const override { return world_->daq_settings(); }

    Result<bool> configure(const DaqSettings& settings) override {
        const DaqModel& d = world_->config().daq;
        const auto listed = [](const std::vector<double>& l, double v) {
            return std::find(l.begin(), l.end(), v) != l.end();
        };
        if (!listed(d.sample_rates_hz, settings.sample_rate_hz)) {
            return make_error("DAQ: " + number(settings.sample_rate_hz) +
                              " Hz is not one of its sample rates: choose one it lists");
        }
        DaqSettings next = settings;
        if (next.ranges_v.empty()) {
            next.ranges_v = world_->daq_settings().ranges_v;
        }
        if (next.ranges_v.size() != 2) {
            return make_error("DAQ: " + std::to_string(next.ranges_v.size()) +
                              " ranges were given for its 2 channels (reference, vibrometer)");
        }
        for (double r : next.ranges_v) {
            if (!listed(d.ranges_v, r)) {
                return make_error("DAQ: ±" + number(r) + " V is not one of its input ranges");
            }
        }
        world_->set_daq_settings(next);
        return true;
    }

    Result<DaqRecord> acquire(double seconds, std::stop_token stop) override {
        if (auto ok = check_record_length("DAQ", seconds); !ok) {
            return ok.error();
        }
        const DaqSettings settings = world_->daq_settings();
        const double rate = settings.sample_rate_hz;
        const auto n =
            std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(seconds * rate)));
        const double duration = static_cast<double>(n) / rate;
        const double start = world_->begin(cursor_, duration);
        const double reached = world_->sleep_until(start, start + duration, stop);
        const auto available =
            reached >= start + duration
                ? n
                : std::min(n, static_cast<std::size_t>(std::floor((reached - start) * rate)));

        const double tau = world_->config().vibrometer.decoder_delay_s;
        const std::vector<Segment> segs = world_->segments(start - tau, start + duration);
        DaqChannelsOut out;
        out.reference.reserve(available);
        out.vibrometer.reserve(available);
        // Fixed chunks, so that a stop between chunks keeps exactly the samples of a whole run.
        constexpr std::size_t chunk = 16384;
        std::size_t done = 0;
        bool cancelled = available < n;
        while (done < available) {
            if (!world_->config().realtime && stop.stop_requested()) {
                cancelled = true;
                break;
            }
            const std::size_t m = std::min(chunk, available - done);
            generate_daq(world_->config(), segs, settings, start + static_cast<double>(done) / rate,
                         m, noise_.get(), out);
            done += m;
        }
        world_->end(cursor_, start + static_cast<double>(done) / rate);

        DaqRecord rec;
        rec.sample_rate_hz = rate;
        rec.channel_names = {"reference", "vibrometer"};
        rec.roles = {DaqChannelRole::reference_accelerometer, DaqChannelRole::vibrometer};
        rec.overload = {out.overload_reference, out.overload_vibrometer};
        rec.channels.reserve(2); // moved in: an initializer list would copy them
        rec.channels.push_back(std::move(out.reference));
        rec.channels.push_back(std::move(out.vibrometer));
        rec.cancelled = cancelled;
        return rec;
    }

private:
    std::shared_ptr<World> world_;
    int cursor_;
    NoiseStream noise_;
};

// --------------------------------------------------------------------------------- vibrometer

class SimVibrometer final : public Vibrometer {
public:
    explicit SimVibrometer(std::shared_ptr<World> world) : world_(std::move(world)) {}
    std::string identity() const override { return world_->config().vibrometer.identity; }
    std::vector<VibrometerRange> ranges() const override {
        std::vector<VibrometerRange> out;
        for (const VibrometerRangeModel& r : world_->config().vibrometer.ranges) {
            out.push_back({r.scale_mps_per_v, r.max_velocity_mps});
        }
        return out;
    }
    VibrometerSettings settings() const override {
        const WorldState s = world_->state();
        const VibrometerModel& v = world_->config().vibrometer;
        return {s.vibrometer_range, v.ranges[s.vibrometer_range].scale_mps_per_v, v.decoder_delay_s,
                s.aim};
    }
    Result<bool> set_range(std::size_t range_index) override {
        const std::size_t count = world_->config().vibrometer.ranges.size();
        if (range_index >= count) {
            return make_error("vibrometer: range " + std::to_string(range_index) +
                              " does not exist: it has ranges 0-" + std::to_string(count - 1));
        }
        return world_->command([&](WorldState& s) -> Result<bool> {
            s.vibrometer_range = range_index;
            return true;
        });
    }
    Result<bool> set_aim(TableAxis axis) override {
        return world_->command([&](WorldState& s) -> Result<bool> {
            s.aim = axis;
            return true;
        });
    }

private:
    std::shared_ptr<World> world_;
};

// ------------------------------------------------------------------------------------ fixture

class SimFixture final : public Fixture {
public:
    explicit SimFixture(std::shared_ptr<World> world) : world_(std::move(world)) {}
    MountingState mounting() const override { return world_->state().mounting; }
    Result<bool> set_mounting(const MountingState& m) override {
        const SimConfig& config = world_->config();
        const PlaneModel* plane = find_plane(config, m.plane_id);
        if (!plane) {
            std::string ids;
            for (const PlaneModel& p : config.planes) {
                ids += (ids.empty() ? "" : ", ") + p.id;
            }
            return make_error("fixture: there is no plane \"" + m.plane_id +
                              "\" on the simulated rig: mount one of " + ids);
        }
        // The simulated rig really mounts the plane: a declared tilt that is not the plane's
        // is a mistake in the declaration.
        if (!(std::abs(m.tilt_deg - plane->tilt_deg) <= 0.5)) {
            return make_error("fixture: plane " + plane->id + " has a tilt of " +
                              number(plane->tilt_deg) + "°, the mounting declares " +
                              number(m.tilt_deg) + "°: correct the tilt or mount the right plane");
        }
        if (!std::isfinite(m.rotation_deg)) {
            return make_error("fixture: the rotation ω is not a number");
        }
        const auto axes = parse_axes(m.axes);
        if (!axes) {
            return make_error("fixture: \"" + m.axes +
                              "\" is not a signed axis permutation such as \"x,-y,-z\"");
        }
        const auto index = static_cast<std::size_t>(plane - config.planes.data());
        return world_->command([&](WorldState& s) -> Result<bool> {
            s.mounting = m;
            s.plane = index;
            s.axes = *axes;
            return true;
        });
    }

private:
    std::shared_ptr<World> world_;
};

} // namespace

std::unique_ptr<Exciter> make_sim_exciter(std::shared_ptr<World> world) {
    return std::make_unique<SimExciter>(std::move(world));
}
std::unique_ptr<Daq> make_sim_daq(std::shared_ptr<World> world) {
    return std::make_unique<SimDaq>(std::move(world));
}
std::unique_ptr<Vibrometer> make_sim_vibrometer(std::shared_ptr<World> world) {
    return std::make_unique<SimVibrometer>(std::move(world));
}
std::unique_ptr<Fixture> make_sim_fixture(std::shared_ptr<World> world) {
    return std::make_unique<SimFixture>(std::move(world));
}

} // namespace triaxcal::rig::sim::detail
