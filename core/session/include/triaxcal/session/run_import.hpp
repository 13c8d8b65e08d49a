// Importing a recorded run directory (FORMATS.md §2) into the database as a calibration session,
// so that `analyze` evaluates it exactly as a live session: the same point analysis and quality
// gates (point_record.hpp), the same store, the same evaluation (evaluation.hpp).
//
// What it finds or creates, and when it refuses:
//  - the device (dut manufacturer, model, serial): found, or created with the run's scale,
//    range and ODR (a found device keeps its own; the records carry the run's);
//  - the reference sensor (model, serial) and a reference calibration from the reference table:
//    an existing valid calibration with the same dates and the same table (bit for bit) is
//    reused, otherwise one is added (certificate number and laboratory from the table's
//    `certificate` and `calibrated_by` keys when present);
//  - the planes by code: created when missing; one whose tilt differs from the run's is an error
//    naming planes[i].tilt_deg and both values;
//  - each plane's characterisation: the plane's current one when identical (phasors,
//    uncertainties and a_ref bit for bit, and the measured date, when the table has one, equal
//    to the date part of measured_at),
//    otherwise a new one (measured on the table's `measured` date, else today);
//  - the session: positions are the distinct (plane, rotation) pairs in the order the manifest
//    first names them, frequencies the distinct frequencies likewise, axes x, y, z (§2 has no
//    axis permutation), the model and seed of the options, the budget defaults of the options
//    or the laboratory's. It is set running, every point is analysed and committed, and it is
//    completed.
//  - repeats: manifest points with the same plane, rotation and frequency are the attempts
//    1, 2, … of one point in manifest order. A record after a rejected one is the next attempt;
//    a record after an accepted one is an error naming both manifest points (a point is never
//    measured twice, and choosing one of two good records silently would change the result).
//    The session allows as many attempts as the run has records of one point (at least 3).
// Everything happens in one transaction: a run that fails to import leaves no session, device,
// plane or calibration behind (only raw files no row refers to, which `db check` lists as
// harmless orphans). Errors name run.json and the field (points[7].mems.file, …).
#pragma once

#include <triaxcal/engine/calibration.hpp>
#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/quality.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/run_directory.hpp>
#include <triaxcal/store/database.hpp>

#include <cstdint>
#include <optional>

namespace triaxcal::session {

struct ImportOptions {
    engine::CorrectionModel model = engine::CorrectionModel::rotation;
    std::uint64_t seed = 1;      ///< the session's seed (its Monte Carlo seeds derive from it)
    engine::QualityLimits limits; ///< the quality gates the records are judged by
    /// The session's budget; nothing: the laboratory's (store::get_budget_defaults).
    std::optional<engine::BudgetDefaults> budget;
    /// The session's operator (users.id); nothing: the actor's user, else a user named after
    /// the actor (created as an operator when missing).
    std::optional<std::int64_t> operator_id;
};

struct ImportResult {
    std::int64_t session_id = 0;
    int points_accepted = 0;
    int points_rejected = 0;
    bool device_created = false;
    bool reference_calibration_created = false;
    int planes_created = 0;
    int characterisations_created = 0;
};

/// Imports `run` (read by rig::read_run_directory) as a completed session; see above.
Result<ImportResult> import_run(store::Database& db, const store::Actor& actor,
                                const rig::RunDirectory& run, const ImportOptions& options = {});

} // namespace triaxcal::session
