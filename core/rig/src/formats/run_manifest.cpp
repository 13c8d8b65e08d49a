// run.json of a recorded run directory (FORMATS.md §2): parse, validate, format.
#include "file_io.hpp"
#include "table_text.hpp"

#include <triaxcal/rig/run_directory.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>

#include <array>
#include <cmath>
#include <cstdio>
#include <set>

namespace triaxcal::rig {
namespace {

using namespace formats;

constexpr int max_channel = 65535;

std::string child(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
}
std::string element(const std::string& path, qsizetype i) {
    return path + "[" + std::to_string(i) + "]";
}

std::string describe(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null:
        return "null";
    case QJsonValue::Bool:
        return v.toBool() ? "true" : "false";
    case QJsonValue::Double:
        return format_number(v.toDouble());
    case QJsonValue::String:
        return "\"" + for_message(v.toString().toStdString()) + "\"";
    case QJsonValue::Array:
        return "an array";
    case QJsonValue::Object:
        return "an object";
    case QJsonValue::Undefined:
        break;
    }
    return "nothing";
}

// Typed access to the fields of run.json, with errors "<source>: <json path>: expected ...".
class Fields {
public:
    explicit Fields(std::string source) : source_(std::move(source)) {}

    Error expected(const std::string& path, std::string_view what, const QJsonValue& got) const {
        if (got.isUndefined()) {
            return make_error(source_ + ": " + path + ": missing; expected " + std::string(what));
        }
        return make_error(source_ + ": " + path + ": expected " + std::string(what) + ", got " +
                          describe(got));
    }

    Result<QJsonObject> object(const QJsonObject& parent, const char* key,
                               const std::string& path) const {
        const QJsonValue v = parent.value(QLatin1String(key));
        if (!v.isObject()) {
            return expected(child(path, key), "an object", v);
        }
        return v.toObject();
    }

    Result<QJsonArray> array(const QJsonObject& parent, const char* key,
                             const std::string& path) const {
        const QJsonValue v = parent.value(QLatin1String(key));
        if (!v.isArray()) {
            return expected(child(path, key), "an array", v);
        }
        return v.toArray();
    }

    Result<std::string> string(const QJsonObject& parent, const char* key, const std::string& path,
                               std::string_view what) const {
        const QJsonValue v = parent.value(QLatin1String(key));
        if (!v.isString()) {
            return expected(child(path, key), what, v);
        }
        return v.toString().toStdString();
    }

    Result<double> number(const QJsonObject& parent, const char* key, const std::string& path,
                          std::string_view what) const {
        const QJsonValue v = parent.value(QLatin1String(key));
        if (!v.isDouble() || !std::isfinite(v.toDouble())) {
            return expected(child(path, key), what, v);
        }
        return v.toDouble();
    }

private:
    std::string source_;
};

// The values, with "got" from the struct, for validate_run_manifest.
class Check {
public:
    explicit Check(std::string source) : source_(std::move(source)) {}

    Error fail(const std::string& path, std::string_view what, const std::string& got) const {
        return make_error(source_ + ": " + path + ": expected " + std::string(what) + ", got " +
                          got);
    }
    std::optional<Error> positive(const std::string& path, double v, std::string_view what) const {
        if (!std::isfinite(v) || !(v > 0.0)) {
            return fail(path, what, format_number(v));
        }
        return std::nullopt;
    }
    std::optional<Error> safe_path(const std::string& path, const std::string& v) const {
        if (!is_safe_relative_path(v)) {
            return fail(path,
                        "a relative path inside the run directory ('/' as separator, no leading "
                        "'/', no '..')",
                        "\"" + for_message(v) + "\"");
        }
        return std::nullopt;
    }

private:
    std::string source_;
};

std::string quoted(const std::string& s) {
    return "\"" + for_message(s) + "\"";
}

// A JSON string literal. Control characters are escaped; the text must be UTF-8.
std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\r':
            out += "\\r";
            break;
        default:
            if (c < 0x20) {
                std::array<char, 8> buf{};
                std::snprintf(buf.data(), buf.size(), "\\u%04x", c);
                out += buf.data();
            } else {
                out += ch;
            }
        }
    }
    return out + "\"";
}

bool is_utf8(const std::string& s) {
    return QString::fromUtf8(s.data(), std::ssize(s)).toStdString() == s;
}

} // namespace

bool is_safe_relative_path(std::string_view path) {
    if (path.empty() || path.front() == '/' || path.find('\\') != std::string_view::npos ||
        path.find('\0') != std::string_view::npos) {
        return false;
    }
    bool names_something = false;
    for (std::size_t start = 0; start <= path.size();) {
        const std::size_t end = std::min(path.find('/', start), path.size());
        const std::string_view part = path.substr(start, end - start);
        if (part == "..") {
            return false;
        }
        if (!part.empty() && part != ".") {
            names_something = true;
        }
        start = end + 1;
    }
    return names_something;
}

