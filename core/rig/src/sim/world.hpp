// The shared world of the simulated rig (internal): the configuration, the timeline of states
// (one Segment per command, each holding its precomputed harmonic responses), the clock and the
// instruments' cursors. Instruments lock it briefly to issue a command or to reserve a stretch
// of world time and copy the segments they need; samples are generated outside the lock by the
// functions of signal_gen.hpp.
#pragma once

#include <triaxcal/engine/distributions.hpp>
#include <triaxcal/rig/sim/sim_config.hpp>

#include <Eigen/Core>

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <stop_token>
#include <vector>

namespace triaxcal::rig::sim::detail {

constexpr int harmonics = 3; ///< fundamental, 2nd and 3rd harmonic of the armature motion

/// The world between two commands: the state and its response per harmonic h (index h − 1) at
/// h·f, so that generating a sample is a few complex multiplications.
struct Segment {
    double t0 = 0.0;
    ExciterState exciter;
    double omega = 0.0;  ///< 2πf
    double phase0 = 0.0; ///< oscillator phase at t0, rad, in [0, 2π)
    Complex env_start;   ///< armature fundamental (RMS phasor) at t0 …
    Complex env_target;  ///< … settling towards this with the exciter's time constant
    double tau = 0.02;
    double modulation = 0.0; ///< fault: 1 + m·sin(2πt/T) on the armature amplitude
    double modulation_period_s = 5.0;

    bool mems_mounted = true;
    Eigen::Matrix3d frame = Eigen::Matrix3d::Identity(); ///< true R(α, ω)·P

    std::array<Complex, harmonics> distortion{}; ///< relative armature harmonic (1 for h = 1)
    std::array<Vector3c, harmonics> table{};     ///< A'(h·f) per unit armature acceleration
    std::array<Complex, harmonics> reference{};  ///< reference volts per m/s² of armature
    std::array<Complex, harmonics> ldv{};        ///< decoder volts per m/s² of armature
    double ldv_limit_v = 10.0;                   ///< decoder output saturation
    double ldv_noise_v = 0.0;                    ///< RMS
};

struct MemsState {
    double range_g = 4.0;
    double odr_nominal_hz = 6660.0;
    double epoch_s = 0.0; ///< time of sample 0 of the sensor's current grid
};

/// Everything a command may change; the next segment is built from it.
struct WorldState {
    ExciterState exciter{160.0, 0.0, false};
    MountingState mounting;
    std::size_t plane = 0;
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    TableAxis aim = TableAxis::z;
    std::size_t vibrometer_range = 0;
    SimFaults faults;
};

class World {
public:
    explicit World(SimConfig config);

    const SimConfig& config() const { return config_; }

    // ------------------------------------------------------------------------------ clock
    double now() const;
    /// A new instrument cursor (its acquisitions follow one another).
    int add_cursor();
    /// A new noise stream (see NoiseStream): its number.
    std::uint64_t add_stream();
    /// The restart count and the seed of stream `stream` since the last restart.
    std::uint64_t generation() const;
    std::uint64_t stream_seed(std::uint64_t stream) const;

    /// Starts a stretch of world history that depends only on `key`, the world's state
    /// (mounting, aim, ranges, faults) and the commands that follow, not on what came before:
    /// the exciter is switched off (frequency kept), the oscillator phase and the envelope start
    /// from zero, the MEMS sample grid restarts, every noise stream is reseeded from (seed, key),
    /// and in virtual time the clock moves on to restart_time(key) (when that is not in the
    /// past; otherwise to now, and the history is no longer a function of the key alone).
    /// Real time cannot jump: the clock keeps running, the rest applies.
    void restart(std::uint64_t key);
    /// restart_spacing_s · (key + 1): far enough apart for any point's records.
    static double restart_time(std::uint64_t key);
    static constexpr double restart_spacing_s = 120.0;
    /// Start of an acquisition of `duration` by `cursor` (virtual time: the later of the
    /// cursor and the last command; the stretch is reserved at once). end() records where it
    /// really ended (earlier when stopped or stalled).
    double begin(int cursor, double duration);
    void end(int cursor, double t_end);
    /// Real time: blocks until world time t (or stop) and returns the time reached; virtual:
    /// returns t at once unless stop was already requested (then the start time).
    double sleep_until(double t_start, double t, const std::stop_token& stop) const;
    void wait(double seconds, const std::stop_token& stop);

    // ---------------------------------------------------------------------------- commands
    WorldState state() const;
    /// Applies `change` to a copy of the state, at the command time; `check` may refuse it.
    template <class Change> Result<bool> command(Change&& change);

    MemsState mems() const;
    /// Sets the full scale and the nominal ODR; a new ODR restarts the sensor's sample grid at
    /// the command time. Both are commands (they move the virtual clock like the others).
    void set_mems(double range_g, double odr_nominal_hz);
    DaqSettings daq_settings() const;
    void set_daq_settings(const DaqSettings& settings);

    /// Copies of the segments covering [t_a, t_b].
    std::vector<Segment> segments(double t_a, double t_b) const;

private:
    void append_segment_locked(const WorldState& next, double t);
    double now_locked() const;
    double wall_now() const;

    const SimConfig config_;
    const std::chrono::steady_clock::time_point wall_start_;
    mutable std::mutex mutex_;
    WorldState state_;
    MemsState mems_;
    DaqSettings daq_;
    std::vector<Segment> timeline_;
    std::vector<double> cursors_;
    double last_command_ = 0.0;
    std::uint64_t streams_ = 0;
    std::uint64_t generation_ = 0;
    std::uint64_t restart_key_ = 0;

    mutable std::mutex sleep_mutex_;
    mutable std::condition_variable_any sleep_cv_;
};

/// An instrument's noise generator, reseeded when the world restarts (World::restart) from the
/// restart's key and the stream's number, so records after a restart do not depend on how many
/// random numbers were drawn before it. Use from the instrument's own thread.
class NoiseStream {
public:
    explicit NoiseStream(World& world)
        : world_(&world), stream_(world.add_stream()), generation_(world.generation()),
          rng_(world.stream_seed(stream_)) {}
    engine::Rng& get() {
        const std::uint64_t g = world_->generation();
        if (g != generation_) {
            generation_ = g;
            rng_ = engine::Rng(world_->stream_seed(stream_));
        }
        return rng_;
    }

private:
    World* world_;
    std::uint64_t stream_;
    std::uint64_t generation_;
    engine::Rng rng_;
};

/// Builds the segment for `state` starting at t, continuing the phase and envelope of `prev`.
Segment make_segment(const SimConfig& config, const WorldState& state, const Segment* prev,
                     double t);

/// The complex armature fundamental at t (the envelope, before the modulation fault).
Complex envelope_at(const Segment& s, double t);
double phase_at(const Segment& s, double t);

/// Mixes a seed and a stream number into a generator seed (splitmix64).
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream);

template <class Change> Result<bool> World::command(Change&& change) {
    std::lock_guard lock(mutex_);
    WorldState next = state_;
    Result<bool> ok = change(next);
    if (!ok) {
        return ok;
    }
    const double t = now_locked();
    last_command_ = t;
    state_ = next;
    append_segment_locked(next, t);
    return ok;
}

} // namespace triaxcal::rig::sim::detail
