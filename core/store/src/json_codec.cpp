// JSON forms of vectors, matrices and quality figures (json_codec.hpp).
#include "json_codec.hpp"

#include "sql.hpp"

#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <limits>

namespace triaxcal::store::detail {

namespace {

Error bad(std::string_view field, std::string_view expected) {
    return make_error(std::string(field) + ": expected " + std::string(expected));
}

} // namespace

QJsonArray matrix_to_json(const Eigen::Matrix3d& m) {
    QJsonArray rows;
    for (int r = 0; r < 3; ++r) {
        rows.append(QJsonArray{m(r, 0), m(r, 1), m(r, 2)});
    }
    return rows;
}

Result<Eigen::Matrix3d> matrix_from_json(const QJsonValue& v, std::string_view field) {
    const QJsonArray rows = v.toArray();
    if (!v.isArray() || rows.size() != 3) {
        return bad(field, "a 3×3 array of numbers");
    }
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) {
        const QJsonArray row = rows[r].toArray();
        if (row.size() != 3) {
            return bad(field, "a 3×3 array of numbers");
        }
        for (int c = 0; c < 3; ++c) {
            if (!row[c].isDouble()) {
                return bad(field, "a 3×3 array of numbers");
            }
            m(r, c) = row[c].toDouble();
        }
    }
    return m;
}

QJsonArray vector_to_json(const Eigen::Vector3d& v) {
    return QJsonArray{v(0), v(1), v(2)};
}

Result<Eigen::Vector3d> vector_from_json(const QJsonValue& v, std::string_view field) {
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble()) {
        return bad(field, "an array of 3 numbers");
    }
    return Eigen::Vector3d(a[0].toDouble(), a[1].toDouble(), a[2].toDouble());
}

QJsonArray complex_vector_to_json(const Vector3c& v) {
    QJsonArray a;
    for (int i = 0; i < 3; ++i) {
        a.append(QJsonArray{v(i).real(), v(i).imag()});
    }
    return a;
}

Result<Vector3c> complex_vector_from_json(const QJsonValue& v, std::string_view field) {
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3) {
        return bad(field, "an array of 3 [re, im] pairs");
    }
    Vector3c out;
    for (int i = 0; i < 3; ++i) {
        const QJsonArray p = a[i].toArray();
        if (p.size() != 2 || !p[0].isDouble() || !p[1].isDouble()) {
            return bad(field, "an array of 3 [re, im] pairs");
        }
        out(i) = Complex(p[0].toDouble(), p[1].toDouble());
    }
    return out;
}

QJsonValue number_or_null(double v) {
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

std::optional<double> number_or_infinity(const QJsonValue& v) {
    if (v.isNull()) {
        return std::numeric_limits<double>::infinity();
    }
    if (v.isDouble()) {
        return v.toDouble();
    }
    return std::nullopt;
}

QJsonObject quality_to_json(const engine::QualityFigures& q) {
    QJsonObject o;
    o.insert(QStringLiteral("residual_rms"), q.residual_rms);
    o.insert(QStringLiteral("thd_percent"), q.thd_percent);
    o.insert(QStringLiteral("snr_db"), number_or_null(q.snr_db)); // a noiseless record: +inf
    o.insert(QStringLiteral("clipped"), q.clipped);
    o.insert(QStringLiteral("clipped_samples"), static_cast<qint64>(q.clipped_samples));
    o.insert(QStringLiteral("amplitude_variation_percent"), q.amplitude_variation_percent);
    o.insert(QStringLiteral("gaps"), static_cast<qint64>(q.gaps));
    return o;
}

Result<engine::QualityFigures> quality_from_json(const QJsonValue& v, std::string_view field) {
    if (!v.isObject()) {
        return bad(field, "an object of quality figures");
    }
    const QJsonObject o = v.toObject();
    engine::QualityFigures q;
    const std::string f(field);
    auto residual = number_member(o, "residual_rms", f + ".residual_rms");
    auto thd = number_member(o, "thd_percent", f + ".thd_percent");
    auto variation =
        number_member(o, "amplitude_variation_percent", f + ".amplitude_variation_percent");
    auto clipped_samples = number_member(o, "clipped_samples", f + ".clipped_samples");
    auto gaps = number_member(o, "gaps", f + ".gaps");
    const auto snr = number_or_infinity(o.value(QStringLiteral("snr_db")));
    for (const auto* r : {&residual, &thd, &variation, &clipped_samples, &gaps}) {
        if (!*r) {
            return r->error();
        }
    }
    if (!snr || !o.value(QStringLiteral("clipped")).isBool()) {
        return bad(f + (snr ? ".clipped" : ".snr_db"), snr ? "true or false" : "a number or null");
    }
    q.residual_rms = *residual;
    q.thd_percent = *thd;
    q.snr_db = *snr;
    q.clipped = o.value(QStringLiteral("clipped")).toBool();
    q.clipped_samples = static_cast<std::size_t>(*clipped_samples);
    q.amplitude_variation_percent = *variation;
    q.gaps = static_cast<std::size_t>(*gaps);
    return q;
}

Result<QJsonValue> parse_json(std::string_view text, std::string_view what) {
    QJsonParseError error{};
    const QByteArray wrapped =
        "[" + QByteArray(text.data(), static_cast<qsizetype>(text.size())) + "]";
    const QJsonDocument doc = QJsonDocument::fromJson(wrapped, &error);
    if (error.error != QJsonParseError::NoError || doc.array().size() != 1) {
        return make_error(std::string(what) + ": not valid JSON" +
                          (error.error != QJsonParseError::NoError
                               ? " (" + error.errorString().toStdString() + " near character " +
                                     std::to_string(std::max(0, error.offset - 1)) + ")"
                               : std::string()));
    }
    return doc.array().at(0);
}

Result<QJsonObject> parse_json_object(std::string_view text, std::string_view what) {
    auto v = parse_json(text, what);
    if (!v) {
        return v.error();
    }
    if (!v->isObject()) {
        return make_error(std::string(what) + ": expected a JSON object");
    }
    return v->toObject();
}

Result<double> number_member(const QJsonObject& o, const char* key, std::string_view field) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isDouble()) {
        return bad(field, "a number");
    }
    return v.toDouble();
}

} // namespace triaxcal::store::detail
