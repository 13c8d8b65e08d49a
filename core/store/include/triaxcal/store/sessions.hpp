// Calibration sessions: what is calibrated, how (the plan, the rig, the budget, the correction
// model, the seed), by whom, in which state; with the planned frequencies (sweep order) and
// positions (plane, rotation, axis permutation, mounting order). Points measured in a session
// are in points.hpp; a point belongs to a planned (position, frequency).
//
// States: planned → running ⇄ paused; running → completed | aborted | failed; failed → running
// (resume after the fault is fixed) | aborted; planned | paused → aborted. completed and aborted
// are final. started_at is set on the first start, finished_at on completed/aborted/failed.
#pragma once

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

enum class SessionState { planned, running, paused, completed, aborted, failed };
std::string_view to_string(SessionState state);
Result<SessionState> parse_session_state(std::string_view text);
bool is_allowed_transition(SessionState from, SessionState to);

struct PositionPlan {
    std::int64_t plane_id = 0;
    double rotation_deg = 0.0;                          ///< ω
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); ///< signed permutation (frames.hpp)
    std::optional<std::int64_t> characterisation_id;    ///< the plane characterisation used
};

struct NewSession {
    std::string uuid; ///< empty: the store makes one
    std::int64_t device_id = 0;
    std::optional<std::int64_t> customer_id;
    std::optional<std::int64_t> reference_calibration_id;
    std::int64_t operator_id = 0;
    engine::CorrectionModel model = engine::CorrectionModel::rotation;
    std::uint64_t seed = 0; ///< stored bit for bit in a signed 64-bit column
    int max_attempts = 3;   ///< attempts per point before it is given up (>= 1)
    std::string plan_json = "{}";
    std::string rig_config_json = "{}";
    std::string budget_defaults_json = "{}";
    std::vector<double> frequencies_hz;  ///< sweep order; distinct, > 0, at least one
    std::vector<PositionPlan> positions; ///< mounting order; at least one
};

struct Session {
    std::int64_t id = 0;
    std::string uuid;
    std::int64_t device_id = 0;
    std::optional<std::int64_t> customer_id;
    std::optional<std::int64_t> reference_calibration_id;
    std::int64_t operator_id = 0;
    SessionState state = SessionState::planned;
    std::string state_reason; ///< why it was paused, aborted or failed (the last Actor::reason)
    engine::CorrectionModel model = engine::CorrectionModel::rotation;
    std::uint64_t seed = 0;
    int max_attempts = 3;
    std::string plan_json;
    std::string rig_config_json;
    std::string budget_defaults_json;
    std::string created_at;
    std::optional<std::string> started_at;
    std::optional<std::string> finished_at;
    std::vector<double> frequencies_hz; ///< sweep order
};

struct Position {
    std::int64_t id = 0;
    std::int64_t session_id = 0;
    int order_index = 0; ///< 0, 1, 2, … in mounting order
    std::int64_t plane_id = 0;
    std::string plane_code; ///< the plane's code, e.g. "P35"
    double tilt_deg = 0.0;  ///< the plane's tilt
    double rotation_deg = 0.0;
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    std::optional<std::int64_t> characterisation_id;
};

/// Creates the session in state planned with its frequencies and positions (one transaction,
/// one audit row holding all of it). Returns the id.
Result<std::int64_t> create_session(Database& db, const Actor& actor, const NewSession& session);
Result<Session> get_session(Database& db, std::int64_t id);
Result<std::optional<Session>> find_session(Database& db, std::string_view uuid);
/// Positions in mounting order.
Result<std::vector<Position>> list_positions(Database& db, std::int64_t session_id);

/// Moves the session to `to` if is_allowed_transition; Actor::reason becomes state_reason.
/// Setting the state it already has is a no-op (no audit row).
Result<bool> set_session_state(Database& db, const Actor& actor, std::int64_t session_id,
                               SessionState to);

/// The operator's "re-measure": gives every point the session gave up (rejected max_attempts
/// times, none accepted) `extra_attempts` more attempts. The session's max_attempts grows by
/// that many (audited with Actor::reason) and a completed or failed session is paused again,
/// so that run_calibration measures those points (and only those) and a new evaluation makes a
/// new result revision. Refused, saying why: an aborted session, one with a certificate that
/// was issued (reissue instead), one with no given-up point. Returns how many points reopen.
Result<int> remeasure_given_up_points(Database& db, const Actor& actor, std::int64_t session_id,
                                      int extra_attempts = 1);
/// Replaces the session's budget defaults (before an evaluation), audited.
Result<bool> set_session_budget_defaults(Database& db, const Actor& actor, std::int64_t session_id,
                                         std::string_view json);
/// Sets the characterisation a position uses, once (it must be of the position's plane).
Result<bool> set_position_characterisation(Database& db, const Actor& actor,
                                           std::int64_t position_id,
                                           std::int64_t characterisation_id);

struct SessionProgress {
    int planned = 0;  ///< positions × frequencies
    int accepted = 0; ///< (position, frequency) pairs with an accepted point
    int given_up = 0; ///< pairs rejected max_attempts times, none accepted
    int attempts = 0; ///< every point row, accepted or rejected
    int remaining() const { return planned - accepted - given_up; }
};
Result<SessionProgress> session_progress(Database& db, std::int64_t session_id);

struct SessionSummary {
    Session session;
    SessionProgress progress;
    std::string device_label; ///< "manufacturer model serial"
};

struct SessionFilter {
    std::vector<SessionState> states; ///< empty: any
    std::size_t limit = 0;            ///< 0: all
};
/// Newest first (by finished_at for finished sessions, else created_at): "resumable" is
/// states {running, paused, failed}, "recent calibrations" is {completed}.
Result<std::vector<SessionSummary>> list_sessions(Database& db, const SessionFilter& filter = {});

} // namespace triaxcal::store
