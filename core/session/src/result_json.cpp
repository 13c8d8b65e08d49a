// The result file (result_json.hpp, FORMATS.md §6).
#include <triaxcal/session/result_json.hpp>

#include "json_numbers.hpp"

#include <triaxcal/engine/sensitivity.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>

#include <cmath>
#include <limits>

namespace triaxcal::session {

using detail::matrix_json;
using detail::number;
using detail::number_or_null;
using detail::qstr;
using detail::vector_json;

namespace {

QJsonValue parse_stored(const std::string& text) {
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text));
    return doc.isArray() ? QJsonValue(doc.array()) : QJsonValue(doc.object());
}

QJsonObject quality_json(const engine::QualityFigures& q) {
    return QJsonObject{{"residual_rms", number_or_null(q.residual_rms)},
                       {"thd_percent", number_or_null(q.thd_percent)},
                       {"snr_db", number_or_null(q.snr_db)},
                       {"clipped", q.clipped},
                       {"clipped_samples", static_cast<qint64>(q.clipped_samples)},
                       {"amplitude_variation_percent", number_or_null(q.amplitude_variation_percent)},
                       {"gaps", static_cast<qint64>(q.gaps)}};
}

QJsonObject frequency_json(const FrequencyEvaluation& fe) {
    const store::FrequencyResult& r = fe.stored;
    const QJsonObject detail = parse_stored(r.detail_json).toObject();
    const QJsonObject transverse = detail.value("transverse").toObject();
    QJsonObject ratio = transverse.value("ratio_percent").toObject();
    QJsonObject max = transverse.value("max_percent").toObject();
    if (ratio.isEmpty() || max.isEmpty()) { // results saved without the figures: from S
        const engine::TransverseFigures t = engine::transverse_figures(r.S);
        for (int k = 0; k < 3; ++k) {
            const auto& pair = t.ratio_percent[static_cast<std::size_t>(k)];
            ratio.insert(detail::axis_name(k),
                         QJsonArray{number_or_null(pair[0]), number_or_null(pair[1])});
            max.insert(detail::axis_name(k), number_or_null(t.max_percent[static_cast<std::size_t>(k)]));
        }
    }
    const QJsonObject mc_detail = detail.value("mc").toObject();
    QJsonObject mc{{"u_S", r.mc_u_S ? QJsonValue(matrix_json(*r.mc_u_S)) : QJsonValue()},
                   {"trials", static_cast<qint64>(r.mc_trials)},
                   {"gum_validated", r.gum_validated},
                   {"run", r.mc_u_S.has_value()}};
    if (mc_detail.contains("seed")) {
        mc.insert("seed", mc_detail.value("seed"));
    }
    QJsonArray budget;
    for (const QJsonValue& line : parse_stored(r.budget_json).toArray()) {
        budget.append(line);
    }
    QJsonObject out{{"frequency_hz", r.frequency_hz},
                    {"S", matrix_json(r.S)},
                    {"u_S", matrix_json(r.u_S)},
                    {"U_S", matrix_json(r.U_S)},
                    {"k", number_or_null(r.k)},
                    {"coverage_probability", r.coverage_probability},
                    {"transverse_percent", ratio},
                    {"max_transverse_percent", max},
                    {"mc", mc},
                    {"positions_used", r.positions_used},
                    {"condition_number", number_or_null(r.condition_number)},
                    {"budget", budget}};
    for (const char* key : {"k_S", "nu_eff", "gum_not_validated", "reference"}) {
        if (detail.contains(QLatin1String(key))) {
            out.insert(QLatin1String(key), detail.value(QLatin1String(key)));
        }
    }
    return out;
}

