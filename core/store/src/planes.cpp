// Planes and their characterisations (planes.hpp).
#include "sql.hpp"

#include <triaxcal/store/planes.hpp>

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <set>

namespace triaxcal::store {

using namespace detail;

namespace {

const QString plane_columns =
    QStringLiteral("SELECT id, code, tilt_deg, description, active, created_at FROM planes");
const QString characterisation_columns = QStringLiteral(
    "SELECT c.id, c.plane_id, c.measured_at, c.a_ref_rms, c.operator_id, c.notes, c.status, "
    "c.withdrawn_reason, c.created_at, p.code, p.tilt_deg FROM plane_characterisations c "
    "JOIN planes p ON p.id = c.plane_id");

Plane read_plane(const QSqlQuery& q) {
    return Plane{q.value(0).toLongLong(),      str(q.value(1)),
                 q.value(2).toDouble(),        str(q.value(3)),
                 q.value(4).toLongLong() != 0, str(q.value(5))};
}

Result<bool> validate_plane(const Plane& p, const std::string& what) {
    if (auto ok = require_text(p.code, "code", what); !ok) {
        return ok;
    }
    if (!(p.tilt_deg >= 0.0 && p.tilt_deg <= 90.0)) {
        return make_error(what + ": tilt_deg is " + format_double(p.tilt_deg) +
                          ", expected 0 to 90");
    }
    return true;
}

Result<std::optional<RawRecord>> read_raw(Database& db, const QVariant& sha) {
    if (sha.isNull()) {
        return std::optional<RawRecord>{};
    }
    auto r = get_raw_record(db, str(sha));
    if (!r) {
        return r.error();
    }
    if (!*r) {
        return make_error("raw record " + str(sha) + " is referred to but not registered");
    }
    return r;
}

Result<std::vector<PlaneCharacterisationRecord>> read_characterisations(Database& db,
                                                                        Result<QSqlQuery> q) {
    if (!q) {
        return q.error();
    }
    std::vector<PlaneCharacterisationRecord> out;
    while (q->next()) {
        PlaneCharacterisationRecord r;
        r.id = q->value(0).toLongLong();
        r.plane_id = q->value(1).toLongLong();
        r.measured_at = str(q->value(2));
        r.characterisation.a_ref_rms = q->value(3).toDouble();
        r.operator_id = opt_int(q->value(4));
        r.notes = str(q->value(5));
        r.status = str(q->value(6)) == "withdrawn" ? RecordStatus::withdrawn : RecordStatus::valid;
        r.withdrawn_reason = str(q->value(7));
        r.created_at = str(q->value(8));
        r.characterisation.id = str(q->value(9));
        r.characterisation.tilt_deg = q->value(10).toDouble();
        out.push_back(std::move(r));
    }
    for (PlaneCharacterisationRecord& r : out) {
        auto p = run(db, "reading the points of plane characterisation " + std::to_string(r.id),
                     QStringLiteral("SELECT frequency_hz, x_re, x_im, y_re, y_im, z_re, z_im, "
                                    "u_amplitude_ms2, u_phase_deg, x_raw_sha256, y_raw_sha256, "
                                    "z_raw_sha256 FROM plane_characterisation_points WHERE "
                                    "characterisation_id = ? ORDER BY frequency_hz"),
                     {var(r.id)});
        if (!p) {
            return p.error();
        }
        bool any_raw = false;
        while (p->next()) {
            engine::PlanePoint point;
            point.frequency_hz = p->value(0).toDouble();
            point.phasors.x = Complex(p->value(1).toDouble(), p->value(2).toDouble());
            point.phasors.y = Complex(p->value(3).toDouble(), p->value(4).toDouble());
            point.phasors.z = Complex(p->value(5).toDouble(), p->value(6).toDouble());
            point.u_amplitude_ms2 = p->value(7).toDouble();
            point.u_phase_deg = p->value(8).toDouble();
            r.characterisation.points.push_back(point);
            CharacterisationRaw raw;
            auto x = read_raw(db, p->value(9));
            auto y = read_raw(db, p->value(10));
            auto z = read_raw(db, p->value(11));
            for (const auto* v : {&x, &y, &z}) {
                if (!*v) {
                    return v->error();
                }
            }
            raw.x = *x;
            raw.y = *y;
            raw.z = *z;
            any_raw = any_raw || raw.x || raw.y || raw.z;
            r.raw.push_back(std::move(raw));
        }
        if (!any_raw) {
            r.raw.clear();
        }
    }
    return out;
}

QJsonValue raw_json(const std::optional<RawRecord>& r) {
    return r ? QJsonValue(qs(r->sha256)) : QJsonValue(QJsonValue::Null);
}

} // namespace

Result<std::int64_t> insert_plane(Database& db, const Actor& actor, const Plane& p) {
    const std::string what = "adding plane " + p.code;
    if (auto ok = validate_plane(p, what); !ok) {
        return ok.error();
    }
    return audited_insert(
        db, actor, what, "planes",
        QStringLiteral("INSERT INTO planes (code, tilt_deg, description, active, "
                       "created_at) VALUES (?, ?, ?, ?, ?)"),
        {var(p.code), var(p.tilt_deg), var(p.description), var(p.active), var(db.now())});
}

Result<bool> update_plane(Database& db, const Actor& actor, const Plane& p) {
    const std::string what = "updating plane " + std::to_string(p.id);
    if (auto ok = validate_plane(p, what); !ok) {
        return ok.error();
    }
    return audited_update(db, actor, what, "planes", "plane", p.id, [&]() -> Result<bool> {
        auto q = run(db, what,
                     QStringLiteral("UPDATE planes SET code = ?, tilt_deg = ?, description = ?, "
                                    "active = ? WHERE id = ?"),
                     {var(p.code), var(p.tilt_deg), var(p.description), var(p.active), var(p.id)});
        return q ? Result<bool>(true) : Result<bool>(q.error());
    });
}

Result<Plane> get_plane(Database& db, std::int64_t id) {
    auto q = run(db, "reading plane " + std::to_string(id),
                 plane_columns + QStringLiteral(" WHERE id = ?"), {var(id)});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return make_error("there is no plane " + std::to_string(id));
    }
    return read_plane(*q);
}

