// The simulated rig's shared world: timeline of segments, clock, cursors (world.hpp).
#include "world.hpp"

#include <triaxcal/rig/sim/physics.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace triaxcal::rig::sim::detail {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

Eigen::Vector3d unit(TableAxis axis) {
    switch (axis) {
    case TableAxis::x:
        return Eigen::Vector3d::UnitX();
    case TableAxis::y:
        return Eigen::Vector3d::UnitY();
    case TableAxis::z:
        break;
    }
    return Eigen::Vector3d::UnitZ();
}

} // namespace

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double phase_at(const Segment& s, double t) {
    return std::fmod(s.phase0 + s.omega * (t - s.t0), two_pi);
}

Complex envelope_at(const Segment& s, double t) {
    const double dt = t - s.t0;
    if (dt <= 0.0) {
        return s.env_start;
    }
    if (dt > 40.0 * s.tau) {
        return s.env_target;
    }
    return s.env_target + (s.env_start - s.env_target) * std::exp(-dt / s.tau);
}

Segment make_segment(const SimConfig& config, const WorldState& state, const Segment* prev,
                     double t) {
    Segment s;
    s.t0 = t;
    s.exciter = state.exciter;
    const double f = state.exciter.frequency_hz;
    s.omega = two_pi * f;
    s.tau = config.exciter.settle_time_constant_s;
    s.phase0 = prev ? phase_at(*prev, t) : 0.0;
    if (s.phase0 < 0.0) {
        s.phase0 += two_pi;
    }
    s.env_start = prev ? envelope_at(*prev, t) : Complex(0.0, 0.0);
    s.env_target = state.exciter.enabled ? state.exciter.drive * exciter_response(config.exciter, f)
                                         : Complex(0.0, 0.0);
    s.modulation = state.faults.amplitude_modulation;
    s.modulation_period_s = state.faults.amplitude_modulation_period_s;

    const PlaneModel& plane = config.planes[state.plane];
    s.mems_mounted = state.mounting.mems_mounted;
    s.frame = sensor_frame(plane.tilt_deg + plane.tilt_error_deg, state.mounting.rotation_deg,
                           state.axes);

    const VibrometerRangeModel& range = config.vibrometer.ranges[state.vibrometer_range];
    s.ldv_limit_v = range.max_velocity_mps / range.scale_mps_per_v;
    s.ldv_noise_v = range.noise_mps_rms / range.scale_mps_per_v;
    const Eigen::Vector3d beam = unit(state.aim);
    s.distortion = {Complex(1.0, 0.0), config.exciter.distortion_h2, config.exciter.distortion_h3};
    for (int h = 0; h < harmonics; ++h) {
        const auto i = static_cast<std::size_t>(h);
        const double fh = f * (h + 1);
        s.table[i] = table_response(config.exciter, plane, fh);
        s.reference[i] = reference_sensitivity(config.reference, fh) * state.faults.reference_gain;
        // The beam sees the velocity along its axis, a/(i·2πf), in volts of the range.
        const Complex along =
            beam(0) * s.table[i](0) + beam(1) * s.table[i](1) + beam(2) * s.table[i](2);
        s.ldv[i] = fh > 0.0 ? along / Complex(0.0, two_pi * fh) / range.scale_mps_per_v
                            : Complex(0.0, 0.0);
    }
    return s;
}

World::World(SimConfig config)
    : config_(std::move(config)), wall_start_(std::chrono::steady_clock::now()) {
    state_.mounting = config_.mounting;
    const PlaneModel* plane = find_plane(config_, config_.mounting.plane_id);
    state_.plane = static_cast<std::size_t>(plane - config_.planes.data());
    state_.mounting.plane_id = plane->id;
    state_.axes = parse_axes(config_.mounting.axes).value_or(Eigen::Matrix3d::Identity());
    state_.vibrometer_range = config_.vibrometer.range_index;
    state_.faults = config_.faults;
    mems_.range_g = config_.mems.range_g;
    mems_.odr_nominal_hz = config_.mems.odr_hz;
    mems_.epoch_s = config_.mems.sample_offset_s;
    daq_.sample_rate_hz = config_.daq.sample_rate_hz;
    daq_.ranges_v = config_.daq.channel_ranges_v;
    timeline_.push_back(make_segment(config_, state_, nullptr, 0.0));
}

double World::wall_now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

double World::now_locked() const {
    if (config_.realtime) {
        return std::max(wall_now(), last_command_);
    }
    double t = last_command_;
    for (double c : cursors_) {
        t = std::max(t, c);
    }
    return t;
}