QJsonObject position_json(const EvaluatedPoint& ep) {
    const store::Point& p = ep.point;
    const engine::PositionMeasurement& m = p.measurement;
    Eigen::Vector3d outputs;
    int main_axis = 0;
    for (int k = 0; k < 3; ++k) {
        outputs(k) = std::abs(m.outputs_rms(k));
        if (outputs(k) > outputs(main_axis)) {
            main_axis = k;
        }
    }
    const engine::QualityFigures& main = p.quality.mems[static_cast<std::size_t>(main_axis)];
    bool clipped = p.quality.reference.clipped;
    std::size_t gaps = 0;
    QJsonArray mems;
    for (const engine::QualityFigures& q : p.quality.mems) {
        clipped = clipped || q.clipped;
        gaps = std::max(gaps, q.gaps);
        mems.append(quality_json(q));
    }
    QJsonObject quality{{"thd_percent", number_or_null(main.thd_percent)},
                        {"snr_db", number_or_null(main.snr_db)},
                        {"clipped", clipped},
                        {"gaps", static_cast<qint64>(gaps)},
                        {"reference", quality_json(p.quality.reference)},
                        {"mems", mems}};
    QJsonObject out{{"plane", qstr(ep.plane_code)},
                    {"tilt_deg", ep.tilt_deg},
                    {"rotation_deg", m.rotation_deg},
                    {"frequency_hz", p.frequency_hz},
                    {"a_ref_rms", number_or_null(m.a_ref_rms)},
                    {"outputs_rms", vector_json(outputs)},
                    {"odr_hz_measured",
                     p.odr_hz_measured ? number_or_null(*p.odr_hz_measured) : QJsonValue()},
                    {"quality", quality},
                    {"attempt", p.attempt},
                    {"point_id", static_cast<qint64>(p.id)},
                    {"used", ep.used}};
    if (ep.A_relative) {
        out.insert("A", detail::complex_vector_json(*ep.A_relative));
    }
    if (ep.apparent_sensitivity) {
        out.insert("apparent_sensitivity", vector_json(*ep.apparent_sensitivity));
    }
    if (!ep.name.empty()) {
        out.insert("name", qstr(ep.name));
    }
    return out;
}

} // namespace

QJsonObject result_to_json(const SessionEvaluation& evaluation) {
    QJsonArray frequencies;
    for (const FrequencyEvaluation& fe : evaluation.frequencies) {
        frequencies.append(frequency_json(fe));
    }
    QJsonArray not_evaluated;
    for (const NotEvaluated& ne : evaluation.not_evaluated) {
        not_evaluated.append(QJsonObject{{"frequency_hz", ne.frequency_hz},
                                         {"accepted_positions", ne.accepted_positions},
                                         {"reason", qstr(ne.reason)}});
    }
    QJsonArray positions;
    for (const EvaluatedPoint& ep : evaluation.points) {
        positions.append(position_json(ep));
    }
    QJsonArray rejected;
    for (const store::Point& p : evaluation.rejected) {
        QJsonObject o{{"plane", qstr(p.measurement.plane_id)},
                      {"rotation_deg", p.measurement.rotation_deg},
                      {"frequency_hz", p.frequency_hz},
                      {"reason", qstr(p.reject_reason)},
                      {"attempt", p.attempt},
                      {"point_id", static_cast<qint64>(p.id)}};
        for (const store::Position& pos : evaluation.positions) {
            if (pos.id == p.position_id) {
                o.insert("tilt_deg", pos.tilt_deg);
            }
        }
        rejected.append(o);
    }
    QJsonObject session{{"uuid", qstr(evaluation.session.uuid)},
                        {"seed", QString::number(evaluation.session.seed)}};
    if (evaluation.revision) {
        session.insert("revision", *evaluation.revision);
    }
    return QJsonObject{{"format", QLatin1String(result_format.data(), result_format.size())},
                       {"unit", QLatin1String(result_unit.data(), result_unit.size())},
                       {"model", qstr(std::string(engine::to_string(evaluation.session.model)))},
                       {"session", session},
                       {"frequencies", frequencies},
                       {"not_evaluated", not_evaluated},
                       {"positions", positions},
                       {"rejected", rejected}};
}

Result<bool> write_result_file(const QString& path, const QJsonObject& result) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        return make_error(path.toStdString() + ": cannot write the result: " +
                          file.errorString().toStdString());
    }
    const QByteArray bytes = QJsonDocument(result).toJson(QJsonDocument::Indented);
    if (file.write(bytes) != bytes.size() || !file.commit()) {
        return make_error(path.toStdString() + ": cannot write the result: " +
                          file.errorString().toStdString());
    }
    return true;
}

// ------------------------------------------------------------------------------ reading back

namespace {

std::string type_name(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return "a boolean";
    case QJsonValue::Double: return "a number";
    case QJsonValue::String: return "a string";
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "nothing (the field is missing)";
}

/// Reads fields and keeps the first error (its path), so that the readers below stay flat.
class Fields {
public:
    explicit Fields(std::string source) : source_(std::move(source)) {}

