// Reference accelerometer tables (FORMATS.md §8).
#include "file_io.hpp"
#include "table_text.hpp"

#include <triaxcal/rig/reference_table.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace triaxcal::rig {
namespace {

using namespace formats;

constexpr std::array<std::string_view, 4> known_keys = {"model", "serial", "calibrated", "due"};

constexpr const char* column_list =
    "frequency_hz, sensitivity_v_per_ms2, phase_deg, U_rel_percent, k (in any order)";

bool is_known_key(std::string_view key) {
    return std::find(known_keys.begin(), known_keys.end(), key) != known_keys.end();
}

std::string table_name(const ReferenceTable& t, const QString& source) {
    if (!source.isEmpty()) {
        return to_std(source);
    }
    return "the reference table " + (t.model.empty() ? std::string("(no model)") : t.model) + " " +
           (t.serial.empty() ? std::string("(no serial)") : t.serial);
}

} // namespace

Result<ReferenceTable> parse_reference_table(std::string_view text, const QString& source_name) {
    const std::string source = to_std(source_name);
    auto table = parse_text_table(text, reference_table_format, source);
    if (!table) {
        return table.error();
    }
    const TextTable& t = *table;
    const int kl = t.format_line;
    ReferenceTable out;

    auto text_key = [&](const char* key, const char* expected) -> Result<std::string> {
        const std::string* v = find_key(t, key);
        if (v == nullptr) {
            return make_error(source + ": line " + std::to_string(kl) +
                              ": the format line lacks the required key \"" + key + "\" (" +
                              expected + ")");
        }
        if (v->empty()) {
            return key_error(source, kl, key, expected, *v);
        }
        return *v;
    };
    auto date_key = [&](const char* key, const char* expected) -> Result<QDate> {
        const auto v = text_key(key, expected);
        if (!v) {
            return v.error();
        }
        const auto date = parse_iso_date(*v);
        if (!date) {
            return key_error(source, kl, key, expected, *v);
        }
        return *date;
    };
    const auto model = text_key("model", "the reference accelerometer's model, e.g. model=8305");
    if (!model) {
        return model.error();
    }
    const auto serial = text_key("serial", "its serial number, e.g. serial=123456");
    if (!serial) {
        return serial.error();
    }
    const auto calibrated =
        date_key("calibrated", "the certificate's calibration date as YYYY-MM-DD (ISO 8601)");
    if (!calibrated) {
        return calibrated.error();
    }
    const auto due = date_key("due", "the next calibration's due date as YYYY-MM-DD (ISO 8601)");
    if (!due) {
        return due.error();
    }
    if (*due < *calibrated) {
        return key_error(source, kl, "due",
                         "a due date on or after calibrated=" + format_iso_date(*calibrated),
                         format_iso_date(*due));
    }
    out.model = *model;
    out.serial = *serial;
    out.calibrated = *calibrated;
    out.due = *due;
    for (const auto& [key, value] : t.keys) {
        if (!is_known_key(key)) {
            out.other_keys.emplace(key, value);
        }
    }

    std::array<std::size_t, 5> c{};
    constexpr std::array<std::string_view, 5> names = {"frequency_hz", "sensitivity_v_per_ms2",
                                                       "phase_deg", "U_rel_percent", "k"};
    for (std::size_t i = 0; i < names.size(); ++i) {
        const auto col = find_column(t, names[i]);
        if (!col) {
            return make_error(source + ": line " + std::to_string(t.column_line) +
                              ": no column \"" + std::string(names[i]) +
                              "\"; expected the columns " + column_list);
        }
        c[i] = *col;
    }
    if (t.rows.empty()) {
        return make_error(source + ": no rows after the column header on line " +
                          std::to_string(t.column_line) + "; expected one row per frequency");
    }
    int previous_line = 0;
    for (const TableRow& row : t.rows) {
        auto number = [&](std::size_t i, const std::string& expected, auto ok) -> Result<double> {
            const std::string_view field = row.fields[c[i]];
            const auto v = parse_finite(field);
            if (!v || !ok(*v)) {
                return field_error(source, row.line, names[i], expected, field);
            }
            return *v;
        };
        auto positive = [](double v) {
            return v > 0.0;
        };
        ReferencePoint p;
        const auto f = number(0, "a frequency in Hz (a finite number > 0)", positive);
        if (!f) {
            return f.error();
        }
        if (!out.points.empty() && (!(*f > out.points.back().frequency_hz) ||
                                    same_frequency(*f, out.points.back().frequency_hz))) {
            return field_error(
                source, row.line, names[0],
                "a frequency above " + format_number(out.points.back().frequency_hz) +
                    " Hz of line " + std::to_string(previous_line) +
                    " (rows in increasing frequency, each frequency once; frequencies within 1e-9 "
                    "of each other are the same)",
                row.fields[c[0]]);
        }
        const auto s = number(1, "a sensitivity in V/(m/s^2) (a finite number > 0)", positive);
        if (!s) {
            return s.error();
        }
        const auto phase = number(2, "a phase in degrees, -360 to 360", valid_phase);
        if (!phase) {
            return phase.error();
        }
        const auto u = number(3, "an expanded relative uncertainty in % (a finite number >= 0)",
                              [](double v) { return v >= 0.0; });
        if (!u) {
            return u.error();
        }
        const auto k = number(4, "a coverage factor (a finite number > 0)", positive);
        if (!k) {
            return k.error();
        }
        p.frequency_hz = *f;
        p.sensitivity_v_per_ms2 = *s;
        p.phase_deg = *phase;
        p.U_rel_percent = *u;
        p.k = *k;
        out.points.push_back(p);
        previous_line = row.line;
    }
    return out;
}

