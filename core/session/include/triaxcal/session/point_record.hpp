// One calibration point from its records to a stored point (METHOD.md §4, §7): the one path
// shared by the live sequencer and by `analyze` importing a recorded run, so a record is judged,
// kept and evaluated the same way whichever way it came in.
//
// What is kept of a point (docs/database.md):
//  - the reference channel as raw record "float64le" (volts, little-endian doubles), meta
//    {"sample_rate_hz", "range_v" (when known), "overload"};
//  - the MEMS record as raw record "int16le" or "int32le" (FORMATS.md §4 bytes, x, y, z
//    interleaved), meta {"odr_hz" (nominal), "lsb_per_g", "range_g", "missing_samples",
//    "gaps", "fault" (when it ended early)};
//  - the fit results (engine::PositionMeasurement), the quality figures, and the verdict:
//    accepted, or rejected with the reason (a limit of §4, or why the records could not be
//    evaluated at all). A rejected point keeps its records too.
#pragma once

#include <triaxcal/engine/measurement.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/mems_raw.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/points.hpp>

#include <QByteArray>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::session {

/// The records of one point as numbers.
struct PointSignals {
    std::vector<double> reference_volts;
    double sample_rate_hz = 0.0;
    std::optional<double> reference_range_v;
    bool reference_overload = false;

    std::vector<std::int32_t> mems_samples; ///< x0, y0, z0, x1, … in LSB (gaps left out)
    rig::MemsSampleFormat mems_format = rig::MemsSampleFormat::int16le;
    double odr_nominal_hz = 0.0;
    double lsb_per_g = 0.0;
    double range_g = 0.0;
    std::size_t missing_samples = 0; ///< per axis, in gaps
    std::size_t gaps = 0;
    std::optional<std::string> mems_fault; ///< the record ended early: why
};

/// The reference sensor at the point's frequency (its certificate table, interpolated).
struct ReferenceAtFrequency {
    double sensitivity_v_per_ms2 = 0.0;
    double phase_deg = 0.0;
};

/// A point analysed and ready to be stored.
struct AnalysedPoint {
    std::optional<engine::PositionAnalysis> analysis; ///< nothing when not evaluable at all
    store::Point point; ///< measurement, quality, status, reason; ids and attempt unset
    QByteArray reference_bytes;
    std::string reference_meta_json;
    QByteArray mems_bytes;
    rig::MemsSampleFormat mems_format = rig::MemsSampleFormat::int16le;
    std::string mems_meta_json;

    bool accepted() const { return point.status == store::PointStatus::accepted; }
};

/// Analyses the records (engine::analyse_position). Records that fail a quality limit, or that
/// cannot be evaluated at all (too short, a fit that does not converge), give a rejected point
/// with the reason; an error is returned only for inputs that make no sense (no sample rate, a
/// MEMS sample out of its format's range, …), naming the field.
Result<AnalysedPoint> analyse_point(const PointSignals& records,
                                    const ReferenceAtFrequency& reference, double frequency_hz,
                                    const engine::PositionSpec& position,
                                    const engine::QualityLimits& limits);

/// Where a point goes in its session.
struct PointSlot {
    std::int64_t session_id = 0;
    std::int64_t position_id = 0;
    double frequency_hz = 0.0;
    int attempt = 1;
};

/// Stores the raw records durably, then inserts the point (store::insert_point: one transaction
/// with its audit row). `extra_json` is kept with the point (e.g. the drive level). Returns the
/// point's id.
Result<std::int64_t> commit_point(store::Database& db, const store::Actor& actor,
                                  const PointSlot& slot, const AnalysedPoint& point,
                                  const std::string& extra_json = "{}");

/// The records of a stored point back as numbers (for exporting a run directory).
Result<PointSignals> load_point_signals(store::Database& db, const store::Point& point);

} // namespace triaxcal::session
