// Throughput of the uncertainty engine (METHOD.md §6): Monte Carlo trials per second for a
// 5-input linear model (so the engine's own per-trial cost shows, not the model's), the cost
// of the summaries, the random number generator, and a GUM evaluation of GUM H.2.
#include <triaxcal/engine/montecarlo.hpp>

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

} // namespace

BENCHMARK_MAIN();
