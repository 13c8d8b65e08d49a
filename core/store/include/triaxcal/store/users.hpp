// Users and their roles. The store keeps the password hash (an Argon2id string made by the
// authentication layer), the failed-attempt count and the lockout time; it does not decide who
// may log in. password_hash never appears in the audit trail (it is shown as "[redacted <fingerprint>]",
// 16 hex digits of its SHA-256, so a hash swapped behind the program's back shows in db check).
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

enum class Role {
    operator_,   ///< "operator" (a C++ keyword, hence the underscore): runs calibrations
    metrologist, ///< reviews and approves, edits budgets
    administrator,
};
std::string_view to_string(Role role); ///< "operator", "metrologist", "administrator"
Result<Role> parse_role(std::string_view text);

struct User {
    std::int64_t id = 0;  ///< set by the store
    std::string username; ///< unique, case-insensitive
    std::string full_name;
    Role role = Role::operator_;
    bool active = true;
    std::optional<std::string> password_hash; ///< nothing: cannot log in with a password
    std::optional<std::string> password_changed_at;
    int failed_attempts = 0;
    std::optional<std::string> locked_until; ///< UTC ISO 8601
    std::optional<std::string> last_login_at;
    std::string created_at; ///< set by the store
};

/// Inserts a user (all fields but id and created_at); returns the id.
Result<std::int64_t> insert_user(Database& db, const Actor& actor, const User& user);
/// Updates username, full_name, role and active of user.id (the password and login state have
/// their own functions).
Result<bool> update_user(Database& db, const Actor& actor, const User& user);
/// Stores a new password hash, sets password_changed_at, clears failed attempts and lockout.
Result<bool> set_password_hash(Database& db, const Actor& actor, std::int64_t user_id,
                               std::string_view password_hash);

struct LoginState {
    int failed_attempts = 0;
    std::optional<std::string> locked_until;
    std::optional<std::string> last_login_at;
};
/// Records the outcome of a login attempt as decided by the authentication layer.
Result<bool> set_login_state(Database& db, const Actor& actor, std::int64_t user_id,
                             const LoginState& state);

Result<User> get_user(Database& db, std::int64_t id);
Result<std::optional<User>> find_user(Database& db, std::string_view username);
Result<std::vector<User>> list_users(Database& db);

} // namespace triaxcal::store
