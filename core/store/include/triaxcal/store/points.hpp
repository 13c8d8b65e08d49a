// Measured points: one row per attempt at a planned (position, frequency) of a session, with
// the fit results the evaluation needs, the quality figures, the verdict and the raw records it
// came from. Points are never changed (an accepted point may later be rejected, with a reason)
// nor deleted.
//
// "Measured twice" is impossible: (session, position, frequency, attempt) is unique, at most one
// attempt per (session, position, frequency) is accepted, a point must be at a planned position
// and frequency of its session, attempts are numbered 1, 2, … without gaps, and points are only
// added while the session is running. Resume is next_point(): the first planned (position,
// frequency) in measuring order (positions by order_index, frequencies in sweep order) with no
// accepted point and fewer than max_attempts attempts.
#pragma once

#include <triaxcal/engine/calibration.hpp>
#include <triaxcal/engine/quality.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/raw_records.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

enum class PointStatus { accepted, rejected };
std::string_view to_string(PointStatus status);

struct PointQuality {
    engine::QualityFigures reference;           ///< of the reference record
    std::array<engine::QualityFigures, 3> mems; ///< of the MEMS axes x, y, z
};

struct Point {
    std::int64_t id = 0; ///< set by the store
    std::int64_t session_id = 0;
    std::int64_t position_id = 0;
    double frequency_hz = 0.0; ///< exactly one of the session's frequencies
    int attempt = 1;           ///< 1, 2, … (next_point() says which)
    PointStatus status = PointStatus::accepted;
    std::string reject_reason; ///< required when rejected
    /// The fit results. On write plane_id, rotation_deg, axes and id are ignored (they are the
    /// position's); on read they are filled from the position ("<plane>_r<rotation>" ids are
    /// left to the engine). Non-finite values are refused except dof_fit and mounting_dof,
    /// which may be infinite.
    engine::PositionMeasurement measurement;
    std::optional<double> odr_hz_measured;
    PointQuality quality;
    std::optional<RawRecord> reference_raw; ///< required when accepted
    std::optional<RawRecord> mems_raw;      ///< required when accepted
    std::string extra_json = "{}"; ///< anything else the sequencer keeps (drive level, …)
    std::string committed_at;      ///< set by the store
};

/// Records a point: registers its raw records (which must already be stored, see
/// raw_records.hpp) and inserts the row and its audit entry in one transaction. Refuses a
/// duplicate, an attempt out of sequence, a second accepted point, a point outside the plan, a
/// session that is not running. Returns the id.
Result<std::int64_t> insert_point(Database& db, const Actor& actor, const Point& point);
/// Rejects an accepted point after the fact (e.g. at review); Actor::reason is the reason. The
/// (position, frequency) can then be measured again.
Result<bool> reject_point(Database& db, const Actor& actor, std::int64_t point_id);

Result<Point> get_point(Database& db, std::int64_t id);

enum class PointSelection { all, accepted, rejected };
/// The session's points in measuring order (position order, sweep order, attempt).
Result<std::vector<Point>> list_points(Database& db, std::int64_t session_id,
                                       PointSelection selection = PointSelection::all);
/// The accepted points at one frequency as the engine's inputs, in position order.
Result<std::vector<engine::PositionMeasurement>>
accepted_measurements(Database& db, std::int64_t session_id, double frequency_hz);

struct NextPoint {
    std::int64_t position_id = 0;
    int position_index = 0; ///< order_index of the position
    double frequency_hz = 0.0;
    int frequency_index = 0; ///< index in the sweep
    int attempt = 1;         ///< the attempt number to record
};
/// The next point to measure, or nothing when every planned point is accepted or given up.
Result<std::optional<NextPoint>> next_point(Database& db, std::int64_t session_id);

} // namespace triaxcal::store
