// Reference sensors and their calibrations (reference_sensors.hpp).
#include "sql.hpp"

#include <triaxcal/store/reference_sensors.hpp>

#include <QDate>
#include <QJsonArray>

#include <algorithm>
#include <set>

namespace triaxcal::store {

using namespace detail;

namespace {

const QString sensor_columns = QStringLiteral(
    "SELECT id, manufacturer, model, serial, active, created_at FROM reference_sensors");
const QString calibration_columns = QStringLiteral(
    "SELECT id, sensor_id, certificate_number, calibrated_by, calibrated_on, due_on, status, "
    "withdrawn_reason, created_at FROM reference_calibrations");

ReferenceSensor read_sensor(const QSqlQuery& q) {
    return ReferenceSensor{
        q.value(0).toLongLong(),      str(q.value(1)), str(q.value(2)), str(q.value(3)),
        q.value(4).toLongLong() != 0, str(q.value(5))};
}

Result<bool> validate_sensor(const ReferenceSensor& s, const std::string& what) {
    if (auto ok = require_text(s.model, "model", what); !ok) {
        return ok;
    }
    return require_text(s.serial, "serial", what);
}

Result<std::vector<ReferenceCalibration>> read_calibrations(Database& db, Result<QSqlQuery> q) {
    if (!q) {
        return q.error();
    }
    std::vector<ReferenceCalibration> out;
    while (q->next()) {
        ReferenceCalibration c;
        c.id = q->value(0).toLongLong();
        c.sensor_id = q->value(1).toLongLong();
        c.certificate_number = str(q->value(2));
        c.calibrated_by = str(q->value(3));
        c.calibrated_on = str(q->value(4));
        c.due_on = str(q->value(5));
        c.status = str(q->value(6)) == "withdrawn" ? RecordStatus::withdrawn : RecordStatus::valid;
        c.withdrawn_reason = str(q->value(7));
        c.created_at = str(q->value(8));
        out.push_back(std::move(c));
    }
    for (ReferenceCalibration& c : out) {
        auto p = run(db, "reading the table of reference calibration " + std::to_string(c.id),
                     QStringLiteral("SELECT frequency_hz, sensitivity_v_per_ms2, phase_deg, "
                                    "U_rel_percent, k FROM reference_calibration_points WHERE "
                                    "calibration_id = ? ORDER BY frequency_hz"),
                     {var(c.id)});
        if (!p) {
            return p.error();
        }
        while (p->next()) {
            c.points.push_back({p->value(0).toDouble(), p->value(1).toDouble(),
                                p->value(2).toDouble(), p->value(3).toDouble(),
                                p->value(4).toDouble()});
        }
    }
    return out;
}

QJsonArray points_json(const std::vector<ReferenceCalibrationPoint>& points) {
    QJsonArray a;
    for (const auto& p : points) {
        a.append(QJsonObject{{QStringLiteral("frequency_hz"), p.frequency_hz},
                             {QStringLiteral("sensitivity_v_per_ms2"), p.sensitivity_v_per_ms2},
                             {QStringLiteral("phase_deg"), p.phase_deg},
                             {QStringLiteral("U_rel_percent"), p.U_rel_percent},
                             {QStringLiteral("k"), p.k}});
    }
    return a;
}

} // namespace

Result<std::int64_t> insert_reference_sensor(Database& db, const Actor& actor,
                                             const ReferenceSensor& s) {
    const std::string what = "adding reference sensor " + s.model + " " + s.serial;
    if (auto ok = validate_sensor(s, what); !ok) {
        return ok.error();
    }
    return audited_insert(
        db, actor, what, "reference_sensors",
        QStringLiteral("INSERT INTO reference_sensors (manufacturer, model, "
                       "serial, active, created_at) VALUES (?, ?, ?, ?, ?)"),
        {var(s.manufacturer), var(s.model), var(s.serial), var(s.active), var(db.now())});
}

Result<bool> update_reference_sensor(Database& db, const Actor& actor, const ReferenceSensor& s) {
    const std::string what = "updating reference sensor " + std::to_string(s.id);
    if (auto ok = validate_sensor(s, what); !ok) {
        return ok.error();
    }
    return audited_update(
        db, actor, what, "reference_sensors", "reference sensor", s.id, [&]() -> Result<bool> {
            auto q =
                run(db, what,
                    QStringLiteral("UPDATE reference_sensors SET "
                                   "manufacturer = ?, model = ?, serial = "
                                   "?, active = ? WHERE id = ?"),
                    {var(s.manufacturer), var(s.model), var(s.serial), var(s.active), var(s.id)});
            return q ? Result<bool>(true) : Result<bool>(q.error());
        });
}

Result<ReferenceSensor> get_reference_sensor(Database& db, std::int64_t id) {
    auto q = run(db, "reading reference sensor " + std::to_string(id),
                 sensor_columns + QStringLiteral(" WHERE id = ?"), {var(id)});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return make_error("there is no reference sensor " + std::to_string(id));
    }
    return read_sensor(*q);
}

