// Calibration sessions, their planned frequencies and positions (sessions.hpp).
#include "json_codec.hpp"
#include "sql.hpp"

#include <triaxcal/engine/frames.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QJsonArray>
#include <QUuid>

#include <bit>
#include <set>

namespace triaxcal::store {

using namespace detail;

std::string_view to_string(SessionState state) {
    switch (state) {
    case SessionState::planned:
        return "planned";
    case SessionState::running:
        return "running";
    case SessionState::paused:
        return "paused";
    case SessionState::completed:
        return "completed";
    case SessionState::aborted:
        return "aborted";
    case SessionState::failed:
        return "failed";
    }
    return "planned";
}

Result<SessionState> parse_session_state(std::string_view text) {
    for (SessionState s : {SessionState::planned, SessionState::running, SessionState::paused,
                           SessionState::completed, SessionState::aborted, SessionState::failed}) {
        if (text == to_string(s)) {
            return s;
        }
    }
    return make_error("unknown session state '" + std::string(text) +
                      "': expected planned, running, paused, completed, aborted or failed");
}

bool is_allowed_transition(SessionState from, SessionState to) {
    using S = SessionState;
    switch (from) {
    case S::planned:
        return to == S::running || to == S::aborted;
    case S::running:
        return to == S::paused || to == S::completed || to == S::aborted || to == S::failed;
    case S::paused:
        return to == S::running || to == S::aborted;
    case S::failed:
        return to == S::running || to == S::aborted;
    case S::completed:
    case S::aborted:
        return false;
    }
    return false;
}

namespace {

const QString session_columns = QStringLiteral(
    "SELECT id, uuid, device_id, customer_id, reference_calibration_id, operator_id, state, "
    "state_reason, model, seed, max_attempts, plan_json, rig_config_json, budget_defaults_json, "
    "created_at, started_at, finished_at FROM sessions");

Result<std::vector<double>> read_frequencies(Database& db, std::int64_t session_id) {
    auto q = run(db, "reading the frequencies of session " + std::to_string(session_id),
                 QStringLiteral("SELECT frequency_hz FROM session_frequencies WHERE session_id = ? "
                                "ORDER BY order_index"),
                 {var(session_id)});
    if (!q) {
        return q.error();
    }
    std::vector<double> out;
    while (q->next()) {
        out.push_back(q->value(0).toDouble());
    }
    return out;
}

Result<std::vector<Session>> read_sessions(Database& db, Result<QSqlQuery> q) {
    if (!q) {
        return q.error();
    }
    std::vector<Session> out;
    while (q->next()) {
        Session s;
        s.id = q->value(0).toLongLong();
        const std::string where = "session " + std::to_string(s.id);
        s.uuid = str(q->value(1));
        s.device_id = q->value(2).toLongLong();
        s.customer_id = opt_int(q->value(3));
        s.reference_calibration_id = opt_int(q->value(4));
        s.operator_id = q->value(5).toLongLong();
        auto state = parse_session_state(str(q->value(6)));
        auto model = engine::parse_correction_model(str(q->value(8)));
        if (!state || !model) {
            return make_error(where + ": " + (!state ? state.error() : model.error()).message);
        }
        s.state = *state;
        s.state_reason = str(q->value(7));
        s.model = *model;
        s.seed = std::bit_cast<std::uint64_t>(static_cast<std::int64_t>(q->value(9).toLongLong()));
        s.max_attempts = static_cast<int>(q->value(10).toLongLong());
        s.plan_json = str(q->value(11));
        s.rig_config_json = str(q->value(12));
        s.budget_defaults_json = str(q->value(13));
        s.created_at = str(q->value(14));
        s.started_at = opt_str(q->value(15));
        s.finished_at = opt_str(q->value(16));
        out.push_back(std::move(s));
    }
    for (Session& s : out) {
        auto f = read_frequencies(db, s.id);
        if (!f) {
            return f.error();
        }
        s.frequencies_hz = std::move(*f);
    }
    return out;
}

Result<std::string> canonical_json(std::string_view text, const std::string& what) {
    auto v = parse_json(text, what);
    if (!v) {
        return v.error();
    }
    return compact_json(*v);
}

Result<bool> valid_axes(const Eigen::Matrix3d& axes, const std::string& what) {
    auto back = engine::parse_axis_permutation(engine::format_axis_permutation(axes));
    if (!back || *back != axes) {
        return make_error(what + ": axes is not a signed axis permutation (entries 0 and ±1, one "
                                 "per row and column)");
    }
    return true;
}

} // namespace

Result<std::int64_t> create_session(Database& db, const Actor& actor, const NewSession& s) {
    const std::string what =
        "creating a calibration session for device " + std::to_string(s.device_id);
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    if (s.max_attempts < 1) {
        return make_error(what + ": max_attempts is " + std::to_string(s.max_attempts) +
                          ", expected at least 1");
    }
    if (s.frequencies_hz.empty() || s.positions.empty()) {
        return make_error(what + ": the plan needs at least one frequency and one position");
    }
    std::set<double> seen;
    for (double f : s.frequencies_hz) {
        if (auto ok = require_positive(f, "a frequency", what); !ok) {
            return ok.error();
        }
        if (!seen.insert(f).second) {
            return make_error(what + ": frequency " + format_double(f) + " Hz is planned twice");
        }
    }
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
        const std::string pos = what + ": position " + std::to_string(i);
        if (auto ok = require_finite(s.positions[i].rotation_deg, "rotation_deg", pos); !ok) {
            return ok.error();
        }
        if (auto ok = valid_axes(s.positions[i].axes, pos); !ok) {
            return ok.error();
        }
    }
    auto plan = canonical_json(s.plan_json, what + ": plan_json");
    auto rig = canonical_json(s.rig_config_json, what + ": rig_config_json");
    auto budget = canonical_json(s.budget_defaults_json, what + ": budget_defaults_json");
    for (const auto* j : {&plan, &rig, &budget}) {
        if (!*j) {
            return j->error();
        }
    }
    const std::string uuid =
        s.uuid.empty() ? QUuid::createUuid().toString(QUuid::WithoutBraces).toStdString() : s.uuid;
    return db.transaction([&]() -> Result<std::int64_t> {
        auto id = run_insert(
            db, what,
            QStringLiteral("INSERT INTO sessions (uuid, device_id, customer_id, "
                           "reference_calibration_id, operator_id, state, model, seed, "
                           "max_attempts, plan_json, rig_config_json, budget_defaults_json, "
                           "created_at) VALUES (?, ?, ?, ?, ?, 'planned', ?, ?, ?, ?, ?, ?, ?)"),
            {var(uuid), var(s.device_id), var(s.customer_id), var(s.reference_calibration_id),
             var(s.operator_id), var(engine::to_string(s.model)),
             var(std::bit_cast<std::int64_t>(s.seed)), var(s.max_attempts), var(*plan), var(*rig),
             var(*budget), var(db.now())});
        if (!id) {
            return id.error();
        }
        QJsonArray frequencies;
        for (std::size_t i = 0; i < s.frequencies_hz.size(); ++i) {
            auto q = run(db, what,
                         QStringLiteral("INSERT INTO session_frequencies (session_id, order_index, "
                                        "frequency_hz) VALUES (?, ?, ?)"),
                         {var(*id), var(static_cast<std::int64_t>(i)), var(s.frequencies_hz[i])});
            if (!q) {
                return q.error();
            }
            frequencies.append(s.frequencies_hz[i]);
        }
        QJsonArray positions;
        for (std::size_t i = 0; i < s.positions.size(); ++i) {
            const PositionPlan& p = s.positions[i];
            const std::string pos = what + ": position " + std::to_string(i);
            if (p.characterisation_id) {
                auto plane_of = query_int(db.connection(), pos,
                                          QStringLiteral("SELECT plane_id FROM "
                                                         "plane_characterisations WHERE id = ?"),
                                          {var(*p.characterisation_id)});
                if (!plane_of || *plane_of != p.plane_id) {
                    return make_error(pos + ": plane characterisation " +
                                      std::to_string(*p.characterisation_id) +
                                      " is not one of plane " + std::to_string(p.plane_id));
                }
            }
            const std::string axes = engine::format_axis_permutation(p.axes);
            auto pid = run_insert(db, pos,
                                  QStringLiteral("INSERT INTO positions (session_id, order_index, "
                                                 "plane_id, characterisation_id, rotation_deg, "
                                                 "axes) VALUES (?, ?, ?, ?, ?, ?)"),
                                  {var(*id), var(static_cast<std::int64_t>(i)), var(p.plane_id),
                                   var(p.characterisation_id), var(p.rotation_deg), var(axes)});
            if (!pid) {
                return pid.error();
            }
            positions.append(QJsonObject{
                {QStringLiteral("id"), static_cast<qint64>(*pid)},
                {QStringLiteral("plane_id"), static_cast<qint64>(p.plane_id)},
                {QStringLiteral("rotation_deg"), p.rotation_deg},
                {QStringLiteral("axes"), qs(axes)},
                {QStringLiteral("characterisation_id"),
                 p.characterisation_id ? QJsonValue(static_cast<qint64>(*p.characterisation_id))
                                       : QJsonValue(QJsonValue::Null)}});
        }
        QJsonObject extra;
        extra.insert(QStringLiteral("frequencies_hz"), frequencies);
        extra.insert(QStringLiteral("positions"), positions);
        if (auto a = audit_row(db, actor, "insert", "sessions", *id, std::nullopt, extra); !a) {
            return a.error();
        }
        return *id;
    });
}

