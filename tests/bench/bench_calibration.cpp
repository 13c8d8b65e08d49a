// The calibration model of one frequency (METHOD.md §6): one model evaluation, the GUM
// framework, and Monte Carlo trials per second on one core (the target: ≥ 10⁶ trials/s with
// 8 positions on 4 planes: 126 inputs, 102 drawn by the Monte Carlo). Throughput only, no
// assertions on time.
#include "calib_synthetic.hpp"

#include <triaxcal/engine/calibration.hpp>

#include <benchmark/benchmark.h>
#include <string>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::engine;

namespace {

CalibrationPoint bench_point() {
    return test::make_point(test::standard_truth(), BudgetDefaults{}, test::SyntheticNoise{}, 1,
                            true);
}

const std::vector<std::string>& names() {
    static const std::vector<std::string> n(CalibrationModel::output_names().begin(),
                                            CalibrationModel::output_names().end());
    return n;
}

// One evaluation of the model at inputs drawn from their distributions (a ring of pre-drawn
// input vectors, so drawing is not timed).
void evaluate_model(benchmark::State& state, bool mc) {
    Result<CalibrationModel> model = CalibrationModel::create(bench_point());
    if (!model) {
        state.SkipWithError(model.error().message.c_str());
        return;
    }
    std::vector<Distribution> inputs;
    if (mc) {
        for (const McInput& in : model->mc_inputs()) {
            inputs.push_back(in.distribution);
        }
    } else {
        for (const ModelInput& in : model->inputs()) {
            inputs.push_back(in.distribution);
        }
    }
    constexpr std::size_t ring = 256;
    std::vector<std::vector<double>> xs(ring, std::vector<double>(inputs.size()));
    Rng rng(5);
    for (auto& x : xs) {
        for (std::size_t i = 0; i < x.size(); ++i) {
            x[i] = sample(inputs[i], rng);
        }
    }
    const ModelFunction f = mc ? model->mc_function() : model->function();
    std::vector<double> y(9);
    std::size_t k = 0;
    long iterations = 0;
    for (auto _ : state) {
        f(xs[k], y);
        iterations += model->last_iterations();
        benchmark::DoNotOptimize(y.data());
        k = (k + 1) % ring;
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["inputs"] = static_cast<double>(inputs.size());
    state.counters["solve_iterations"] =
        static_cast<double>(iterations) / static_cast<double>(state.iterations());
}

void BM_calibration_model_mc_tolerance(benchmark::State& state) {
    evaluate_model(state, true);
}
void BM_calibration_model_gum_tolerance(benchmark::State& state) {
    evaluate_model(state, false);
}

// The same evaluations through mc_block_function(), over blocks of pre-drawn trials of the size
// run_monte_carlo hands it (321 with 102 inputs). items/s = model evaluations per second. Arg:
// 1 with AVX2 where the CPU has it (the default), 0 with the baseline x86-64 code.
void BM_calibration_model_block(benchmark::State& state) {
    CalibrationModelOptions mo;
    mo.wide_vectors = state.range(0) != 0;
    Result<CalibrationModel> model = CalibrationModel::create(bench_point(), mo);
    if (!model) {
        state.SkipWithError(model.error().message.c_str());
        return;
    }
    const std::vector<McInput> inputs = model->mc_inputs();
    const std::size_t n = inputs.size();
    const std::size_t count = 32'768 / n;
    std::vector<double> x(n * count), y(9 * count);
    Rng rng(5);
    for (std::size_t i = 0; i < n; ++i) {
        sample_strided(inputs[i].distribution, rng, std::span<double>(x.data() + i * count, count),
                       1);
    }
    const BlockModelFunction f = model->mc_block_function();
    for (auto _ : state) {
        f(count, x, y);
        benchmark::DoNotOptimize(y.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(count));
}

// Drawing the inputs alone, as the Monte Carlo does it for a block model: input by input, each
// into its own row of `block` trials.
void BM_calibration_draw_inputs(benchmark::State& state) {
    Result<CalibrationModel> model = CalibrationModel::create(bench_point());
    const std::vector<McInput> inputs = model->mc_inputs();
    const auto block = static_cast<std::size_t>(state.range(0));
    const std::size_t n = inputs.size();
    std::vector<double> x(block * n);
    Rng rng(9);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) {
            sample_strided(inputs[i].distribution, rng,
                           std::span<double>(x.data() + i * block, block), 1);
        }
        benchmark::DoNotOptimize(x.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(block));
}

// The whole Monte Carlo of one frequency as evaluate_calibration runs it (the model over blocks
// of trials): drawing, the model, storing 9 outputs per trial, their moments and the coverage
// intervals. items/s = trials per second (single thread).
template <class Function>
void monte_carlo(benchmark::State& state, const Function& make, bool wide = true) {
    CalibrationModelOptions mo;
    mo.wide_vectors = wide;
    Result<CalibrationModel> model = CalibrationModel::create(bench_point(), mo);
    const std::vector<McInput> inputs = model->mc_inputs();
    McOptions options;
    options.trials = static_cast<std::size_t>(state.range(0));
    options.coverage_probability = 0.9545;
    options.threads = 1;
    const auto f = make(*model);
    for (auto _ : state) {
        Result<McResult> r = run_monte_carlo(inputs, Eigen::MatrixXd(), names(), f, options);
        if (!r) {
            state.SkipWithError(r.error().message.c_str());
            return;
        }
        benchmark::DoNotOptimize(r->outputs.data());
        ++options.seed;
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_calibration_monte_carlo(benchmark::State& state) {
    monte_carlo(state, [](const CalibrationModel& m) { return m.mc_block_function(); });
}

// The same with the baseline x86-64 code only (what a CPU without AVX2 runs).
void BM_calibration_monte_carlo_no_avx2(benchmark::State& state) {
    monte_carlo(
        state, [](const CalibrationModel& m) { return m.mc_block_function(); }, false);
}

// The same with the model called once per trial (mc_function()).
void BM_calibration_monte_carlo_per_trial(benchmark::State& state) {
    monte_carlo(state, [](const CalibrationModel& m) { return m.mc_function(); });
}

// The same Monte Carlo with a trivial model (nine sums of inputs): the floor set by drawing the
// inputs, storing the outputs and the coverage intervals, whatever the model costs.
void BM_calibration_monte_carlo_runner_floor(benchmark::State& state) {
    Result<CalibrationModel> model = CalibrationModel::create(bench_point());
    const std::vector<McInput> inputs = model->mc_inputs();
    McOptions options;
    options.trials = static_cast<std::size_t>(state.range(0));
    options.coverage_probability = 0.9545;
    options.threads = 1;
    const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
        for (std::size_t j = 0; j < 9; ++j) {
            y[j] = x[j] + x[j + 9];
        }
    };
    for (auto _ : state) {
        Result<McResult> r = run_monte_carlo(inputs, Eigen::MatrixXd(), names(), f, options);
        benchmark::DoNotOptimize(r.ok());
        ++options.seed;
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The GUM framework over the same model (2 evaluations per input plus one).
void BM_calibration_gum(benchmark::State& state) {
    Result<CalibrationModel> model = CalibrationModel::create(bench_point());
    const std::vector<GumInput> inputs = model->gum_inputs();
    const ModelFunction f = model->function();
    for (auto _ : state) {
        Result<GumResult> r = evaluate_gum(inputs, Eigen::MatrixXd(), names(), f);
        benchmark::DoNotOptimize(r.ok());
    }
    state.SetItemsProcessed(state.iterations());
}

// Everything evaluate_calibration does for one frequency with 10⁵ trials: model construction,
// the nominal solve, GUM, Monte Carlo and the validation.
void BM_evaluate_calibration(benchmark::State& state) {
    const CalibrationPoint point = bench_point();
    CalibrationOptions options;
    options.trials = 100'000;
    for (auto _ : state) {
        Result<CalibrationResult> r = evaluate_calibration(point, options);
        benchmark::DoNotOptimize(r.ok());
    }
    state.SetItemsProcessed(state.iterations());
}

} // namespace

BENCHMARK(BM_calibration_model_mc_tolerance);
BENCHMARK(BM_calibration_model_gum_tolerance);
BENCHMARK(BM_calibration_model_block)->ArgName("avx2")->Arg(0)->Arg(1);
// 10⁴ trials: an 8 MB buffer, out of cache; 321: run_monte_carlo's chunk of ~256 KiB, in cache.
BENCHMARK(BM_calibration_draw_inputs)->Arg(10'000)->Arg(321);
BENCHMARK(BM_calibration_monte_carlo)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_calibration_monte_carlo_no_avx2)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_calibration_monte_carlo_per_trial)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_calibration_monte_carlo_runner_floor)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_calibration_gum)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_evaluate_calibration)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