Result<std::vector<ReferenceSensor>> list_reference_sensors(Database& db) {
    auto q = run(db, "listing reference sensors",
                 sensor_columns + QStringLiteral(" ORDER BY model, serial"));
    if (!q) {
        return q.error();
    }
    std::vector<ReferenceSensor> out;
    while (q->next()) {
        out.push_back(read_sensor(*q));
    }
    return out;
}

Result<std::int64_t> add_reference_calibration(Database& db, const Actor& actor,
                                               const ReferenceCalibration& c) {
    const std::string what = "adding a calibration of reference sensor " +
                             std::to_string(c.sensor_id) + " (" + c.calibrated_on + ")";
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    if (!is_iso_date(c.calibrated_on) || !is_iso_date(c.due_on)) {
        return make_error(what + ": calibrated_on and due_on must be dates YYYY-MM-DD (got '" +
                          c.calibrated_on + "', '" + c.due_on + "')");
    }
    if (c.due_on < c.calibrated_on) {
        return make_error(what + ": due_on " + c.due_on + " is before calibrated_on");
    }
    if (c.points.empty()) {
        return make_error(what + ": the sensitivity table has no rows");
    }
    std::set<double> frequencies;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
        const auto& p = c.points[i];
        const std::string row = what + ": row " + std::to_string(i + 1);
        for (auto r : {require_positive(p.frequency_hz, "frequency_hz", row),
                       require_positive(p.sensitivity_v_per_ms2, "sensitivity_v_per_ms2", row),
                       require_finite(p.phase_deg, "phase_deg", row),
                       require_finite(p.U_rel_percent, "U_rel_percent", row),
                       require_positive(p.k, "k", row)}) {
            if (!r) {
                return r.error();
            }
        }
        if (p.U_rel_percent < 0.0) {
            return make_error(row + ": U_rel_percent is negative");
        }
        if (!frequencies.insert(p.frequency_hz).second) {
            return make_error(row + ": frequency " + format_double(p.frequency_hz) +
                              " Hz appears twice");
        }
    }
    return db.transaction([&]() -> Result<std::int64_t> {
        auto id = run_insert(db, what,
                             QStringLiteral("INSERT INTO reference_calibrations (sensor_id, "
                                            "certificate_number, calibrated_by, calibrated_on, "
                                            "due_on, created_at) VALUES (?, ?, ?, ?, ?, ?)"),
                             {var(c.sensor_id), var(c.certificate_number), var(c.calibrated_by),
                              var(c.calibrated_on), var(c.due_on), var(db.now())});
        if (!id) {
            return id.error();
        }
        for (const auto& p : c.points) {
            auto q = run(db, what,
                         QStringLiteral("INSERT INTO reference_calibration_points (calibration_id, "
                                        "frequency_hz, sensitivity_v_per_ms2, phase_deg, "
                                        "U_rel_percent, k) VALUES (?, ?, ?, ?, ?, ?)"),
                         {var(*id), var(p.frequency_hz), var(p.sensitivity_v_per_ms2),
                          var(p.phase_deg), var(p.U_rel_percent), var(p.k)});
            if (!q) {
                return q.error();
            }
        }
        QJsonObject extra;
        extra.insert(QStringLiteral("points"), points_json(c.points));
        if (auto a =
                audit_row(db, actor, "insert", "reference_calibrations", *id, std::nullopt, extra);
            !a) {
            return a.error();
        }
        return *id;
    });
}

