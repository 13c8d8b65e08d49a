// Results per frequency, in revisions (results.hpp).
#include "json_codec.hpp"
#include "sql.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/results.hpp>

#include <map>
#include <set>

namespace triaxcal::store {

using namespace detail;

namespace {

const QString result_columns = QStringLiteral(
    "SELECT r.id, r.session_id, r.revision, r.frequency_hz, r.S_json, r.u_S_json, "
    "r.expanded_U_S_json, "
    "r.k, r.coverage_probability, r.mc_u_S_json, r.mc_trials, r.gum_validated, "
    "r.positions_used, r.condition_number, r.budget_json, r.detail_json, r.computed_at "
    "FROM results r JOIN session_frequencies f ON f.session_id = r.session_id AND "
    "f.frequency_hz = r.frequency_hz");

Result<Eigen::Matrix3d> matrix_column(const QVariant& v, const std::string& field) {
    auto j = parse_json(str(v), field);
    if (!j) {
        return j.error();
    }
    return matrix_from_json(*j, field);
}

Result<FrequencyResult> read(const QSqlQuery& q) {
    FrequencyResult r;
    r.id = q.value(0).toLongLong();
    const std::string where = "result " + std::to_string(r.id);
    r.session_id = q.value(1).toLongLong();
    r.revision = static_cast<int>(q.value(2).toLongLong());
    r.frequency_hz = q.value(3).toDouble();
    auto S = matrix_column(q.value(4), where + " S_json");
    auto u = matrix_column(q.value(5), where + " u_S_json");
    auto U = matrix_column(q.value(6), where + " expanded_U_S_json");
    for (const auto* m : {&S, &u, &U}) {
        if (!*m) {
            return m->error();
        }
    }
    r.S = *S;
    r.u_S = *u;
    r.U_S = *U;
    r.k = q.value(7).toDouble();
    r.coverage_probability = q.value(8).toDouble();
    if (!q.value(9).isNull()) {
        auto mc = matrix_column(q.value(9), where + " mc_u_S_json");
        if (!mc) {
            return mc.error();
        }
        r.mc_u_S = *mc;
    }
    r.mc_trials = q.value(10).toLongLong();
    r.gum_validated = q.value(11).toLongLong() != 0;
    r.positions_used = static_cast<int>(q.value(12).toLongLong());
    r.condition_number = q.value(13).toDouble();
    r.budget_json = str(q.value(14));
    r.detail_json = str(q.value(15));
    r.computed_at = str(q.value(16));
    return r;
}

Result<bool> validate(const FrequencyResult& r, const std::string& what) {
    for (const Eigen::Matrix3d* m : {&r.S, &r.u_S, &r.U_S}) {
        if (!m->allFinite()) {
            return make_error(what + ": S, u_S and U_S must be finite");
        }
    }
    if (r.mc_u_S && !r.mc_u_S->allFinite()) {
        return make_error(what + ": mc_u_S must be finite");
    }
    if (auto ok = require_positive(r.k, "k", what); !ok) {
        return ok;
    }
    if (!(r.coverage_probability > 0.0 && r.coverage_probability < 1.0)) {
        return make_error(what + ": coverage_probability must be between 0 and 1");
    }
    if (r.mc_trials < 0 || r.positions_used < 0) {
        return make_error(what + ": mc_trials and positions_used must be >= 0");
    }
    if (auto ok = require_finite(r.condition_number, "condition_number", what); !ok) {
        return ok;
    }
    for (const auto& [name, text] :
         {std::pair{"budget_json", &r.budget_json}, std::pair{"detail_json", &r.detail_json}}) {
        if (auto ok = parse_json(*text, what + ": " + name); !ok) {
            return ok.error();
        }
    }
    return true;
}

QVariantList values(const FrequencyResult& r) {
    return {var(compact_json(matrix_to_json(r.S))),
            var(compact_json(matrix_to_json(r.u_S))),
            var(compact_json(matrix_to_json(r.U_S))),
            var(r.k),
            var(r.coverage_probability),
            r.mc_u_S ? var(compact_json(matrix_to_json(*r.mc_u_S)))
                     : QVariant(QMetaType::fromType<QString>()),
            var(r.mc_trials),
            var(r.gum_validated),
            var(r.positions_used),
            var(r.condition_number),
            var(compact_json(*parse_json(r.budget_json, "budget_json"))),
            var(compact_json(*parse_json(r.detail_json, "detail_json")))};
}

} // namespace

Result<int> save_results(Database& db, const Actor& actor, std::int64_t session_id,
                         const std::vector<FrequencyResult>& results) {
    const std::string what = "saving the results of session " + std::to_string(session_id);
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    std::set<double> seen;
    for (const FrequencyResult& r : results) {
        const std::string at = what + " at " + format_double(r.frequency_hz) + " Hz";
        if (!seen.insert(r.frequency_hz).second) {
            return make_error(at + ": two results for the same frequency");
        }
        if (auto ok = validate(r, at); !ok) {
            return ok.error();
        }
    }
    return db.transaction([&]() -> Result<int> {
        auto latest = latest_result_revision(db, session_id);
        if (!latest) {
            return latest.error();
        }
        int revision = 1;
        if (*latest) {
            // Any certificate of the revision, a draft under review too, states its numbers:
            // a new evaluation then makes a new revision (and the draft must be prepared again).
            auto frozen = query_int(db.connection(), what,
                                    QStringLiteral("SELECT count(*) FROM certificates WHERE "
                                                   "session_id = ? AND result_revision = ?"),
                                    {var(session_id), var(**latest)});
            if (!frozen) {
                return frozen.error();
            }
            revision = *frozen > 0 ? **latest + 1 : **latest;
        }
        std::map<double, std::int64_t> existing;
        {
            auto q = run(db, what,
                         QStringLiteral("SELECT frequency_hz, id FROM results WHERE session_id = ? "
                                        "AND revision = ?"),
                         {var(session_id), var(revision)});
            if (!q) {
                return q.error();
            }
            while (q->next()) {
                existing[q->value(0).toDouble()] = q->value(1).toLongLong();
            }
        }
        for (const FrequencyResult& r : results) {
            const std::string at = what + " at " + format_double(r.frequency_hz) + " Hz";
            QVariantList args = values(r);
            args << var(db.now());
            if (auto it = existing.find(r.frequency_hz); it != existing.end()) {
                const std::int64_t id = it->second;
                existing.erase(it);
                args << var(id);
                auto ok =
                    audited_update(db, actor, at, "results", "result", id, [&]() -> Result<bool> {
                        auto q = run(db, at,
                                     QStringLiteral(
                                         "UPDATE results SET S_json = ?, u_S_json = ?, "
                                         "expanded_U_S_json = ?, k = ?, coverage_probability = ?, "
                                         "mc_u_S_json = ?, mc_trials = ?, gum_validated = ?, "
                                         "positions_used = ?, condition_number = ?, "
                                         "budget_json = ?, detail_json = ?, computed_at = ? "
                                         "WHERE id = ?"),
                                     args);
                        return q ? Result<bool>(true) : Result<bool>(q.error());
                    });
                if (!ok) {
                    return ok.error();
                }
            } else {
                QVariantList insert_args{var(session_id), var(revision), var(r.frequency_hz)};
                insert_args += args;
                auto id = audited_insert(
                    db, actor, at, "results",
                    QStringLiteral("INSERT INTO results (session_id, revision, frequency_hz, "
                                   "S_json, u_S_json, expanded_U_S_json, k, coverage_probability, "
                                   "mc_u_S_json, mc_trials, gum_validated, positions_used, "
                                   "condition_number, budget_json, detail_json, computed_at) "
                                   "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
                    insert_args);
                if (!id) {
                    return id.error();
                }
            }
        }
        for (const auto& [frequency, id] : existing) {
            auto before = row_json(db, "results", "id", var(id));
            if (!before) {
                return before.error();
            }
            auto q = run(db, what, QStringLiteral("DELETE FROM results WHERE id = ?"), {var(id)});
            if (!q) {
                return q.error();
            }
            auto a = append_audit(db, actor, "delete", "results", id,
                                  *before ? std::optional<std::string>(compact_json(**before))
                                          : std::nullopt,
                                  std::nullopt);
            if (!a) {
                return a.error();
            }
        }
        return revision;
    });
}

Result<std::vector<FrequencyResult>> get_results(Database& db, std::int64_t session_id,
                                                 std::optional<int> revision) {
    if (!revision) {
        auto latest = latest_result_revision(db, session_id);
        if (!latest) {
            return latest.error();
        }
        if (!*latest) {
            return std::vector<FrequencyResult>{};
        }
        revision = *latest;
    }
    auto q = run(db, "reading the results of session " + std::to_string(session_id),
                 result_columns + QStringLiteral(" WHERE r.session_id = ? AND r.revision = ? "
                                                 "ORDER BY f.order_index"),
                 {var(session_id), var(*revision)});
    if (!q) {
        return q.error();
    }
    std::vector<FrequencyResult> out;
    while (q->next()) {
        auto r = read(*q);
        if (!r) {
            return r.error();
        }
        out.push_back(std::move(*r));
    }
    return out;
}

Result<std::optional<int>> latest_result_revision(Database& db, std::int64_t session_id) {
    auto q = run(db, "reading the result revisions of session " + std::to_string(session_id),
                 QStringLiteral("SELECT max(revision) FROM results WHERE session_id = ?"),
                 {var(session_id)});
    if (!q) {
        return q.error();
    }
    if (!q->next() || q->value(0).isNull()) {
        return std::optional<int>{};
    }
    return std::optional<int>{static_cast<int>(q->value(0).toLongLong())};
}

} // namespace triaxcal::store
