// The laboratory's calibration budget defaults (budget_defaults.hpp).
#include <triaxcal/session/budget_defaults.hpp>
#include <triaxcal/store/settings.hpp>

#include <algorithm>
#include <cctype>

namespace triaxcal::session {

bool may_change_budget_defaults(const store::User& user) {
    return user.active && user.role == store::Role::metrologist;
}

Result<engine::BudgetDefaults> budget_defaults(store::Database& db) {
    return store::get_budget_defaults(db);
}

Result<bool> change_budget_defaults(store::Database& db, const store::User& user,
                                    const engine::BudgetDefaults& defaults,
                                    const std::string& reason) {
    // The user as stored now: a role changed or an account deactivated since sign-in counts.
    auto current = store::get_user(db, user.id);
    if (!current) {
        return current.error();
    }
    if (!may_change_budget_defaults(*current)) {
        // "an operator", "an administrator", "an inactive metrologist"
        return make_error("the budget defaults are changed by an active metrologist; " +
                          current->username + " is an " + (current->active ? "" : "inactive ") +
                          std::string(store::to_string(current->role)));
    }
    if (std::all_of(reason.begin(), reason.end(),
                    [](unsigned char c) { return std::isspace(c) != 0; })) {
        return make_error("say why the budget defaults change (the audit trail keeps the "
                          "reason)");
    }
    return store::set_budget_defaults(
        db, store::Actor{current->id, current->username, "budget defaults: " + reason}, defaults);
}

} // namespace triaxcal::session
