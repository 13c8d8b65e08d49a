// The workbench's models (uncertainty_model.hpp): checks, muParser compilation, and the GUM
// framework and Monte Carlo over them. The JSON side is in model_json.cpp.
#include "model_expressions.hpp"
#include "text.hpp"

#include <triaxcal/engine/uncertainty_model.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

namespace triaxcal::engine {

namespace detail {

namespace {

double hypot2(double x, double y) {
    return std::hypot(x, y);
}
double pow2(double x, double y) {
    return std::pow(x, y);
}

} // namespace

void set_up_parser(mu::Parser& parser) {
    parser.DefineConst("pi", std::numbers::pi);
    parser.DefineFun("hypot", hypot2);
    parser.DefineFun("pow", pow2);
}

const std::set<std::string, std::less<>>& reserved_names() {
    static const std::set<std::string, std::less<>> names = [] {
        mu::Parser p;
        set_up_parser(p);
        std::set<std::string, std::less<>> s;
        for (const auto& [name, callback] : p.GetFunDef())
            s.insert(name);
        for (const auto& [name, value] : p.GetConst())
            s.insert(name);
        return s;
    }();
    return names;
}

bool valid_identifier(std::string_view name) {
    if (name.empty())
        return false;
    const auto alpha = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    };
    if (!alpha(name[0]))
        return false;
    return std::all_of(name.begin(), name.end(),
                       [&](char c) { return alpha(c) || (c >= '0' && c <= '9'); });
}

int assignment_position(std::string_view e) {
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (e[i] != '=')
            continue;
        if (i + 1 < e.size() && e[i + 1] == '=') { // ==
            ++i;
            continue;
        }
        const char before = i > 0 ? e[i - 1] : ' ';
        if (before == '<' || before == '>' || before == '!')
            continue;
        // +=, -=, *=, /= and plain = all assign.
        return static_cast<int>(
            before == '+' || before == '-' || before == '*' || before == '/' ? i - 1 : i);
    }
    return -1;
}

std::optional<ModelProblem> expression_problem(const std::string& field,
                                               std::string_view expression,
                                               const std::vector<std::string>& inputs) {
    const auto problem = [&](int position, std::string message) {
        return ModelProblem{field, position, 0, 0, std::move(message)};
    };
    if (std::all_of(expression.begin(), expression.end(),
                    [](char c) { return c == ' ' || c == '\t'; }))
        return problem(-1, "the expression is empty: write the output as a formula of the "
                           "inputs, e.g. X1 + X2");
    if (const int at = assignment_position(expression); at >= 0)
        return problem(at, "'=' assigns, which an output must not do: write only the formula "
                           "(use == to compare)");
    mu::Parser p;
    set_up_parser(p);
    std::vector<double> values(inputs.size(), 1.0);
    try {
        // Names muParser refuses are reported by check_model and not passed here; the try
        // covers them all the same (an exception must never leave the engine).
        for (std::size_t i = 0; i < inputs.size(); ++i)
            p.DefineVar(inputs[i], &values[i]);
        p.SetExpr(std::string(expression));
        p.Eval();
        if (p.GetNumResults() != 1)
            return problem(-1, "one formula per output: a comma makes a list of " +
                                   std::to_string(p.GetNumResults()) + " values");
    } catch (const mu::Parser::exception_type& e) {
        const int end = static_cast<int>(expression.size());
        const int at = std::clamp(e.GetPos(), 0, std::max(0, end - 1));
        const std::string& token = e.GetToken();
        switch (e.GetCode()) {
        case mu::ecUNASSIGNABLE_TOKEN:
            if (valid_identifier(token)) {
                std::string known;
                for (std::size_t i = 0; i < inputs.size() && i < 12; ++i)
                    known += (i ? ", " : "") + inputs[i];
                return problem(at,
                               "unknown name '" + token +
                                   "': it is neither an input nor a "
                                   "function; add it as an input" +
                                   (known.empty() ? std::string() : " (inputs: " + known + ")"));
            }
            return problem(at, "unexpected '" + token + "'");
        case mu::ecUNEXPECTED_EOF:
            return problem(at, "the formula ends too early: an operand or ')' is missing");
        case mu::ecMISSING_PARENS:
            return problem(at, "a parenthesis is not closed");
        case mu::ecUNEXPECTED_PARENS:
            return problem(at, "unexpected ')'");
        case mu::ecTOO_FEW_PARAMS:
            return problem(at, "too few arguments for '" + token + "'");
        case mu::ecTOO_MANY_PARAMS:
            return problem(at, "too many arguments for '" + token + "'");
        default: {
            std::string m = e.GetMsg();
            if (!m.empty() && m.back() == '.')
                m.pop_back();
            return problem(at, m);
        }
        }
    }
    return std::nullopt;
}

} // namespace detail

