// Propagation of distributions by Monte Carlo (JCGM 101:2008): fixed or adaptive (§7.9) trial
// counts, correlated normal inputs, reproducible seeds, probabilistically symmetric and shortest
// coverage intervals, and the §8 validation of a GUM framework result.
#pragma once

#include <triaxcal/engine/distributions.hpp>
#include <triaxcal/engine/gum.hpp>
#include <triaxcal/engine/result.hpp>

#include <Eigen/Core>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::engine {

struct McInput {
    std::string name;
    Distribution distribution;
};

struct McOptions {
    std::size_t trials = 1'000'000;  ///< fixed trial count (when not adaptive)
    bool adaptive = false;           ///< JCGM 101 §7.9
    int significant_digits = 2;      ///< adaptive: digits of u and interval to stabilise
    std::size_t max_trials = 50'000'000;
    std::uint64_t seed = 1;
    double coverage_probability = 0.95;
    bool keep_values = false;        ///< keep every output value (sorted) in the result
    const std::atomic<bool>* cancel = nullptr; ///< checked between blocks
};

struct McOutput {
    std::string name;
    double mean = 0.0;
    double u = 0.0;
    double interval_symmetric_low = 0.0;
    double interval_symmetric_high = 0.0;
    double interval_shortest_low = 0.0;
    double interval_shortest_high = 0.0;
    std::vector<double> values; ///< sorted, when keep_values
};

struct McResult {
    std::vector<McOutput> outputs;
    std::size_t trials = 0;
    bool converged = true;       ///< adaptive: stabilised before max_trials
    Eigen::MatrixXd correlation; ///< of the outputs
};

/// Runs the model over `trials` draws of the inputs. input_correlation (inputs × inputs, or
/// empty) may only couple normal inputs (they are drawn as one multivariate normal); coupling any
/// other distribution is an error naming the pair.
Result<McResult> run_monte_carlo(std::span<const McInput> inputs,
                                 const Eigen::MatrixXd& input_correlation,
                                 std::span<const std::string> output_names,
                                 const ModelFunction& model, const McOptions& options = {});

/// JCGM 101 §8: the GUM interval y ± U is validated when both end-point differences with the
/// Monte Carlo (probabilistically symmetric) interval are within the numerical tolerance δ of
/// u(y) stated to n_dig significant digits.
struct GumValidation {
    bool validated = false;
    double delta = 0.0;
    double d_low = 0.0;
    double d_high = 0.0;
};

GumValidation validate_gum(const GumOutput& gum, const McOutput& mc, int significant_digits = 2);

/// Probabilistically symmetric and shortest 100p % intervals of sorted values (JCGM 101 §7.7).
struct CoverageInterval {
    double low = 0.0;
    double high = 0.0;
};
CoverageInterval symmetric_interval(std::span<const double> sorted, double p);
CoverageInterval shortest_interval(std::span<const double> sorted, double p);

} // namespace triaxcal::engine
