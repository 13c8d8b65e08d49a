// Reference accelerometer tables (FORMATS.md §8, `triaxcal-reference/1`): the sensitivity of
// the back-to-back reference per frequency, from its calibration certificate.
//
//   # triaxcal-reference/1 model="B&K 8305" serial=123456 calibrated=2026-03-01 due=2027-03-01
//   frequency_hz,sensitivity_v_per_ms2,phase_deg,U_rel_percent,k
//   80,0.010021,-0.1,0.3,2
//
// Format line: `model`, `serial` (non-empty; double-quote values with spaces), `calibrated` and
// `due` (YYYY-MM-DD, due not before calibrated) are required; other keys are kept and written
// back. Every column is required, found by name in any order; unknown columns are ignored.
// sensitivity > 0, phase -360 to 360 degrees, U_rel_percent >= 0, k > 0, frequencies > 0 in
// strictly increasing order (repeated or out-of-order rows are refused, as for plane tables).
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QDate>
#include <QString>

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::rig {

inline constexpr std::string_view reference_table_format = "triaxcal-reference/1";

struct ReferencePoint {
    double frequency_hz = 0.0;
    double sensitivity_v_per_ms2 = 0.0;
    double phase_deg = 0.0;     ///< phase of the output relative to the acceleration
    double U_rel_percent = 0.0; ///< expanded relative uncertainty of the sensitivity, %
    double k = 2.0;             ///< its coverage factor

    double u_rel() const { return U_rel_percent / 100.0 / k; } ///< standard, relative (1 = 100 %)
};

struct ReferenceTable {
    std::string model;
    std::string serial;
    QDate calibrated;
    QDate due;                                     ///< the next calibration is due on this day
    std::vector<ReferencePoint> points;            ///< increasing frequency
    std::map<std::string, std::string> other_keys; ///< format-line keys not interpreted here
};

Result<ReferenceTable> parse_reference_table(std::string_view text, const QString& source);
Result<ReferenceTable> read_reference_table(const QString& path);

/// The file text; every number is written so that it reads back exactly. Refuses a table the
/// reader would refuse.
Result<std::string> format_reference_table(const ReferenceTable& table);
/// format_reference_table, written atomically (QSaveFile).
Result<bool> write_reference_table(const QString& path, const ReferenceTable& table);

/// The table's values at `frequency_hz`: exact at a tabulated frequency, otherwise linear in
/// log(frequency) between the two neighbours (certificates tabulate on a logarithmic frequency
/// axis, e.g. the ISO 266 third-octave series), for sensitivity, phase, U_rel_percent and k
/// alike. Refuses to extrapolate: the error names the table (`source`, e.g. its path) and its
/// range. `source` may be empty, then "the reference table <model> <serial>" is named.
Result<ReferencePoint> interpolate_reference(const ReferenceTable& table, double frequency_hz,
                                             const QString& source = {});

/// Whether the reference must be recalibrated before use on `today`: true from the due date on
/// (and for an invalid `today`, which cannot prove otherwise).
bool is_due(const ReferenceTable& table, const QDate& today);

} // namespace triaxcal::rig
