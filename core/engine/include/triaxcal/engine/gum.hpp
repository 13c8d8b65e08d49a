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
};

struct GumOptions {
    double coverage_probability = 0.9545;
    /// Central-difference step as a fraction of each input's u (METHOD.md §6).
    double step_fraction = 0.01;
};

struct GumResult {
    std::vector<GumOutput> outputs;
    Eigen::MatrixXd sensitivity; ///< outputs × inputs
    Eigen::MatrixXd covariance;  ///< of the outputs
    Eigen::MatrixXd correlation; ///< of the outputs
};

/// Evaluates the model at the input values and propagates their uncertainties.
/// input_correlation: inputs × inputs, or empty for independent inputs; it must be symmetric
/// with unit diagonal and positive semi-definite (an error names the offending pair).
Result<GumResult> evaluate_gum(std::span<const GumInput> inputs,
                               const Eigen::MatrixXd& input_correlation,
                               std::span<const std::string> output_names,
                               const ModelFunction& model, const GumOptions& options = {});

/// k = t_{ν}((1 + p)/2); ν = ∞ gives the normal quantile (2.0 for p = 0.9545 to 3 decimals).
double coverage_factor(double nu_eff, double coverage_probability);

/// Welch-Satterthwaite ν_eff = u⁴(y) / Σ (c_i u_i)⁴/ν_i.
double welch_satterthwaite(double u_y, std::span<const double> contributions,
                           std::span<const double> dofs);

/// Checks a correlation matrix: square, symmetric, unit diagonal, entries in [−1, 1], positive
/// semi-definite. The error names the first offending pair or says it is not PSD.
Result<bool> check_correlation(const Eigen::MatrixXd& correlation,
                               std::span<const std::string> names);

} // namespace triaxcal::engine
