// Plane characterisation tables (FORMATS.md §8).
#include "file_io.hpp"
#include "table_text.hpp"

#include <triaxcal/rig/plane_table.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

namespace triaxcal::rig {
namespace {

using namespace formats;

constexpr std::array<std::string_view, 4> known_keys = {"plane", "tilt_deg", "a_ref_rms",
                                                        "measured"};

struct AxisColumns {
    std::string_view rel;
    std::string_view phase;
};
constexpr std::array<AxisColumns, 3> axis_columns = {
    {{"x_rel", "x_phase_deg"}, {"y_rel", "y_phase_deg"}, {"z_rel", "z_phase_deg"}}};

constexpr const char* column_list =
    "frequency_hz, x_rel, x_phase_deg, y_rel, y_phase_deg, z_rel, z_phase_deg, and optionally "
    "u_amp_ms2, u_phase_deg (in any order)";

constexpr const char* expect_frequency = "a frequency in Hz (a finite number > 0)";
constexpr const char* expect_amplitude = "an amplitude relative to a_ref (a finite number >= 0)";
constexpr const char* expect_phase = "a phase in degrees, -360 to 360";
constexpr const char* expect_u_amp = "a standard uncertainty in m/s^2 (a finite number >= 0)";
constexpr const char* expect_u_phase = "a standard uncertainty in degrees (a finite number >= 0)";

bool is_known_key(std::string_view key) {
    return std::find(known_keys.begin(), known_keys.end(), key) != known_keys.end();
}

Complex& component(engine::PlanePhasors& p, std::size_t axis) {
    return axis == 0 ? p.x : (axis == 1 ? p.y : p.z);
}
const Complex& component(const engine::PlanePhasors& p, std::size_t axis) {
    return axis == 0 ? p.x : (axis == 1 ? p.y : p.z);
}

Error missing_key(const std::string& source, int line, const char* key, const char* example) {
    return make_error(source + ": line " + std::to_string(line) +
                      ": the format line lacks the required key \"" + key + "\" (e.g. " + example +
                      ")");
}

bool valid_tilt(double v) {
    return v >= 0.0 && v <= 90.0;
}

std::string plane_name(const PlaneTable& t) {
    return "plane table " + (t.plane.id.empty() ? std::string("(no id)") : t.plane.id);
}

} // namespace

Result<PlaneTable> parse_plane_table(std::string_view text, const QString& source_name) {
    const std::string source = to_std(source_name);
    auto table = parse_text_table(text, plane_table_format, source);
    if (!table) {
        return table.error();
    }
    const TextTable& t = *table;
    const int kl = t.format_line;
    PlaneTable out;

    const std::string* id = find_key(t, "plane");
    if (id == nullptr) {
        return missing_key(source, kl, "plane", "plane=P35");
    }
    if (id->empty()) {
        return key_error(source, kl, "plane", "the plane's id, e.g. P35", *id);
    }
    out.plane.id = *id;

    const std::string* tilt = find_key(t, "tilt_deg");
    if (tilt == nullptr) {
        return missing_key(source, kl, "tilt_deg", "tilt_deg=35");
    }
    const auto tilt_value = parse_finite(*tilt);
    if (!tilt_value || !valid_tilt(*tilt_value)) {
        return key_error(source, kl, "tilt_deg", "the plane's tilt in degrees, 0 to 90", *tilt);
    }
    out.plane.tilt_deg = *tilt_value;

    const std::string* a_ref = find_key(t, "a_ref_rms");
    if (a_ref == nullptr) {
        return missing_key(source, kl, "a_ref_rms", "a_ref_rms=10");
    }
    const auto a_ref_value = parse_finite(*a_ref);
    if (!a_ref_value || !(*a_ref_value > 0.0)) {
        return key_error(source, kl, "a_ref_rms",
                         "the RMS reference acceleration of the characterisation in m/s^2 (> 0)",
                         *a_ref);
    }
    out.plane.a_ref_rms = *a_ref_value;

    if (const std::string* measured = find_key(t, "measured")) {
        const auto date = parse_iso_date(*measured);
        if (!date) {
            return key_error(source, kl, "measured",
                             "the characterisation date as YYYY-MM-DD (ISO 8601)", *measured);
        }
        out.measured = *date;
    }
    for (const auto& [key, value] : t.keys) {
        if (!is_known_key(key)) {
            out.other_keys.emplace(key, value);
        }
    }

    auto required = [&](std::string_view name) -> Result<std::size_t> {
        if (const auto c = find_column(t, name)) {
            return *c;
        }
        return make_error(source + ": line " + std::to_string(t.column_line) + ": no column \"" +
                          std::string(name) + "\"; expected the columns " + column_list);
    };
    const auto c_freq = required("frequency_hz");
    if (!c_freq) {
        return c_freq.error();
    }
    std::array<std::size_t, 3> c_rel{}, c_phase{};
    for (std::size_t a = 0; a < 3; ++a) {
        const auto rel = required(axis_columns[a].rel);
        if (!rel) {
            return rel.error();
        }
        const auto phase = required(axis_columns[a].phase);
        if (!phase) {
            return phase.error();
        }
        c_rel[a] = *rel;
        c_phase[a] = *phase;
    }
    const auto c_u_amp = find_column(t, "u_amp_ms2");
    const auto c_u_phase = find_column(t, "u_phase_deg");

    if (t.rows.empty()) {
        return make_error(source + ": no rows after the column header on line " +
                          std::to_string(t.column_line) + "; expected one row per frequency");
    }
    int previous_line = 0;
    for (const TableRow& row : t.rows) {
        // One field as a number that satisfies `ok`, or an error naming line and column.
        auto number = [&](std::size_t c, const char* expected, auto ok) -> Result<double> {
            const auto v = parse_finite(row.fields[c]);
            if (!v || !ok(*v)) {
                return field_error(source, row.line, t.columns[c], expected, row.fields[c]);
            }
            return *v;
        };
        auto positive = [](double v) {
            return v > 0.0;
        };
        auto non_negative = [](double v) {
            return v >= 0.0;
        };

        engine::PlanePoint p;
        const auto f = number(*c_freq, expect_frequency, positive);
        if (!f) {
            return f.error();
        }
        if (!out.plane.points.empty() &&
            (!(*f > out.plane.points.back().frequency_hz) ||
             same_frequency(*f, out.plane.points.back().frequency_hz))) {
            const double before = out.plane.points.back().frequency_hz;
            return field_error(
                source, row.line, "frequency_hz",
                "a frequency above " + format_number(before) + " Hz of line " +
                    std::to_string(previous_line) +
                    " (rows in increasing frequency, each frequency once; frequencies within 1e-9 "
                    "of each other are the same)",
                row.fields[*c_freq]);
        }
        p.frequency_hz = *f;
        for (std::size_t a = 0; a < 3; ++a) {
            const auto rel = number(c_rel[a], expect_amplitude, non_negative);
            if (!rel) {
                return rel.error();
            }
            const auto phase = number(c_phase[a], expect_phase, valid_phase);
            if (!phase) {
                return phase.error();
            }
            component(p.phasors, a) = std::polar(*rel, deg_to_rad(*phase));
        }
        if (c_u_amp) {
            const auto u = number(*c_u_amp, expect_u_amp, non_negative);
            if (!u) {
                return u.error();
            }
            p.u_amplitude_ms2 = *u;
        }
        if (c_u_phase) {
            const auto u = number(*c_u_phase, expect_u_phase, non_negative);
            if (!u) {
                return u.error();
            }
            p.u_phase_deg = *u;
        }
        out.plane.points.push_back(p);
        previous_line = row.line;
    }
    return out;
}

Result<PlaneTable> read_plane_table(const QString& path) {
    const auto bytes = read_whole_file(path, "a plane characterisation table (triaxcal-plane/1)");
    if (!bytes) {
        return bytes.error();
    }
    return parse_plane_table(std::string_view(bytes->constData(), bytes->size()), path);
}

Result<std::string> format_plane_table(const PlaneTable& table) {
    const std::string name = plane_name(table);
    const engine::PlaneCharacterisation& plane = table.plane;
    const auto id = format_key_value(plane.id);
    if (plane.id.empty() || !id) {
        return make_error(name + ": the plane id must be non-empty printable text");
    }
    if (!std::isfinite(plane.tilt_deg) || !valid_tilt(plane.tilt_deg)) {
        return make_error(name + ": tilt_deg " + format_number(plane.tilt_deg) +
                          " is not a tilt of 0 to 90 degrees");
    }
    if (!std::isfinite(plane.a_ref_rms) || !(plane.a_ref_rms > 0.0)) {
        return make_error(name + ": a_ref_rms " + format_number(plane.a_ref_rms) +
                          " is not a positive acceleration");
    }
    if (table.measured && !table.measured->isValid()) {
        return make_error(name + ": the measured date is not a valid date");
    }
    std::string text = "# " + std::string(plane_table_format) + " plane=" + *id +
                       " tilt_deg=" + format_number(plane.tilt_deg) +
                       " a_ref_rms=" + format_number(plane.a_ref_rms);
    if (table.measured) {
        text += " measured=" + format_iso_date(*table.measured);
    }
    for (const auto& [key, value] : table.other_keys) {
        const auto v = format_key_value(value);
        if (!is_valid_key(key) || is_known_key(key) || !v) {
            return make_error(name + ": cannot write the extra key \"" + key +
                              "\" (keys are letters, digits, '_', '-', '.', not one of plane, "
                              "tilt_deg, a_ref_rms, measured; values are printable text)");
        }
        text += " " + key + "=" + *v;
    }
    text += "\nfrequency_hz,x_rel,x_phase_deg,y_rel,y_phase_deg,z_rel,z_phase_deg,u_amp_ms2,"
            "u_phase_deg\n";

    if (plane.points.empty()) {
        return make_error(name + ": has no points to write");
    }
    std::vector<engine::PlanePoint> points = plane.points;
    std::sort(points.begin(), points.end(),
              [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
    for (std::size_t i = 0; i < points.size(); ++i) {
        const engine::PlanePoint& p = points[i];
        const std::string at = name + ", point at " + format_number(p.frequency_hz) + " Hz: ";
        if (!std::isfinite(p.frequency_hz) || !(p.frequency_hz > 0.0)) {
            return make_error(at + "the frequency must be positive");
        }
        if (i > 0 && same_frequency(p.frequency_hz, points[i - 1].frequency_hz)) {
            return make_error(at + "the frequency is given twice");
        }
        if (!std::isfinite(p.u_amplitude_ms2) || p.u_amplitude_ms2 < 0.0 ||
            !std::isfinite(p.u_phase_deg) || p.u_phase_deg < 0.0) {
            return make_error(at + "the uncertainties must be finite and >= 0");
        }
        text += format_number(p.frequency_hz);
        for (std::size_t a = 0; a < 3; ++a) {
            const Complex z = component(p.phasors, a);
            const double rel = std::abs(z);
            // + 0.0 turns a phase of -0 into 0, so a zero phase reads "0" and not "-0".
            const double phase = rad_to_deg(std::arg(z)) + 0.0;
            if (!std::isfinite(rel) || !std::isfinite(phase)) {
                return make_error(at + "the phasors must be finite");
            }
            text += "," + format_number(rel, 15) + "," + format_number(phase, 15);
        }
        text += "," + format_number(p.u_amplitude_ms2) + "," + format_number(p.u_phase_deg) + "\n";
    }
    return text;
}

Result<bool> write_plane_table(const QString& path, const PlaneTable& table) {
    const auto text = format_plane_table(table);
    if (!text) {
        return make_error(to_std(path) + ": " + text.error().message);
    }
    return write_file_atomically(path, QByteArrayView(text->data(), std::ssize(*text)),
                                 "the plane table");
}

} // namespace triaxcal::rig