Result<Session> get_session(Database& db, std::int64_t id) {
    auto all = read_sessions(db, run(db, "reading session " + std::to_string(id),
                                     session_columns + QStringLiteral(" WHERE id = ?"), {var(id)}));
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return make_error("there is no calibration session " + std::to_string(id));
    }
    return all->front();
}

Result<std::optional<Session>> find_session(Database& db, std::string_view uuid) {
    auto all =
        read_sessions(db, run(db, "looking up session " + std::string(uuid),
                              session_columns + QStringLiteral(" WHERE uuid = ?"), {var(uuid)}));
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return std::optional<Session>{};
    }
    return std::optional<Session>{all->front()};
}

Result<std::vector<Position>> list_positions(Database& db, std::int64_t session_id) {
    auto q = run(db, "reading the positions of session " + std::to_string(session_id),
                 QStringLiteral("SELECT p.id, p.session_id, p.order_index, p.plane_id, pl.code, "
                                "pl.tilt_deg, p.rotation_deg, p.axes, p.characterisation_id "
                                "FROM positions p JOIN planes pl ON pl.id = p.plane_id "
                                "WHERE p.session_id = ? ORDER BY p.order_index"),
                 {var(session_id)});
    if (!q) {
        return q.error();
    }
    std::vector<Position> out;
    while (q->next()) {
        Position p;
        p.id = q->value(0).toLongLong();
        p.session_id = q->value(1).toLongLong();
        p.order_index = static_cast<int>(q->value(2).toLongLong());
        p.plane_id = q->value(3).toLongLong();
        p.plane_code = str(q->value(4));
        p.tilt_deg = q->value(5).toDouble();
        p.rotation_deg = q->value(6).toDouble();
        auto axes = engine::parse_axis_permutation(str(q->value(7)));
        if (!axes) {
            return make_error("position " + std::to_string(p.id) + ": " + axes.error().message);
        }
        p.axes = *axes;
        p.characterisation_id = opt_int(q->value(8));
        out.push_back(std::move(p));
    }
    return out;
}

