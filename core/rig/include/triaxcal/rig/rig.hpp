// A bench built from a rig configuration: every instrument created by its driver from the
// registration list (rig_config.hpp), each on its own worker thread (instrument_thread.hpp).
// The sequencer and the GUI talk to the instruments through the hosts only.
#pragma once

#include <triaxcal/rig/instrument_thread.hpp>
#include <triaxcal/rig/instruments.hpp>
#include <triaxcal/rig/rig_config.hpp>
#include <triaxcal/rig/sim/simulated_rig.hpp>

#include <functional>
#include <memory>

namespace triaxcal::rig {

/// Instruments a caller makes instead of the configured driver (tests and tools). The MEMS
/// board gets the simulated world (null when nothing is simulated): e.g. the TXB/1 driver
/// talking to the board emulator in virtual time, the simulated sensor as its signal, so the
/// serial driver runs a whole calibration on the simulated rig.
struct RigFactories {
    std::function<Result<std::unique_ptr<MemsBoard>>(std::shared_ptr<sim::SimulatedRig>)> mems_board;
};

/// What Rig::create checks before it opens anything: drivers that can work together (a
/// simulated DAQ or MEMS board needs the simulated fixture), a readable simulation, and the
/// options a driver needs (a txb-serial board's port and baud rate). For a settings screen:
/// an error names the instrument and the field to fix.
Result<bool> check_rig_config(const RigConfig& config,
                              const QString& source = QStringLiteral("rig configuration"));

class Rig {
public:
    /// Builds every instrument. An error names the instrument kind, its driver and what failed
    /// (e.g. a serial port that does not exist), so the user knows which setting to fix.
    static Result<std::unique_ptr<Rig>> create(const RigConfig& config,
                                               const QString& source = QStringLiteral("rig configuration"),
                                               RigFactories factories = {});

    InstrumentHost<Exciter>& exciter() { return *exciter_; }
    InstrumentHost<Daq>& daq() { return *daq_; }
    InstrumentHost<Vibrometer>& vibrometer() { return *vibrometer_; }
    InstrumentHost<MemsBoard>& mems_board() { return *mems_board_; }
    InstrumentHost<Fixture>& fixture() { return *fixture_; }

    /// The simulated world when any backend is simulated (its ground truth, faults and settling
    /// time), otherwise null.
    std::shared_ptr<sim::SimulatedRig> simulation() const { return simulation_; }
    const RigConfig& config() const { return config_; }

    /// Called by the sequencer before each point with the point's ordinal in the session (an
    /// increasing number): on a simulated bench it restarts the world's history from the key
    /// (sim::SimulatedRig::restart), so a resumed session records bit for bit what an
    /// uninterrupted one would have; on real hardware it does nothing.
    void begin_point(std::uint64_t ordinal);
    /// Stops every running and queued instrument job (abort).
    void request_stop_all();

private:
    Rig() = default;
    RigConfig config_;
    std::shared_ptr<sim::SimulatedRig> simulation_;
    // Destroyed in reverse order: the instruments go before the world they share.
    std::unique_ptr<InstrumentHost<Exciter>> exciter_;
    std::unique_ptr<InstrumentHost<Daq>> daq_;
    std::unique_ptr<InstrumentHost<Vibrometer>> vibrometer_;
    std::unique_ptr<InstrumentHost<MemsBoard>> mems_board_;
    std::unique_ptr<InstrumentHost<Fixture>> fixture_;
};

} // namespace triaxcal::rig
