// GUI responsiveness during a live sweep (issue 5): the calibration page runs the short demo
// sweep on the simulated rig through its runner thread, prompts answered as they come, while a
// 1 ms timer on the GUI thread measures how long the event loop is ever kept from it (the
// longest stall, and the 99th percentile), and every committed point is drawn by the live plots
// with an immediate replot of its three plots, whose time is the plot frame time. Printed as counters, never
// asserted. Runs offscreen.
#include "calibrate_page.hpp"
#include "live_plots.hpp"

#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <qcustomplot.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>
#include <vector>

using namespace triaxcal;

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

void BM_LiveSweepResponsiveness(benchmark::State& state) {
    for (auto _ : state) {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        auto db = store::Database::open(path);
        if (!db) {
            state.SkipWithError(db.error().message.c_str());
            return;
        }
        store::Laboratory lab;
        lab.name = "Benchmark laboratory";
        auto admin = session::create_first_administrator(*db, lab, "bench", "Bench", "benchmark password");
        if (!admin) {
            state.SkipWithError(admin.error().message.c_str());
            return;
        }
        ui::AppContext context(*db, path, rig::RigConfig{});
        context.set_user(*admin);
        context.set_fast_sweep(true);
        ui::CalibratePage page(context);
        page.resize(1400, 900);
        page.show();

        // Plot frame time: the page's live plots, drawn synchronously after each point.
        auto* plots = page.findChild<ui::LivePlots*>();
        std::vector<double> frames_ms;
        QObject::connect(&page.runner(), &ui::CalibrationRunner::pointRecorded, &page,
                         [&](const ui::PointView&) {
                             QElapsedTimer t;
                             t.start();
                             // The three plots replotted (layout, axes, graphs) and painted now.
                             for (QCustomPlot* plot : plots->findChildren<QCustomPlot*>()) {
                                 plot->replot(QCustomPlot::rpImmediateRefresh);
                             }
                             frames_ms.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
                         });
        QObject::connect(&page.runner(), &ui::CalibrationRunner::prompted, &page,
                         [&](const session::Prompt&) {
                             QTimer::singleShot(0, &page, [&] {
                                 page.findChild<QPushButton*>(QStringLiteral("promptDoneButton"))->click();
                             });
                         });
        // Event-loop stalls: the gaps between the ticks of a 1 ms timer, minus the 1 ms.
        std::vector<double> stalls_ms;
        QElapsedTimer since;
        QTimer tick;
        tick.setTimerType(Qt::PreciseTimer);
        tick.setInterval(1);
        QObject::connect(&tick, &QTimer::timeout, [&] {
            if (since.isValid()) {
                stalls_ms.push_back(std::max(0.0, static_cast<double>(since.nsecsElapsed()) / 1e6 - 1.0));
            }
            since.restart();
        });
        QEventLoop loop;
        bool completed = false;
        QObject::connect(&page.runner(), &ui::CalibrationRunner::finished, &loop,
                         [&](const ui::RunEnd& end) {
                             completed = end.ok && end.outcome == session::RunOutcome::completed;
                             loop.quit();
                         });
        tick.start();
        QTimer::singleShot(0, &page, [&] {
            page.findChild<QPushButton*>(QStringLiteral("startButton"))->click();
        });
        loop.exec();
        tick.stop();
        if (!completed) {
            state.SkipWithError("the sweep did not complete");
            return;
        }
        state.counters["points"] = static_cast<double>(frames_ms.size());
        state.counters["stall_max_ms"] = *std::max_element(stalls_ms.begin(), stalls_ms.end());
        state.counters["stall_p99_ms"] = percentile(stalls_ms, 0.99);
        state.counters["frame_mean_ms"] =
            frames_ms.empty() ? 0.0
                              : std::accumulate(frames_ms.begin(), frames_ms.end(), 0.0) /
                                    static_cast<double>(frames_ms.size());
        state.counters["frame_max_ms"] =
            frames_ms.empty() ? 0.0 : *std::max_element(frames_ms.begin(), frames_ms.end());
    }
}
BENCHMARK(BM_LiveSweepResponsiveness)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

} // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