Result<std::optional<Plane>> find_plane(Database& db, std::string_view code) {
    auto q = run(db, "looking up plane " + std::string(code),
                 plane_columns + QStringLiteral(" WHERE code = ?"), {var(code)});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return std::optional<Plane>{};
    }
    return std::optional<Plane>{read_plane(*q)};
}

Result<std::vector<Plane>> list_planes(Database& db) {
    auto q = run(db, "listing planes", plane_columns + QStringLiteral(" ORDER BY tilt_deg, code"));
    if (!q) {
        return q.error();
    }
    std::vector<Plane> out;
    while (q->next()) {
        out.push_back(read_plane(*q));
    }
    return out;
}

Result<std::int64_t> add_plane_characterisation(Database& db, const Actor& actor,
                                                const PlaneCharacterisationRecord& r) {
    const auto& c = r.characterisation;
    const std::string what = "adding a characterisation of plane " + std::to_string(r.plane_id) +
                             " (" + r.measured_at + ")";
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    auto plane = get_plane(db, r.plane_id);
    if (!plane) {
        return make_error(what + ": " + plane.error().message);
    }
    if (!c.id.empty() && c.id != plane->code) {
        return make_error(what + ": the characterisation is of plane '" + c.id +
                          "', not of plane " + plane->code);
    }
    if (!is_iso_timestamp(r.measured_at)) {
        return make_error(what + ": measured_at '" + r.measured_at +
                          "' is not an ISO 8601 date or date-time");
    }
    if (auto ok = require_positive(c.a_ref_rms, "a_ref_rms", what); !ok) {
        return ok.error();
    }
    if (c.points.empty()) {
        return make_error(what + ": no characterised frequency");
    }
    if (!r.raw.empty() && r.raw.size() != c.points.size()) {
        return make_error(what + ": " + std::to_string(r.raw.size()) + " raw entries for " +
                          std::to_string(c.points.size()) +
                          " points (give one per point, or none)");
    }
    std::set<double> frequencies;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
        const engine::PlanePoint& p = c.points[i];
        const std::string row = what + ": point " + std::to_string(i + 1);
        if (auto ok = require_positive(p.frequency_hz, "frequency_hz", row); !ok) {
            return ok.error();
        }
        for (double v : {p.phasors.x.real(), p.phasors.x.imag(), p.phasors.y.real(),
                         p.phasors.y.imag(), p.phasors.z.real(), p.phasors.z.imag()}) {
            if (auto ok = require_finite(v, "a phasor component", row); !ok) {
                return ok.error();
            }
        }
        if (!(p.u_amplitude_ms2 >= 0.0) || !(p.u_phase_deg >= 0.0) ||
            !std::isfinite(p.u_amplitude_ms2) || !std::isfinite(p.u_phase_deg)) {
            return make_error(row + ": uncertainties must be finite and >= 0");
        }
        if (!frequencies.insert(p.frequency_hz).second) {
            return make_error(row + ": frequency " + format_double(p.frequency_hz) +
                              " Hz appears twice");
        }
    }
    return db.transaction([&]() -> Result<std::int64_t> {
        auto id = run_insert(db, what,
                             QStringLiteral("INSERT INTO plane_characterisations (plane_id, "
                                            "measured_at, a_ref_rms, operator_id, notes, "
                                            "created_at) VALUES (?, ?, ?, ?, ?, ?)"),
                             {var(r.plane_id), var(r.measured_at), var(c.a_ref_rms),
                              var(r.operator_id), var(r.notes), var(db.now())});
        if (!id) {
            return id.error();
        }
        QJsonArray points;
        for (std::size_t i = 0; i < c.points.size(); ++i) {
            const engine::PlanePoint& p = c.points[i];
            const CharacterisationRaw raw = r.raw.empty() ? CharacterisationRaw{} : r.raw[i];
            for (const auto* rec : {&raw.x, &raw.y, &raw.z}) {
                if (*rec) {
                    if (auto ok = register_raw_record(db, **rec, what); !ok) {
                        return ok.error();
                    }
                }
            }
            const auto sha = [](const std::optional<RawRecord>& rec) {
                return rec ? std::optional<std::string>(rec->sha256) : std::nullopt;
            };
            auto q = run(db, what,
                         QStringLiteral("INSERT INTO plane_characterisation_points "
                                        "(characterisation_id, frequency_hz, x_re, x_im, y_re, "
                                        "y_im, z_re, z_im, u_amplitude_ms2, u_phase_deg, "
                                        "x_raw_sha256, y_raw_sha256, z_raw_sha256) VALUES "
                                        "(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
                         {var(*id), var(p.frequency_hz), var(p.phasors.x.real()),
                          var(p.phasors.x.imag()), var(p.phasors.y.real()), var(p.phasors.y.imag()),
                          var(p.phasors.z.real()), var(p.phasors.z.imag()), var(p.u_amplitude_ms2),
                          var(p.u_phase_deg), var(sha(raw.x)), var(sha(raw.y)), var(sha(raw.z))});
            if (!q) {
                return q.error();
            }
            points.append(QJsonObject{
                {QStringLiteral("frequency_hz"), p.frequency_hz},
                {QStringLiteral("x"), QJsonArray{p.phasors.x.real(), p.phasors.x.imag()}},
                {QStringLiteral("y"), QJsonArray{p.phasors.y.real(), p.phasors.y.imag()}},
                {QStringLiteral("z"), QJsonArray{p.phasors.z.real(), p.phasors.z.imag()}},
                {QStringLiteral("u_amplitude_ms2"), p.u_amplitude_ms2},
                {QStringLiteral("u_phase_deg"), p.u_phase_deg},
                {QStringLiteral("raw"),
                 QJsonArray{raw_json(raw.x), raw_json(raw.y), raw_json(raw.z)}}});
        }
        QJsonObject extra;
        extra.insert(QStringLiteral("points"), points);
        if (auto a =
                audit_row(db, actor, "insert", "plane_characterisations", *id, std::nullopt, extra);
            !a) {
            return a.error();
        }
        return *id;
    });
}

