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
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::engine {

struct McInput {
    std::string name;
    Distribution distribution;
};

struct McOptions {
    std::size_t trials = 1'000'000; ///< fixed trial count (when not adaptive)
    bool adaptive = false;          ///< JCGM 101 §7.9
    int significant_digits = 2;     ///< adaptive: digits of u and interval to stabilise
    std::size_t max_trials = 50'000'000;
    std::uint64_t seed = 1;
    double coverage_probability = 0.95;
    bool keep_values = false;                  ///< keep every output value (sorted) in the result
    const std::atomic<bool>* cancel = nullptr; ///< checked between blocks
    /// Progress: the trials done so far, added to after each block (another thread may read
    /// it at any time, e.g. a progress bar's timer).
    std::atomic<std::size_t>* trials_done = nullptr;
    /// Worker threads evaluating blocks of trials at the same time. Each block of trials draws
    /// from its own stream (the seed's generator jumped once per block), so the results are
    /// bit-identical for any thread count. With more than one thread the model is called
    /// concurrently and must be safe for that (no shared scratch state). 0: one per core.
    unsigned threads = 1;
    /// Adaptive: never stop before this many trials (rounded up to whole blocks). The §7.9 rule
    /// alone may stop after its minimum of two blocks when they happen to agree (≈ 0.5 % of
    /// seeds at n_dig = 2); METHOD.md §6 asks for at least 10⁵ trials.
    std::size_t min_trials = 0;
};

struct McOutput {
    std::string name;
    double mean = 0.0;
    double u = 0.0;
    double interval_symmetric_low = 0.0;
    double interval_symmetric_high = 0.0;
    double interval_shortest_low = 0.0;
    double interval_shortest_high = 0.0;
    std::vector<double> values;         ///< sorted, when keep_values
    double coverage_probability = 0.95; ///< the p of both intervals
};

/// y = f(x) for a block of `trials` trials at once, as structures of arrays: input i of trial t
/// is x[i·trials + t], and the model writes output j of trial t to y[j·trials + t] (y holds NaN
/// on entry, so an output the model forgets is reported). A model can then work across trials
/// (vectorised, its set-up paid once per call). The rules of ModelFunction apply: no state
/// between calls that changes results, and safe to call concurrently when threads > 1. A call
/// holds at most max(16, 32768 / inputs) trials (about 256 KiB of inputs), and no more than a
/// block.
using BlockModelFunction =
    std::function<void(std::size_t trials, std::span<const double> x, std::span<double> y)>;

/// Trials run in blocks of max(⌈100/(1−p)⌉, 10⁴) (JCGM 101 §7.9.4 b); cancellation is checked
/// and, when adaptive, the stopping rule applied after each block. Every output value is held
/// until the end (8 bytes per output and trial), as the final intervals use all of them; mean,
/// u and the correlations are accumulated block by block while the values are in cache (per
/// block, then the blocks combined in order, so the thread count does not change them).
struct McResult {
    std::vector<McOutput> outputs;
    std::size_t trials = 0;
    bool converged = true;       ///< adaptive: stabilised before max_trials
    Eigen::MatrixXd correlation; ///< of the outputs
    std::size_t block_size = 0;  ///< trials per block (adaptive runs stop at whole blocks)
};

/// Runs the model over `trials` draws of the inputs. input_correlation (inputs × inputs, or
/// empty) may only couple normal inputs (they are drawn as one multivariate normal); coupling any
/// other distribution is an error naming the pair.
Result<McResult> run_monte_carlo(std::span<const McInput> inputs,
                                 const Eigen::MatrixXd& input_correlation,
                                 std::span<const std::string> output_names,
                                 const ModelFunction& model, const McOptions& options = {});

/// The same with a model evaluated over blocks of trials. Each trial's inputs are the values
/// drawn for it by the ModelFunction overload with the same seed, so both give the same results
/// for models that compute the same outputs.
Result<McResult> run_monte_carlo(std::span<const McInput> inputs,
                                 const Eigen::MatrixXd& input_correlation,
                                 std::span<const std::string> output_names,
                                 const BlockModelFunction& model, const McOptions& options = {});

/// JCGM 101 §8: the GUM interval y ± U is validated when both end-point differences with the
/// Monte Carlo (probabilistically symmetric) interval are within the numerical tolerance δ of
/// u(y) stated to n_dig significant digits.
struct GumValidation {
    bool validated = false;
    double delta = 0.0;
    double d_low = 0.0;
    double d_high = 0.0;
    std::string note; ///< why the comparison could not be made, when it could not
};

/// d_low = |y − U − y_low|, d_high = |y + U − y_high| with δ from the GUM u(y). Not validated
/// (with a note) when the two coverage probabilities differ.
GumValidation validate_gum(const GumOutput& gum, const McOutput& mc, int significant_digits = 2);

/// JCGM 101 §7.9.2: with u written as c·10^l, c an integer of n_dig digits, δ = ½·10^l
/// (u = 0.0123, n_dig = 2 → δ = 0.0005). Zero for u ≤ 0.
double numerical_tolerance(double u, int significant_digits);

/// Probabilistically symmetric and shortest 100p % intervals of sorted values (JCGM 101 §7.7):
/// q = ⌊pM + ½⌋ (clamped to [1, M − 1]); symmetric [y_(r), y_(r+q)] with r = ⌈(M − q)/2⌉;
/// shortest: the r in 1 … M − q with the least y_(r+q) − y_(r) (the first one on ties).
/// Only the M − q smallest and the M − q largest values are read. NaN for no values.
struct CoverageInterval {
    double low = 0.0;
    double high = 0.0;
};
CoverageInterval symmetric_interval(std::span<const double> sorted, double p);
CoverageInterval shortest_interval(std::span<const double> sorted, double p);

/// Reorders values so that the two functions above read them as if sorted: the M − q smallest
/// and the M − q largest in order, the middle in no particular order. O(M) for large M (about
/// a fortieth of a full std::sort at 10⁶ values); what run_monte_carlo does unless keep_values
/// (which sorts all values, by radix sort).
void order_tails(std::vector<double>& values, double p);
void order_tails(std::span<double> values, double p);

} // namespace triaxcal::engine
