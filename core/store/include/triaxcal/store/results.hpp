// Results of a session per frequency: the sensitivity matrix S with its standard and expanded
// uncertainties, the Monte Carlo figures and the budget (FORMATS.md §6). Results come in
// revisions: save_results() replaces the latest revision while no certificate (not even a draft
// under review) refers to it, and starts a new one once one does, so the numbers a draft or an
// issued certificate states never change (a correction is a new revision on a new certificate).
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::store {

struct FrequencyResult {
    std::int64_t id = 0;                           ///< set by the store
    std::int64_t session_id = 0;                   ///< set by the store (save_results' argument)
    int revision = 0;                              ///< set by the store
    double frequency_hz = 0.0;                     ///< one of the session's frequencies
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();   ///< LSB/(m/s²)
    Eigen::Matrix3d u_S = Eigen::Matrix3d::Zero(); ///< standard uncertainties (GUM)
    Eigen::Matrix3d U_S = Eigen::Matrix3d::Zero(); ///< expanded
    double k = 2.0;
    double coverage_probability = 0.9545;
    std::optional<Eigen::Matrix3d> mc_u_S; ///< Monte Carlo standard uncertainties
    std::int64_t mc_trials = 0;
    bool gum_validated = false; ///< JCGM 101 §8 validation of the GUM result
    int positions_used = 0;
    double condition_number = 0.0;
    std::string budget_json = "[]"; ///< FORMATS.md §6 "budget" array
    /// Anything else of the result (transverse figures, intervals, the budget defaults used).
    std::string detail_json = "{}";
    std::string computed_at; ///< set by the store
};

/// Saves a complete set of results (at most one per frequency) for the session; returns the
/// revision written. Frequencies of the revision absent from `results` are removed from it.
Result<int> save_results(Database& db, const Actor& actor, std::int64_t session_id,
                         const std::vector<FrequencyResult>& results);
/// The results of a revision (default: the latest) in sweep order; empty when none saved.
Result<std::vector<FrequencyResult>> get_results(Database& db, std::int64_t session_id,
                                                 std::optional<int> revision = std::nullopt);
/// The latest revision, or nothing.
Result<std::optional<int>> latest_result_revision(Database& db, std::int64_t session_id);

} // namespace triaxcal::store
