// One point from its records to a stored point (point_record.hpp).
#include <triaxcal/session/point_record.hpp>

#include <triaxcal/store/raw_records.hpp>

#include <QJsonDocument>
#include <QJsonObject>
#include <QtEndian>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace triaxcal::session {

namespace {

std::string json_text(const QJsonObject& o) {
    return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}

QByteArray encode_float64le(const std::vector<double>& v) {
    QByteArray bytes(static_cast<qsizetype>(v.size() * sizeof(double)), Qt::Uninitialized);
    auto* out = reinterpret_cast<uchar*>(bytes.data());
    for (std::size_t i = 0; i < v.size(); ++i) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v[i], sizeof bits);
        qToLittleEndian(bits, out + i * sizeof bits);
    }
    return bytes;
}

Result<std::vector<double>> decode_float64le(const QByteArray& bytes, const std::string& what) {
    if (bytes.size() % static_cast<qsizetype>(sizeof(double)) != 0) {
        return make_error(what + ": " + std::to_string(bytes.size()) +
                          " bytes is not a whole number of float64 samples");
    }
    std::vector<double> v(static_cast<std::size_t>(bytes.size()) / sizeof(double));
    const auto* in = reinterpret_cast<const uchar*>(bytes.constData());
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::uint64_t bits = qFromLittleEndian<std::uint64_t>(in + i * sizeof bits);
        std::memcpy(&v[i], &bits, sizeof bits);
    }
    return v;
}

Result<bool> check_signals(const PointSignals& s) {
    if (!(s.sample_rate_hz > 0.0) || !std::isfinite(s.sample_rate_hz)) {
        return make_error("point records: the reference channel's sample rate must be > 0");
    }
    if (!(s.odr_nominal_hz > 0.0) || !(s.lsb_per_g > 0.0) || !(s.range_g > 0.0)) {
        return make_error("point records: the MEMS record needs its nominal ODR, LSB per g and "
                          "range (all > 0)");
    }
    if (s.mems_samples.size() % 3 != 0) {
        return make_error("point records: the MEMS samples are not whole x, y, z triples");
    }
    if (!std::all_of(s.reference_volts.begin(), s.reference_volts.end(),
                     [](double v) { return std::isfinite(v); })) {
        return make_error("point records: the reference channel holds a value that is not a "
                          "finite number");
    }
    return true;
}

QJsonObject reference_meta(const PointSignals& s) {
    QJsonObject o{{"sample_rate_hz", s.sample_rate_hz}, {"overload", s.reference_overload}};
    if (s.reference_range_v) {
        o.insert(QStringLiteral("range_v"), *s.reference_range_v);
    }
    return o;
}

QJsonObject mems_meta(const PointSignals& s) {
    QJsonObject o{{"odr_hz", s.odr_nominal_hz},
                  {"lsb_per_g", s.lsb_per_g},
                  {"range_g", s.range_g},
                  {"missing_samples", static_cast<double>(s.missing_samples)},
                  {"gaps", static_cast<double>(s.gaps)}};
    if (s.mems_fault) {
        o.insert(QStringLiteral("fault"), QString::fromStdString(*s.mems_fault));
    }
    return o;
}

} // namespace

Result<AnalysedPoint> analyse_point(const PointSignals& recs,
                                    const ReferenceAtFrequency& reference, double frequency_hz,
                                    const engine::PositionSpec& position,
                                    const engine::QualityLimits& limits) {
    if (auto ok = check_signals(recs); !ok) {
        return ok.error();
    }
    if (!(reference.sensitivity_v_per_ms2 > 0.0)) {
        return make_error("point records: the reference sensitivity at " +
                          std::to_string(frequency_hz) + " Hz must be > 0 (its certificate table)");
    }
    AnalysedPoint out;
    auto mems_bytes = rig::encode_mems_raw(recs.mems_samples, recs.mems_format);
    if (!mems_bytes) {
        return make_error("point records: MEMS record: " + mems_bytes.error().message);
    }
    out.mems_bytes = std::move(*mems_bytes);
    out.mems_format = recs.mems_format;
    out.mems_meta_json = json_text(mems_meta(recs));
    out.reference_bytes = encode_float64le(recs.reference_volts);
    out.reference_meta_json = json_text(reference_meta(recs));

    const std::size_t n = recs.mems_samples.size() / 3;
    std::vector<double> x(n), y(n), z(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = recs.mems_samples[3 * i];
        y[i] = recs.mems_samples[3 * i + 1];
        z[i] = recs.mems_samples[3 * i + 2];
    }
    // Clipping: the sensor's full scale, or the format's limit when that is lower (a ±16 g
    // range at 2048 LSB/g is the whole int16 span).
    const double format_limit = recs.mems_format == rig::MemsSampleFormat::int16le
                                    ? 32767.0
                                    : static_cast<double>(std::numeric_limits<std::int32_t>::max());
    engine::ReferenceRecord ref{recs.reference_volts,   recs.sample_rate_hz,
                                reference.sensitivity_v_per_ms2, reference.phase_deg,
                                recs.reference_range_v, recs.reference_overload};
    engine::MemsAxesRecord mems{x,
                                y,
                                z,
                                recs.odr_nominal_hz,
                                std::min(recs.lsb_per_g * recs.range_g, format_limit),
                                recs.missing_samples,
                                recs.mems_fault};

    store::Point& p = out.point;
    p.frequency_hz = frequency_hz;
    p.measurement.plane_id = position.plane_id;
    p.measurement.rotation_deg = position.rotation_deg;
    p.measurement.axes = position.axes;
    p.measurement.id = position.id;
    auto analysis = engine::analyse_position(ref, mems, frequency_hz, position, limits);
    if (!analysis) {
        p.status = store::PointStatus::rejected;
        p.reject_reason = "the records cannot be evaluated: " + analysis.error().message;
        p.quality.mems[0].gaps = recs.missing_samples;
        return out;
    }
    p.measurement = analysis->measurement;
    p.odr_hz_measured = analysis->mems.odr_measured_hz;
    p.quality.reference = analysis->reference.quality;
    p.quality.mems = analysis->mems_quality;
    if (analysis->rejection) {
        p.status = store::PointStatus::rejected;
        p.reject_reason = *analysis->rejection;
    }
    out.analysis = std::move(*analysis);
    return out;
}

