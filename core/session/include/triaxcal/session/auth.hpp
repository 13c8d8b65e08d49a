// Authentication over the store: Argon2id password hashes (libsodium), the password policy,
// sign-in with lockout after repeated failures, the first administrator of a new database, and
// user administration with the role checks it needs.
//
// Threading: hashing and verifying take about 100 ms on purpose, too long for the GUI thread,
// while a store::Database belongs to the thread that opened it. So each slow operation is split
// into three steps: read what is needed on the database's thread (read_sign_in,
// plan_password_change), do the slow work on any thread (verify_sign_in, hash_password,
// prepare_password_change: they touch no database and no shared state), and write the outcome
// back on the database's thread (record_sign_in_attempt, apply_password_change, ...). The
// one-call functions (sign_in, change_password, create_first_administrator) chain the steps for
// callers that may block: the CLI and the tests.
//
// Messages are English, name what to do, and never say whether a username exists when the
// password is wrong: an unknown user and a wrong password both give "wrong username or
// password", and take about as long (an unknown user's password is checked against a dummy hash).
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/users.hpp>

#include <QDateTime>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace triaxcal::session {

inline constexpr int min_password_length = 10; ///< in characters (Unicode code points)
inline constexpr int max_failed_attempts = 5;  ///< consecutive failures that lock an account
inline constexpr std::chrono::minutes lockout_duration{15};

/// The message of every failed sign-in that must not reveal whether the username exists.
inline constexpr std::string_view wrong_credentials_message = "wrong username or password";

// --- Passwords (pure, any thread) -----------------------------------------------------------

/// An Argon2id hash of `password` in libsodium's string form ("$argon2id$v=19$m=65536,t=2,p=1$…"),
/// with a random salt and the interactive cost limits. Slow (~100 ms): not on the GUI thread.
Result<std::string> hash_password(std::string_view password);

/// Whether `password` matches `hash` (from hash_password). False for a hash that is not an
/// Argon2 string. Slow (~100 ms): not on the GUI thread.
bool verify_password(std::string_view hash, std::string_view password);

/// Whether `hash` is a libsodium Argon2id string (the store is never given anything else).
bool is_argon2id_hash(std::string_view hash);

/// The password policy: at least min_password_length characters, not the username (in any
/// case), not one character repeated. The error says what to change.
Result<bool> check_password_policy(std::string_view password, std::string_view username);

// --- Sign-in ---------------------------------------------------------------------------------

/// What sign-in reads on the database's thread before the password is verified.
struct SignInCredentials {
    std::string username;            ///< as typed
    std::optional<store::User> user; ///< nothing: no such user
};

/// Step 1 (database thread): looks the user up. An unknown username is not an error here (the
/// caller must not learn it before the password is checked); only a database failure or an empty
/// username is.
Result<SignInCredentials> read_sign_in(store::Database& db, std::string_view username);

/// Step 2 (any thread, slow): whether `password` matches the user's hash. For an unknown user or
/// one without a password the password is checked against a dummy hash and the answer is false.
bool verify_sign_in(const SignInCredentials& credentials, std::string_view password);

/// Step 3 (database thread): decides and records the attempt at `now_utc`. Re-reads the user (the
/// state may have changed since step 1). A locked account is refused (whatever the password) with
/// the time it unlocks; a wrong password counts a failure (the max_failed_attempts-th locks the
/// account for lockout_duration); a right password on a deactivated account is refused; success
/// clears the failures and sets last_login_at. Writes are audited with the user as actor and the
/// reason "sign-in" (or `reason`: an electronic signature re-asks the password the same way, and
/// its failures count towards the same lockout). Returns the user as stored after the attempt.
Result<store::User> record_sign_in_attempt(store::Database& db,
                                           const SignInCredentials& credentials, bool password_ok,
                                           const QDateTime& now_utc,
                                           std::string_view reason = "sign-in");

/// The three steps in one call (blocks for the verification).
Result<store::User> sign_in(store::Database& db, std::string_view username,
                            std::string_view password, QDateTime now_utc);

/// Whether `user` is locked at `now_utc`, and until when (UTC).
std::optional<QDateTime> locked_until(const store::User& user, const QDateTime& now_utc);

// --- First start -----------------------------------------------------------------------------

/// Whether the database has no user yet (the program then asks for the laboratory and its first
/// administrator instead of a sign-in).
Result<bool> needs_first_administrator(store::Database& db);

/// Saves the laboratory and an active administrator with `password_hash` (from hash_password) in
/// one transaction; refused when the database already has a user. For callers that hashed the
/// password themselves off their database thread, after check_password_policy.
Result<store::User> save_first_administrator(store::Database& db,
                                             const store::Laboratory& laboratory,
                                             std::string username, std::string full_name,
                                             std::string_view password_hash);

/// Checks the policy, hashes `password` and calls save_first_administrator (blocks).
Result<store::User> create_first_administrator(store::Database& db,
                                               const store::Laboratory& laboratory,
                                               std::string username, std::string full_name,
                                               std::string_view password);

// --- Administration (the acting user is re-read: a stale role in memory grants nothing) ------

/// Adds `user` (username, full_name, role, active) with `password_hash` (from hash_password,
/// after check_password_policy). Only an active administrator `by_user_id` may.
Result<store::User> add_user(store::Database& db, std::int64_t by_user_id, store::User user,
                             std::string_view password_hash);

/// Updates full_name, role and active of `user.id` (the username stays). Only an active
/// administrator may; the last active administrator can be neither deactivated nor demoted.
Result<store::User> edit_user(store::Database& db, std::int64_t by_user_id,
                              const store::User& user);

/// A password change as authorised on the database's thread.
struct PasswordChangePlan {
    std::int64_t user_id = 0;
    std::string username;                    ///< of the user whose password changes
    std::optional<std::string> current_hash; ///< to verify the old password against
    bool needs_old_password = true; ///< false when an administrator resets another's password
    store::Actor actor;             ///< who changes it, and why
};

/// Step 1 (database thread): users change their own password (with the old one); an active
/// administrator resets anyone else's (without it). Anyone else is refused.
Result<PasswordChangePlan> plan_password_change(store::Database& db, std::int64_t by_user_id,
                                                std::int64_t user_id);

/// Step 2 (any thread, slow): verifies the old password when the plan needs it, checks the
/// policy for the new one and hashes it. Returns the new hash.
Result<std::string> prepare_password_change(const PasswordChangePlan& plan,
                                            std::optional<std::string_view> old_password,
                                            std::string_view new_password);

/// Step 3 (database thread): stores the new hash (which clears failures and a lockout).
Result<bool> apply_password_change(store::Database& db, const PasswordChangePlan& plan,
                                   std::string_view new_hash);

/// The three steps in one call (blocks). `old_password` is required unless an administrator
/// resets another user's password.
Result<bool> change_password(store::Database& db, std::int64_t by_user_id, std::int64_t user_id,
                             std::optional<std::string_view> old_password,
                             std::string_view new_password);

} // namespace triaxcal::session