    bool failed() const { return error_.has_value(); }
    Error error() const { return make_error(*error_); }

    void fail(const std::string& path, const std::string& expected, const QJsonValue& got) {
        if (!error_) {
            error_ = source_ + ": " + path + ": expected " + expected + ", got " + type_name(got);
        }
    }
    void fail_text(const std::string& path, const std::string& text) {
        if (!error_) {
            error_ = source_ + ": " + path + ": " + text;
        }
    }

    double number(const QJsonValue& v, const std::string& path) {
        if (!v.isDouble()) {
            fail(path, "a number", v);
            return 0.0;
        }
        return v.toDouble();
    }
    /// A number, or null (infinite or not available).
    std::optional<double> number_or_null(const QJsonValue& v, const std::string& path) {
        if (v.isNull()) {
            return std::nullopt;
        }
        return number(v, path);
    }
    bool boolean(const QJsonValue& v, const std::string& path) {
        if (!v.isBool()) {
            fail(path, "true or false", v);
        }
        return v.toBool();
    }
    std::string string(const QJsonValue& v, const std::string& path) {
        if (!v.isString()) {
            fail(path, "a string", v);
        }
        return v.toString().toStdString();
    }
    std::int64_t integer(const QJsonValue& v, const std::string& path) {
        const double d = number(v, path);
        if (!failed() && (d != std::floor(d) || d < 0)) {
            fail_text(path, "expected a whole number ≥ 0, got " + detail::number(d));
        }
        return static_cast<std::int64_t>(d);
    }
    QJsonArray array(const QJsonValue& v, const std::string& path, qsizetype size = -1) {
        if (!v.isArray()) {
            fail(path, size < 0 ? "an array" : "an array of " + std::to_string(size), v);
            return {};
        }
        QJsonArray a = v.toArray();
        if (size >= 0 && a.size() != size) {
            fail_text(path, "expected an array of " + std::to_string(size) + ", got " +
                                std::to_string(a.size()) + " elements");
            return {};
        }
        return a;
    }
    QJsonObject object(const QJsonValue& v, const std::string& path) {
        if (!v.isObject()) {
            fail(path, "an object", v);
        }
        return v.toObject();
    }
    Eigen::Matrix3d matrix(const QJsonValue& v, const std::string& path) {
        Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
        const QJsonArray rows = array(v, path, 3);
        for (qsizetype r = 0; r < rows.size() && !failed(); ++r) {
            const std::string rp = path + "[" + std::to_string(r) + "]";
            const QJsonArray row = array(rows[r], rp, 3);
            for (qsizetype c = 0; c < row.size(); ++c) {
                m(r, c) = number(row[c], rp + "[" + std::to_string(c) + "]");
            }
        }
        return m;
    }
    Eigen::Vector3d vector(const QJsonValue& v, const std::string& path) {
        Eigen::Vector3d out = Eigen::Vector3d::Zero();
        const QJsonArray a = array(v, path, 3);
        for (qsizetype k = 0; k < a.size(); ++k) {
            out(k) = number(a[k], path + "[" + std::to_string(k) + "]");
        }
        return out;
    }
    /// [[re, im] × 3]; apparent sensitivities and A may hold null (NaN) where an axis has no
    /// excitation, read back as NaN.
    Vector3c complex_vector(const QJsonValue& v, const std::string& path) {
        Vector3c out = Vector3c::Zero();
        const QJsonArray a = array(v, path, 3);
        for (qsizetype k = 0; k < a.size(); ++k) {
            const std::string kp = path + "[" + std::to_string(k) + "]";
            const QJsonArray pair = array(a[k], kp, 2);
            if (pair.size() == 2) {
                out(k) = Complex(number(pair[0], kp + "[0]"), number(pair[1], kp + "[1]"));
            }
        }
        return out;
    }
    Eigen::Vector3d vector_or_nan(const QJsonValue& v, const std::string& path) {
        Eigen::Vector3d out = Eigen::Vector3d::Zero();
        const QJsonArray a = array(v, path, 3);
        for (qsizetype k = 0; k < a.size(); ++k) {
            out(k) = number_or_null(a[k], path + "[" + std::to_string(k) + "]")
                         .value_or(std::numeric_limits<double>::quiet_NaN());
        }
        return out;
    }

private:
    std::string source_;
    std::optional<std::string> error_;
};

std::string at(const std::string& array, qsizetype i) {
    return array + "[" + std::to_string(i) + "]";
}

ResultFrequency read_frequency(Fields& in, const QJsonObject& o, const std::string& p) {
    ResultFrequency f;
    f.frequency_hz = in.number(o.value("frequency_hz"), p + ".frequency_hz");
    f.S = in.matrix(o.value("S"), p + ".S");
    f.u_S = in.matrix(o.value("u_S"), p + ".u_S");
    f.U_S = in.matrix(o.value("U_S"), p + ".U_S");
    f.k = in.number(o.value("k"), p + ".k");
    f.coverage_probability = in.number(o.value("coverage_probability"), p + ".coverage_probability");
    const QJsonObject tp = in.object(o.value("transverse_percent"), p + ".transverse_percent");
    const QJsonObject mp = in.object(o.value("max_transverse_percent"), p + ".max_transverse_percent");
    for (int k = 0; k < 3 && !in.failed(); ++k) {
        const QString axis = detail::axis_name(k);
        const std::string tpk = p + ".transverse_percent." + axis.toStdString();
        const QJsonArray pair = in.array(tp.value(axis), tpk, 2);
        for (qsizetype j = 0; j < pair.size(); ++j) {
            f.transverse_percent[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] =
                in.number(pair[j], at(tpk, j));
        }
        f.max_transverse_percent[static_cast<std::size_t>(k)] =
            in.number(mp.value(axis), p + ".max_transverse_percent." + axis.toStdString());
    }
    const QJsonObject mc = in.object(o.value("mc"), p + ".mc");
    f.mc_trials = in.integer(mc.value("trials"), p + ".mc.trials");
    f.gum_validated = in.boolean(mc.value("gum_validated"), p + ".mc.gum_validated");
    if (!mc.value("u_S").isNull() || f.mc_trials > 0) {
        f.mc_u_S = in.matrix(mc.value("u_S"), p + ".mc.u_S");
    }
    f.positions_used = static_cast<int>(in.integer(o.value("positions_used"), p + ".positions_used"));
    f.condition_number = in.number(o.value("condition_number"), p + ".condition_number");
    const QJsonArray budget = in.array(o.value("budget"), p + ".budget");
    for (qsizetype i = 0; i < budget.size() && !in.failed(); ++i) {
        const std::string bp = at(p + ".budget", i);
        const QJsonObject b = in.object(budget[i], bp);
        ResultBudgetLine line;
        line.quantity = in.string(b.value("quantity"), bp + ".quantity");
        line.input = in.string(b.value("input"), bp + ".input");
        line.u = in.number(b.value("u"), bp + ".u");
        line.c = in.number(b.value("c"), bp + ".c");
        line.contribution = in.number(b.value("contribution"), bp + ".contribution");
        f.budget.push_back(std::move(line));
    }
    if (o.contains("k_S")) {
        f.k_S = in.matrix(o.value("k_S"), p + ".k_S");
    }
    if (o.contains("gum_not_validated")) {
        const QJsonArray names = in.array(o.value("gum_not_validated"), p + ".gum_not_validated");
        for (qsizetype i = 0; i < names.size(); ++i) {
            f.gum_not_validated.push_back(in.string(names[i], at(p + ".gum_not_validated", i)));
        }
    }
    if (!in.failed() && !(f.frequency_hz > 0.0)) {
        in.fail_text(p + ".frequency_hz", "expected a frequency > 0, got " + number(f.frequency_hz));
    }
    if (!in.failed() && !(f.coverage_probability > 0.0 && f.coverage_probability < 1.0)) {
        in.fail_text(p + ".coverage_probability",
                     "expected a probability between 0 and 1, got " + number(f.coverage_probability));
    }
    return f;
}

ResultPosition read_position(Fields& in, const QJsonObject& o, const std::string& p) {
    ResultPosition r;
    r.plane = in.string(o.value("plane"), p + ".plane");
    r.tilt_deg = in.number(o.value("tilt_deg"), p + ".tilt_deg");
    r.rotation_deg = in.number(o.value("rotation_deg"), p + ".rotation_deg");
    r.frequency_hz = in.number(o.value("frequency_hz"), p + ".frequency_hz");
    r.a_ref_rms = in.number(o.value("a_ref_rms"), p + ".a_ref_rms");
    if (o.contains("used")) {
        r.used = in.boolean(o.value("used"), p + ".used");
    }
    if (r.used || o.contains("A")) {
        r.A = in.complex_vector(o.value("A"), p + ".A");
    }
    r.outputs_rms = in.vector(o.value("outputs_rms"), p + ".outputs_rms");
    if (r.used || o.contains("apparent_sensitivity")) {
        r.apparent_sensitivity = in.vector_or_nan(o.value("apparent_sensitivity"),
                                                  p + ".apparent_sensitivity");
    }
    if (!o.contains("odr_hz_measured")) {
        in.fail(p + ".odr_hz_measured", "a number or null", QJsonValue(QJsonValue::Undefined));
    }
    r.odr_hz_measured = in.number_or_null(o.value("odr_hz_measured"), p + ".odr_hz_measured");
    const QJsonObject q = in.object(o.value("quality"), p + ".quality");
    r.quality.thd_percent = in.number(q.value("thd_percent"), p + ".quality.thd_percent");
    r.quality.snr_db = in.number(q.value("snr_db"), p + ".quality.snr_db");
    r.quality.clipped = in.boolean(q.value("clipped"), p + ".quality.clipped");
    r.quality.gaps = in.integer(q.value("gaps"), p + ".quality.gaps");
    return r;
}

} // namespace

