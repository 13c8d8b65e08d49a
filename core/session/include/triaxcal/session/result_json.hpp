// The result file (FORMATS.md §6, `triaxcal-result/1`): a session's evaluation as JSON, and the
// reader that checks one. Tests, lab scripts and the certificate read results back through it.
//
// Numbers: Qt 6 writes every double in the shortest form that reads back exactly, so S, u_S,
// U_S and everything else round-trip bit for bit (except -0, written as 0). A non-finite number
// (an infinite degree of freedom) is written as null.
//
// Fields beyond §6 (optional; a reader of §6 ignores them):
//  - top level: "session" {uuid, seed (decimal string, 64 bits exactly), revision},
//    "not_evaluated" [{frequency_hz, accepted_positions, reason}];
//  - per frequency: "k_S" (each element's own coverage factor; "k" is the largest of them),
//    "nu_eff" (null = infinite), "gum_not_validated" ["Sxy", …] (the elements JCGM 101 §8 did
//    not validate), "mc"."run" and "mc"."seed", "reference" {U_rel_percent, k, source};
//    budget lines carry "value" and "share" as well;
//  - per position: "attempt", "point_id", "name" (its name in the budget), "used" (false at a
//    frequency that was not evaluated; "A" and "apparent_sensitivity" are then absent when the
//    plane is not characterised there); "quality" also has "reference" and "mems" [x, y, z]
//    with every figure;
//  - per rejected attempt: "tilt_deg", "attempt", "point_id".
// "quality" of a position: thd_percent and snr_db of the MEMS axis with the largest output
// (the one the quality gate judges), clipped if the reference or any MEMS axis clipped, gaps
// the MEMS record's missing samples.
#pragma once

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/types.hpp>
#include <triaxcal/session/evaluation.hpp>

#include <Eigen/Core>
#include <QJsonObject>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::session {

inline constexpr std::string_view result_format = "triaxcal-result/1";
inline constexpr std::string_view result_unit = "LSB/(m/s^2)";

/// The result file of an evaluation: its frequencies, accepted points ("positions") and
/// rejected attempts ("rejected"), all taken from `evaluation`.
QJsonObject result_to_json(const SessionEvaluation& evaluation);

/// Writes `result` (indented) to `path` atomically (QSaveFile): the file is whole or untouched.
Result<bool> write_result_file(const QString& path, const QJsonObject& result);

// ------------------------------------------------------------------------------ reading back

struct ResultBudgetLine {
    std::string quantity; ///< "Sxx" … "Szz"
    std::string input;
    double u = 0.0;
    double c = 0.0;
    double contribution = 0.0;
};

struct ResultFrequency {
    double frequency_hz = 0.0;
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d u_S = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d U_S = Eigen::Matrix3d::Zero();
    double k = 0.0;
    double coverage_probability = 0.0;
    std::array<std::array<double, 2>, 3> transverse_percent{}; ///< x: {Sxy, Sxz}/Sxx, …
    std::array<double, 3> max_transverse_percent{};
    std::optional<Eigen::Matrix3d> mc_u_S; ///< null when the Monte Carlo was not run
    std::int64_t mc_trials = 0;
    bool gum_validated = false;
    int positions_used = 0;
    double condition_number = 0.0;
    std::vector<ResultBudgetLine> budget;
    std::optional<Eigen::Matrix3d> k_S;        ///< extension, when present
    std::vector<std::string> gum_not_validated; ///< extension, when present
};

struct ResultQuality {
    double thd_percent = 0.0;
    double snr_db = 0.0;
    bool clipped = false;
    std::int64_t gaps = 0;
};

struct ResultPosition {
    std::string plane;
    double tilt_deg = 0.0;
    double rotation_deg = 0.0;
    double frequency_hz = 0.0;
    double a_ref_rms = 0.0;
    std::optional<Vector3c> A; ///< absent only where "used" is false
    Eigen::Vector3d outputs_rms = Eigen::Vector3d::Zero();
    std::optional<Eigen::Vector3d> apparent_sensitivity; ///< as A
    std::optional<double> odr_hz_measured;              ///< null when not measured
    ResultQuality quality;
    bool used = true; ///< extension; true when absent
};

struct ResultRejected {
    std::string plane;
    double rotation_deg = 0.0;
    double frequency_hz = 0.0;
    std::string reason;
};

struct ResultDocument {
    std::string unit;
    engine::CorrectionModel model = engine::CorrectionModel::rotation;
    std::vector<ResultFrequency> frequencies;
    std::vector<ResultPosition> positions;
    std::vector<ResultRejected> rejected;
};

/// Checks and reads a result: the format and unit, every field of §6 with its type (numbers
/// finite where §6 needs a number; 3×3 matrices; [re, im] pairs). Errors name `source` and the
/// field, e.g. "result.json: frequencies[2].U_S[1][0]: expected a number, got a string".
/// Unknown fields are ignored.
Result<ResultDocument> result_from_json(const QJsonObject& json, const QString& source);
/// Reads a result file (JSON syntax errors give the offset).
Result<ResultDocument> read_result_file(const QString& path);

} // namespace triaxcal::session
