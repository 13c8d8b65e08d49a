// Measured points, resume queries (points.hpp).
#include "json_codec.hpp"
#include "sql.hpp"

#include <triaxcal/engine/frames.hpp>
#include <triaxcal/store/points.hpp>

#include <QJsonArray>

#include <cmath>

namespace triaxcal::store {

using namespace detail;

std::string_view to_string(PointStatus status) {
    return status == PointStatus::accepted ? "accepted" : "rejected";
}

namespace {

const QString point_columns = QStringLiteral(
    "SELECT pt.id, pt.session_id, pt.position_id, pt.frequency_hz, pt.attempt, pt.status, "
    "pt.reject_reason, pt.odr_hz_measured, pt.measurement_json, pt.quality_json, "
    "pt.extra_json, pt.reference_sha256, pt.mems_sha256, pt.committed_at, pl.code, "
    "pos.rotation_deg, pos.axes FROM points pt "
    "JOIN positions pos ON pos.id = pt.position_id "
    "JOIN planes pl ON pl.id = pos.plane_id "
    "JOIN session_frequencies f ON f.session_id = pt.session_id AND f.frequency_hz = "
    "pt.frequency_hz");
const QString point_order = QStringLiteral(" ORDER BY pos.order_index, f.order_index, pt.attempt");

QJsonObject measurement_to_json(const engine::PositionMeasurement& m) {
    QJsonObject o;
    o.insert(QStringLiteral("a_ref_rms"), m.a_ref_rms);
    o.insert(QStringLiteral("u_a_ref_fit_rel"), m.u_a_ref_fit_rel);
    o.insert(QStringLiteral("dof_fit"), number_or_null(m.dof_fit));
    o.insert(QStringLiteral("thd_ref_percent"), m.thd_ref_percent);
    o.insert(QStringLiteral("outputs_rms"), complex_vector_to_json(m.outputs_rms));
    o.insert(QStringLiteral("u_outputs_fit"), vector_to_json(m.u_outputs_fit));
    o.insert(QStringLiteral("u_phase_fit_rad"), vector_to_json(m.u_phase_fit_rad));
    o.insert(QStringLiteral("u_quantisation"), vector_to_json(m.u_quantisation));
    o.insert(QStringLiteral("thd_outputs_percent"), vector_to_json(m.thd_outputs_percent));
    if (m.u_mounting_rel) {
        o.insert(QStringLiteral("u_mounting_rel"), *m.u_mounting_rel);
    }
    o.insert(QStringLiteral("mounting_dof"), number_or_null(m.mounting_dof));
    return o;
}

Result<engine::PositionMeasurement> measurement_from_json(const QJsonObject& o,
                                                          const std::string& where) {
    engine::PositionMeasurement m;
    auto a_ref = number_member(o, "a_ref_rms", where + ".a_ref_rms");
    auto u_a_ref = number_member(o, "u_a_ref_fit_rel", where + ".u_a_ref_fit_rel");
    auto thd = number_member(o, "thd_ref_percent", where + ".thd_ref_percent");
    auto outputs =
        complex_vector_from_json(o.value(QStringLiteral("outputs_rms")), where + ".outputs_rms");
    auto u_out =
        vector_from_json(o.value(QStringLiteral("u_outputs_fit")), where + ".u_outputs_fit");
    auto u_phase =
        vector_from_json(o.value(QStringLiteral("u_phase_fit_rad")), where + ".u_phase_fit_rad");
    auto u_quant =
        vector_from_json(o.value(QStringLiteral("u_quantisation")), where + ".u_quantisation");
    auto thd_out = vector_from_json(o.value(QStringLiteral("thd_outputs_percent")),
                                    where + ".thd_outputs_percent");
    const auto dof = number_or_infinity(o.value(QStringLiteral("dof_fit")));
    const auto mounting_dof = number_or_infinity(o.value(QStringLiteral("mounting_dof")));
    for (const auto* r : {&a_ref, &u_a_ref, &thd}) {
        if (!*r) {
            return r->error();
        }
    }
    if (!outputs) {
        return outputs.error();
    }
    for (const auto* r : {&u_out, &u_phase, &u_quant, &thd_out}) {
        if (!*r) {
            return r->error();
        }
    }
    if (!dof || !mounting_dof) {
        return make_error(where + ": dof_fit and mounting_dof must be numbers or null");
    }
    m.a_ref_rms = *a_ref;
    m.u_a_ref_fit_rel = *u_a_ref;
    m.thd_ref_percent = *thd;
    m.dof_fit = *dof;
    m.outputs_rms = *outputs;
    m.u_outputs_fit = *u_out;
    m.u_phase_fit_rad = *u_phase;
    m.u_quantisation = *u_quant;
    m.thd_outputs_percent = *thd_out;
    const QJsonValue mounting = o.value(QStringLiteral("u_mounting_rel"));
    if (mounting.isDouble()) {
        m.u_mounting_rel = mounting.toDouble();
    }
    m.mounting_dof = *mounting_dof;
    return m;
}

Result<bool> validate_measurement(const engine::PositionMeasurement& m, const std::string& what) {
    std::vector<std::pair<const char*, double>> finite = {{"a_ref_rms", m.a_ref_rms},
                                                          {"u_a_ref_fit_rel", m.u_a_ref_fit_rel},
                                                          {"thd_ref_percent", m.thd_ref_percent}};
    for (int k = 0; k < 3; ++k) {
        finite.emplace_back("outputs_rms", m.outputs_rms(k).real());
        finite.emplace_back("outputs_rms", m.outputs_rms(k).imag());
        finite.emplace_back("u_outputs_fit", m.u_outputs_fit(k));
        finite.emplace_back("u_phase_fit_rad", m.u_phase_fit_rad(k));
        finite.emplace_back("u_quantisation", m.u_quantisation(k));
        finite.emplace_back("thd_outputs_percent", m.thd_outputs_percent(k));
    }
    if (m.u_mounting_rel) {
        finite.emplace_back("u_mounting_rel", *m.u_mounting_rel);
    }
    for (const auto& [field, value] : finite) {
        if (auto ok = require_finite(value, field, what); !ok) {
            return ok;
        }
    }
    if (std::isnan(m.dof_fit) || std::isnan(m.mounting_dof)) {
        return make_error(what + ": dof_fit and mounting_dof must be numbers (infinity allowed)");
    }
    return true;
}

Result<std::optional<RawRecord>> raw_of(Database& db, const QVariant& sha) {
    if (sha.isNull()) {
        return std::optional<RawRecord>{};
    }
    return get_raw_record(db, str(sha));
}

Result<std::vector<Point>> read_points(Database& db, Result<QSqlQuery> q) {
    if (!q) {
        return q.error();
    }
    std::vector<Point> out;
    std::vector<std::pair<QVariant, QVariant>> raw;
    while (q->next()) {
        Point p;
        p.id = q->value(0).toLongLong();
        const std::string where = "point " + std::to_string(p.id);
        p.session_id = q->value(1).toLongLong();
        p.position_id = q->value(2).toLongLong();
        p.frequency_hz = q->value(3).toDouble();
        p.attempt = static_cast<int>(q->value(4).toLongLong());
        p.status = str(q->value(5)) == "accepted" ? PointStatus::accepted : PointStatus::rejected;
        p.reject_reason = str(q->value(6));
        p.odr_hz_measured = opt_double(q->value(7));
        auto m = parse_json_object(str(q->value(8)), where + " measurement_json");
        if (!m) {
            return m.error();
        }
        auto measurement = measurement_from_json(*m, where + " measurement_json");
        if (!measurement) {
            return measurement.error();
        }
        p.measurement = std::move(*measurement);
        auto quality = parse_json_object(str(q->value(9)), where + " quality_json");
        if (!quality) {
            return quality.error();
        }
        auto ref_q = quality_from_json(quality->value(QStringLiteral("reference")),
                                       where + " quality_json.reference");
        if (!ref_q) {
            return ref_q.error();
        }
        p.quality.reference = *ref_q;
        const QJsonArray mems = quality->value(QStringLiteral("mems")).toArray();
        if (mems.size() != 3) {
            return make_error(where + " quality_json.mems: expected 3 axes");
        }
        for (int k = 0; k < 3; ++k) {
            auto mq = quality_from_json(mems[k], where + " quality_json.mems");
            if (!mq) {
                return mq.error();
            }
            p.quality.mems[static_cast<std::size_t>(k)] = *mq;
        }
        p.extra_json = str(q->value(10));
        raw.emplace_back(q->value(11), q->value(12));
        p.committed_at = str(q->value(13));
        p.measurement.plane_id = str(q->value(14));
        p.measurement.rotation_deg = q->value(15).toDouble();
        auto axes = engine::parse_axis_permutation(str(q->value(16)));
        if (!axes) {
            return make_error(where + ": " + axes.error().message);
        }
        p.measurement.axes = *axes;
        out.push_back(std::move(p));
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        auto ref = raw_of(db, raw[i].first);
        auto mems = raw_of(db, raw[i].second);
        if (!ref || !mems) {
            return (!ref ? ref : mems).error();
        }
        out[i].reference_raw = *ref;
        out[i].mems_raw = *mems;
    }
    return out;
}

} // namespace

Result<std::int64_t> insert_point(Database& db, const Actor& actor, const Point& p) {
    const std::string what = "recording point (session " + std::to_string(p.session_id) +
                             ", position " + std::to_string(p.position_id) + ", " +
                             format_double(p.frequency_hz) + " Hz, attempt " +
                             std::to_string(p.attempt) + ")";
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    if (p.status == PointStatus::rejected && p.reject_reason.empty()) {
        return make_error(what + ": a rejected point needs its reason");
    }
    if (p.status == PointStatus::accepted && (!p.reference_raw || !p.mems_raw)) {
        return make_error(what + ": an accepted point needs its reference and MEMS raw records");
    }
    if (auto ok = validate_measurement(p.measurement, what); !ok) {
        return ok.error();
    }
    if (p.odr_hz_measured) {
        if (auto ok = require_finite(*p.odr_hz_measured, "odr_hz_measured", what); !ok) {
            return ok.error();
        }
    }
    auto extra = parse_json(p.extra_json, what + ": extra_json");
    if (!extra) {
        return extra.error();
    }
    QJsonObject quality;
    quality.insert(QStringLiteral("reference"), quality_to_json(p.quality.reference));
    QJsonArray mems;
    for (const auto& q : p.quality.mems) {
        mems.append(quality_to_json(q));
    }
    quality.insert(QStringLiteral("mems"), mems);

    return db.transaction([&]() -> Result<std::int64_t> {
        QSqlDatabase& c = db.connection();
        auto session =
            run(db, what, QStringLiteral("SELECT state, max_attempts FROM sessions WHERE id = ?"),
                {var(p.session_id)});
        if (!session) {
            return session.error();
        }
        if (!session->next()) {
            return make_error(what + ": there is no session " + std::to_string(p.session_id));
        }
        if (str(session->value(0)) != "running") {
            return make_error(what + ": the session is " + str(session->value(0)) +
                              "; points are only recorded while it is running");
        }
        const std::int64_t max_attempts = session->value(1).toLongLong();
        auto planned = query_int(
            c, what,
            QStringLiteral(
                "SELECT (SELECT count(*) FROM positions WHERE id = ? AND session_id = ?) "
                "+ 2 * (SELECT count(*) FROM session_frequencies WHERE session_id = ? "
                "AND frequency_hz = ?)"),
            {var(p.position_id), var(p.session_id), var(p.session_id), var(p.frequency_hz)});
        if (!planned) {
            return planned.error();
        }
        if (*planned != 3) {
            return make_error(what + ": " +
                              ((*planned & 1) == 0 ? "the position is not one of the session's"
                                                   : "the frequency is not one of the session's"));
        }
        auto before =
            run(db, what,
                QStringLiteral("SELECT coalesce(max(attempt), 0), "
                               "coalesce(max(CASE WHEN status = 'accepted' THEN id END), 0) "
                               "FROM points WHERE session_id = ? AND position_id = ? AND "
                               "frequency_hz = ?"),
                {var(p.session_id), var(p.position_id), var(p.frequency_hz)});
        if (!before || !before->next()) {
            return before ? make_error(what + ": no answer from the database") : before.error();
        }
        const std::int64_t last_attempt = before->value(0).toLongLong();
        const std::int64_t accepted_id = before->value(1).toLongLong();
        if (accepted_id != 0) {
            return make_error(what + ": this point is already measured and accepted (point " +
                              std::to_string(accepted_id) + "); it is never measured twice");
        }
        if (p.attempt != last_attempt + 1) {
            return make_error(what + ": attempt " + std::to_string(p.attempt) +
                              " is out of sequence, the next one is " +
                              std::to_string(last_attempt + 1) + " (see next_point)");
        }
        if (p.attempt > max_attempts) {
            return make_error(what + ": the session allows " + std::to_string(max_attempts) +
                              " attempts per point");
        }
        for (const auto* r : {&p.reference_raw, &p.mems_raw}) {
            if (*r) {
                if (auto ok = register_raw_record(db, **r, what); !ok) {
                    return ok.error();
                }
            }
        }
        auto id = run_insert(
            db, what,
            QStringLiteral("INSERT INTO points (session_id, position_id, frequency_hz, attempt, "
                           "status, reject_reason, a_ref_rms, odr_hz_measured, thd_ref_percent, "
                           "measurement_json, quality_json, extra_json, reference_sha256, "
                           "mems_sha256, committed_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                           "?, ?, ?)"),
            {var(p.session_id), var(p.position_id), var(p.frequency_hz), var(p.attempt),
             var(to_string(p.status)), var(p.reject_reason), var(p.measurement.a_ref_rms),
             var(p.odr_hz_measured), var(p.measurement.thd_ref_percent),
             var(compact_json(measurement_to_json(p.measurement))), var(compact_json(quality)),
             var(compact_json(*extra)),
             var(p.reference_raw ? std::optional<std::string>(p.reference_raw->sha256)
                                 : std::nullopt),
             var(p.mems_raw ? std::optional<std::string>(p.mems_raw->sha256) : std::nullopt),
             var(db.now())});
        if (!id) {
            return id.error();
        }
        if (auto a = audit_row(db, actor, "insert", "points", *id, std::nullopt); !a) {
            return a.error();
        }
        return *id;
    });
}

Result<bool> reject_point(Database& db, const Actor& actor, std::int64_t point_id) {
    const std::string what = "rejecting point " + std::to_string(point_id);
    return audited_update(db, actor, what, "points", "point", point_id, [&]() -> Result<bool> {
        auto q = run(db, what,
                     QStringLiteral("UPDATE points SET status = 'rejected', reject_reason = ? "
                                    "WHERE id = ?"),
                     {var(actor.reason), var(point_id)});
        return q ? Result<bool>(true) : Result<bool>(q.error());
    });
}

Result<Point> get_point(Database& db, std::int64_t id) {
    auto all = read_points(db, run(db, "reading point " + std::to_string(id),
                                   point_columns + QStringLiteral(" WHERE pt.id = ?"), {var(id)}));
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return make_error("there is no point " + std::to_string(id));
    }
    return all->front();
}

