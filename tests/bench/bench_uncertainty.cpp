// Throughput of the uncertainty engine (METHOD.md §6): Monte Carlo trials per second for a
// 5-input linear model (so the engine's own per-trial cost shows, not the model's), the cost
// of the summaries, the random number generator, a GUM evaluation of GUM H.2, and the
// workbench (FORMATS.md §7): trials per second of a five-input nonlinear model written as a
// formula (muParser), against the same model compiled in C++.
#include <triaxcal/engine/montecarlo.hpp>
#include <triaxcal/engine/uncertainty_model.hpp>

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cmath>
#include <vector>

using namespace triaxcal::engine;

namespace {

struct LinearCase {
    std::vector<McInput> inputs;
    Eigen::MatrixXd correlation;
    std::vector<std::string> outputs{"y"};
    ModelFunction model = [](std::span<const double> x, std::span<double> y) {
        y[0] = 1.0 * x[0] - 2.0 * x[1] + 0.5 * x[2] + 3.0 * x[3] - x[4];
    };

    LinearCase() {
        inputs = {{"a", *Distribution::normal(1, 0.1)},
                  {"b", *Distribution::normal(2, 0.2)},
                  {"c", *Distribution::rectangular(-1, 1)},
                  {"d", *Distribution::triangular(0, 2)},
                  {"e", *Distribution::normal(0, 1)}};
        correlation = Eigen::MatrixXd::Identity(5, 5);
        correlation(0, 1) = correlation(1, 0) = 0.5; // a and b drawn as one bivariate normal
    }
};

// Args: trials, threads, keep_values (full sort instead of ordering the tails only).
void BM_mc_linear(benchmark::State& state) {
    const LinearCase c;
    McOptions opt;
    opt.trials = static_cast<std::size_t>(state.range(0));
    opt.threads = static_cast<unsigned>(state.range(1));
    opt.keep_values = state.range(2) != 0;
    for (auto _ : state) {
        auto r = run_monte_carlo(c.inputs, c.correlation, c.outputs, c.model, opt);
        benchmark::DoNotOptimize(r);
    }
    state.counters["trials/s"] = benchmark::Counter(static_cast<double>(opt.trials) *
                                                        static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_mc_linear)
    ->ArgNames({"trials", "threads", "keep"})
    ->Args({100'000, 1, 0})
    ->Args({1'000'000, 1, 0})
    ->Args({1'000'000, 1, 1})
    ->Args({1'000'000, 2, 0})
    ->UseRealTime() // wall clock: the rate of the threaded run counts both cores' work once
    ->Unit(benchmark::kMillisecond);

// Adaptive to 2 significant digits (u ≈ 3.1 → δ = 0.05).
void BM_mc_linear_adaptive(benchmark::State& state) {
    const LinearCase c;
    McOptions opt;
    opt.adaptive = true;
    std::size_t trials = 0;
    for (auto _ : state) {
        auto r = run_monte_carlo(c.inputs, c.correlation, c.outputs, c.model, opt);
        trials = r->trials;
        benchmark::DoNotOptimize(r);
    }
    state.counters["trials"] = static_cast<double>(trials);
}
BENCHMARK(BM_mc_linear_adaptive)->UseRealTime()->Unit(benchmark::kMillisecond);

// What the interval summary of one output costs: ordering only the tails (what
// run_monte_carlo does) against a full sort, for 10⁶ values (including a 10⁶ copy).
void BM_summary_order(benchmark::State& state) {
    Rng rng(5);
    std::vector<double> base(1'000'000);
    for (double& v : base)
        v = rng.normal();
    std::vector<double> v;
    const bool full = state.range(0) != 0;
    for (auto _ : state) {
        v = base;
        if (full)
            std::sort(v.begin(), v.end());
        else
            order_tails(v, 0.95);
        benchmark::DoNotOptimize(shortest_interval(v, 0.95));
    }
}
BENCHMARK(BM_summary_order)->ArgName("full_sort")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_rng_normal(benchmark::State& state) {
    Rng rng(1);
    for (auto _ : state)
        benchmark::DoNotOptimize(rng.normal());
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_rng_normal);

void BM_rng_uniform(benchmark::State& state) {
    Rng rng(1);
    for (auto _ : state)
        benchmark::DoNotOptimize(rng.uniform());
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_rng_uniform);

void BM_gum_h2(benchmark::State& state) {
    const std::vector<GumInput> in = {
        {"V", 4.999, 3.2e-3}, {"I", 19.661e-3, 9.5e-6}, {"phi", 1.04446, 7.5e-4}};
    Eigen::MatrixXd r(3, 3);
    r << 1, -0.36, 0.86, -0.36, 1, -0.65, 0.86, -0.65, 1;
    const std::vector<std::string> outs = {"R", "X", "Z"};
    const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
        y[0] = x[0] * std::cos(x[2]) / x[1];
        y[1] = x[0] * std::sin(x[2]) / x[1];
        y[2] = x[0] / x[1];
    };
    for (auto _ : state) {
        auto g = evaluate_gum(in, r, outs, f);
        benchmark::DoNotOptimize(g);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_gum_h2)->Unit(benchmark::kMicrosecond);

// The workbench's five-input nonlinear model: a transverse-sensitivity-like ratio with a cosine
// projection, a square root and an exponential, inputs of five different distributions.
constexpr const char* workbench_model = R"m({
  "format": "triaxcal-model/1",
  "outputs": {"Y": "a * cos(b) / (c + d^2) + sqrt(abs(e)) * exp(-b^2)"},
  "inputs": {
    "a": {"dist": "normal", "mean": 1.0, "sd": 0.01},
    "b": {"dist": "rectangular", "low": 0.5, "high": 0.6},
    "c": {"dist": "triangular", "low": 1.9, "high": 2.1},
    "d": {"dist": "t", "mean": 0.3, "scale": 0.02, "dof": 8},
    "e": {"dist": "arcsine", "mean": 4.0, "halfwidth": 0.1}
  },
  "coverage_probability": 0.95,
  "mc": {"trials": 1000000, "seed": 1}
})m";

// Args: trials, threads; the whole evaluate_model (GUM, Monte Carlo, §8 comparison).
void BM_workbench_formula(benchmark::State& state) {
    auto model = parse_model_json(workbench_model, "bench");
    if (!model) {
        state.SkipWithError(model.error().message.c_str());
        return;
    }
    EvaluateOptions options;
    options.trials = static_cast<std::size_t>(state.range(0));
    options.threads = static_cast<unsigned>(state.range(1));
    for (auto _ : state) {
        auto r = evaluate_model(*model, options);
        if (!r) {
            state.SkipWithError(r.error().message.c_str());
            return;
        }
        benchmark::DoNotOptimize(r);
    }
    state.counters["trials/s"] = benchmark::Counter(static_cast<double>(*options.trials) *
                                                        static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_workbench_formula)
    ->ArgNames({"trials", "threads"})
    ->Args({1'000'000, 1})
    ->Args({1'000'000, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The same model in C++ through run_monte_carlo: what the formula costs over compiled code.
void BM_workbench_compiled(benchmark::State& state) {
    auto model = parse_model_json(workbench_model, "bench");
    std::vector<McInput> inputs;
    for (const ModelInputSpec& in : model->inputs)
        inputs.push_back({in.name, in.distribution});
    const std::vector<std::string> outputs{"Y"};
    const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
        y[0] = x[0] * std::cos(x[1]) / (x[2] + x[3] * x[3]) +
               std::sqrt(std::abs(x[4])) * std::exp(-x[1] * x[1]);
    };
    McOptions opt;
    opt.trials = static_cast<std::size_t>(state.range(0));
    opt.coverage_probability = 0.95;
    for (auto _ : state) {
        auto r = run_monte_carlo(inputs, Eigen::MatrixXd(), outputs, f, opt);
        benchmark::DoNotOptimize(r);
    }
    state.counters["trials/s"] = benchmark::Counter(static_cast<double>(opt.trials) *
                                                        static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_workbench_compiled)
    ->ArgName("trials")
    ->Arg(1'000'000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