Result<bool> withdraw_reference_calibration(Database& db, const Actor& actor,
                                            std::int64_t calibration_id) {
    const std::string what = "withdrawing reference calibration " + std::to_string(calibration_id);
    return audited_update(db, actor, what, "reference_calibrations", "reference calibration",
                          calibration_id, [&]() -> Result<bool> {
                              auto q = run(db, what,
                                           QStringLiteral("UPDATE reference_calibrations SET "
                                                          "status = 'withdrawn', "
                                                          "withdrawn_reason = ? WHERE id = ?"),
                                           {var(actor.reason), var(calibration_id)});
                              return q ? Result<bool>(true) : Result<bool>(q.error());
                          });
}

Result<ReferenceCalibration> get_reference_calibration(Database& db, std::int64_t id) {
    auto all = read_calibrations(db, run(db, "reading reference calibration " + std::to_string(id),
                                         calibration_columns + QStringLiteral(" WHERE id = ?"),
                                         {var(id)}));
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return make_error("there is no reference calibration " + std::to_string(id));
    }
    return all->front();
}

Result<std::vector<ReferenceCalibration>> list_reference_calibrations(Database& db,
                                                                      std::int64_t sensor_id) {
    return read_calibrations(
        db, run(db, "listing the calibrations of reference sensor " + std::to_string(sensor_id),
                calibration_columns +
                    QStringLiteral(" WHERE sensor_id = ? ORDER BY calibrated_on DESC, id DESC"),
                {var(sensor_id)}));
}

Result<std::optional<ReferenceCalibration>> current_reference_calibration(Database& db,
                                                                          std::int64_t sensor_id) {
    auto all = read_calibrations(
        db,
        run(db, "reading the current calibration of reference sensor " + std::to_string(sensor_id),
            calibration_columns + QStringLiteral(" WHERE sensor_id = ? AND status = 'valid' "
                                                 "ORDER BY calibrated_on DESC, id DESC LIMIT 1"),
            {var(sensor_id)}));
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return std::optional<ReferenceCalibration>{};
    }
    return std::optional<ReferenceCalibration>{all->front()};
}

Result<std::vector<ReferenceDue>> list_reference_sensors_due(Database& db, const std::string& today,
                                                             int within_days) {
    const QDate day = QDate::fromString(qs(today), Qt::ISODate);
    if (!day.isValid()) {
        return make_error("listing reference sensors due: '" + today +
                          "' is not a date YYYY-MM-DD");
    }
    auto sensors = list_reference_sensors(db);
    if (!sensors) {
        return sensors.error();
    }
    std::vector<ReferenceDue> out;
    for (const ReferenceSensor& s : *sensors) {
        if (!s.active) {
            continue;
        }
        auto current = current_reference_calibration(db, s.id);
        if (!current) {
            return current.error();
        }
        ReferenceDue due{s, std::nullopt, std::nullopt, std::nullopt};
        if (*current) {
            const QDate due_on = QDate::fromString(qs((*current)->due_on), Qt::ISODate);
            const int left = static_cast<int>(day.daysTo(due_on));
            if (left > within_days) {
                continue;
            }
            due.calibration_id = (*current)->id;
            due.due_on = (*current)->due_on;
            due.days_left = left;
        }
        out.push_back(std::move(due));
    }
    std::stable_sort(out.begin(), out.end(), [](const ReferenceDue& a, const ReferenceDue& b) {
        if (a.days_left.has_value() != b.days_left.has_value()) {
            return !a.days_left.has_value();
        }
        return a.days_left.value_or(0) < b.days_left.value_or(0);
    });
    return out;
}

} // namespace triaxcal::store
