// The calibration sequencer (METHOD.md §7): plane characterisations (per plane: aim the laser
// along x', y', z', sweep) and MEMS calibration sessions (positions × frequencies), driven
// through the rig's instrument hosts only and checkpointed in the store.
//
// A calibration session is a state machine kept in the database (store::SessionState):
//   planned → running ⇄ paused, running → completed | aborted | failed, failed → running.
// run_calibration() takes a session from planned, paused or failed to running and measures the
// store's next_point() until none is left: every point (accepted, or rejected with its reason
// and re-measured up to max_attempts) is committed in one transaction with its raw records, so a
// crash, a kill or a lost instrument loses at most the point being measured, and a resumed
// session starts at the first point without an accepted or given-up record — nothing measured
// twice. Before each point the rig is told the point's ordinal (Rig::begin_point), which makes a
// simulated bench record the same whether or not the session was interrupted.
//
// The operator is asked, through Prompt data the GUI and the CLI render, to mount each position
// (plane, rotation, axes) and to aim the laser; on the simulated bench the fixture and the
// vibrometer carry out the prompt themselves.
//
// Everything here blocks: run it on a worker thread (the GUI's sequencer thread, or the CLI's
// main thread), with its own store::Database (a Database belongs to one thread).
#pragma once

#include <triaxcal/engine/measurement.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/reference_table.hpp>
#include <triaxcal/rig/rig.hpp>
#include <triaxcal/session/plan.hpp>
#include <triaxcal/session/point_record.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/sessions.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>

namespace triaxcal::session {

/// Something the operator must do before the sequencer goes on.
struct Prompt {
    enum class Kind {
        mount_position, ///< mount the plane, the MEMS on it at this rotation and axes
        aim_laser,      ///< aim the vibrometer along this table axis of the plane
    };
    Kind kind = Kind::mount_position;
    std::string plane_id;
    double tilt_deg = 0.0;
    double rotation_deg = 0.0;
    std::string axes = "x,y,z";
    rig::TableAxis aim = rig::TableAxis::z;
    std::string text; ///< what to say, e.g. "Mount plane P35 (35°) with the MEMS at ω = 45°"
};

/// What the sequencer is doing, for progress bars and logs.
struct Progress {
    std::string stage; ///< "characterising P35" or "calibrating"
    int done = 0;      ///< points finished (accepted or given up) …
    int total = 0;     ///< … of this many
    int rejected = 0;  ///< rejected records so far (each re-measured or given up)
    std::string point; ///< the point being measured, e.g. "P35_r45 at 80 Hz, attempt 1"
    std::optional<double> remaining_s; ///< estimated time remaining (wall clock)
};

/// A point just committed, for live plots: its records (the reference channel in volts, the
/// MEMS samples x, y, z interleaved) and what the analysis made of them.
struct RecordedPoint {
    std::string plane_id;
    double rotation_deg = 0.0;
    double frequency_hz = 0.0;
    int attempt = 1;
    bool accepted = false;
    std::string reject_reason;
    std::vector<double> reference_volts;
    double sample_rate_hz = 0.0;
    std::vector<std::int32_t> mems_samples;
    double odr_hz = 0.0;
    double a_ref_rms = 0.0;                                   ///< m/s² RMS
    Eigen::Vector3d outputs_rms_lsb = Eigen::Vector3d::Zero(); ///< |MEMS axis phasors|, LSB RMS
};

/// Who answers prompts and hears about progress. Called on the sequencer's thread.
struct SequencerHooks {
    /// Blocks until the operator has done what the prompt says (true), or declines (false: the
    /// session pauses). Empty: every prompt is taken as done (simulated bench, scripted runs).
    std::function<bool(const Prompt&)> confirm;
    std::function<void(const Progress&)> progress;
    /// A line for the log: what happened (a point rejected and why, a pause, a resume).
    std::function<void(const std::string&)> message;
    /// Every committed point (accepted or rejected), after its transaction.
    std::function<void(const RecordedPoint&)> point_recorded;
};

/// Pause and abort requests from another thread (the GUI): pause takes effect after the point
/// being measured is committed; abort stops the instruments at once and loses that point only.
struct SequencerControl {
    std::atomic<bool> pause_requested{false};
    std::stop_source abort;
};

/// The reference sensor's certificate table as the rig's reference table: for interpolation,
/// and for run directories (its certificate number and laboratory as the "certificate" and
/// "calibrated_by" keys).
rig::ReferenceTable reference_table(const store::ReferenceSensor& sensor,
                                    const store::ReferenceCalibration& calibration);

/// The checks done before anything is measured; each failure says what to do. `today` is
/// YYYY-MM-DD. Refuses: a reference calibration due on or before today, a position whose plane
/// characterisation is missing or does not cover every planned frequency, a plan that cannot
/// determine the matrix (check_plan).
Result<bool> check_session_can_run(store::Database& db, std::int64_t session_id,
                                   const std::string& today);

enum class RunOutcome { completed, paused, aborted };

struct RunReport {
    RunOutcome outcome = RunOutcome::completed;
    std::string reason;     ///< why it paused or was aborted
    int points_measured = 0; ///< points committed by this run (accepted or rejected)
};

/// Measures the session to its end, or until paused (a request, a declined prompt, a lost MEMS
/// board: the session is left paused with the reason, and resuming it later goes on where it
/// stopped) or aborted. An Error means the session could not run or failed (it is then left
/// failed with the message, e.g. an amplitude loop that did not settle): fix the cause and run
/// it again to resume. Points use the session's plan (MeasurementRules in its plan_json).
Result<RunReport> run_calibration(rig::Rig& rig, store::Database& db, const store::Actor& actor,
                                  std::int64_t session_id, const SequencerHooks& hooks,
                                  SequencerControl& control);

struct CharacterisationReport {
    std::int64_t characterisation_id = 0;
    int records = 0;  ///< vibrometer records taken (accepted and rejected)
    int rejected = 0;
};

/// Characterises one plane (METHOD.md §7.1): for x', y', z' in turn, asks to aim the laser, then
/// sweeps the plan's frequencies (amplitude loop, synchronous reference and vibrometer record,
/// engine::analyse_plane_axis, up to max_attempts per frequency), and stores the phasors with
/// their uncertainties and the raw records as one new characterisation of the plane. A
/// frequency that gets no accepted record fails the characterisation (nothing is stored).
/// `key_base` makes the rig keys (Rig::begin_point) of this plane distinct from others.
Result<CharacterisationReport>
characterise_plane(rig::Rig& rig, store::Database& db, const store::Actor& actor,
                   const CharacterisationPlan& plan, std::int64_t plane_db_id,
                   const rig::ReferenceTable& reference, std::uint64_t key_base,
                   const SequencerHooks& hooks, SequencerControl& control);

} // namespace triaxcal::session
