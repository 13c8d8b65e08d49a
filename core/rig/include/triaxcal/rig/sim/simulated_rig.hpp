// The simulated rig: the default bench when no hardware is configured (METHOD.md §1,
// docs/simulator.md). One world — the exciter's state over time, what is mounted, where the
// vibrometer points, the faults — shared by the simulated instruments, which its factory methods
// return behind the ordinary interfaces of instruments.hpp. Each instrument may run on its own
// worker thread; the world is locked only briefly, records are generated outside the lock.
//
// The clock. Virtual (the default): as fast as the CPU allows. Each acquisition (DAQ record,
// MEMS record) starts at the later of its own instrument's previous end and the last command
// (set_frequency, set_drive, set_mounting, set_aim, wait(), …), so a DAQ record and a MEMS
// record started after the same command cover the same world time whatever the threads'
// timing, and a command is issued after every acquisition already under way. Real time: world
// time is wall time since the rig was made, and records block until their time has passed.
//
// Determinism: the same configuration (seed included) and the same calls in the same order on
// each instrument give bit-identical records; every instrument draws its noise from its own
// generator, seeded from the configuration's seed and the order the instruments were made in.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/instruments.hpp>
#include <triaxcal/rig/sim/mems_stream.hpp>
#include <triaxcal/rig/sim/sim_config.hpp>

#include <Eigen/Core>

#include <memory>
#include <stop_token>
#include <string>

namespace triaxcal::rig::sim {

namespace detail {
class World;
}

/// What is really mounted: the plane's true tilt, ω and the axes (ground truth for tests).
struct MountingTruth {
    std::string plane_id;
    double tilt_deg = 0.0;     ///< true α (nominal + the plane's tilt error)
    double rotation_deg = 0.0; ///< ω
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); ///< signed permutation P
    bool mems_mounted = true;
};

class SimulatedRig {
public:
    /// Validates the configuration; the error names the field to fix.
    static Result<SimulatedRig> create(SimConfig config);

    SimulatedRig(SimulatedRig&&) noexcept;
    SimulatedRig& operator=(SimulatedRig&&) noexcept;
    ~SimulatedRig();

    const SimConfig& config() const;

    std::unique_ptr<Exciter> make_exciter();
    std::unique_ptr<Daq> make_daq(); ///< channels "reference" and "vibrometer"
    std::unique_ptr<Vibrometer> make_vibrometer();
    std::unique_ptr<MemsBoard> make_mems_board();
    std::unique_ptr<Fixture> make_fixture();
    /// The sensor's samples as a continuing stream from the current world time, for the TXB/1
    /// board emulator. It follows the MEMS board's range and ODR (set them through a
    /// make_mems_board() handle); serial faults are the emulator's, not the stream's. Use a
    /// real-time rig when the stream is paced by a wall clock.
    std::unique_ptr<MemsSampleStream> open_mems_stream();

    /// World time, s: virtual or wall time since the rig was made.
    double now() const;
    /// Lets `seconds` of world time pass (settling): virtual mode moves the clock on, real time
    /// sleeps (returning early on `stop`).
    void wait(double seconds, std::stop_token stop = {});

    /// Makes what follows depend on `key` alone (and the mounting, aim, ranges and faults in
    /// force, and the commands that follow), not on what came before: the exciter is switched
    /// off, its oscillator and the MEMS sample grid restart, every instrument's noise is
    /// reseeded from (seed, key) and the virtual clock moves on to a time fixed by the key. The
    /// sequencer calls it (through Rig::begin_point) before each point with the point's ordinal,
    /// so a session resumed on a new rig records what an uninterrupted one would have. Keys
    /// must increase (a key whose time has passed keeps the clock, and the records then depend
    /// on the history again).
    void restart(std::uint64_t key);

    SimFaults faults() const;
    void set_faults(const SimFaults& faults); ///< from now on

    // Ground truth, for tests and the simulator's own display.
    MountingTruth mounting_truth() const;
    double mems_odr_true_hz() const;          ///< for the board's current nominal ODR
    Eigen::Matrix3d mems_sensitivity() const; ///< flat S, LSB/(m/s²), current range
    Eigen::Matrix3d mems_sensitivity_at(double frequency_hz) const; ///< S·|H_lowpass(f)|
    /// Steady armature acceleration phasor for the exciter's current frequency and drive.
    Complex armature_acceleration() const;

private:
    explicit SimulatedRig(std::shared_ptr<detail::World> world);
    std::shared_ptr<detail::World> world_;
};

} // namespace triaxcal::rig::sim
