// The uncertainty workbench's measurement models (FORMATS.md §7, `triaxcal-model/1`): outputs
// written as expressions (muParser) over named inputs, each input a JCGM 101 §6.4 distribution
// with optional degrees of freedom, correlations, the coverage probability and the Monte Carlo
// settings. evaluate_model() runs the same GUM framework (gum.hpp) and Monte Carlo
// (montecarlo.hpp) as the calibrations, with the JCGM 101 §8 comparison, and the result is
// written as the output JSON of §7.
#pragma once

#include <triaxcal/engine/distributions.hpp>
#include <triaxcal/engine/gum.hpp>
#include <triaxcal/engine/montecarlo.hpp>
#include <triaxcal/engine/result.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::engine {

struct ModelOutput {
    std::string name;
    std::string expression; ///< muParser syntax over the inputs' names
};

struct ModelInputSpec {
    std::string name;
    Distribution distribution;
    /// Degrees of freedom for the GUM framework (∞: known exactly). A `t` input without its own
    /// `dof` takes the distribution's.
    double dof = std::numeric_limits<double>::infinity();
};

struct ModelCorrelation {
    std::string first;
    std::string second;
    double r = 0.0;
};

struct ModelMcSettings {
    std::size_t trials = 1'000'000; ///< fixed trial count (when not adaptive)
    std::uint64_t seed = 1;
    bool adaptive = false;               ///< JCGM 101 §7.9: trials until n_dig digits are stable
    int significant_digits = 2;          ///< n_dig of §7.9 and of the §8 comparison
    std::size_t max_trials = 50'000'000; ///< adaptive: give up (not converged) beyond this
};

/// A whole model file. Names are muParser identifiers ([A-Za-z_][A-Za-z0-9_]*), unique across
/// inputs and outputs, and none of the reserved names (the functions, `pi`, `_pi`, `_e`).
struct UncertaintyModel {
    std::vector<ModelOutput> outputs;   ///< in file order
    std::vector<ModelInputSpec> inputs; ///< in file order
    std::vector<ModelCorrelation> correlations;
    double coverage_probability = 0.95;
    ModelMcSettings mc;
    bool higher_order = false; ///< GUM: the JCGM 100 §5.1.2 next-order terms (`gum.higher_order`)
    std::string title;         ///< optional, shown by the workbench and its PDF
};

/// One thing wrong with a model, precise enough for an editor to point at it.
struct ModelProblem {
    /// Where: "outputs.Y", "inputs.X1.sd", "correlations[2]", "coverage_probability", "mc.trials",
    /// or "" for the file as a whole.
    std::string field;
    /// For an expression: the 0-based character (UTF-8 byte) position in it; −1 otherwise.
    int position = -1;
    /// For a JSON syntax error: 1-based line and column in the file; 0 otherwise.
    int line = 0;
    int column = 0;
    std::string message; ///< what is wrong and what to do
};

/// "outputs.Y, position 7: unknown name 'X3' …" (the form the Error messages use).
std::string describe(const ModelProblem& problem);

/// Reads a `triaxcal-model/1` file. Every problem found is reported (not only the first), each
/// naming its field; `source` (the file name) starts the Error message, which lists them all.
/// Unknown top-level or per-input fields are refused (a misspelt "sd" must not go unnoticed).
struct ParsedModel {
    std::optional<UncertaintyModel> model; ///< set when there is no problem
    std::vector<ModelProblem> problems;
};
ParsedModel read_model_json(std::string_view text);
Result<UncertaintyModel> parse_model_json(std::string_view text, std::string_view source);

/// The model as a `triaxcal-model/1` file (what read_model_json reads back unchanged). Each
/// distribution is written with the parameters of §7.
std::string model_to_json(const UncertaintyModel& model);