double World::now() const {
    std::lock_guard lock(mutex_);
    return now_locked();
}

int World::add_cursor() {
    std::lock_guard lock(mutex_);
    cursors_.push_back(0.0);
    return static_cast<int>(cursors_.size()) - 1;
}

std::uint64_t World::add_stream() {
    std::lock_guard lock(mutex_);
    return streams_++;
}

std::uint64_t World::generation() const {
    std::lock_guard lock(mutex_);
    return generation_;
}

std::uint64_t World::stream_seed(std::uint64_t stream) const {
    std::lock_guard lock(mutex_);
    // Before any restart: the seeds streams have always had.
    const std::uint64_t base =
        generation_ == 0 ? config_.seed : mix_seed(config_.seed ^ 0x5EED5EED5EED5EEDull, restart_key_);
    return mix_seed(base, stream);
}

double World::restart_time(std::uint64_t key) {
    return restart_spacing_s * static_cast<double>(key + 1);
}

void World::restart(std::uint64_t key) {
    std::lock_guard lock(mutex_);
    double t = now_locked();
    if (!config_.realtime) {
        t = std::max(t, restart_time(key));
        for (double& c : cursors_) {
            c = t;
        }
    }
    last_command_ = t;
    state_.exciter.enabled = false;
    state_.exciter.drive = 0.0;
    timeline_.push_back(make_segment(config_, state_, nullptr, t));
    mems_.epoch_s = t + config_.mems.sample_offset_s;
    ++generation_;
    restart_key_ = key;
}

double World::begin(int cursor, double duration) {
    std::lock_guard lock(mutex_);
    auto& c = cursors_[static_cast<std::size_t>(cursor)];
    const double t = config_.realtime ? now_locked() : std::max(c, last_command_);
    // Reserved at once, so that a command issued meanwhile lands after this acquisition.
    c = t + duration;
    return t;
}

void World::end(int cursor, double t_end) {
    std::lock_guard lock(mutex_);
    cursors_[static_cast<std::size_t>(cursor)] = t_end;
}

double World::sleep_until(double t_start, double t, const std::stop_token& stop) const {
    if (!config_.realtime) {
        return stop.stop_requested() ? t_start : t;
    }
    const auto deadline =
        wall_start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(t));
    std::unique_lock lock(sleep_mutex_);
    sleep_cv_.wait_until(lock, stop, deadline, [] { return false; });
    return std::clamp(wall_now(), t_start, t);
}

void World::wait(double seconds, const std::stop_token& stop) {
    if (!(seconds > 0.0)) {
        return;
    }
    if (config_.realtime) {
        const double t0 = now();
        sleep_until(t0, t0 + seconds, stop);
        return;
    }
    std::lock_guard lock(mutex_);
    last_command_ = now_locked() + seconds;
}

WorldState World::state() const {
    std::lock_guard lock(mutex_);
    return state_;
}

MemsState World::mems() const {
    std::lock_guard lock(mutex_);
    return mems_;
}

void World::set_mems(double range_g, double odr_nominal_hz) {
    std::lock_guard lock(mutex_);
    const double t = now_locked();
    last_command_ = t;
    mems_.range_g = range_g;
    if (odr_nominal_hz != mems_.odr_nominal_hz) {
        mems_.odr_nominal_hz = odr_nominal_hz;
        mems_.epoch_s = t;
    }
}

DaqSettings World::daq_settings() const {
    std::lock_guard lock(mutex_);
    return daq_;
}

void World::set_daq_settings(const DaqSettings& settings) {
    std::lock_guard lock(mutex_);
    daq_ = settings;
}

void World::append_segment_locked(const WorldState& next, double t) {
    // Commands come in time order: the clock never goes back.
    timeline_.push_back(make_segment(config_, next, &timeline_.back(), t));
}

std::vector<Segment> World::segments(double t_a, double t_b) const {
    std::lock_guard lock(mutex_);
    // The last segment starting at or before t_a, up to the last one starting before t_b.
    const auto after_a = std::upper_bound(timeline_.begin(), timeline_.end(), t_a,
                                          [](double t, const Segment& s) { return t < s.t0; });
    const auto first = after_a == timeline_.begin() ? after_a : after_a - 1;
    const auto last = std::upper_bound(first, timeline_.end(), t_b,
                                       [](double t, const Segment& s) { return t < s.t0; });
    return std::vector<Segment>(first, last);
}

} // namespace triaxcal::rig::sim::detail