Result<bool> set_session_state(Database& db, const Actor& actor, std::int64_t session_id,
                               SessionState to) {
    const std::string what =
        "setting session " + std::to_string(session_id) + " to " + std::string(to_string(to));
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    return db.transaction([&]() -> Result<bool> {
        auto s = get_session(db, session_id);
        if (!s) {
            return s.error();
        }
        if (s->state == to) {
            return true;
        }
        if (!is_allowed_transition(s->state, to)) {
            return make_error(what + ": a " + std::string(to_string(s->state)) +
                              " session cannot become " + std::string(to_string(to)));
        }
        const bool finishing = to == SessionState::completed || to == SessionState::aborted ||
                               to == SessionState::failed;
        return audited_update(
            db, actor, what, "sessions", "session", session_id, [&]() -> Result<bool> {
                auto q =
                    run(db, what,
                        QStringLiteral("UPDATE sessions SET state = ?, state_reason = ?, "
                                       "started_at = coalesce(started_at, ?), finished_at = ? "
                                       "WHERE id = ?"),
                        {var(to_string(to)), var(actor.reason),
                         to == SessionState::running ? var(db.now())
                                                     : QVariant(QMetaType::fromType<QString>()),
                         finishing ? var(db.now()) : QVariant(QMetaType::fromType<QString>()),
                         var(session_id)});
                return q ? Result<bool>(true) : Result<bool>(q.error());
            });
    });
}