Result<ResultDocument> result_from_json(const QJsonObject& json, const QString& source) {
    Fields in(source.toStdString());
    ResultDocument doc;
    const std::string format = in.string(json.value("format"), "format");
    if (!in.failed() && format != result_format) {
        in.fail_text("format", "expected \"" + std::string(result_format) + "\", got \"" +
                                   format + "\"");
    }
    doc.unit = in.string(json.value("unit"), "unit");
    if (!in.failed() && doc.unit != result_unit) {
        in.fail_text("unit", "expected \"" + std::string(result_unit) + "\", got \"" + doc.unit + "\"");
    }
    const std::string model = in.string(json.value("model"), "model");
    if (!in.failed()) {
        auto parsed = engine::parse_correction_model(model);
        if (!parsed) {
            in.fail_text("model", parsed.error().message);
        } else {
            doc.model = *parsed;
        }
    }
    const QJsonArray frequencies = in.array(json.value("frequencies"), "frequencies");
    for (qsizetype i = 0; i < frequencies.size() && !in.failed(); ++i) {
        const std::string p = at("frequencies", i);
        doc.frequencies.push_back(read_frequency(in, in.object(frequencies[i], p), p));
    }
    const QJsonArray positions = in.array(json.value("positions"), "positions");
    for (qsizetype i = 0; i < positions.size() && !in.failed(); ++i) {
        const std::string p = at("positions", i);
        doc.positions.push_back(read_position(in, in.object(positions[i], p), p));
    }
    const QJsonArray rejected = in.array(json.value("rejected"), "rejected");
    for (qsizetype i = 0; i < rejected.size() && !in.failed(); ++i) {
        const std::string p = at("rejected", i);
        const QJsonObject o = in.object(rejected[i], p);
        ResultRejected r;
        r.plane = in.string(o.value("plane"), p + ".plane");
        r.rotation_deg = in.number(o.value("rotation_deg"), p + ".rotation_deg");
        r.frequency_hz = in.number(o.value("frequency_hz"), p + ".frequency_hz");
        r.reason = in.string(o.value("reason"), p + ".reason");
        doc.rejected.push_back(std::move(r));
    }
    if (in.failed()) {
        return in.error();
    }
    return doc;
}

Result<ResultDocument> read_result_file(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return make_error(path.toStdString() + ": cannot read the result: " +
                          file.errorString().toStdString());
    }
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    if (error.error != QJsonParseError::NoError) {
        return make_error(path.toStdString() + ": not valid JSON at byte " +
                          std::to_string(error.offset) + ": " + error.errorString().toStdString());
    }
    if (!doc.isObject()) {
        return make_error(path.toStdString() + ": expected a JSON object (a triaxcal-result/1)");
    }
    return result_from_json(doc.object(), path);
}

} // namespace triaxcal::session
