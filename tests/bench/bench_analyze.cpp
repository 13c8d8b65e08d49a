// What `triaxcal-cli analyze` spends per point (FORMATS.md §1): a recorded run directory of
// 8 positions × 3 frequencies (24 records of 0.5 s, synthetic_run.hpp) imported into the
// database as a session, every record analysed and judged by the quality gates, stored with its
// raw files, and the session evaluated (GUM; the Monte Carlo has its own benchmark,
// bench_calibration). The argument is the number of runs already in the database, 1, 10 and
// 100: how the time per point grows as the laboratory's database fills. Throughput only, no
// assertions on time.
#include "synthetic_run.hpp"

#include <triaxcal/session/evaluation.hpp>
#include <triaxcal/session/run_import.hpp>
#include <triaxcal/store/database.hpp>

#include <QCoreApplication>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>
#include <memory>
#include <optional>

using namespace triaxcal;

namespace {

const store::Actor actor{std::nullopt, "bench", "analyze benchmark"};

/// The run directory, written once for every benchmark.
struct Fixture {
    QTemporaryDir dir;
    std::optional<rig::RunDirectory> run;
    std::size_t points = 0;
    Fixture() {
        test::SyntheticRunPlan plan;
        plan.record_seconds = 0.5;
        const auto contents = test::make_synthetic_run(plan);
        points = contents.manifest.points.size();
        const QString path = dir.filePath(QStringLiteral("run"));
        if (rig::write_run_directory(path, contents)) {
            auto r = rig::read_run_directory(path);
            if (r) {
                run.emplace(std::move(*r));
            }
        }
    }
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

Result<std::int64_t> analyze(store::Database& db, const rig::RunDirectory& run) {
    auto imported = session::import_run(db, actor, run);
    if (!imported) {
        return imported.error();
    }
    session::EvaluationOptions options;
    options.run_mc = false;
    options.trials = 0;
    auto evaluated = session::evaluate_session(db, actor, imported->session_id, options);
    if (!evaluated) {
        return evaluated.error();
    }
    return imported->session_id;
}

void BM_AnalyzeRun(benchmark::State& state) {
    Fixture& f = fixture();
    if (!f.run) {
        state.SkipWithError("the synthetic run directory could not be written");
        return;
    }
    QTemporaryDir dir;
    auto db = store::Database::open(dir.filePath(QStringLiteral("lab.sqlite")));
    if (!db) {
        state.SkipWithError(db.error().message.c_str());
        return;
    }
    for (std::int64_t i = 0; i < state.range(0); ++i) {
        if (auto r = analyze(*db, *f.run); !r) {
            state.SkipWithError(r.error().message.c_str());
            return;
        }
    }
    for (auto _ : state) {
        auto r = analyze(*db, *f.run);
        if (!r) {
            state.SkipWithError(r.error().message.c_str());
            return;
        }
        benchmark::DoNotOptimize(*r);
    }
    const auto points = static_cast<double>(f.points) * static_cast<double>(state.iterations());
    state.SetItemsProcessed(static_cast<std::int64_t>(points));
    state.counters["points/s"] = benchmark::Counter(points, benchmark::Counter::kIsRate);
    state.counters["s/point"] =
        benchmark::Counter(points, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AnalyzeRun)
    ->ArgName("runs_in_db")
    ->Arg(1)
    ->Arg(10)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv); // Qt Sql wants an application object
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
