// The amplitude loop and synchronous records.
#include <triaxcal/engine/sinefit.hpp>
#include <triaxcal/session/acquisition.hpp>

#include <QString>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

namespace triaxcal::session {

namespace {

std::string num(double v) {
    return QString::number(v, 'g', 4).toStdString();
}

Result<std::size_t> channel_of(const rig::DaqRecord& r, rig::DaqChannelRole role,
                               const char* what) {
    if (const auto c = r.channel_index(role)) {
        return *c;
    }
    return make_error(std::string("the DAQ has no ") + what +
                      " channel; assign one under Settings → Bench");
}

// a_ref from a short DAQ record.
Result<double> measure_level(rig::Rig& rig, double frequency_hz, double s_ref, double seconds,
                             std::stop_token stop) {
    auto job = rig.daq().submit(
        [seconds, stop](rig::Daq& d, std::stop_token) { return d.acquire(seconds, stop); });
    job.future.waitForFinished();
    Result<rig::DaqRecord> rec = job.future.takeResult();
    if (!rec) {
        return make_error("level check: " + rec.error().message);
    }
    auto c = channel_of(*rec, rig::DaqChannelRole::reference_accelerometer, "reference");
    if (!c) {
        return c.error();
    }
    auto fit = engine::fit_sine3(rec->channels[*c], rec->sample_rate_hz, frequency_hz);
    if (!fit) {
        return make_error("level check: reference channel: " + fit.error().message);
    }
    return fit->amplitude_rms() / s_ref;
}

} // namespace

double reachable_level(const rig::ExciterLimits& limits, double frequency_hz, double target_rms) {
    double level = target_rms;
    if (limits.max_displacement_pp_m > 0.0) {
        const double omega = 2.0 * std::numbers::pi * frequency_hz;
        // Peak displacement a_peak/ω², with a 10 % margin on the stroke.
        const double max_rms =
            0.9 * (limits.max_displacement_pp_m / 2.0) * omega * omega / std::numbers::sqrt2;
        level = std::min(level, max_rms);
    }
    if (limits.max_acceleration_rms_ms2 > 0.0) {
        level = std::min(level, 0.9 * limits.max_acceleration_rms_ms2);
    }
    return level;
}

void settle(rig::Rig& rig, double seconds, std::stop_token stop) {
    if (seconds <= 0.0) {
        return;
    }
    if (auto sim = rig.simulation()) {
        sim->wait(seconds, stop);
        return;
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!stop.stop_requested() && std::chrono::steady_clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

Result<LevelResult> settle_level(rig::Rig& rig, double frequency_hz, double s_ref,
                                 const MeasurementRules& rules, double drive_hint,
                                 std::stop_token stop) {
    const rig::ExciterLimits limits =
        rig.exciter().call([](rig::Exciter& e, std::stop_token) { return e.limits(); });
    LevelResult out;
    out.target_rms = reachable_level(limits, frequency_hz, rules.target_a_ref_rms);
    const std::string at = num(frequency_hz) + " Hz";
    double drive = drive_hint > 0.0 ? drive_hint : 0.05 * limits.max_drive;
    auto set =
        rig.exciter().call([frequency_hz, drive](rig::Exciter& e, std::stop_token) -> Result<bool> {
            if (auto r = e.set_frequency(frequency_hz); !r) {
                return r;
            }
            if (auto r = e.set_drive(drive); !r) {
                return r;
            }
            return e.set_enabled(true);
        });
    if (!set) {
        return make_error("exciter at " + at + ": " + set.error().message);
    }
    for (out.tries = 1; out.tries <= rules.max_level_tries; ++out.tries) {
        settle(rig, rules.settle_s, stop);
        if (stop.stop_requested()) {
            return make_error("level adjustment at " + at + " stopped");
        }
        auto level = measure_level(rig, frequency_hz, s_ref, rules.level_check_s, stop);
        if (!level) {
            return make_error("amplitude loop at " + at + ": " + level.error().message);
        }
        out.a_ref_rms = *level;
        out.drive = drive;
        if (std::abs(*level / out.target_rms - 1.0) <= rules.level_tolerance) {
            return out;
        }
        if (!(*level > 0.0)) {
            return make_error("amplitude loop at " + at +
                              ": the reference sees no vibration at drive " + num(drive) +
                              " V; check the amplifier, the exciter and the reference cable");
        }
        // The exciter is linear in the drive: scale it, aiming at the middle of the band.
        double next = drive * out.target_rms / *level;
        if (next > limits.max_drive) {
            if (drive >= limits.max_drive) {
                return make_error("amplitude loop at " + at + ": the exciter reaches only " +
                                  num(*level) + " m/s² at its drive limit " +
                                  num(limits.max_drive) + " V, short of " + num(out.target_rms) +
                                  " m/s²; check the amplifier's gain and the exciter's load");
            }
            next = limits.max_drive;
        }
        drive = next;
        auto r = rig.exciter().call(
            [drive](rig::Exciter& e, std::stop_token) { return e.set_drive(drive); });
        if (!r) {
            return make_error("exciter at " + at + ": " + r.error().message);
        }
    }
    return make_error("amplitude loop at " + at + ": a_ref did not settle within ±" +
                      num(100.0 * rules.level_tolerance) + " % of " + num(out.target_rms) +
                      " m/s² after " + std::to_string(rules.max_level_tries) +
                      " drive adjustments (last " + num(out.a_ref_rms) +
                      " m/s²); check that the exciter and amplifier are stable, then resume");
}

Result<PointRecords> record_point(rig::Rig& rig, double seconds, bool with_mems,
                                  std::stop_token stop) {
    auto daq_job = rig.daq().submit(
        [seconds, stop](rig::Daq& d, std::stop_token) { return d.acquire(seconds, stop); });
    std::optional<rig::InstrumentJob<Result<rig::MemsRecord>>> mems_job;
    if (with_mems) {
        mems_job = rig.mems_board().submit([seconds, stop](rig::MemsBoard& m, std::stop_token) {
            return m.record(seconds, stop);
        });
    }
    daq_job.future.waitForFinished();
    Result<rig::DaqRecord> daq = daq_job.future.takeResult();
    std::optional<Result<rig::MemsRecord>> mems;
    if (mems_job) {
        mems_job->future.waitForFinished();
        mems = mems_job->future.takeResult();
    }
    if (!daq) {
        return make_error("DAQ: " + daq.error().message);
    }
    if (mems && !*mems) {
        return make_error("MEMS board: " + mems->error().message);
    }
    PointRecords out;
    out.daq = std::move(daq).value();
    if (mems) {
        out.mems = std::move(*mems).value();
    }
    auto ref = channel_of(out.daq, rig::DaqChannelRole::reference_accelerometer, "reference");
    if (!ref) {
        return ref.error();
    }
    out.reference_channel = *ref;
    const rig::DaqSettings settings =
        rig.daq().call([](rig::Daq& d, std::stop_token) { return d.settings(); });
    if (*ref < settings.ranges_v.size()) {
        out.reference_range_v = settings.ranges_v[*ref];
    }
    if (auto v = channel_of(out.daq, rig::DaqChannelRole::vibrometer, "vibrometer")) {
        out.vibrometer_channel = *v;
        if (*v < settings.ranges_v.size()) {
            out.vibrometer_range_v = settings.ranges_v[*v];
        }
    }
    return out;
}

} // namespace triaxcal::session