namespace {

using detail::format_number;

constexpr std::array<DistributionKind, 10> kinds = {
    DistributionKind::normal,      DistributionKind::rectangular,
    DistributionKind::trapezoidal, DistributionKind::curvilinear_trapezoid,
    DistributionKind::triangular,  DistributionKind::arcsine,
    DistributionKind::student_t,   DistributionKind::exponential,
    DistributionKind::gamma,       DistributionKind::constant,
};

struct KindInfo {
    DistributionKind kind;
    std::string_view file_name;
    std::array<std::string_view, 3> parameters;
    std::size_t count;
};

constexpr std::array<KindInfo, 10> kind_info = {{
    {DistributionKind::normal, "normal", {"mean", "sd", ""}, 2},
    {DistributionKind::rectangular, "rectangular", {"low", "high", ""}, 2},
    {DistributionKind::trapezoidal, "trapezoidal", {"low", "high", "beta"}, 3},
    {DistributionKind::curvilinear_trapezoid,
     "curvilinear_trapezoid",
     {"mean", "halfwidth", "d"},
     3},
    {DistributionKind::triangular, "triangular", {"low", "high", ""}, 2},
    {DistributionKind::arcsine, "arcsine", {"mean", "halfwidth", ""}, 2},
    {DistributionKind::student_t, "t", {"mean", "scale", "dof"}, 3},
    {DistributionKind::exponential, "exponential", {"mean", "", ""}, 1},
    {DistributionKind::gamma, "gamma", {"shape", "scale", ""}, 2},
    {DistributionKind::constant, "constant", {"value", "", ""}, 1},
}};

const KindInfo& info(DistributionKind kind) {
    for (const KindInfo& k : kind_info)
        if (k.kind == kind)
            return k;
    return kind_info.back();
}

} // namespace

std::string describe(const ModelProblem& p) {
    std::string s = p.field.empty() ? std::string("the model") : p.field;
    if (p.line > 0)
        s += " (line " + std::to_string(p.line) + ", column " + std::to_string(p.column) + ")";
    if (p.position >= 0)
        s += ", position " + std::to_string(p.position + 1);
    return s + ": " + p.message;
}

std::span<const std::string_view> distribution_parameters(DistributionKind kind) {
    const KindInfo& k = info(kind);
    return {k.parameters.data(), k.count};
}

std::string_view distribution_file_name(DistributionKind kind) {
    return info(kind).file_name;
}

std::optional<DistributionKind> distribution_from_file_name(std::string_view name) {
    for (const KindInfo& k : kind_info)
        if (k.file_name == name)
            return k.kind;
    return std::nullopt;
}

std::span<const DistributionKind> all_distribution_kinds() {
    return kinds;
}

