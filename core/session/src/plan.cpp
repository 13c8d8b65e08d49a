// Plans: defaults, JSON, and the check that a plan can determine the matrix.
#include <triaxcal/session/plan.hpp>

#include <triaxcal/engine/frames.hpp>
#include <triaxcal/engine/sensitivity.hpp>

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace triaxcal::session {

namespace {

std::string number(double v) {
    QString s = QString::number(v, 'g', 10);
    return s.toStdString();
}

Result<double> get_number(const QJsonObject& o, const char* key, const std::string& where,
                          std::optional<double> fallback = std::nullopt) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined() && fallback) {
        return *fallback;
    }
    if (!v.isDouble() || !std::isfinite(v.toDouble())) {
        return make_error(where + "." + key + ": expected a number");
    }
    return v.toDouble();
}

} // namespace

std::string PlannedPosition::id() const {
    return plane_id + "_r" + number(rotation_deg);
}

double MeasurementRules::record_seconds(double frequency_hz) const {
    return std::max(record_s, min_periods / frequency_hz);
}

std::vector<double> third_octave_frequencies(double from_hz, double to_hz) {
    // ISO 266 preferred numbers of the R10 series.
    static constexpr double r10[] = {1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0};
    std::vector<double> out;
    for (double decade = 1.0; decade <= 1e5; decade *= 10.0) {
        for (double m : r10) {
            const double f = m * decade;
            if (f >= from_hz * (1.0 - 1e-9) && f <= to_hz * (1.0 + 1e-9)) {
                out.push_back(f);
            }
        }
    }
    return out;
}

CalibrationPlan default_calibration_plan() {
    CalibrationPlan plan;
    plan.positions.push_back({"P00", 0.0, 0.0, "x,y,z"});
    for (double tilt : {15.0, 35.0, 55.0, 75.0}) {
        const std::string id = "P" + std::to_string(static_cast<int>(tilt));
        plan.positions.push_back({id, tilt, 0.0, "x,y,z"});
        plan.positions.push_back({id, tilt, 45.0, "x,y,z"});
    }
    plan.positions.push_back({"P90", 90.0, 0.0, "x,y,z"});
    plan.frequencies_hz = third_octave_frequencies(5.0, 3150.0);
    return plan;
}

QJsonObject to_json(const CalibrationPlan& plan) {
    QJsonArray positions;
    for (const PlannedPosition& p : plan.positions) {
        positions.append(QJsonObject{{QStringLiteral("plane"), QString::fromStdString(p.plane_id)},
                                     {QStringLiteral("tilt_deg"), p.tilt_deg},
                                     {QStringLiteral("rotation_deg"), p.rotation_deg},
                                     {QStringLiteral("axes"), QString::fromStdString(p.axes)}});
    }
    QJsonArray frequencies;
    for (double f : plan.frequencies_hz) {
        frequencies.append(f);
    }
    const MeasurementRules& r = plan.rules;
    const QJsonObject rules{
        {QStringLiteral("target_a_ref_rms"), r.target_a_ref_rms},
        {QStringLiteral("level_tolerance"), r.level_tolerance},
        {QStringLiteral("max_level_tries"), r.max_level_tries},
        {QStringLiteral("settle_s"), r.settle_s},
        {QStringLiteral("level_check_s"), r.level_check_s},
        {QStringLiteral("record_s"), r.record_s},
        {QStringLiteral("min_periods"), r.min_periods},
        {QStringLiteral("max_attempts"), r.max_attempts},
        {QStringLiteral("max_thd_percent"), r.limits.max_thd_percent},
        {QStringLiteral("min_snr_db"), r.limits.min_snr_db},
        {QStringLiteral("max_amplitude_variation_percent"), r.limits.max_amplitude_variation_percent},
    };
    return QJsonObject{{QStringLiteral("positions"), positions},
                       {QStringLiteral("frequencies_hz"), frequencies},
                       {QStringLiteral("rules"), rules}};
}