Result<int> remeasure_given_up_points(Database& db, const Actor& actor, std::int64_t session_id,
                                      int extra_attempts) {
    const std::string what =
        "re-measuring the given-up points of session " + std::to_string(session_id);
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    if (extra_attempts < 1 || extra_attempts > 10) {
        return make_error(what + ": the extra attempts per point must be 1 to 10, not " +
                          std::to_string(extra_attempts));
    }
    return db.transaction([&]() -> Result<int> {
        auto s = get_session(db, session_id);
        if (!s) {
            return s.error();
        }
        if (s->state == SessionState::aborted) {
            return make_error(what + ": the session was aborted; start a new calibration");
        }
        auto certified = query_int(
            db.connection(), what,
            QStringLiteral("SELECT count(*) FROM certificates WHERE session_id = ? AND "
                           "status <> 'draft'"),
            {var(session_id)});
        if (!certified) {
            return certified.error();
        }
        if (*certified > 0) {
            return make_error(what + ": a certificate of this calibration was issued, so its "
                                     "points stay as they are; a new calibration is needed");
        }
        auto progress = session_progress(db, session_id);
        if (!progress) {
            return progress.error();
        }
        if (progress->given_up == 0) {
            return make_error(what + ": no point was given up");
        }
        const bool reopen =
            s->state == SessionState::completed || s->state == SessionState::failed;
        auto updated = audited_update(
            db, actor, what, "sessions", "session", session_id, [&]() -> Result<bool> {
                auto q = run(db, what,
                             reopen ? QStringLiteral("UPDATE sessions SET max_attempts = "
                                                     "max_attempts + ?, state = 'paused', "
                                                     "state_reason = ?, finished_at = NULL "
                                                     "WHERE id = ?")
                                    : QStringLiteral("UPDATE sessions SET max_attempts = "
                                                     "max_attempts + ?, state_reason = ? "
                                                     "WHERE id = ?"),
                             {var(extra_attempts), var(actor.reason), var(session_id)});
                return q ? Result<bool>(true) : Result<bool>(q.error());
            });
        if (!updated) {
            return updated.error();
        }
        return progress->given_up;
    });
}

Result<bool> set_session_budget_defaults(Database& db, const Actor& actor, std::int64_t session_id,
                                         std::string_view json) {
    const std::string what = "setting the budget defaults of session " + std::to_string(session_id);
    auto canonical = canonical_json(json, what);
    if (!canonical) {
        return canonical.error();
    }
    return audited_update(
        db, actor, what, "sessions", "session", session_id, [&]() -> Result<bool> {
            auto q =
                run(db, what,
                    QStringLiteral("UPDATE sessions SET budget_defaults_json = ? WHERE id = ?"),
                    {var(*canonical), var(session_id)});
            return q ? Result<bool>(true) : Result<bool>(q.error());
        });
}