Result<ReferenceTable> read_reference_table(const QString& path) {
    const auto bytes =
        read_whole_file(path, "a reference accelerometer table (triaxcal-reference/1)");
    if (!bytes) {
        return bytes.error();
    }
    return parse_reference_table(std::string_view(bytes->constData(), bytes->size()), path);
}

Result<std::string> format_reference_table(const ReferenceTable& table) {
    const std::string name = table_name(table, {});
    const auto model = format_key_value(table.model);
    const auto serial = format_key_value(table.serial);
    if (table.model.empty() || table.serial.empty() || !model || !serial) {
        return make_error(name + ": model and serial must be non-empty printable text");
    }
    if (!table.calibrated.isValid() || !table.due.isValid() || table.due < table.calibrated) {
        return make_error(name + ": needs valid calibrated and due dates, due not before "
                                 "calibrated");
    }
    std::string text = "# " + std::string(reference_table_format) + " model=" + *model +
                       " serial=" + *serial + " calibrated=" + format_iso_date(table.calibrated) +
                       " due=" + format_iso_date(table.due);
    for (const auto& [key, value] : table.other_keys) {
        const auto v = format_key_value(value);
        if (!is_valid_key(key) || is_known_key(key) || !v) {
            return make_error(name + ": cannot write the extra key \"" + key +
                              "\" (keys are letters, digits, '_', '-', '.', not one of model, "
                              "serial, calibrated, due; values are printable text)");
        }
        text += " " + key + "=" + *v;
    }
    text += "\nfrequency_hz,sensitivity_v_per_ms2,phase_deg,U_rel_percent,k\n";
    if (table.points.empty()) {
        return make_error(name + ": has no points to write");
    }
    for (std::size_t i = 0; i < table.points.size(); ++i) {
        const ReferencePoint& p = table.points[i];
        const std::string at = name + ", point " + std::to_string(i) + ": ";
        const bool finite = std::isfinite(p.frequency_hz) &&
                            std::isfinite(p.sensitivity_v_per_ms2) && std::isfinite(p.phase_deg) &&
                            std::isfinite(p.U_rel_percent) && std::isfinite(p.k);
        if (!finite || !(p.frequency_hz > 0.0) || !(p.sensitivity_v_per_ms2 > 0.0) ||
            p.U_rel_percent < 0.0 || !(p.k > 0.0) || !valid_phase(p.phase_deg)) {
            return make_error(at + "needs finite values with frequency, sensitivity and k > 0, "
                                   "U_rel_percent >= 0 and a phase of -360 to 360 degrees");
        }
        if (i > 0 && (!(p.frequency_hz > table.points[i - 1].frequency_hz) ||
                      same_frequency(p.frequency_hz, table.points[i - 1].frequency_hz))) {
            return make_error(at + "frequencies must increase from point to point (by more "
                                   "than 1e-9 relative)");
        }
        text += format_number(p.frequency_hz) + "," + format_number(p.sensitivity_v_per_ms2) + "," +
                format_number(p.phase_deg + 0.0) + "," + format_number(p.U_rel_percent) + "," +
                format_number(p.k) + "\n";
    }
    return text;
}