Result<Distribution> make_distribution(DistributionKind kind, std::span<const double> p) {
    if (p.size() != info(kind).count)
        return make_error(std::string(info(kind).file_name) + " takes " +
                          std::to_string(info(kind).count) + " parameters");
    switch (kind) {
    case DistributionKind::constant:
        if (!std::isfinite(p[0]))
            return make_error("constant: value must be a finite number");
        return Distribution::constant(p[0]);
    case DistributionKind::normal:
        return Distribution::normal(p[0], p[1]);
    case DistributionKind::rectangular:
        return Distribution::rectangular(p[0], p[1]);
    case DistributionKind::trapezoidal:
        return Distribution::trapezoidal(p[0], p[1], p[2]);
    case DistributionKind::curvilinear_trapezoid:
        return Distribution::curvilinear_trapezoid(p[0], p[1], p[2]);
    case DistributionKind::triangular:
        return Distribution::triangular(p[0], p[1]);
    case DistributionKind::arcsine:
        return Distribution::arcsine(p[0], p[1]);
    case DistributionKind::student_t:
        return Distribution::student_t(p[0], p[1], p[2]);
    case DistributionKind::exponential:
        return Distribution::exponential(p[0]);
    case DistributionKind::gamma:
        return Distribution::gamma(p[0], p[1]);
    }
    return make_error("unknown distribution");
}

std::vector<double> distribution_parameter_values(const Distribution& d) {
    const double all[3] = {d.a, d.b, d.c};
    return {all, all + info(d.kind).count};
}

std::vector<std::string> names_used(std::string_view expression) {
    struct Names {
        std::vector<std::string> seen;
        std::vector<std::unique_ptr<double>> storage;
    } names;
    mu::Parser p;
    detail::set_up_parser(p);
    p.SetVarFactory(
        [](const char* name, void* user) -> double* {
            auto* n = static_cast<Names*>(user);
            n->seen.emplace_back(name);
            n->storage.push_back(std::make_unique<double>(1.0));
            return n->storage.back().get();
        },
        &names);
    try {
        p.SetExpr(std::string(expression));
        p.Eval();
    } catch (const mu::Parser::exception_type&) {
        return {};
    }
    return names.seen; // the factory is called once per new name, in the order of parsing
}