Result<std::vector<Point>> list_points(Database& db, std::int64_t session_id,
                                       PointSelection selection) {
    QString where = QStringLiteral(" WHERE pt.session_id = ?");
    if (selection != PointSelection::all) {
        where += selection == PointSelection::accepted
                     ? QStringLiteral(" AND pt.status = 'accepted'")
                     : QStringLiteral(" AND pt.status = 'rejected'");
    }
    return read_points(db, run(db, "listing the points of session " + std::to_string(session_id),
                               point_columns + where + point_order, {var(session_id)}));
}

Result<std::vector<engine::PositionMeasurement>>
accepted_measurements(Database& db, std::int64_t session_id, double frequency_hz) {
    auto points = read_points(
        db, run(db, "reading the accepted points of session " + std::to_string(session_id),
                point_columns +
                    QStringLiteral(" WHERE pt.session_id = ? AND pt.frequency_hz = ? AND "
                                   "pt.status = 'accepted'") +
                    point_order,
                {var(session_id), var(frequency_hz)}));
    if (!points) {
        return points.error();
    }
    std::vector<engine::PositionMeasurement> out;
    out.reserve(points->size());
    for (Point& p : *points) {
        out.push_back(std::move(p.measurement));
    }
    return out;
}

Result<std::optional<NextPoint>> next_point(Database& db, std::int64_t session_id) {
    auto q = run(
        db, "finding the next point of session " + std::to_string(session_id),
        QStringLiteral(
            "SELECT p.id, p.order_index, f.frequency_hz, f.order_index, "
            " (SELECT coalesce(max(x.attempt), 0) FROM points x WHERE x.session_id = ? AND "
            "  x.position_id = p.id AND x.frequency_hz = f.frequency_hz) "
            "FROM positions p JOIN session_frequencies f ON f.session_id = p.session_id "
            "WHERE p.session_id = ? "
            " AND NOT EXISTS (SELECT 1 FROM points x WHERE x.session_id = ? AND "
            "  x.position_id = p.id AND x.frequency_hz = f.frequency_hz AND x.status = 'accepted') "
            " AND (SELECT count(*) FROM points x WHERE x.session_id = ? AND x.position_id = p.id "
            "  AND x.frequency_hz = f.frequency_hz) < (SELECT max_attempts FROM sessions WHERE id "
            "= ?) "
            "ORDER BY p.order_index, f.order_index LIMIT 1"),
        {var(session_id), var(session_id), var(session_id), var(session_id), var(session_id)});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return std::optional<NextPoint>{};
    }
    return std::optional<NextPoint>{
        NextPoint{q->value(0).toLongLong(), static_cast<int>(q->value(1).toLongLong()),
                  q->value(2).toDouble(), static_cast<int>(q->value(3).toLongLong()),
                  static_cast<int>(q->value(4).toLongLong()) + 1}};
}

} // namespace triaxcal::store
