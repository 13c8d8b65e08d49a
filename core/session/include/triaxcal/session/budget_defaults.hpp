// The laboratory's calibration budget defaults (METHOD.md §6: "all editable, stored with each
// calibration"): who may change them and the audited change. A new calibration session copies
// the defaults in force when it is set up (calibration_setup.hpp), so a change applies to later
// calibrations only, never to one already measured.
#pragma once

#include <triaxcal/engine/calibration.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/users.hpp>

#include <string>

namespace triaxcal::session {

/// Only an active metrologist edits budgets (the roles of the product).
bool may_change_budget_defaults(const store::User& user);

/// The defaults in force (the stored ones, or METHOD.md §6's when none were stored).
Result<engine::BudgetDefaults> budget_defaults(store::Database& db);

/// Stores new defaults for later calibrations, audited under `user` with `reason` (required:
/// why the budget changed). Refused, naming why, for a user who may not, an empty reason or a
/// value out of range (the field named).
Result<bool> change_budget_defaults(store::Database& db, const store::User& user,
                                    const engine::BudgetDefaults& defaults,
                                    const std::string& reason);

} // namespace triaxcal::session
