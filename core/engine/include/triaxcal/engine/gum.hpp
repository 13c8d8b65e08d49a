// The GUM uncertainty framework (JCGM 100:2008) over any model function: sensitivity
// coefficients by central differences with steps scaled to each input's uncertainty,
// correlated inputs, several outputs with their covariance, Welch-Satterthwaite effective
// degrees of freedom and the Student-t coverage factor.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::engine {

/// y = f(x): writes every output for the input vector x. Must not keep state between calls
/// that changes results.
using ModelFunction = std::function<void(std::span<const double> x, std::span<double> y)>;

struct GumInput {
    std::string name;
    double value = 0.0;
    double u = 0.0;
    double dof = std::numeric_limits<double>::infinity();
};

struct BudgetLine {
    std::string input;
    double value = 0.0;
    double u = 0.0;
    double c = 0.0;            ///< sensitivity coefficient ∂y/∂x
    double contribution = 0.0; ///< c·u (signed)
    double share = 0.0;        ///< (c·u)² / u(y)², the fraction of the variance (uncorrelated)
};

struct GumOutput {
    std::string name;
    double estimate = 0.0;
    double u = 0.0;
    double nu_eff = std::numeric_limits<double>::infinity();
    double k = 2.0;
    double U = 0.0; ///< k·u
    double interval_low = 0.0;
    double interval_high = 0.0;
    std::vector<BudgetLine> budget;
    double coverage_probability = 0.9545; ///< the p that k and the interval are for
};

struct GumOptions {
    double coverage_probability = 0.9545;
    /// Central-difference step as a fraction of each input's u (METHOD.md §6). An input with
    /// u = 0 is differentiated with a step of ∛ε·|x| (∛ε if x = 0) so that its c is reported.
    double step_fraction = 0.01;
    /// Adds the next-order terms of the note to JCGM 100 §5.1.2 (normal inputs):
    /// Σ_i Σ_j [½(∂²f/∂x_i∂x_j)² + ∂f/∂x_i·∂³f/∂x_i∂x_j²]·u²(x_i)·u²(x_j), extended to output
    /// covariances, with the derivatives by finite differences with the same steps (2n² + 2n
    /// more model calls). Needs uncorrelated inputs. The budget lines keep the
    /// first-order c; the extra variance is taken with infinite degrees of freedom.
    bool higher_order = false;
};

struct GumResult {
    std::vector<GumOutput> outputs;
    Eigen::MatrixXd sensitivity; ///< outputs × inputs
    Eigen::MatrixXd covariance;  ///< of the outputs
    Eigen::MatrixXd correlation; ///< of the outputs
};

/// Evaluates the model at the input values and propagates their uncertainties
/// (u²(y) = c·V·cᵀ with V = D·R·D, D = diag(u)).
/// input_correlation: inputs × inputs, or empty for independent inputs; it must be symmetric
/// with unit diagonal and positive semi-definite (an error names the offending pair).
///
/// ν_eff with correlated inputs: JCGM 100 gives Welch-Satterthwaite for independent inputs
/// only. With a_i = c_i·u_i and g_i = Σ_j r_ij·a_j (so that u²(y) = Σ a_i·g_i), the variance of
/// the estimate u²(y), when each u_i² is an independent estimate with ν_i degrees of freedom
/// and the r_ij are known, is 2·Σ (a_i·g_i)²/ν_i; matching it to a scaled χ² gives
/// ν_eff = u⁴(y) / Σ (a_i·g_i)²/ν_i. Without correlations g_i = a_i and this is eq. (G.2b).
/// Unlike eq. (G.2b) with the correlated u(y) in the numerator it does not collapse when
/// correlated contributions cancel (y = x₁ − x₂ with r = 0.99 and ν₁ = ν₂ = 10 gives 20).
/// It is computed through welch_satterthwaite() with contributions √|a_i·g_i|.
Result<GumResult> evaluate_gum(std::span<const GumInput> inputs,
                               const Eigen::MatrixXd& input_correlation,
                               std::span<const std::string> output_names,
                               const ModelFunction& model, const GumOptions& options = {});

/// k = t_{ν}((1 + p)/2); ν = ∞ gives the normal quantile (2.0 for p = 0.9545 to 3 decimals).
double coverage_factor(double nu_eff, double coverage_probability);

/// Welch-Satterthwaite ν_eff = u⁴(y) / Σ (c_i u_i)⁴/ν_i (JCGM 100 eq. G.2b). Terms with
/// infinite ν_i drop out; returns ∞ when nothing remains (or u_y = 0).
double welch_satterthwaite(double u_y, std::span<const double> contributions,
                           std::span<const double> dofs);

/// Checks a correlation matrix: square, symmetric, unit diagonal, entries in [−1, 1], positive
/// semi-definite. The error names the first offending pair or says it is not PSD.
Result<bool> check_correlation(const Eigen::MatrixXd& correlation,
                               std::span<const std::string> names);

} // namespace triaxcal::engine
