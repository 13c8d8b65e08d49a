// Throughput of the sensitivity solve (METHOD.md §5) for 8 positions, as the Monte Carlo uses it:
// every trial perturbs the plane phasors, angles and outputs a little; a cold start begins from
// the largest output, a warm start from the unperturbed solution's phases.
#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/sensitivity.hpp>

#include <benchmark/benchmark.h>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::engine;

namespace {

struct Plan {
    double tilt_deg;
    double rotation_deg;
};

constexpr Plan plan[8] = {{0, 0},   {35, 0}, {35, 45}, {55, 0},
                          {55, 45}, {75, 0}, {75, 45}, {90, 45}};

struct Trials {
    std::vector<std::vector<PositionObservation>> sets;
    std::vector<double> theta0;
};

Trials make_trials(std::size_t count) {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::Matrix3d S;
    S << 1670.0, 20.0, -35.0, //
        -12.0, 1655.0, 41.0,  //
        30.0, -25.0, 1702.0;
    std::vector<PlanePhasors> planes;
    std::vector<double> theta;
    for (std::size_t p = 0; p < 8; ++p) {
        planes.push_back(
            {std::polar(0.002 + 0.08 * uni(rng), 2 * std::numbers::pi * uni(rng)),
             std::polar(0.002 + 0.08 * uni(rng), 2 * std::numbers::pi * uni(rng)),
             1.0 + std::polar(0.002 + 0.08 * uni(rng), 2 * std::numbers::pi * uni(rng))});
        theta.push_back(2 * std::numbers::pi * uni(rng) - std::numbers::pi);
    }
    auto jitter = [&](Complex c, double u_amp, double u_deg) {
        return std::polar(std::abs(c) + u_amp * normal(rng),
                          std::arg(c) + u_deg * std::numbers::pi / 180.0 * normal(rng));
    };
    Trials t;
    for (std::size_t i = 0; i <= count; ++i) {
        const bool nominal = i == 0;
        std::vector<PositionObservation> set;
        for (std::size_t p = 0; p < 8; ++p) {
            Mounting m;
            m.tilt_deg = plan[p].tilt_deg + (nominal ? 0.0 : 0.058 * normal(rng));
            m.rotation_deg = plan[p].rotation_deg + (nominal ? 0.0 : 0.29 * normal(rng));
            PlanePhasors ph = planes[p];
            if (!nominal) {
                ph = {jitter(ph.x, 1.4e-4, 2.0), jitter(ph.y, 1.4e-4, 2.0),
                      jitter(ph.z, 1.4e-4, 2.0)};
            }
            PositionObservation obs;
            obs.A = 10.0 * corrected_axis_accelerations(m, ph);
            obs.outputs = std::polar(1.0, theta[p]) * (S.cast<Complex>() * obs.A);
            if (!nominal) {
                for (int k = 0; k < 3; ++k) {
                    obs.outputs(k) += Complex(0.5 * normal(rng), 0.5 * normal(rng));
                }
            }
            set.push_back(obs);
        }
        if (nominal) {
            t.theta0 = solve_sensitivity(set)->theta_rad;
        } else {
            t.sets.push_back(std::move(set));
        }
    }
    return t;
}

const Trials& trials() {
    static const Trials t = make_trials(1024);
    return t;
}

void BM_solve_cold(benchmark::State& state) {
    const Trials& t = trials();
    std::size_t i = 0;
    double iterations = 0.0;
    for (auto _ : state) {
        auto r = solve_sensitivity(t.sets[i++ % t.sets.size()]);
        iterations += r->iterations;
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
    state.counters["iterations"] = iterations / static_cast<double>(state.iterations());
}
BENCHMARK(BM_solve_cold);

// state.range(0): −log10 of the phase tolerance (15 is the default of SolveOptions).
void BM_solve_warm(benchmark::State& state) {
    const Trials& t = trials();
    SolveOptions options;
    options.tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
    std::size_t i = 0;
    double iterations = 0.0;
    for (auto _ : state) {
        auto r = solve_sensitivity(t.sets[i++ % t.sets.size()], t.theta0, options);
        iterations += r->iterations;
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
    state.counters["iterations"] = iterations / static_cast<double>(state.iterations());
}
BENCHMARK(BM_solve_warm)->Arg(15)->Arg(12)->Arg(9);

void BM_check_positions(benchmark::State& state) {
    const Trials& t = trials();
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = check_positions(t.sets[i++ % t.sets.size()]);
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_check_positions);

} // namespace

BENCHMARK_MAIN();
