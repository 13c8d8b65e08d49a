// Authentication over the store (auth.hpp).
#include <triaxcal/session/auth.hpp>

#include <QString>

#include <algorithm>
#include <array>
#include <sodium.h>
#include <utility>

namespace triaxcal::session {

namespace {

// Audit reasons: stored in the records, so fixed English rather than translated.
constexpr const char* reason_first_start = "first start: the laboratory and its administrator";
constexpr const char* reason_user_created = "user created by an administrator";
constexpr const char* reason_user_edited = "user edited by an administrator";
constexpr const char* reason_password_changed = "password changed by its user";
constexpr const char* reason_password_reset = "password reset by an administrator";

/// sodium_init once, from any thread (a function-local static is initialised exactly once).
bool sodium_ready() {
    static const bool ready = sodium_init() >= 0;
    return ready;
}

QString qs(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

std::string iso_utc(const QDateTime& t) {
    return t.toUTC().toString(Qt::ISODateWithMs).toStdString();
}

/// A lockout time as the user reads it: local wall-clock hours and minutes.
std::string local_hh_mm(const QDateTime& utc) {
    return utc.toLocalTime().toString(QStringLiteral("HH:mm")).toStdString();
}

std::string locked_message(const QDateTime& until) {
    return "the account is locked until " + local_hh_mm(until) + " after " +
           std::to_string(max_failed_attempts) +
           " failed attempts: try again then, or ask an administrator to reset the password";
}

/// A hash of a random password nobody knows, made once: an unknown user's password is checked
/// against it so that "no such user" takes as long as "wrong password".
const std::string& dummy_hash() {
    static const std::string hash = [] {
        std::array<unsigned char, 32> secret{};
        if (!sodium_ready()) {
            return std::string();
        }
        randombytes_buf(secret.data(), secret.size());
        std::string text(crypto_pwhash_STRBYTES, '\0');
        const auto* p = reinterpret_cast<const char*>(secret.data());
        if (crypto_pwhash_str_alg(
                text.data(), p, secret.size(), crypto_pwhash_argon2id_OPSLIMIT_INTERACTIVE,
                crypto_pwhash_argon2id_MEMLIMIT_INTERACTIVE, crypto_pwhash_ALG_ARGON2ID13) != 0) {
            return std::string();
        }
        sodium_memzero(secret.data(), secret.size());
        text.resize(std::char_traits<char>::length(text.c_str()));
        return text;
    }();
    return hash;
}

std::string trimmed(std::string_view text) {
    return qs(text).trimmed().toStdString();
}

Result<store::User> require_administrator(store::Database& db, std::int64_t by_user_id) {
    auto by = store::get_user(db, by_user_id);
    if (!by) {
        return by.error();
    }
    if (!by->active || by->role != store::Role::administrator) {
        return make_error("only an active administrator can manage users: sign in as one");
    }
    return by;
}

store::Actor actor_of(const store::User& user, std::string reason) {
    return store::Actor{user.id, user.username, std::move(reason)};
}

Result<bool> require_argon2id(std::string_view hash) {
    if (!is_argon2id_hash(hash)) {
        return make_error("internal error: a password must be stored as an Argon2id hash "
                          "(from hash_password), never as given");
    }
    return true;
}

} // namespace

// --- Passwords -------------------------------------------------------------------------------

Result<std::string> hash_password(std::string_view password) {
    if (!sodium_ready()) {
        return make_error("the cryptography library (libsodium) could not start: reinstall "
                          "TriaxCal or its libsodium package");
    }
    std::string text(crypto_pwhash_STRBYTES, '\0');
    if (crypto_pwhash_str_alg(text.data(), password.data(), password.size(),
                              crypto_pwhash_argon2id_OPSLIMIT_INTERACTIVE,
                              crypto_pwhash_argon2id_MEMLIMIT_INTERACTIVE,
                              crypto_pwhash_ALG_ARGON2ID13) != 0) {
        return make_error("hashing the password ran out of memory (Argon2id needs 64 MiB): "
                          "close other programs and try again");
    }
    text.resize(std::char_traits<char>::length(text.c_str()));
    return text;
}

bool verify_password(std::string_view hash, std::string_view password) {
    if (!sodium_ready() || hash.empty() || hash.size() >= crypto_pwhash_STRBYTES) {
        return false;
    }
    const std::string terminated(hash); // libsodium reads a NUL-terminated string
    return crypto_pwhash_str_verify(terminated.c_str(), password.data(), password.size()) == 0;
}

bool is_argon2id_hash(std::string_view hash) {
    return hash.starts_with("$argon2id$") && hash.size() < crypto_pwhash_STRBYTES;
}

Result<bool> check_password_policy(std::string_view password, std::string_view username) {
    const QList<uint> chars = qs(password).toUcs4();
    if (chars.size() < min_password_length) {
        return make_error("the password has " + std::to_string(chars.size()) +
                          " characters: use at least " + std::to_string(min_password_length));
    }
    if (!username.empty() && qs(password).compare(qs(username), Qt::CaseInsensitive) == 0) {
        return make_error("the password is the username: choose something else");
    }
    if (std::all_of(chars.begin(), chars.end(), [&](uint c) { return c == chars.front(); })) {
        return make_error("the password repeats one character: mix different characters");
    }
    return true;
}

// --- Sign-in ---------------------------------------------------------------------------------

std::optional<QDateTime> locked_until(const store::User& user, const QDateTime& now_utc) {
    if (!user.locked_until) {
        return std::nullopt;
    }
    const QDateTime until = QDateTime::fromString(qs(*user.locked_until), Qt::ISODateWithMs);
    if (!until.isValid() || until <= now_utc) {
        return std::nullopt;
    }
    return until.toUTC();
}

Result<SignInCredentials> read_sign_in(store::Database& db, std::string_view username) {
    SignInCredentials credentials;
    credentials.username = trimmed(username);
    if (credentials.username.empty()) {
        return make_error("enter your username");
    }
    auto found = store::find_user(db, credentials.username);
    if (!found) {
        return found.error();
    }
    credentials.user = std::move(*found);
    return credentials;
}

bool verify_sign_in(const SignInCredentials& credentials, std::string_view password) {
    if (credentials.user && credentials.user->password_hash) {
        return verify_password(*credentials.user->password_hash, password);
    }
    (void)verify_password(dummy_hash(), password); // the same work as for a real user
    return false;
}

Result<store::User> record_sign_in_attempt(store::Database& db,
                                           const SignInCredentials& credentials, bool password_ok,
                                           const QDateTime& now_utc, std::string_view reason) {
    if (!credentials.user) {
        return make_error(std::string(wrong_credentials_message));
    }
    auto fresh = store::get_user(db, credentials.user->id);
    if (!fresh) {
        return fresh.error();
    }
    store::User user = std::move(*fresh);
    if (auto until = locked_until(user, now_utc)) {
        return make_error(locked_message(*until));
    }
    if (user.password_hash != credentials.user->password_hash) {
        // Verified against a hash that has been replaced since: neither a success nor a failure.
        return make_error("the password was changed meanwhile: sign in again");
    }
    const store::Actor actor = actor_of(user, std::string(reason));
    if (!password_ok || !user.password_hash) {
        // An expired lockout starts a fresh count.
        const int before = user.locked_until ? 0 : user.failed_attempts;
        store::LoginState state{before + 1, std::nullopt, user.last_login_at};
        std::optional<QDateTime> until;
        if (state.failed_attempts >= max_failed_attempts) {
            until = now_utc.toUTC().addSecs(
                std::chrono::duration_cast<std::chrono::seconds>(lockout_duration).count());
            state.locked_until = iso_utc(*until);
        }
        if (auto written = store::set_login_state(db, actor, user.id, state); !written) {
            return written.error();
        }
        if (until) {
            return make_error(std::string(wrong_credentials_message) + "; " +
                              locked_message(*until));
        }
        return make_error(std::string(wrong_credentials_message));
    }
    if (!user.active) {
        return make_error("the account '" + user.username +
                          "' is deactivated: ask an administrator to reactivate it");
    }
    const store::LoginState state{0, std::nullopt, iso_utc(now_utc)};
    if (auto written = store::set_login_state(db, actor, user.id, state); !written) {
        return written.error();
    }
    return store::get_user(db, user.id);
}

Result<store::User> sign_in(store::Database& db, std::string_view username,
                            std::string_view password, QDateTime now_utc) {
    auto credentials = read_sign_in(db, username);
    if (!credentials) {
        return credentials.error();
    }
    const bool ok = verify_sign_in(*credentials, password);
    return record_sign_in_attempt(db, *credentials, ok, now_utc);
}

// --- First start -----------------------------------------------------------------------------

Result<bool> needs_first_administrator(store::Database& db) {
    auto users = store::list_users(db);
    if (!users) {
        return users.error();
    }
    return users->empty();
}

Result<store::User> save_first_administrator(store::Database& db,
                                             const store::Laboratory& laboratory,
                                             std::string username, std::string full_name,
                                             std::string_view password_hash) {
    username = trimmed(username);
    if (username.empty()) {
        return make_error("enter a username for the administrator");
    }
    if (trimmed(laboratory.name).empty()) {
        return make_error("enter the laboratory's name");
    }
    if (auto ok = require_argon2id(password_hash); !ok) {
        return ok.error();
    }
    return db.transaction([&]() -> Result<store::User> {
        auto empty = needs_first_administrator(db);
        if (!empty) {
            return empty.error();
        }
        if (!*empty) {
            return make_error("the database already has users, so its first administrator "
                              "exists: sign in instead");
        }
        store::User admin;
        admin.username = username;
        admin.full_name = trimmed(full_name);
        admin.role = store::Role::administrator;
        admin.active = true;
        admin.password_hash = std::string(password_hash);
        admin.password_changed_at = db.now();
        auto id =
            store::insert_user(db, store::Actor{std::nullopt, username, reason_first_start}, admin);
        if (!id) {
            return id.error();
        }
        const store::Actor actor{*id, username, reason_first_start};
        if (auto saved = store::save_laboratory(db, actor, laboratory); !saved) {
            return saved.error();
        }
        return store::get_user(db, *id);
    });
}

Result<store::User> create_first_administrator(store::Database& db,
                                               const store::Laboratory& laboratory,
                                               std::string username, std::string full_name,
                                               std::string_view password) {
    if (auto ok = check_password_policy(password, username); !ok) {
        return ok.error();
    }
    auto hash = hash_password(password);
    if (!hash) {
        return hash.error();
    }
    return save_first_administrator(db, laboratory, std::move(username), std::move(full_name),
                                    *hash);
}

// --- Administration --------------------------------------------------------------------------

Result<store::User> add_user(store::Database& db, std::int64_t by_user_id, store::User user,
                             std::string_view password_hash) {
    user.username = trimmed(user.username);
    if (user.username.empty()) {
        return make_error("enter a username for the new user");
    }
    if (auto ok = require_argon2id(password_hash); !ok) {
        return ok.error();
    }
    return db.transaction([&]() -> Result<store::User> {
        auto by = require_administrator(db, by_user_id);
        if (!by) {
            return by.error();
        }
        auto existing = store::find_user(db, user.username);
        if (!existing) {
            return existing.error();
        }
        if (*existing) {
            return make_error("the username '" + user.username +
                              "' is taken (usernames ignore case): choose another");
        }
        user.full_name = trimmed(user.full_name);
        user.password_hash = std::string(password_hash);
        user.password_changed_at = db.now();
        user.failed_attempts = 0;
        user.locked_until.reset();
        user.last_login_at.reset();
        auto id = store::insert_user(db, actor_of(*by, reason_user_created), user);
        if (!id) {
            return id.error();
        }
        return store::get_user(db, *id);
    });
}

Result<store::User> edit_user(store::Database& db, std::int64_t by_user_id,
                              const store::User& user) {
    return db.transaction([&]() -> Result<store::User> {
        auto by = require_administrator(db, by_user_id);
        if (!by) {
            return by.error();
        }
        auto stored = store::get_user(db, user.id);
        if (!stored) {
            return stored.error();
        }
        const bool was_admin = stored->active && stored->role == store::Role::administrator;
        const bool stays_admin = user.active && user.role == store::Role::administrator;
        if (was_admin && !stays_admin) {
            auto all = store::list_users(db);
            if (!all) {
                return all.error();
            }
            const auto admins = std::count_if(all->begin(), all->end(), [](const store::User& u) {
                return u.active && u.role == store::Role::administrator;
            });
            if (admins <= 1) {
                return make_error("'" + stored->username +
                                  "' is the last active administrator: make another user an "
                                  "administrator first");
            }
        }
        store::User updated = *stored;
        updated.full_name = trimmed(user.full_name);
        updated.role = user.role;
        updated.active = user.active;
        if (auto ok = store::update_user(db, actor_of(*by, reason_user_edited), updated); !ok) {
            return ok.error();
        }
        return store::get_user(db, user.id);
    });
}

Result<PasswordChangePlan> plan_password_change(store::Database& db, std::int64_t by_user_id,
                                                std::int64_t user_id) {
    auto by = store::get_user(db, by_user_id);
    if (!by) {
        return by.error();
    }
    if (!by->active) {
        return make_error("the account '" + by->username +
                          "' is deactivated: ask an administrator to reactivate it");
    }
    auto target = store::get_user(db, user_id);
    if (!target) {
        return target.error();
    }
    PasswordChangePlan plan;
    plan.user_id = target->id;
    plan.username = target->username;
    plan.current_hash = target->password_hash;
    if (by->id == target->id) {
        plan.needs_old_password = true;
        plan.actor = actor_of(*by, reason_password_changed);
    } else if (by->role == store::Role::administrator) {
        plan.needs_old_password = false;
        plan.actor = actor_of(*by, reason_password_reset);
    } else {
        return make_error("only an administrator can reset another user's password");
    }
    return plan;
}

Result<std::string> prepare_password_change(const PasswordChangePlan& plan,
                                            std::optional<std::string_view> old_password,
                                            std::string_view new_password) {
    if (plan.needs_old_password) {
        if (!old_password || old_password->empty()) {
            return make_error("enter the current password to change it");
        }
        if (!plan.current_hash || !verify_password(*plan.current_hash, *old_password)) {
            return make_error("the current password is wrong: type it again");
        }
        if (*old_password == new_password) {
            return make_error("the new password is the current one: choose a different one");
        }
    }
    if (auto ok = check_password_policy(new_password, plan.username); !ok) {
        return ok.error();
    }
    return hash_password(new_password);
}

Result<bool> apply_password_change(store::Database& db, const PasswordChangePlan& plan,
                                   std::string_view new_hash) {
    if (auto ok = require_argon2id(new_hash); !ok) {
        return ok;
    }
    return db.transaction([&]() -> Result<bool> {
        if (plan.needs_old_password) {
            // The old password was verified against current_hash: it must still be the one.
            auto user = store::get_user(db, plan.user_id);
            if (!user) {
                return user.error();
            }
            if (user->password_hash != plan.current_hash) {
                return make_error("the password was changed meanwhile: try again");
            }
        }
        return store::set_password_hash(db, plan.actor, plan.user_id, new_hash);
    });
}

Result<bool> change_password(store::Database& db, std::int64_t by_user_id, std::int64_t user_id,
                             std::optional<std::string_view> old_password,
                             std::string_view new_password) {
    auto plan = plan_password_change(db, by_user_id, user_id);
    if (!plan) {
        return plan.error();
    }
    auto hash = prepare_password_change(*plan, old_password, new_password);
    if (!hash) {
        return hash.error();
    }
    return apply_password_change(db, *plan, *hash);
}

} // namespace triaxcal::session