Result<bool> write_reference_table(const QString& path, const ReferenceTable& table) {
    const auto text = format_reference_table(table);
    if (!text) {
        return make_error(to_std(path) + ": " + text.error().message);
    }
    return write_file_atomically(path, QByteArrayView(text->data(), std::ssize(*text)),
                                 "the reference table");
}

Result<ReferencePoint> interpolate_reference(const ReferenceTable& table, double frequency_hz,
                                             const QString& source) {
    const std::string name = table_name(table, source);
    if (table.points.empty()) {
        return make_error(name + " has no frequencies");
    }
    if (!std::isfinite(frequency_hz) || !(frequency_hz > 0.0)) {
        return make_error(name + ": cannot interpolate at " + format_number(frequency_hz) +
                          " Hz: the frequency must be positive");
    }
    for (std::size_t i = 1; i < table.points.size(); ++i) {
        if (!(table.points[i].frequency_hz > table.points[i - 1].frequency_hz)) {
            return make_error(name + ": its frequencies are not in increasing order");
        }
    }
    for (const ReferencePoint& p : table.points) {
        if (same_frequency(p.frequency_hz, frequency_hz)) {
            ReferencePoint exact = p;
            exact.frequency_hz = frequency_hz;
            return exact;
        }
    }
    const double lo_f = table.points.front().frequency_hz;
    const double hi_f = table.points.back().frequency_hz;
    if (frequency_hz < lo_f || frequency_hz > hi_f) {
        return make_error(name + " gives the reference sensitivity from " + format_number(lo_f) +
                          " Hz to " + format_number(hi_f) + " Hz only; " +
                          format_number(frequency_hz) +
                          " Hz is outside that range and is not extrapolated: use a reference "
                          "calibrated at that frequency or calibrate within the range");
    }
    const auto upper =
        std::upper_bound(table.points.begin(), table.points.end(), frequency_hz,
                         [](double f, const ReferencePoint& p) { return f < p.frequency_hz; });
    const ReferencePoint& hi = *upper;
    const ReferencePoint& lo = *(upper - 1);
    const double t =
        std::log(frequency_hz / lo.frequency_hz) / std::log(hi.frequency_hz / lo.frequency_hz);
    auto lerp = [t](double a, double b) {
        return a + t * (b - a);
    };
    // Phase the short way round, so 179° and -179° interpolate through 180°, not 0°.
    // (Each phase is reduced first, so phases of any size cannot overflow the difference.)
    const double phase_step = std::remainder(
        std::remainder(hi.phase_deg, 360.0) - std::remainder(lo.phase_deg, 360.0), 360.0);
    ReferencePoint out;
    out.frequency_hz = frequency_hz;
    out.sensitivity_v_per_ms2 = lerp(lo.sensitivity_v_per_ms2, hi.sensitivity_v_per_ms2);
    out.phase_deg = lo.phase_deg + t * phase_step;
    out.U_rel_percent = lerp(lo.U_rel_percent, hi.U_rel_percent);
    out.k = lerp(lo.k, hi.k);
    return out;
}

bool is_due(const ReferenceTable& table, const QDate& today) {
    return !today.isValid() || !table.due.isValid() || today >= table.due;
}

} // namespace triaxcal::rig