Result<bool> withdraw_plane_characterisation(Database& db, const Actor& actor,
                                             std::int64_t characterisation_id) {
    const std::string what =
        "withdrawing plane characterisation " + std::to_string(characterisation_id);
    return audited_update(db, actor, what, "plane_characterisations", "plane characterisation",
                          characterisation_id, [&]() -> Result<bool> {
                              auto q = run(db, what,
                                           QStringLiteral("UPDATE plane_characterisations SET "
                                                          "status = 'withdrawn', "
                                                          "withdrawn_reason = ? WHERE id = ?"),
                                           {var(actor.reason), var(characterisation_id)});
                              return q ? Result<bool>(true) : Result<bool>(q.error());
                          });
}

Result<PlaneCharacterisationRecord> get_plane_characterisation(Database& db, std::int64_t id) {
    auto all = read_characterisations(
        db, run(db, "reading plane characterisation " + std::to_string(id),
                characterisation_columns + QStringLiteral(" WHERE c.id = ?"), {var(id)}));
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return make_error("there is no plane characterisation " + std::to_string(id));
    }
    return all->front();
}

Result<std::vector<PlaneCharacterisationRecord>>
list_plane_characterisations(Database& db, std::int64_t plane_id) {
    return read_characterisations(
        db, run(db, "listing the characterisations of plane " + std::to_string(plane_id),
                characterisation_columns +
                    QStringLiteral(" WHERE c.plane_id = ? ORDER BY c.measured_at DESC, c.id DESC"),
                {var(plane_id)}));
}