/// The parameter names of a distribution in a model file, in order: e.g. {"low", "high"} for
/// rectangular, {"mean", "sd"} for normal, {"shape", "scale"} for gamma.
std::span<const std::string_view> distribution_parameters(DistributionKind kind);
/// The file's name of a distribution ("rectangular", "t", …) and back.
std::string_view distribution_file_name(DistributionKind kind);
std::optional<DistributionKind> distribution_from_file_name(std::string_view name);
/// Every distribution kind, in the order of FORMATS.md §7.
std::span<const DistributionKind> all_distribution_kinds();
/// The distribution from its §7 parameters in order (see distribution_parameters), validated.
Result<Distribution> make_distribution(DistributionKind kind, std::span<const double> parameters);
/// The parameters of a distribution in the order of distribution_parameters().
std::vector<double> distribution_parameter_values(const Distribution& distribution);

/// Every problem of a model that is not a JSON matter: names (valid, unique, not reserved),
/// expressions (syntax, with the position; names that are not inputs; an empty expression),
/// correlations (unknown or repeated pairs, |r| > 1, a matrix that is not positive
/// semi-definite, correlating an input that is not normal when Monte Carlo must draw it),
/// coverage probability in (0, 1), trial count and digits. Empty when the model can run.
std::vector<ModelProblem> check_model(const UncertaintyModel& model);

/// The names an expression uses that are not functions or constants (in order of first use);
/// the editor offers to add the unknown ones as inputs. Nothing when it does not parse.
std::vector<std::string> names_used(std::string_view expression);

/// The model's outputs compiled once (muParser bytecode) for many evaluations. Copyable handle;
/// evaluation is thread-safe (each thread takes its own parsers from a pool).
class CompiledModel {
public:
    /// Checks (check_model) and compiles; the error lists every problem.
    static Result<CompiledModel> compile(const UncertaintyModel& model);

    std::span<const std::string> input_names() const;
    std::span<const std::string> output_names() const;
    /// y = f(x) for one trial (x in input order, y in output order).
    void evaluate(std::span<const double> x, std::span<double> y) const;
    /// The Monte Carlo's block form (montecarlo.hpp BlockModelFunction layout).
    void evaluate_block(std::size_t trials, std::span<const double> x, std::span<double> y) const;
    ModelFunction function() const;
    BlockModelFunction block_function() const;

    struct State;

private:
    std::shared_ptr<State> state_;
};

struct ModelOutputResult {
    GumOutput gum;            ///< estimate, u, ν_eff, k, U, interval, budget
    McOutput mc;              ///< mean, u, both intervals (values when keep_values)
    GumValidation validation; ///< JCGM 101 §8 at mc.significant_digits
};

struct ModelResult {
    std::vector<ModelOutputResult> outputs; ///< in the model's order
    Eigen::MatrixXd gum_correlation;        ///< of the outputs
    Eigen::MatrixXd mc_correlation;
    std::size_t trials = 0;
    bool converged = true; ///< adaptive: stabilised before max_trials
    std::uint64_t seed = 1;
    bool higher_order = false;
};

struct EvaluateOptions {
    /// Overrides of the file's settings (`--trials`, `--seed`); trials also turns adaptive off.
    std::optional<std::size_t> trials = std::nullopt;
    std::optional<std::uint64_t> seed = std::nullopt;
    bool keep_values = false; ///< keep the sorted Monte Carlo values (the histogram)
    unsigned threads = 0;     ///< Monte Carlo worker threads, 0: one per core
    const std::atomic<bool>* cancel = nullptr;
    std::atomic<std::size_t>* trials_done = nullptr; ///< progress, updated per block
};

/// GUM framework (first order, or with the higher-order terms when the model asks) and Monte
/// Carlo over the same model, and their comparison. Inputs enter the GUM framework with the
/// expectation and standard deviation of their distribution (JCGM 101 §6.4), the degrees of
/// freedom of the input, and the correlations.
Result<ModelResult> evaluate_model(const UncertaintyModel& model,
                                   const EvaluateOptions& options = {});

/// The output JSON of FORMATS.md §7, keyed by output name, in the model's order. Compatible
/// extensions: "U", "coverage_probability" and "correlations" (with the other outputs) in
/// "gum" and "mc", "share" in the budget lines, "validation" {delta, d_low, d_high, note} and
/// "converged" beside "gum_validated". Infinite ν_eff is written as null.
std::string model_result_to_json(const UncertaintyModel& model, const ModelResult& result);

} // namespace triaxcal::engine
