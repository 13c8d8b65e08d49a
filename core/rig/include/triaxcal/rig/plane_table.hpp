// Plane characterisation tables (FORMATS.md §8, `triaxcal-plane/1`): the vibrometer's
// measurement of one inclined plane's motion, per frequency, relative to a_ref.
//
//   # triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10 measured=2026-11-02
//   frequency_hz,x_rel,x_phase_deg,y_rel,y_phase_deg,z_rel,z_phase_deg,u_amp_ms2,u_phase_deg
//   80,0.0123,35.0,0.0041,-60.0,1.0012,0.2,0.00144,2.0
//
// Format line: `plane`, `tilt_deg` (0 to 90) and `a_ref_rms` (> 0, m/s²) are required;
// `measured` (YYYY-MM-DD, the characterisation date) is optional; other keys are kept and
// written back unchanged, for forward compatibility. Columns may come in any order and are
// found by name; u_amp_ms2 and u_phase_deg are optional (engine::PlanePoint's defaults) and
// unknown columns are ignored. Amplitudes are ≥ 0, uncertainties ≥ 0, and the rows must be in
// strictly increasing frequency: a repeated or out-of-order frequency is refused, because in a
// hand-edited table it is nearly always a pasted row or a typo, and the writer never makes one.
// Phases are degrees from -360 to 360 (more is a unit slip or a typo); they are kept as complex
// phasors, so they read back wrapped to (-180, 180].
#pragma once

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/result.hpp>

#include <QDate>
#include <QString>

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace triaxcal::rig {

inline constexpr std::string_view plane_table_format = "triaxcal-plane/1";

struct PlaneTable {
    engine::PlaneCharacterisation plane; ///< points sorted by increasing frequency
    std::optional<QDate> measured;       ///< the `measured` key, when given
    /// Format-line keys this version does not interpret, kept for the writer.
    std::map<std::string, std::string> other_keys;
};

/// Parses the text of a plane table. `source` names it in error messages (normally the path).
Result<PlaneTable> parse_plane_table(std::string_view text, const QString& source);
Result<PlaneTable> read_plane_table(const QString& path);

/// The file text of a table. Amplitudes and phases are written with 15 significant digits:
/// enough to read back within 1e-15 of the phasor, few enough that a table typed by hand with
/// phases in (-180, 180] is written back character for character. Everything else is written
/// exactly. Refuses a table the reader would refuse (naming `plane.id` and the point).
Result<std::string> format_plane_table(const PlaneTable& table);
/// format_plane_table, written atomically (QSaveFile).
Result<bool> write_plane_table(const QString& path, const PlaneTable& table);

} // namespace triaxcal::rig
