// Users (users.hpp).
#include "sql.hpp"

#include <triaxcal/store/users.hpp>

namespace triaxcal::store {

using namespace detail;

std::string_view to_string(Role role) {
    switch (role) {
    case Role::operator_:
        return "operator";
    case Role::metrologist:
        return "metrologist";
    case Role::administrator:
        return "administrator";
    }
    return "operator";
}

Result<Role> parse_role(std::string_view text) {
    for (Role r : {Role::operator_, Role::metrologist, Role::administrator}) {
        if (text == to_string(r)) {
            return r;
        }
    }
    return make_error("unknown role '" + std::string(text) +
                      "': expected operator, metrologist or administrator");
}

namespace {

const QString columns = QStringLiteral(
    "SELECT id, username, full_name, role, active, password_hash, password_changed_at, "
    "failed_attempts, locked_until, last_login_at, created_at FROM users");

Result<User> read(const QSqlQuery& q) {
    User u;
    u.id = q.value(0).toLongLong();
    u.username = str(q.value(1));
    u.full_name = str(q.value(2));
    auto role = parse_role(str(q.value(3)));
    if (!role) {
        return make_error("user " + std::to_string(u.id) + ": " + role.error().message);
    }
    u.role = *role;
    u.active = q.value(4).toLongLong() != 0;
    u.password_hash = opt_str(q.value(5));
    u.password_changed_at = opt_str(q.value(6));
    u.failed_attempts = static_cast<int>(q.value(7).toLongLong());
    u.locked_until = opt_str(q.value(8));
    u.last_login_at = opt_str(q.value(9));
    u.created_at = str(q.value(10));
    return u;
}

Result<std::vector<User>> read_all(Result<QSqlQuery> q) {
    if (!q) {
        return q.error();
    }
    std::vector<User> out;
    while (q->next()) {
        auto u = read(*q);
        if (!u) {
            return u.error();
        }
        out.push_back(std::move(*u));
    }
    return out;
}

Result<bool> check_times(const std::optional<std::string>& t, std::string_view field,
                         const std::string& what) {
    if (t && !is_iso_timestamp(*t)) {
        return make_error(what + ": " + std::string(field) + " '" + *t +
                          "' is not an ISO 8601 date-time");
    }
    return true;
}

} // namespace

Result<std::int64_t> insert_user(Database& db, const Actor& actor, const User& u) {
    const std::string what = "adding user '" + u.username + "'";
    if (auto ok = require_text(u.username, "username", what); !ok) {
        return ok.error();
    }
    if (u.failed_attempts < 0) {
        return make_error(what + ": failed_attempts is negative");
    }
    for (auto r : {check_times(u.locked_until, "locked_until", what),
                   check_times(u.password_changed_at, "password_changed_at", what),
                   check_times(u.last_login_at, "last_login_at", what)}) {
        if (!r) {
            return r.error();
        }
    }
    return audited_insert(
        db, actor, what, "users",
        QStringLiteral("INSERT INTO users (username, full_name, role, active, password_hash, "
                       "password_changed_at, failed_attempts, locked_until, last_login_at, "
                       "created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        {var(u.username), var(u.full_name), var(to_string(u.role)), var(u.active),
         var(u.password_hash), var(u.password_changed_at), var(u.failed_attempts),
         var(u.locked_until), var(u.last_login_at), var(db.now())});
}

Result<bool> update_user(Database& db, const Actor& actor, const User& u) {
    const std::string what = "updating user " + std::to_string(u.id);
    if (auto ok = require_text(u.username, "username", what); !ok) {
        return ok.error();
    }
    return audited_update(db, actor, what, "users", "user", u.id, [&]() -> Result<bool> {
        auto q = run(
            db, what,
            QStringLiteral("UPDATE users SET username = ?, full_name = ?, role = ?, "
                           "active = ? WHERE id = ?"),
            {var(u.username), var(u.full_name), var(to_string(u.role)), var(u.active), var(u.id)});
        return q ? Result<bool>(true) : Result<bool>(q.error());
    });
}

Result<bool> set_password_hash(Database& db, const Actor& actor, std::int64_t user_id,
                               std::string_view password_hash) {
    const std::string what = "setting the password of user " + std::to_string(user_id);
    if (auto ok = require_text(password_hash, "password hash", what); !ok) {
        return ok.error();
    }
    return audited_update(db, actor, what, "users", "user", user_id, [&]() -> Result<bool> {
        auto q = run(db, what,
                     QStringLiteral("UPDATE users SET password_hash = ?, password_changed_at = ?, "
                                    "failed_attempts = 0, locked_until = NULL WHERE id = ?"),
                     {var(password_hash), var(db.now()), var(user_id)});
        return q ? Result<bool>(true) : Result<bool>(q.error());
    });
}

Result<bool> set_login_state(Database& db, const Actor& actor, std::int64_t user_id,
                             const LoginState& state) {
    const std::string what = "recording a login of user " + std::to_string(user_id);
    if (state.failed_attempts < 0) {
        return make_error(what + ": failed_attempts is negative");
    }
    for (auto r : {check_times(state.locked_until, "locked_until", what),
                   check_times(state.last_login_at, "last_login_at", what)}) {
        if (!r) {
            return r;
        }
    }
    return audited_update(db, actor, what, "users", "user", user_id, [&]() -> Result<bool> {
        auto q = run(db, what,
                     QStringLiteral("UPDATE users SET failed_attempts = ?, locked_until = ?, "
                                    "last_login_at = ? WHERE id = ?"),
                     {var(state.failed_attempts), var(state.locked_until), var(state.last_login_at),
                      var(user_id)});
        return q ? Result<bool>(true) : Result<bool>(q.error());
    });
}

Result<User> get_user(Database& db, std::int64_t id) {
    auto all = read_all(run(db, "reading user " + std::to_string(id),
                            columns + QStringLiteral(" WHERE id = ?"), {var(id)}));
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return make_error("there is no user " + std::to_string(id));
    }
    return all->front();
}

Result<std::optional<User>> find_user(Database& db, std::string_view username) {
    auto all = read_all(run(db, "looking up user '" + std::string(username) + "'",
                            columns + QStringLiteral(" WHERE username = ?"), {var(username)}));
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return std::optional<User>{};
    }
    return std::optional<User>{all->front()};
}

Result<std::vector<User>> list_users(Database& db) {
    return read_all(run(db, "listing users", columns + QStringLiteral(" ORDER BY username")));
}

} // namespace triaxcal::store