Result<std::int64_t> commit_point(store::Database& db, const store::Actor& actor,
                                  const PointSlot& slot, const AnalysedPoint& point,
                                  const std::string& extra_json) {
    // The files first (durable before any row refers to them), then the row.
    auto ref = store::store_raw_record(db, point.reference_bytes, "float64le",
                                       point.reference_meta_json);
    if (!ref) {
        return make_error("storing the reference record: " + ref.error().message);
    }
    auto mems = store::store_raw_record(db, point.mems_bytes, rig::to_string(point.mems_format),
                                        point.mems_meta_json);
    if (!mems) {
        return make_error("storing the MEMS record: " + mems.error().message);
    }
    store::Point p = point.point;
    p.session_id = slot.session_id;
    p.position_id = slot.position_id;
    p.frequency_hz = slot.frequency_hz;
    p.attempt = slot.attempt;
    p.reference_raw = *ref;
    p.mems_raw = *mems;
    p.extra_json = extra_json;
    return store::insert_point(db, actor, p);
}

Result<PointSignals> load_point_signals(store::Database& db, const store::Point& point) {
    if (!point.reference_raw || !point.mems_raw) {
        return make_error("point " + std::to_string(point.id) + " has no raw records");
    }
    PointSignals s;
    const std::string what = "point " + std::to_string(point.id);
    auto ref_bytes = store::read_raw_record(db, point.reference_raw->sha256);
    if (!ref_bytes) {
        return ref_bytes.error();
    }
    auto volts = decode_float64le(*ref_bytes, what + " reference record");
    if (!volts) {
        return volts.error();
    }
    s.reference_volts = std::move(*volts);
    const QJsonObject rm =
        QJsonDocument::fromJson(QByteArray::fromStdString(point.reference_raw->meta_json)).object();
    s.sample_rate_hz = rm.value(QStringLiteral("sample_rate_hz")).toDouble();
    s.reference_overload = rm.value(QStringLiteral("overload")).toBool();
    if (rm.contains(QStringLiteral("range_v"))) {
        s.reference_range_v = rm.value(QStringLiteral("range_v")).toDouble();
    }

    auto format = rig::parse_mems_sample_format(point.mems_raw->format);
    if (!format) {
        return make_error(what + ": MEMS record format \"" + point.mems_raw->format +
                          "\" is not int16le or int32le");
    }
    auto mems_bytes = store::read_raw_record(db, point.mems_raw->sha256);
    if (!mems_bytes) {
        return mems_bytes.error();
    }
    auto data = rig::parse_mems_raw(*mems_bytes, *format, QString::fromStdString(what));
    if (!data) {
        return data.error();
    }
    s.mems_samples = std::move(data->samples);
    s.mems_format = *format;
    const QJsonObject mm =
        QJsonDocument::fromJson(QByteArray::fromStdString(point.mems_raw->meta_json)).object();
    s.odr_nominal_hz = mm.value(QStringLiteral("odr_hz")).toDouble();
    s.lsb_per_g = mm.value(QStringLiteral("lsb_per_g")).toDouble();
    s.range_g = mm.value(QStringLiteral("range_g")).toDouble();
    s.missing_samples = static_cast<std::size_t>(mm.value(QStringLiteral("missing_samples")).toDouble());
    s.gaps = static_cast<std::size_t>(mm.value(QStringLiteral("gaps")).toDouble());
    if (mm.contains(QStringLiteral("fault"))) {
        s.mems_fault = mm.value(QStringLiteral("fault")).toString().toStdString();
    }
    if (auto ok = check_signals(s); !ok) {
        return make_error(what + ": " + ok.error().message);
    }
    return s;
}

} // namespace triaxcal::session
