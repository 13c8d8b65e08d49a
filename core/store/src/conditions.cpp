// Environmental conditions of sessions (conditions.hpp).
#include "sql.hpp"

#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/sessions.hpp>

#include <algorithm>
#include <cmath>

namespace triaxcal::store {

using namespace detail;

namespace {

const QString columns = QStringLiteral(
    "SELECT id, session_id, stage, temperature_c, relative_humidity_percent, pressure_hpa, "
    "notes, recorded_by, recorded_at FROM session_conditions");

std::string number(double v) {
    return QString::number(v, 'g', 6).toStdString();
}

Result<bool> require_range(std::optional<double> value, double low, double high,
                           std::string_view field, std::string_view unit, std::string_view what) {
    if (value && !(std::isfinite(*value) && *value >= low && *value <= high)) {
        return make_error(std::string(what) + ": " + std::string(field) + " must be between " +
                          number(low) + " and " + number(high) + " " +
                          std::string(unit) + ", not " + number(*value));
    }
    return true;
}

void widen(std::optional<double>& low, std::optional<double>& high, std::optional<double> v) {
    if (v) {
        low = low ? std::min(*low, *v) : *v;
        high = high ? std::max(*high, *v) : *v;
    }
}

} // namespace

std::string_view to_string(ConditionsStage stage) {
    switch (stage) {
    case ConditionsStage::start:
        return "start";
    case ConditionsStage::during:
        return "during";
    case ConditionsStage::end:
        return "end";
    }
    return "start";
}

Result<ConditionsStage> parse_conditions_stage(std::string_view text) {
    for (auto s : {ConditionsStage::start, ConditionsStage::during, ConditionsStage::end}) {
        if (text == to_string(s)) {
            return s;
        }
    }
    return make_error("unknown stage of environmental conditions '" + std::string(text) +
                      "': expected start, during or end");
}

Result<std::int64_t> record_conditions(Database& db, const Actor& actor,
                                       const ConditionsReading& r) {
    const std::string what =
        "recording the environmental conditions of session " + std::to_string(r.session_id);
    if (auto session = get_session(db, r.session_id); !session) {
        return make_error(what + ": " + session.error().message);
    }
    for (auto ok : {require_range(r.temperature_c, -40, 80, "temperature", "°C", what),
                    require_range(r.relative_humidity_percent, 0, 100, "relative humidity", "%",
                                  what),
                    require_range(r.pressure_hpa, 500, 1200, "air pressure", "hPa", what)}) {
        if (!ok) {
            return ok.error();
        }
    }
    return audited_insert(
        db, actor, what, "session_conditions",
        QStringLiteral("INSERT INTO session_conditions (session_id, stage, temperature_c, "
                       "relative_humidity_percent, pressure_hpa, notes, recorded_by, "
                       "recorded_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"),
        {var(r.session_id), var(to_string(r.stage)), var(r.temperature_c),
         var(r.relative_humidity_percent), var(r.pressure_hpa), var(r.notes),
         var(actor.user_id), var(db.now())});
}

Result<std::vector<ConditionsReading>> list_conditions(Database& db, std::int64_t session_id) {
    const std::string what =
        "reading the environmental conditions of session " + std::to_string(session_id);
    auto q = run(db, what, columns + QStringLiteral(" WHERE session_id = ? ORDER BY id"),
                 {var(session_id)});
    if (!q) {
        return q.error();
    }
    std::vector<ConditionsReading> out;
    while (q->next()) {
        auto stage = parse_conditions_stage(str(q->value(2)));
        if (!stage) {
            return make_error(what + ": " + stage.error().message);
        }
        ConditionsReading r;
        r.id = q->value(0).toLongLong();
        r.session_id = q->value(1).toLongLong();
        r.stage = *stage;
        r.temperature_c = q->value(3).toDouble();
        r.relative_humidity_percent = opt_double(q->value(4));
        r.pressure_hpa = opt_double(q->value(5));
        r.notes = str(q->value(6));
        r.recorded_by = opt_int(q->value(7));
        r.recorded_at = str(q->value(8));
        out.push_back(std::move(r));
    }
    return out;
}

std::optional<ConditionsRange> conditions_range(const std::vector<ConditionsReading>& readings) {
    if (readings.empty()) {
        return std::nullopt;
    }
    ConditionsRange range;
    range.readings = static_cast<int>(readings.size());
    range.temperature_min_c = range.temperature_max_c = readings.front().temperature_c;
    for (const auto& r : readings) {
        range.temperature_min_c = std::min(range.temperature_min_c, r.temperature_c);
        range.temperature_max_c = std::max(range.temperature_max_c, r.temperature_c);
        widen(range.humidity_min_percent, range.humidity_max_percent,
              r.relative_humidity_percent);
        widen(range.pressure_min_hpa, range.pressure_max_hpa, r.pressure_hpa);
    }
    return range;
}

} // namespace triaxcal::store
