// Laboratory-wide settings kept in the database as JSON by key, every change audited; above all
// the default uncertainty budget of new calibrations (METHOD.md §6: "all editable, stored with
// each calibration"), as engine::BudgetDefaults.
#pragma once

#include <triaxcal/engine/calibration.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace triaxcal::store {

/// The JSON text stored under `key`, or nothing when the key was never set.
Result<std::optional<std::string>> get_setting(Database& db, std::string_view key);
/// Sets `key` to the JSON text `value_json` (an object, array or scalar), audited.
Result<bool> set_setting(Database& db, const Actor& actor, std::string_view key,
                         std::string_view value_json);

inline constexpr std::string_view budget_defaults_key = "budget_defaults";

/// {"reference_sensitivity": 1.0, "reference_U_rel_percent": 0.3, …, "thd_model":
/// "rms_difference"}: every field of engine::BudgetDefaults by its name.
std::string budget_defaults_to_json(const engine::BudgetDefaults& defaults);
/// Reads what budget_defaults_to_json writes; missing fields keep the engine's defaults, a
/// field of the wrong type or out of range is an error naming it and `source`.
Result<engine::BudgetDefaults> budget_defaults_from_json(std::string_view json,
                                                         std::string_view source);

/// The laboratory's budget defaults: the stored ones, or the engine's when none were stored.
Result<engine::BudgetDefaults> get_budget_defaults(Database& db);
Result<bool> set_budget_defaults(Database& db, const Actor& actor,
                                 const engine::BudgetDefaults& defaults);

} // namespace triaxcal::store
