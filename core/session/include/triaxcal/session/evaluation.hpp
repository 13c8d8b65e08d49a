// Evaluating a stored calibration session (METHOD.md §5, §6): for every frequency of the sweep,
// the accepted points, the planes' characterisations at that frequency and the session's budget
// become one engine::CalibrationPoint, evaluated with the GUM framework and Monte Carlo; the
// results are saved as the session's latest result revision (store/results.hpp) and returned
// with everything a result file (FORMATS.md §6, result_json.hpp) needs.
//
// A frequency that cannot be evaluated (fewer than three accepted positions, positions that do
// not span the three axes, a plane characterised at other frequencies only, a reference
// certificate that does not cover it) is listed with the reason in not_evaluated, never dropped
// silently, and the other frequencies are still evaluated. Errors are kept for what concerns
// the whole session: no such session, a position with accepted points but no plane
// characterisation, unreadable budget defaults, cancellation, no frequency evaluated at all.
//
// Deterministic: the same session and options give bit-identical results; each frequency's
// Monte Carlo seed is frequency_seed(session.seed, index in the sweep).
#pragma once

#include <triaxcal/engine/calibration.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/results.hpp>
#include <triaxcal/store/sessions.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::session {

/// Reported before each frequency is evaluated.
struct EvaluationProgress {
    int frequency_index = 0; ///< 0-based, in sweep order
    int frequency_count = 0;
    double frequency_hz = 0.0;
};

struct EvaluationOptions {
    bool run_mc = true;            ///< false: GUM only (mc fields empty, gum_validated false)
    std::size_t trials = 100'000;  ///< Monte Carlo trials per frequency (JCGM 101: ≥ 10⁵)
    bool adaptive = false;         ///< JCGM 101 §7.9 adaptive Monte Carlo
    double coverage_probability = 0.9545;
    bool save = true;              ///< save the results as the session's latest revision
    std::function<void(const EvaluationProgress&)> progress;
    /// Set (from any thread) to stop; checked between frequencies and inside the Monte Carlo.
    const std::atomic<bool>* cancel = nullptr;
};

/// The reference certificate's uncertainty at a calibration frequency.
struct ReferenceUncertainty {
    double sensitivity_v_per_ms2 = 0.0;
    double U_rel_percent = 0.0;
    double k = 2.0;
    /// "tabulated": the certificate has this frequency; "larger neighbour": between two rows,
    /// the row with the larger standard uncertainty U/k (a certificate states nothing between
    /// its rows, so the conservative one is taken); "budget defaults": the session has no
    /// reference calibration and its budget's values are used.
    std::string source;
};

/// The certificate's values at `frequency_hz` (see ReferenceUncertainty::source); outside the
/// table an error naming the calibration and its range (no extrapolation).
Result<ReferenceUncertainty> reference_uncertainty_at(const store::ReferenceCalibration& calibration,
                                                      double frequency_hz);

/// The Monte Carlo seed of frequency `frequency_index` of a session seeded with `session_seed`
/// (SplitMix64 of both): deterministic, and different for every frequency of the sweep.
std::uint64_t frequency_seed(std::uint64_t session_seed, int frequency_index);

/// One accepted point as the result file shows it.
struct EvaluatedPoint {
    store::Point point;     ///< as stored
    std::string plane_code; ///< e.g. "P35"
    double tilt_deg = 0.0;
    std::string name;       ///< the position's name in the budget ("P35_r45"), when used
    bool used = false;      ///< its frequency was evaluated (the point is in that result)
    /// Corrected axis accelerations per unit a_ref (phase vs a_ref) and |o_k|/|A_k|: from the
    /// evaluation where it was used, else from the plane at the frequency when that is known.
    std::optional<Vector3c> A_relative;
    std::optional<Eigen::Vector3d> apparent_sensitivity;
};

struct FrequencyEvaluation {
    int frequency_index = 0;
    engine::CalibrationResult result; ///< everything the engine computed
    store::FrequencyResult stored;    ///< what was saved (budget_json and detail_json included)
    std::vector<std::int64_t> point_ids; ///< the accepted points used, in the engine's order
    std::uint64_t mc_seed = 0;
    ReferenceUncertainty reference;
};

struct NotEvaluated {
    double frequency_hz = 0.0;
    int frequency_index = 0;
    int accepted_positions = 0;
    std::string reason; ///< what is missing and what to do
};

struct SessionEvaluation {
    store::Session session;
    std::vector<store::Position> positions;      ///< mounting order
    std::vector<FrequencyEvaluation> frequencies; ///< the evaluated ones, sweep order
    std::vector<NotEvaluated> not_evaluated;      ///< the others, sweep order, with reasons
    std::vector<EvaluatedPoint> points;           ///< every accepted point, measuring order
    std::vector<store::Point> rejected;           ///< every rejected attempt, measuring order
    std::optional<int> revision;                  ///< the result revision saved
    EvaluationOptions options_used;               ///< without progress and cancel
};

/// Evaluates session `session_id` (see the top of this file) and, with options.save, saves the
/// results of the evaluated frequencies as the latest revision (actor and reason recorded).
Result<SessionEvaluation> evaluate_session(store::Database& db, const store::Actor& actor,
                                           std::int64_t session_id,
                                           const EvaluationOptions& options = {});

} // namespace triaxcal::session
