// Sensitivities (METHOD.md §5): apparent per-position sensitivities, the real 3×3 matrix with one
// unknown common phase per position, transverse figures and deviation from nominal.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/types.hpp>

#include <Eigen/Core>

#include <array>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::engine {

/// One position (plane α, rotation ω) at one frequency.
struct PositionObservation {
    std::string label;          ///< e.g. "P35 ω=45°", used in error messages
    Vector3c A;                 ///< axis accelerations, m/s² RMS phasors (phase vs a_ref)
    Vector3c outputs;           ///< o_k, RMS LSB phasors, phase in the MEMS clock
    Eigen::Vector3d u_outputs = Eigen::Vector3d::Ones(); ///< weights: standard u of each o_k
};

struct SolveOptions {
    int max_iterations = 500;
    /// On the phases, rad: stop when the largest change of a position's phase, or the distance
    /// still to go that the alternation's linear rate predicts, is below it. 1e-15 is machine
    /// precision; a Monte Carlo trial loses nothing with 1e-12 and is ~10 % faster.
    double tolerance = 1e-15;
    double max_condition = 1e3;   ///< above it the positions are called degenerate
};

struct SensitivitySolution {
    Eigen::Matrix3d S;              ///< LSB/(m/s²), rows = MEMS output axes
    std::vector<double> theta_rad;  ///< per position: MEMS clock phase vs the reference
    int iterations = 0;
    double condition_number = 0.0;  ///< of the positions' excitation directions
    double residual_rms = 0.0;      ///< weighted RMS of |e^{-iθ}o − S·A| / u
};

/// Solves o_p = e^{iθ_p}·S·A_p for the real S and the phases θ_p by alternating weighted least
/// squares (start θ_p from the axis with the largest output; S by least squares on the stacked
/// real and imaginary parts; θ_p = arg⟨S·A_p, o_p⟩; repeat until it settles). The common sign is
/// fixed by positive main sensitivities. Errors name what is missing: fewer than three
/// positions, or an axis direction the positions do not excite.
/// The alternation converges linearly; when it slows down (strongly coupled S and θ) it is
/// finished with a few Gauss-Newton steps on the same weighted objective, to machine precision on
/// noise-free data (iterations counts both kinds). A cold start that explains the outputs poorly
/// is retried with the other sign patterns of the main sensitivities, so that a sensor with an
/// inverted axis does not trap the alternation.
Result<SensitivitySolution> solve_sensitivity(std::span<const PositionObservation> positions,
                                              const SolveOptions& options = {});

/// The same, started from given phases θ_p (one per position, rad) instead of the largest output:
/// for Monte Carlo trials, start from the unperturbed solution's theta_rad. An empty span is a
/// cold start. (options has no default so that solve_sensitivity(positions, {}) stays
/// unambiguous.)
Result<SensitivitySolution> solve_sensitivity(std::span<const PositionObservation> positions,
                                              std::span<const double> theta_start,
                                              const SolveOptions& options);

/// The condition number of the positions' excitation directions (rows Re(e^{-iψ_p}·A_p), ψ_p the
/// phase of A_p's largest component, normalised to unit length) and, when it exceeds the limit,
/// an error naming the orientation that is missing in the sensor frame. Fewer than three
/// positions, non-finite values or non-positive u_outputs are errors too.
Result<double> check_positions(std::span<const PositionObservation> positions,
                               double max_condition = 1e3);

/// The paper's apparent main sensitivities of one position: |o_k| / |A_k| (NaN where A_k = 0).
Eigen::Vector3d apparent_sensitivity(const PositionObservation& position);

struct TransverseFigures {
    /// ratio_percent[k] = {S_kj/S_kk, S_kl/S_kk}·100 with (j, l) the other two axes in order
    /// (x: y, z; y: x, z; z: x, y).
    std::array<std::array<double, 2>, 3> ratio_percent{};
    /// √(S_kj² + S_kl²)/S_kk·100
    std::array<double, 3> max_percent{};
    /// Direction of the maximum transverse sensitivity in the plane of axes j and l, degrees
    /// from axis j towards axis l.
    std::array<double, 3> direction_deg{};
};

TransverseFigures transverse_figures(const Eigen::Matrix3d& S);

struct NominalDeviation {
    Eigen::Vector3d percent; ///< (S_kk − S_nom)/S_nom·100
    Eigen::Vector3d db;      ///< 20·log10(S_kk/S_nom)
};

/// Main sensitivities against a nominal scale, e.g. 16384 LSB/g → 16384/9.80665 LSB/(m/s²).
NominalDeviation deviation_from_nominal(const Eigen::Matrix3d& S, double nominal_lsb_per_ms2);

} // namespace triaxcal::engine
