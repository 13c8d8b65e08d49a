// The demonstration: a whole calibration on the simulated rig (`triaxcal-cli demo`, and the GUI
// when no hardware is configured). It enters what a laboratory would have entered (the
// laboratory, a demo operator and metrologist, the simulated MEMS as the device, the simulated
// reference accelerometer with its certificate, the six planes), characterises every plane that
// has no current characterisation, creates a calibration session with the default plan and runs
// it. Run again on the same database with the same tag, it resumes the unfinished session.
#pragma once

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/sim/sim_config.hpp>
#include <triaxcal/session/certificate_issue.hpp>
#include <triaxcal/session/plan.hpp>
#include <triaxcal/session/sequencer.hpp>
#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/database.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace triaxcal::session {

struct DemoOptions {
    std::uint64_t seed = 1; ///< the simulated bench (its true sensor, planes, noise) and the MC
    bool fast = false;      ///< fast_demo_frequencies() instead of the 1/3-octave sweep
    engine::CorrectionModel model = engine::CorrectionModel::rotation;
    /// Identifies the demo's session among others in the database (the CLI uses --out's
    /// absolute path): a run with the same tag, seed, model and speed resumes it.
    std::string tag;
    /// Also take up the demo's completed session (and run nothing): for a run that was stopped
    /// after the measurements but before its result was written.
    bool reuse_completed = false;
    /// Who runs it (the GUI's signed-in user): the session's operator and the audit trail's
    /// actor. Nothing: the demo laboratory's demo operator.
    std::optional<store::Actor> actor;

    // What the desktop wizard chose for a new session (a resumed one keeps its own). Nothing:
    // the demo laboratory's simulated MEMS, no customer, the simulated reference's certificate,
    // demo_plan(). On the simulated bench the device record names what is calibrated; the
    // signals are the simulated sensor's whichever device is chosen.
    std::optional<std::int64_t> device_id;
    std::optional<std::int64_t> customer_id;
    std::optional<std::int64_t> reference_calibration_id;
    /// Positions on the bench's planes (P0 … P90) at any frequencies in 5 Hz to 3150 Hz.
    std::optional<CalibrationPlan> plan;
    /// The environmental conditions read at the start, recorded with the new session.
    std::optional<store::ConditionsReading> conditions;
};

/// The plan of the demo: default_calibration_plan(), or with fast its positions at
/// fast_demo_frequencies().
CalibrationPlan demo_plan(const DemoOptions& options);
/// 10, 80, 630 and 2500 Hz: the low band, the exciter's lateral mode, mid band, the top.
std::vector<double> fast_demo_frequencies();

/// The simulated bench of a seed as the demo uses it (default_sim_config(seed), with the
/// reference certificate dated `today`, YYYY-MM-DD: calibrated 90 days before, due a year later).
rig::sim::SimConfig demo_sim_config(std::uint64_t seed, const std::string& today);

/// The password of the demo laboratory's users (demo-operator, demo-metrologist), with which the
/// demo signs its certificates. Documented, so never use the demo users in a real laboratory.
inline constexpr std::string_view demo_password = "triaxcal-demo";
inline constexpr const char* demo_customer_name = "Demonstration customer";

struct DemoLab {
    std::int64_t operator_id = 0;
    std::int64_t metrologist_id = 0;
    std::int64_t customer_id = 0;
    std::int64_t device_id = 0;
    std::int64_t reference_calibration_id = 0;
    std::map<std::string, std::int64_t> planes; ///< code → plane id
};

/// Enters what is missing of the demo laboratory (idempotent: finds what is there).
Result<DemoLab> prepare_demo_lab(store::Database& db, const rig::sim::SimConfig& sim);

struct DemoRun {
    std::int64_t session_id = 0;
    bool resumed = false;
    int planes_characterised = 0;
    RunReport report;
};

/// Finds the demo's unfinished session (same tag, seed, model, fast) or characterises the planes
/// the plan mounts (those without a characterisation covering its frequencies) and creates one, then runs it to its end (or until paused or aborted) on `bench`, or when
/// null on a new simulated rig of demo_sim_config(seed, today).
Result<DemoRun> run_demo(store::Database& db, const DemoOptions& options,
                         const SequencerHooks& hooks, SequencerControl& control,
                         rig::Rig* bench = nullptr);

/// The end of the demo, after the evaluation: the laboratory key (created on first use), a
/// certificate draft, the signatures performed (demo-operator), reviewed and approved
/// (demo-metrologist) with the demo password, and the issue. A session whose latest result is
/// already issued gives that certificate; one evaluated again after its issue is reissued.
Result<IssuedFiles> certify_demo(store::Database& db, std::int64_t session_id);

} // namespace triaxcal::session