std::vector<ModelProblem> check_model(const UncertaintyModel& m) {
    std::vector<ModelProblem> out;
    const auto add = [&](std::string field, std::string message) {
        out.push_back(ModelProblem{std::move(field), -1, 0, 0, std::move(message)});
    };
    const auto& reserved = detail::reserved_names();
    std::map<std::string, std::string, std::less<>> taken; // name → what has it
    const auto check_name = [&](const std::string& field, const std::string& name,
                                const char* what) {
        if (!detail::valid_identifier(name)) {
            add(field, "'" + name +
                           "' is not a valid name: use letters, digits and _, not "
                           "starting with a digit");
        } else if (reserved.contains(name)) {
            add(field, "'" + name +
                           "' is a function or constant of the formulas; choose "
                           "another name");
        } else if (auto it = taken.find(name); it != taken.end()) {
            add(field, "'" + name + "' is already the name of " + it->second);
        } else {
            taken.emplace(name, what);
        }
    };
    std::vector<std::string> input_names;  // all, for the correlation matrix
    std::vector<std::string> usable_names; // valid and unique, for the formulas
    for (const ModelInputSpec& in : m.inputs) {
        const std::size_t before = out.size();
        check_name("inputs." + in.name, in.name, "an input");
        input_names.push_back(in.name);
        if (out.size() == before)
            usable_names.push_back(in.name);
        if (auto ok = validate(in.distribution); !ok)
            add("inputs." + in.name, ok.error().message);
        else if (!std::isfinite(in.distribution.standard_uncertainty()))
            add("inputs." + in.name, "a t distribution needs dof > 2 for a standard "
                                     "uncertainty, which the GUM framework propagates");
        if (!(in.dof > 0.0))
            add("inputs." + in.name + ".dof", "degrees of freedom must be positive (leave "
                                              "them out for an exactly known input)");
    }
    if (m.outputs.empty())
        add("outputs", "the model has no output: add one, e.g. \"Y\": \"X1 + X2\"");
    for (const ModelOutput& o : m.outputs) {
        const std::string field = "outputs." + o.name;
        check_name(field, o.name, "an output");
        if (auto p = detail::expression_problem(field, o.expression, usable_names))
            out.push_back(std::move(*p));
    }
    // Correlations: known, distinct inputs, each pair once, |r| ≤ 1, then the matrix.
    const std::size_t n = m.inputs.size();
    Eigen::MatrixXd r =
        Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    bool matrix_ok = true;
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> pairs;
    const auto index_of = [&](const std::string& name) -> std::optional<std::size_t> {
        for (std::size_t i = 0; i < n; ++i)
            if (m.inputs[i].name == name)
                return i;
        return std::nullopt;
    };
    for (std::size_t c = 0; c < m.correlations.size(); ++c) {
        const ModelCorrelation& k = m.correlations[c];
        const std::string field = "correlations[" + std::to_string(c) + "]";
        const auto i = index_of(k.first);
        const auto j = index_of(k.second);
        if (!i || !j) {
            add(field, "'" + (!i ? k.first : k.second) + "' is not an input");
            matrix_ok = false;
            continue;
        }
        if (*i == *j) {
            add(field, "correlates '" + k.first + "' with itself");
            matrix_ok = false;
            continue;
        }
        if (!std::isfinite(k.r) || std::abs(k.r) > 1.0) {
            add(field, "r = " + format_number(k.r, 6) +
                           " is not a correlation coefficient "
                           "(−1 ≤ r ≤ 1)");
            matrix_ok = false;
            continue;
        }
        const auto key = std::minmax(*i, *j);
        if (auto [it, fresh] = pairs.emplace(key, c); !fresh) {
            add(field, "'" + k.first + "' and '" + k.second +
                           "' are already correlated in "
                           "correlations[" +
                           std::to_string(it->second) + "]");
            matrix_ok = false;
            continue;
        }
        r(static_cast<Eigen::Index>(*i), static_cast<Eigen::Index>(*j)) = k.r;
        r(static_cast<Eigen::Index>(*j), static_cast<Eigen::Index>(*i)) = k.r;
        if (k.r != 0.0) {
            for (const std::size_t idx : {*i, *j}) {
                const ModelInputSpec& in = m.inputs[idx];
                if (in.distribution.kind != DistributionKind::normal)
                    add(field, "'" + in.name + "' is " +
                                   std::string(distribution_file_name(in.distribution.kind)) +
                                   ": Monte Carlo draws correlated inputs as one multivariate "
                                   "normal, so only normal inputs may be correlated");
            }
            if (m.higher_order)
                add(field, "the higher-order terms of JCGM 100 §5.1.2 need uncorrelated "
                           "inputs: remove the correlation or turn gum.higher_order off");
        }
    }
    if (matrix_ok && !m.correlations.empty()) {
        if (auto ok = check_correlation(r, input_names); !ok)
            add("correlations", ok.error().message);
    }
    if (!(m.coverage_probability > 0.0 && m.coverage_probability < 1.0))
        add("coverage_probability", "must lie strictly between 0 and 1, e.g. 0.95");
    const double p = m.coverage_probability > 0.0 && m.coverage_probability < 1.0
                         ? m.coverage_probability
                         : 0.95;
    const auto min_trials = static_cast<std::size_t>(std::ceil(1.0 / (1.0 - p))) + 1;
    if (!m.mc.adaptive && m.mc.trials < min_trials)
        add("mc.trials", "at least " + std::to_string(min_trials) + " trials are needed for a " +
                             format_number(100.0 * p, 6) +
                             " % interval (JCGM 101 §7.2 asks "
                             "for at least 10⁴ times 1/(1 − p))");
    if (m.mc.significant_digits < 1 || m.mc.significant_digits > 6)
        add("mc.significant_digits", "must be 1 to 6 (JCGM 101 §7.9 uses 1 or 2)");
    if (m.mc.adaptive && m.mc.max_trials < 2 * 10'000)
        add("mc.max_trials", "must allow at least two blocks of 10⁴ trials");
    // The Monte Carlo keeps every output value until the end (8 bytes per output and trial):
    // a bound, so that a mistyped trial count is refused instead of exhausting the memory.
    constexpr std::size_t max_values = 200'000'000; // 1.6 GB
    const std::size_t limit = max_values / std::max<std::size_t>(1, m.outputs.size());
    const std::string too_many = "at most " + std::to_string(limit) + " trials for " +
                                 std::to_string(std::max<std::size_t>(1, m.outputs.size())) +
                                 " output(s): the Monte Carlo keeps every value (8 bytes per "
                                 "output and trial, 1.6 GB in all)";
    if (!m.mc.adaptive && m.mc.trials > limit)
        add("mc.trials", too_many);
    if (m.mc.adaptive && m.mc.max_trials > limit)
        add("mc.max_trials", too_many);
    return out;
}

// ---------------------------------------------------------------------------------------------
// The compiled model: a pool of evaluators, each with its own parsers over its own buffers.

namespace {

/// Trials per bulk evaluation: the input buffers stay in cache.
constexpr std::size_t chunk_trials = 4096;

struct Evaluator {
    std::vector<std::vector<double>> inputs;          // per input, chunk_trials values
    std::vector<std::unique_ptr<mu::Parser>> parsers; // per output
};

} // namespace

struct CompiledModel::State {
    std::vector<std::string> input_names;
    std::vector<std::string> output_names;
    std::vector<std::string> expressions;
    std::mutex mutex;
    std::vector<std::unique_ptr<Evaluator>> idle;

    std::unique_ptr<Evaluator> make() const {
        auto ev = std::make_unique<Evaluator>();
        ev->inputs.assign(input_names.size(), std::vector<double>(chunk_trials, 0.0));
        for (const std::string& e : expressions) {
            auto p = std::make_unique<mu::Parser>();
            detail::set_up_parser(*p);
            for (std::size_t i = 0; i < input_names.size(); ++i)
                p->DefineVar(input_names[i], ev->inputs[i].data());
            p->SetExpr(e);
            ev->parsers.push_back(std::move(p));
        }
        return ev;
    }
    std::unique_ptr<Evaluator> acquire() {
        {
            const std::lock_guard lock(mutex);
            if (!idle.empty()) {
                auto ev = std::move(idle.back());
                idle.pop_back();
                return ev;
            }
        }
        return make();
    }
    void release(std::unique_ptr<Evaluator> ev) {
        const std::lock_guard lock(mutex);
        idle.push_back(std::move(ev));
    }
};

Result<CompiledModel> CompiledModel::compile(const UncertaintyModel& model) {
    if (auto problems = check_model(model); !problems.empty()) {
        std::string m = "the model cannot be evaluated:";
        for (const ModelProblem& p : problems)
            m += "\n  " + describe(p);
        return make_error(std::move(m));
    }
    CompiledModel c;
    c.state_ = std::make_shared<State>();
    for (const ModelInputSpec& in : model.inputs)
        c.state_->input_names.push_back(in.name);
    for (const ModelOutput& o : model.outputs) {
        c.state_->output_names.push_back(o.name);
        c.state_->expressions.push_back(o.expression);
    }
    try { // the first evaluator parses every expression once (bytecode), and is kept
        auto ev = c.state_->make();
        for (auto& p : ev->parsers)
            p->Eval();
        c.state_->release(std::move(ev));
    } catch (const mu::Parser::exception_type& e) {
        return make_error("the model's formulas do not compile: " + e.GetMsg());
    }
    return c;
}

std::span<const std::string> CompiledModel::input_names() const {
    return state_->input_names;
}

std::span<const std::string> CompiledModel::output_names() const {
    return state_->output_names;
}

void CompiledModel::evaluate(std::span<const double> x, std::span<double> y) const {
    evaluate_block(1, x, y);
}

void CompiledModel::evaluate_block(std::size_t trials, std::span<const double> x,
                                   std::span<double> y) const {
    auto ev = state_->acquire();
    const std::size_t n = state_->input_names.size();
    const std::size_t m = state_->output_names.size();
    for (std::size_t off = 0; off < trials; off += chunk_trials) {
        const std::size_t count = std::min(chunk_trials, trials - off);
        for (std::size_t i = 0; i < n; ++i)
            std::copy_n(x.data() + i * trials + off, count, ev->inputs[i].data());
        for (std::size_t j = 0; j < m; ++j) {
            double* out = y.data() + j * trials + off;
            if (count == 1)
                *out = ev->parsers[j]->Eval();
            else
                ev->parsers[j]->Eval(out, static_cast<int>(count));
        }
    }
    state_->release(std::move(ev));
}

ModelFunction CompiledModel::function() const {
    return [self = *this](std::span<const double> x, std::span<double> y) {
        self.evaluate(x, y);
    };
}

BlockModelFunction CompiledModel::block_function() const {
    return [self = *this](std::size_t trials, std::span<const double> x, std::span<double> y) {
        self.evaluate_block(trials, x, y);
    };
}

// ---------------------------------------------------------------------------------------------

Result<ModelResult> evaluate_model(const UncertaintyModel& model_in,
                                   const EvaluateOptions& options) {
    UncertaintyModel model = model_in;
    if (options.trials) {
        model.mc.trials = *options.trials;
        model.mc.adaptive = false;
    }
    if (options.seed)
        model.mc.seed = *options.seed;
    auto compiled = CompiledModel::compile(model);
    if (!compiled)
        return compiled.error();
    const std::size_t n = model.inputs.size();
    const auto ni = static_cast<Eigen::Index>(n);
    Eigen::MatrixXd correlation;
    if (!model.correlations.empty()) {
        correlation = Eigen::MatrixXd::Identity(ni, ni);
        for (const ModelCorrelation& k : model.correlations) {
            Eigen::Index i = 0;
            Eigen::Index j = 0;
            for (std::size_t t = 0; t < n; ++t) {
                if (model.inputs[t].name == k.first)
                    i = static_cast<Eigen::Index>(t);
                if (model.inputs[t].name == k.second)
                    j = static_cast<Eigen::Index>(t);
            }
            correlation(i, j) = correlation(j, i) = k.r;
        }
    }
    std::vector<GumInput> gum_inputs;
    std::vector<McInput> mc_inputs;
    for (const ModelInputSpec& in : model.inputs) {
        const double dof =
            in.distribution.kind == DistributionKind::student_t ? in.distribution.c : in.dof;
        gum_inputs.push_back(
            {in.name, in.distribution.mean(), in.distribution.standard_uncertainty(), dof});
        mc_inputs.push_back({in.name, in.distribution});
    }
    GumOptions gum_options;
    gum_options.coverage_probability = model.coverage_probability;
    gum_options.higher_order = model.higher_order;
    auto gum = evaluate_gum(gum_inputs, correlation, compiled->output_names(), compiled->function(),
                            gum_options);
    if (!gum)
        return make_error("GUM framework: " + gum.error().message);
    McOptions mc_options;
    mc_options.trials = model.mc.trials;
    mc_options.adaptive = model.mc.adaptive;
    mc_options.significant_digits = model.mc.significant_digits;
    mc_options.max_trials = model.mc.max_trials;
    mc_options.seed = model.mc.seed;
    mc_options.coverage_probability = model.coverage_probability;
    mc_options.keep_values = options.keep_values;
    mc_options.cancel = options.cancel;
    mc_options.trials_done = options.trials_done;
    mc_options.threads = options.threads;
    auto mc = run_monte_carlo(mc_inputs, correlation, compiled->output_names(),
                              compiled->block_function(), mc_options);
    if (!mc)
        return make_error(mc.error().message == "cancelled" ? std::string("cancelled")
                                                            : "Monte Carlo: " + mc.error().message);
    ModelResult result;
    for (std::size_t j = 0; j < model.outputs.size(); ++j) {
        ModelOutputResult o;
        o.gum = gum->outputs[j];
        o.mc = std::move(mc->outputs[j]);
        o.validation = validate_gum(o.gum, o.mc, model.mc.significant_digits);
        result.outputs.push_back(std::move(o));
    }
    result.gum_correlation = gum->correlation;
    result.mc_correlation = mc->correlation;
    result.trials = mc->trials;
    result.converged = mc->converged;
    result.seed = model.mc.seed;
    result.higher_order = model.higher_order;
    return result;
}

} // namespace triaxcal::engine
