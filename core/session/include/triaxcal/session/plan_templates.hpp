// Saved calibration plans ("templates"): a laboratory's usual positions and frequencies under a
// name, offered by the calibration wizard next to the built-in full and short sweeps. Kept in
// the store's audited settings under "plan_templates" as [{"name": …, "plan": to_json(plan)}],
// by name; saving a name again replaces that template (the audit trail keeps the old one).
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/session/plan.hpp>
#include <triaxcal/store/database.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::session {

inline constexpr std::string_view plan_templates_key = "plan_templates";

struct PlanTemplate {
    std::string name; ///< unique, not empty
    CalibrationPlan plan;
};

/// The saved templates by name. A stored template that no longer reads is an error naming it.
Result<std::vector<PlanTemplate>> list_plan_templates(store::Database& db);
/// Saves (or replaces) a template; refuses an empty name and a plan check_plan() refuses.
Result<bool> save_plan_template(store::Database& db, const store::Actor& actor,
                                const PlanTemplate& plan_template);
/// Removes a template by name; false when there was none of that name.
Result<bool> delete_plan_template(store::Database& db, const store::Actor& actor,
                                  std::string_view name);

} // namespace triaxcal::session