Result<CalibrationPlan> calibration_plan_from_json(const QJsonObject& json, const QString& source) {
    const std::string where = source.toStdString();
    CalibrationPlan plan;
    const QJsonArray positions = json.value(QStringLiteral("positions")).toArray();
    if (positions.isEmpty()) {
        return make_error(where + ".positions: expected a list of {plane, tilt_deg, rotation_deg}");
    }
    for (qsizetype i = 0; i < positions.size(); ++i) {
        const std::string w = where + ".positions[" + std::to_string(i) + "]";
        const QJsonObject o = positions[i].toObject();
        PlannedPosition p;
        p.plane_id = o.value(QStringLiteral("plane")).toString().toStdString();
        if (p.plane_id.empty()) {
            return make_error(w + ".plane: expected the plane's id, e.g. \"P35\"");
        }
        auto tilt = get_number(o, "tilt_deg", w);
        auto rot = get_number(o, "rotation_deg", w);
        if (!tilt) {
            return tilt.error();
        }
        if (!rot) {
            return rot.error();
        }
        p.tilt_deg = *tilt;
        p.rotation_deg = *rot;
        p.axes = o.value(QStringLiteral("axes")).toString(QStringLiteral("x,y,z")).toStdString();
        if (auto axes = engine::parse_axis_permutation(p.axes); !axes) {
            return make_error(w + ".axes: " + axes.error().message);
        }
        plan.positions.push_back(p);
    }
    const QJsonArray frequencies = json.value(QStringLiteral("frequencies_hz")).toArray();
    if (frequencies.isEmpty()) {
        return make_error(where + ".frequencies_hz: expected a list of frequencies in Hz");
    }
    for (qsizetype i = 0; i < frequencies.size(); ++i) {
        const double f = frequencies[i].toDouble(-1.0);
        if (!(f > 0.0) || !std::isfinite(f)) {
            return make_error(where + ".frequencies_hz[" + std::to_string(i) +
                              "]: expected a positive frequency in Hz");
        }
        if (std::find(plan.frequencies_hz.begin(), plan.frequencies_hz.end(), f) !=
            plan.frequencies_hz.end()) {
            return make_error(where + ".frequencies_hz[" + std::to_string(i) + "]: " + number(f) +
                              " Hz is listed twice");
        }
        plan.frequencies_hz.push_back(f);
    }
    const QJsonObject r = json.value(QStringLiteral("rules")).toObject();
    const std::string w = where + ".rules";
    MeasurementRules& rules = plan.rules;
    const MeasurementRules d;
    struct Field {
        const char* key;
        double* target;
        double fallback;
        double min;
    };
    double tries = d.max_level_tries;
    double attempts = d.max_attempts;
    const Field fields[] = {
        {"target_a_ref_rms", &rules.target_a_ref_rms, d.target_a_ref_rms, 1e-6},
        {"level_tolerance", &rules.level_tolerance, d.level_tolerance, 1e-6},
        {"max_level_tries", &tries, tries, 1.0},
        {"settle_s", &rules.settle_s, d.settle_s, 0.0},
        {"level_check_s", &rules.level_check_s, d.level_check_s, 1e-3},
        {"record_s", &rules.record_s, d.record_s, 1e-3},
        {"min_periods", &rules.min_periods, d.min_periods, 1.0},
        {"max_attempts", &attempts, attempts, 1.0},
        {"max_thd_percent", &rules.limits.max_thd_percent, d.limits.max_thd_percent, 0.0},
        {"min_snr_db", &rules.limits.min_snr_db, d.limits.min_snr_db, -1e9},
        {"max_amplitude_variation_percent", &rules.limits.max_amplitude_variation_percent,
         d.limits.max_amplitude_variation_percent, 0.0},
    };
    for (const Field& f : fields) {
        auto v = get_number(r, f.key, w, f.fallback);
        if (!v) {
            return v.error();
        }
        if (*v < f.min) {
            return make_error(w + "." + f.key + ": " + number(*v) + " is below the smallest "
                              "sensible value " + number(f.min));
        }
        *f.target = *v;
    }
    rules.max_level_tries = static_cast<int>(tries);
    rules.max_attempts = static_cast<int>(attempts);
    return plan;
}

Result<bool> check_plan(const CalibrationPlan& plan) {
    if (plan.frequencies_hz.empty()) {
        return make_error("the plan has no frequencies; add at least one");
    }
    std::vector<engine::PositionObservation> obs;
    for (const PlannedPosition& p : plan.positions) {
        auto axes = engine::parse_axis_permutation(p.axes);
        if (!axes) {
            return make_error("plan position " + p.id() + ": " + axes.error().message);
        }
        const engine::Mounting m{p.tilt_deg, p.rotation_deg, *axes};
        const Eigen::Vector3d a = engine::nominal_axis_accelerations(m);
        engine::PositionObservation o;
        o.label = p.plane_id + " ω=" + number(p.rotation_deg) + "°";
        o.A = a.cast<Complex>();
        o.outputs = o.A;
        obs.push_back(o);
    }
    auto c = engine::check_positions(obs);
    if (!c) {
        return make_error("the planned positions cannot determine the sensitivity matrix: " +
                          c.error().message);
    }
    return true;
}

} // namespace triaxcal::session
