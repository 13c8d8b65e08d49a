// A new calibration session from what the operator chose: the device and its customer, the
// reference calibration, the plan, the bench it runs on, and the environmental conditions at
// the start. Every planned position mounts a plane of the store with its current
// characterisation (the one a later check_session_can_run verifies against the plan's
// frequencies). The desktop wizard uses it for a bench with real instruments; the demo (the
// simulated bench, demo.hpp) for its own sessions after characterising what it needs.
#pragma once

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/rig_config.hpp>
#include <triaxcal/session/plan.hpp>
#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/database.hpp>

#include <QJsonObject>

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace triaxcal::session {

struct CalibrationRequest {
    std::int64_t device_id = 0;
    std::optional<std::int64_t> customer_id;
    std::int64_t reference_calibration_id = 0;
    std::int64_t operator_id = 0; ///< who measures (the session's operator)
    CalibrationPlan plan;
    engine::CorrectionModel model = engine::CorrectionModel::rotation;
    std::uint64_t seed = 1; ///< the Monte Carlo's and, on a simulated bench, the world's
    rig::RigConfig rig_config;
    /// Plane code → characterisation id, for positions whose characterisation was chosen (the
    /// demo's, just measured); other planes use their current characterisation.
    std::map<std::string, std::int64_t> characterisations;
    /// Keys added to the stored plan JSON (the demo's tag).
    QJsonObject plan_extra;
    /// Recorded with the session as its conditions at the start.
    std::optional<store::ConditionsReading> conditions;
};

/// Checks the plan (check_plan), finds each position's plane by its code and a
/// characterisation for it (an error names a plane the store does not have, or one never
/// characterised, and says to characterise it under Planes), stores the session with the
/// laboratory's budget defaults, and records the conditions. Returns the session's id.
Result<std::int64_t> create_calibration_session(store::Database& db, const store::Actor& actor,
                                                const CalibrationRequest& request);

} // namespace triaxcal::session
