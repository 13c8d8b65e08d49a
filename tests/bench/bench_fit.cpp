// Throughput of the sine fits (METHOD.md §4), in samples per second (items_processed). The
// target is a 3-parameter fit of 10^6 samples at ≥ 4·10^8 samples/s on one core.
#include <triaxcal/engine/sinefit.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

namespace {

using namespace triaxcal::engine;

constexpr double fs = 50000.0;
constexpr double f = 159.1549;

/// A non-coherent sine with offset and a little noise, as a DAQ record would be.
std::vector<double> make_record(std::size_t n) {
    std::mt19937_64 rng(42);
    std::normal_distribution<double> noise(0.0, 1e-3);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / fs;
        y[i] = 1.3 * std::sin(2.0 * std::numbers::pi * f * t + 0.4) + 0.25 + noise(rng);
    }
    return y;
}

void run_fit3(benchmark::State& state, bool residual) {
    const auto y = make_record(static_cast<std::size_t>(state.range(0)));
    FitOptions options;
    options.compute_residual = residual;
    for (auto _ : state) {
        auto fit = fit_sine3(y, fs, f, options);
        benchmark::DoNotOptimize(fit);
        if (!fit) {
            state.SkipWithError(fit.error().message.c_str());
            break;
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(y.size()));
}

void BM_fit3_1M(benchmark::State& state) { run_fit3(state, true); }
void BM_fit3_1M_no_residual(benchmark::State& state) { run_fit3(state, false); }
void BM_fit3(benchmark::State& state) { run_fit3(state, true); }

void BM_fit4_1M(benchmark::State& state) {
    const auto y = make_record(static_cast<std::size_t>(state.range(0)));
    int iterations = 0;
    for (auto _ : state) {
        // Started 0.3 bin off, as an interpolated FFT peak would be.
        auto fit = fit_sine4(y, fs, f + 0.3 * fs / static_cast<double>(y.size()));
        benchmark::DoNotOptimize(fit);
        if (!fit) {
            state.SkipWithError(fit.error().message.c_str());
            break;
        }
        iterations = fit->iterations;
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(y.size()));
    state.counters["gauss_newton_steps"] = iterations;
}

void BM_estimate_frequency(benchmark::State& state) {
    const auto y = make_record(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        auto peak = estimate_frequency(y, fs);
        benchmark::DoNotOptimize(peak);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(y.size()));
}

} // namespace

BENCHMARK(BM_fit3_1M)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fit3_1M_no_residual)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fit4_1M)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fit3)->RangeMultiplier(10)->Range(1'000, 10'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_estimate_frequency)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