Result<std::optional<PlaneCharacterisationRecord>>
current_plane_characterisation(Database& db, std::int64_t plane_id) {
    auto all = read_characterisations(
        db, run(db, "reading the current characterisation of plane " + std::to_string(plane_id),
                characterisation_columns +
                    QStringLiteral(" WHERE c.plane_id = ? AND c.status = 'valid' "
                                   "ORDER BY c.measured_at DESC, c.id DESC LIMIT 1"),
                {var(plane_id)}));
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return std::optional<PlaneCharacterisationRecord>{};
    }
    return std::optional<PlaneCharacterisationRecord>{all->front()};
}

Result<std::vector<PlaneStatus>> list_plane_status(Database& db) {
    auto q = run(
        db, "listing the planes' characterisations",
        QStringLiteral("SELECT p.id, p.code, p.tilt_deg, p.description, p.active, p.created_at, "
                       "(SELECT c.id FROM plane_characterisations c WHERE c.plane_id = p.id AND "
                       " c.status = 'valid' ORDER BY c.measured_at DESC, c.id DESC LIMIT 1) AS cid "
                       "FROM planes p WHERE p.active = 1"));
    if (!q) {
        return q.error();
    }
    std::vector<PlaneStatus> out;
    while (q->next()) {
        out.push_back(PlaneStatus{read_plane(*q), opt_int(q->value(6)), std::nullopt});
    }
    for (PlaneStatus& s : out) {
        if (s.characterisation_id) {
            auto m =
                run(db, "reading a plane characterisation's date",
                    QStringLiteral("SELECT measured_at FROM plane_characterisations WHERE id = ?"),
                    {var(*s.characterisation_id)});
            if (!m) {
                return m.error();
            }
            if (m->next()) {
                s.measured_at = str(m->value(0));
            }
        }
    }
    std::stable_sort(out.begin(), out.end(), [](const PlaneStatus& a, const PlaneStatus& b) {
        if (a.measured_at.has_value() != b.measured_at.has_value()) {
            return !a.measured_at.has_value();
        }
        return a.measured_at.value_or("") < b.measured_at.value_or("");
    });
    return out;
}

} // namespace triaxcal::store