Result<bool> set_position_characterisation(Database& db, const Actor& actor,
                                           std::int64_t position_id,
                                           std::int64_t characterisation_id) {
    const std::string what =
        "setting the plane characterisation of position " + std::to_string(position_id);
    return audited_update(
        db, actor, what, "positions", "position", position_id, [&]() -> Result<bool> {
            auto same_plane = query_int(
                db.connection(), what,
                QStringLiteral("SELECT count(*) FROM positions p JOIN plane_characterisations c ON "
                               "c.plane_id = p.plane_id WHERE p.id = ? AND c.id = ?"),
                {var(position_id), var(characterisation_id)});
            if (!same_plane) {
                return same_plane.error();
            }
            if (*same_plane == 0) {
                return make_error(what + ": characterisation " +
                                  std::to_string(characterisation_id) +
                                  " is not of the position's plane");
            }
            auto q =
                run(db, what,
                    QStringLiteral("UPDATE positions SET characterisation_id = ? WHERE id = ?"),
                    {var(characterisation_id), var(position_id)});
            return q ? Result<bool>(true) : Result<bool>(q.error());
        });
}

Result<SessionProgress> session_progress(Database& db, std::int64_t session_id) {
    const std::string what = "reading the progress of session " + std::to_string(session_id);
    QSqlDatabase& c = db.connection();
    const QVariantList id{var(session_id)};
    auto planned =
        query_int(c, what,
                  QStringLiteral("SELECT (SELECT count(*) FROM positions WHERE session_id = ?) * "
                                 "(SELECT count(*) FROM session_frequencies WHERE session_id = ?)"),
                  {var(session_id), var(session_id)});
    auto accepted = query_int(c, what,
                              QStringLiteral("SELECT count(*) FROM points WHERE session_id = ? AND "
                                             "status = 'accepted'"),
                              id);
    auto attempts =
        query_int(c, what, QStringLiteral("SELECT count(*) FROM points WHERE session_id = ?"), id);
    auto given_up = query_int(
        c, what,
        QStringLiteral(
            "SELECT count(*) FROM (SELECT 1 FROM points p WHERE p.session_id = ? "
            "GROUP BY p.position_id, p.frequency_hz HAVING sum(p.status = 'accepted') = 0 "
            "AND count(*) >= (SELECT max_attempts FROM sessions WHERE id = ?))"),
        {var(session_id), var(session_id)});
    for (const auto* r : {&planned, &accepted, &attempts, &given_up}) {
        if (!*r) {
            return r->error();
        }
    }
    return SessionProgress{static_cast<int>(*planned), static_cast<int>(*accepted),
                           static_cast<int>(*given_up), static_cast<int>(*attempts)};
}

Result<std::vector<SessionSummary>> list_sessions(Database& db, const SessionFilter& filter) {
    QString where = QStringLiteral(" WHERE 1");
    QVariantList args;
    if (!filter.states.empty()) {
        where += QStringLiteral(" AND state IN (");
        for (std::size_t i = 0; i < filter.states.size(); ++i) {
            where += i == 0 ? QStringLiteral("?") : QStringLiteral(", ?");
            args << var(to_string(filter.states[i]));
        }
        where += QStringLiteral(")");
    }
    QString sql = session_columns + where +
                  QStringLiteral(" ORDER BY coalesce(finished_at, created_at) DESC, id DESC");
    if (filter.limit > 0) {
        sql += QStringLiteral(" LIMIT %1").arg(filter.limit);
    }
    auto sessions = read_sessions(db, run(db, "listing sessions", sql, args));
    if (!sessions) {
        return sessions.error();
    }
    std::vector<SessionSummary> out;
    for (Session& s : *sessions) {
        auto progress = session_progress(db, s.id);
        if (!progress) {
            return progress.error();
        }
        auto label =
            run(db, "reading a device label",
                QStringLiteral("SELECT trim(manufacturer || ' ' || model || ' ' || serial) "
                               "FROM devices WHERE id = ?"),
                {var(s.device_id)});
        if (!label) {
            return label.error();
        }
        std::string device = label->next() ? str(label->value(0)) : std::string();
        out.push_back(SessionSummary{std::move(s), *progress, std::move(device)});
    }
    return out;
}

} // namespace triaxcal::store