Result<RunManifest> parse_run_manifest(QByteArrayView json, const QString& source_name) {
    const std::string source = to_std(source_name);
    QJsonParseError parse_error{};
    const QJsonDocument doc = QJsonDocument::fromJson(json.toByteArray(), &parse_error);
    if (parse_error.error != QJsonParseError::NoError) {
        const qsizetype offset = std::clamp<qsizetype>(parse_error.offset, 0, json.size());
        int line = 1, column = 1;
        for (qsizetype i = 0; i < offset; ++i) {
            if (json[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        return make_error(source + ": line " + std::to_string(line) + ", column " +
                          std::to_string(column) + ": not valid JSON (" +
                          to_std(parse_error.errorString()) + ")");
    }
    if (!doc.isObject()) {
        return make_error(source + ": expected a JSON object at the top level (\"format\": \"" +
                          std::string(run_manifest_format) + "\", ...)");
    }
    const QJsonObject root = doc.object();
    const Fields f(source);
    RunManifest m;

    const std::string expected_format = "\"" + std::string(run_manifest_format) + "\"";
    const QJsonValue format = root.value(QLatin1String("format"));
    if (!format.isString() || format.toString().toStdString() != run_manifest_format) {
        return f.expected("format", expected_format, format);
    }

    const auto dut = f.object(root, "dut", "");
    if (!dut) {
        return dut.error();
    }
    const char* text = "a string";
    for (auto [key, target] :
         {std::pair{"manufacturer", &m.dut.manufacturer}, std::pair{"model", &m.dut.model},
          std::pair{"serial", &m.dut.serial}}) {
        const auto v = f.string(*dut, key, "dut", text);
        if (!v) {
            return v.error();
        }
        *target = *v;
    }
    for (auto [key, target, what] :
         {std::tuple{"lsb_per_g", &m.dut.lsb_per_g, "the scale in LSB/g (a number > 0)"},
          std::tuple{"range_g", &m.dut.range_g, "the full scale in g (a number > 0)"},
          std::tuple{"odr_hz", &m.dut.odr_hz,
                     "the nominal output data rate in Hz (a number > 0)"}}) {
        const auto v = f.number(*dut, key, "dut", what);
        if (!v) {
            return v.error();
        }
        *target = *v;
    }

    const auto reference = f.object(root, "reference", "");
    if (!reference) {
        return reference.error();
    }
    for (auto [key, target, what] :
         {std::tuple{"model", &m.reference.model, "a string"},
          std::tuple{"serial", &m.reference.serial, "a string"},
          std::tuple{"sensitivity_table", &m.reference.sensitivity_table,
                     "the relative path of the reference table (a string)"}}) {
        const auto v = f.string(*reference, key, "reference", what);
        if (!v) {
            return v.error();
        }
        *target = *v;
    }

    const auto daq = f.object(root, "daq", "");
    if (!daq) {
        return daq.error();
    }
    const auto rate =
        f.number(*daq, "sample_rate_hz", "daq", "the sample rate in Hz (a number > 0)");
    if (!rate) {
        return rate.error();
    }
    m.daq.sample_rate_hz = *rate;

    const auto planes = f.array(root, "planes", "");
    if (!planes) {
        return planes.error();
    }
    for (qsizetype i = 0; i < planes->size(); ++i) {
        const std::string path = element("planes", i);
        const QJsonValue v = planes->at(i);
        if (!v.isObject()) {
            return f.expected(path, "an object {\"id\", \"tilt_deg\", \"characterisation\"}", v);
        }
        const QJsonObject o = v.toObject();
        RunPlane p;
        const auto id = f.string(o, "id", path, "the plane's id (a string)");
        const auto tilt = f.number(o, "tilt_deg", path, "the tilt in degrees (a number, 0 to 90)");
        const auto table = f.string(o, "characterisation", path,
                                    "the relative path of the plane table (a string)");
        if (!id || !tilt || !table) {
            return !id ? id.error() : (!tilt ? tilt.error() : table.error());
        }
        p.id = *id;
        p.tilt_deg = *tilt;
        p.characterisation = *table;
        m.planes.push_back(std::move(p));
    }

    const auto points = f.array(root, "points", "");
    if (!points) {
        return points.error();
    }
    for (qsizetype i = 0; i < points->size(); ++i) {
        const std::string path = element("points", i);
        const QJsonValue v = points->at(i);
        if (!v.isObject()) {
            return f.expected(path, "an object {\"plane\", \"rotation_deg\", ...}", v);
        }
        const QJsonObject o = v.toObject();
        RunPoint p;
        const auto plane = f.string(o, "plane", path, "the id of one of the planes (a string)");
        if (!plane) {
            return plane.error();
        }
        p.plane = *plane;
        const auto rotation =
            f.number(o, "rotation_deg", path, "the rotation in degrees (a number)");
        if (!rotation) {
            return rotation.error();
        }
        p.rotation_deg = *rotation;
        const auto frequency =
            f.number(o, "frequency_hz", path, "the frequency in Hz (a number > 0)");
        if (!frequency) {
            return frequency.error();
        }
        p.frequency_hz = *frequency;

        const std::string ref_path = child(path, "reference");
        const auto ref = f.object(o, "reference", path);
        if (!ref) {
            return ref.error();
        }
        const auto ref_file =
            f.string(*ref, "file", ref_path, "the relative path of the signal file (a string)");
        if (!ref_file) {
            return ref_file.error();
        }
        p.reference.file = *ref_file;
        const QJsonValue channel = ref->value(QLatin1String("channel"));
        const double c = channel.toDouble(-1.0);
        if (!channel.isDouble() || !(c >= 0.0) || c > max_channel || c != std::floor(c)) {
            return f.expected(child(ref_path, "channel"),
                              "a channel number (a whole number from 0, 0 = the first channel)",
                              channel);
        }
        p.reference.channel = static_cast<int>(c);
        if (ref->contains(QLatin1String("volts_full_scale"))) {
            const auto fs = f.number(*ref, "volts_full_scale", ref_path,
                                     "the volts of integer-PCM full scale (a number > 0)");
            if (!fs) {
                return fs.error();
            }
            p.reference.volts_full_scale = *fs;
        }

        const std::string mems_path = child(path, "mems");
        const auto mems = f.object(o, "mems", path);
        if (!mems) {
            return mems.error();
        }
        const auto mems_file =
            f.string(*mems, "file", mems_path, "the relative path of the MEMS raw file (a string)");
        if (!mems_file) {
            return mems_file.error();
        }
        p.mems.file = *mems_file;
        const QJsonValue mems_format = mems->value(QLatin1String("format"));
        const auto parsed = parse_mems_sample_format(mems_format.toString().toStdString());
        if (!mems_format.isString() || !parsed) {
            return f.expected(child(mems_path, "format"), "\"int16le\" or \"int32le\"",
                              mems_format);
        }
        p.mems.format = *parsed;
        m.points.push_back(std::move(p));
    }

    const auto valid = validate_run_manifest(m, source_name);
    if (!valid) {
        return valid.error();
    }
    return m;
}

Result<bool> validate_run_manifest(const RunManifest& m, const QString& source_name) {
    const Check c(to_std(source_name));
    std::optional<Error> e;
    if ((e = c.positive("dut.lsb_per_g", m.dut.lsb_per_g, "the scale in LSB/g (> 0)")) ||
        (e = c.positive("dut.range_g", m.dut.range_g, "the full scale in g (> 0)")) ||
        (e = c.positive("dut.odr_hz", m.dut.odr_hz, "the nominal output data rate in Hz (> 0)")) ||
        (e = c.safe_path("reference.sensitivity_table", m.reference.sensitivity_table)) ||
        (e = c.positive("daq.sample_rate_hz", m.daq.sample_rate_hz,
                        "the sample rate in Hz (> 0)"))) {
        return *e;
    }
    if (m.planes.empty()) {
        return c.fail("planes", "at least one plane", "none");
    }
    std::set<std::string, std::less<>> ids;
    for (std::size_t i = 0; i < m.planes.size(); ++i) {
        const RunPlane& p = m.planes[i];
        const std::string path = element("planes", static_cast<qsizetype>(i));
        if (p.id.empty()) {
            return c.fail(path + ".id", "the plane's id, e.g. \"P35\"", "\"\"");
        }
        if (!ids.insert(p.id).second) {
            return c.fail(path + ".id", "an id no other plane has", quoted(p.id));
        }
        if (!std::isfinite(p.tilt_deg) || p.tilt_deg < 0.0 || p.tilt_deg > 90.0) {
            return c.fail(path + ".tilt_deg", "the tilt in degrees, 0 to 90",
                          format_number(p.tilt_deg));
        }
        if ((e = c.safe_path(path + ".characterisation", p.characterisation))) {
            return *e;
        }
    }
    if (m.points.empty()) {
        return c.fail("points", "at least one measured point", "none");
    }
    for (std::size_t i = 0; i < m.points.size(); ++i) {
        const RunPoint& p = m.points[i];
        const std::string path = element("points", static_cast<qsizetype>(i));
        if (ids.find(p.plane) == ids.end()) {
            std::vector<std::string> known;
            for (const RunPlane& plane : m.planes) {
                known.push_back(quoted(plane.id));
            }
            return c.fail(path + ".plane", "one of the planes' ids (" + join(known) + ")",
                          quoted(p.plane));
        }
        if (!std::isfinite(p.rotation_deg)) {
            return c.fail(path + ".rotation_deg", "a rotation in degrees",
                          format_number(p.rotation_deg));
        }
        if ((e = c.positive(path + ".frequency_hz", p.frequency_hz, "a frequency in Hz (> 0)")) ||
            (e = c.safe_path(path + ".reference.file", p.reference.file)) ||
            (e = c.safe_path(path + ".mems.file", p.mems.file))) {
            return *e;
        }
        if (p.reference.channel < 0 || p.reference.channel > max_channel) {
            return c.fail(path + ".reference.channel", "a channel number from 0",
                          std::to_string(p.reference.channel));
        }
        if (p.reference.volts_full_scale &&
            (e = c.positive(path + ".reference.volts_full_scale", *p.reference.volts_full_scale,
                            "the volts of full scale (> 0)"))) {
            return *e;
        }
    }
    return true;
}

Result<QByteArray> format_run_manifest(const RunManifest& m) {
    const auto valid = validate_run_manifest(m, QStringLiteral("run.json (to write)"));
    if (!valid) {
        return valid.error();
    }
    std::vector<const std::string*> texts = {&m.dut.manufacturer, &m.dut.model,
                                             &m.dut.serial,       &m.reference.model,
                                             &m.reference.serial, &m.reference.sensitivity_table};
    for (const RunPlane& p : m.planes) {
        texts.push_back(&p.id);
        texts.push_back(&p.characterisation);
    }
    for (const RunPoint& p : m.points) {
        texts.push_back(&p.reference.file);
        texts.push_back(&p.mems.file);
    }
    for (const std::string* t : texts) {
        if (!is_utf8(*t)) {
            return make_error("run.json (to write): " + quoted(*t) + " is not valid UTF-8 text");
        }
    }
    auto num = [](double v) {
        return format_number(v);
    };
    auto s = [](const std::string& v) {
        return json_string(v);
    };
    std::string out = "{\n  \"format\": " + json_string(std::string(run_manifest_format)) + ",\n";
    out += "  \"dut\": {\"manufacturer\": " + s(m.dut.manufacturer) +
           ", \"model\": " + s(m.dut.model) + ", \"serial\": " + s(m.dut.serial) +
           ",\n          \"lsb_per_g\": " + num(m.dut.lsb_per_g) +
           ", \"range_g\": " + num(m.dut.range_g) + ", \"odr_hz\": " + num(m.dut.odr_hz) + "},\n";
    out += "  \"reference\": {\"model\": " + s(m.reference.model) +
           ", \"serial\": " + s(m.reference.serial) +
           ", \"sensitivity_table\": " + s(m.reference.sensitivity_table) + "},\n";
    out += "  \"daq\": {\"sample_rate_hz\": " + num(m.daq.sample_rate_hz) + "},\n";
    out += "  \"planes\": [\n";
    for (std::size_t i = 0; i < m.planes.size(); ++i) {
        const RunPlane& p = m.planes[i];
        out += "    {\"id\": " + s(p.id) + ", \"tilt_deg\": " + num(p.tilt_deg) +
               ", \"characterisation\": " + s(p.characterisation) + "}" +
               (i + 1 < m.planes.size() ? ",\n" : "\n");
    }
    out += "  ],\n  \"points\": [\n";
    for (std::size_t i = 0; i < m.points.size(); ++i) {
        const RunPoint& p = m.points[i];
        out += "    {\"plane\": " + s(p.plane) + ", \"rotation_deg\": " + num(p.rotation_deg) +
               ", \"frequency_hz\": " + num(p.frequency_hz) +
               ",\n     \"reference\": {\"file\": " + s(p.reference.file) +
               ", \"channel\": " + std::to_string(p.reference.channel);
        if (p.reference.volts_full_scale) {
            out += ", \"volts_full_scale\": " + num(*p.reference.volts_full_scale);
        }
        out += "},\n     \"mems\": {\"file\": " + s(p.mems.file) +
               ", \"format\": " + json_string(to_string(p.mems.format)) + "}}" +
               (i + 1 < m.points.size() ? ",\n" : "\n");
    }
    out += "  ]\n}\n";
    return QByteArray(out.data(), std::ssize(out));
}

} // namespace triaxcal::rig
