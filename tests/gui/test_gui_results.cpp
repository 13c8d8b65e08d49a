// The results review's apparent per-position sensitivities, GUM against Monte Carlo and the
// comparison with earlier calibrations (issue 5), offscreen, against the evaluation itself. Two
// demo calibrations of the same simulated device on the fast sweep (few Monte Carlo trials):
// the first on the demo bench, the second on the same bench whose x axis has drifted by 3 % (and
// with other noise), so that the comparison must flag Sxx and not the others.
//  - The apparent table holds each PositionResult's |o_k|/|A_k| exactly, for a fresh evaluation
//    and for the saved session (read back from the store), with the positions' planes and
//    angles; its plot has one graph per position on its main axis; the CSV has the numbers.
//  - The GUM/Monte Carlo table holds u(GUM), u(MC), U, k, the Monte Carlo interval and the
//    JCGM 101 §8 verdict of all nine elements at every frequency.
//  - The comparison lists the other calibration (read on a worker thread), and its E_n equals
//    (S1 − S2)/√(U1² + U2²) computed here from the two evaluations, |E_n| > 1 highlighted.
//  - Every plot exports non-empty PNG, SVG and PDF; an unknown name is an error.
#include "results_comparison_tab.hpp"
#include "results_gum_mc_tab.hpp"
#include "results_page.hpp"
#include "results_positions_tab.hpp"

#include <triaxcal/rig/rig.hpp>
#include <triaxcal/rig/sim/sim_config.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/evaluation.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QFile>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>
#include <memory>
#include <optional>
#include <set>

using namespace triaxcal;
using namespace triaxcal::ui;

namespace {

const store::Actor tester{std::nullopt, "tester", "results review test"};

double exact(const QTableWidget& t, int row, int column) {
    const QTableWidgetItem* item = t.item(row, column);
    return item ? item->data(Qt::UserRole).toDouble() : std::nan("");
}

QString text(const QTableWidget& t, int row, int column) {
    const QTableWidgetItem* item = t.item(row, column);
    return item ? item->text() : QString();
}

/// The CSV's data rows split into fields (no field of these tables holds a comma).
QList<QList<QByteArray>> csv_rows(const QString& path) {
    QFile f(path);
    QList<QList<QByteArray>> out;
    if (!f.open(QIODevice::ReadOnly)) {
        return out;
    }
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    for (qsizetype i = 1; i < lines.size(); ++i) {
        out << lines[i].split(',');
    }
    return out;
}

QByteArray failure(const QString& what, double got, double expected) {
    return QStringLiteral("%1: got %2, expected %3")
        .arg(what)
        .arg(got, 0, 'g', 17)
        .arg(expected, 0, 'g', 17)
        .toUtf8();
}

} // namespace

class TestGuiResults : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    std::optional<store::Database> db_;
    std::unique_ptr<AppContext> context_;
    std::shared_ptr<const session::SessionEvaluation> first_, second_;

    /// A fast demo calibration on `bench` (null: the demo's own), evaluated with few trials.
    std::shared_ptr<const session::SessionEvaluation> calibrate(const char* tag, rig::Rig* bench) {
        session::DemoOptions options;
        options.seed = 1;
        options.fast = true;
        options.tag = tag;
        session::SequencerControl control;
        auto run = session::run_demo(*db_, options, {}, control, bench);
        if (!run) {
            qWarning("%s", run.error().message.c_str());
            return {};
        }
        session::EvaluationOptions evaluation;
        evaluation.trials = 4000;
        auto ev = session::evaluate_session(*db_, tester, run->session_id, evaluation);
        if (!ev) {
            qWarning("%s", ev.error().message.c_str());
            return {};
        }
        return std::make_shared<const session::SessionEvaluation>(std::move(*ev));
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        const QString path = dir_.filePath(QStringLiteral("lab.sqlite"));
        auto db = store::Database::open(path);
        QVERIFY2(db, db ? "" : db.error().message.c_str());
        db_.emplace(std::move(*db));
        context_ = std::make_unique<AppContext>(*db_, path, rig::RigConfig{});

        first_ = calibrate("results-first", nullptr);
        QVERIFY(first_);
        // The same device later: its x gain drifted by 3 %, and other noise.
        rig::sim::SimConfig drifted = session::demo_sim_config(1, db_->today());
        drifted.seed = 7;
        drifted.mems.gain(0, 0) *= 1.03;
        rig::RigConfig config;
        config.simulation = rig::sim::to_json(drifted);
        auto bench = rig::Rig::create(config, QStringLiteral("drifted demo rig"));
        QVERIFY2(bench, bench ? "" : bench.error().message.c_str());
        second_ = calibrate("results-second", bench->get());
        QVERIFY(second_);
        QCOMPARE(second_->session.device_id, first_->session.device_id);
        QVERIFY(second_->session.id != first_->session.id);
        QCOMPARE(first_->frequencies.size(), std::size_t{4});
        QCOMPARE(second_->frequencies.size(), std::size_t{4});
    }

    void cleanupTestCase() {
        context_.reset();
        db_.reset();
    }

    void apparent_sensitivities_are_the_evaluations() {
        ResultsPage page(*context_);
        auto* tab = page.findChild<ResultsPositionsTab*>();
        auto* table = page.findChild<QTableWidget*>(QStringLiteral("apparentTable"));
        auto* plot = page.findChild<QCustomPlot*>(QStringLiteral("apparentPlot"));
        QVERIFY(tab && table && plot);
        const QString csv = dir_.filePath(QStringLiteral("apparent.csv"));
        // Fresh, then saved: the saved session reads the same numbers back from the store.
        for (bool fresh : {true, false}) {
            if (fresh) {
                page.show_evaluation(first_);
            } else {
                page.show_session(first_->session.id);
            }
            int row = 0;
            std::set<std::string> names;
            for (const session::FrequencyEvaluation& fe : first_->frequencies) {
                for (const engine::PositionResult& p : fe.result.positions) {
                    names.insert(p.name);
                    QCOMPARE(exact(*table, row, ResultsPositionsTab::FrequencyColumn),
                             fe.result.frequency_hz);
                    QCOMPARE(text(*table, row, ResultsPositionsTab::PositionColumn),
                             QString::fromStdString(p.name));
                    QCOMPARE(text(*table, row, ResultsPositionsTab::PlaneColumn),
                             QString::fromStdString(p.plane_id));
                    QCOMPARE(exact(*table, row, ResultsPositionsTab::TiltColumn), p.tilt_deg);
                    QCOMPARE(exact(*table, row, ResultsPositionsTab::RotationColumn),
                             p.rotation_deg);
                    int main = 0;
                    for (int k = 0; k < 3; ++k) {
                        const double shown =
                            exact(*table, row, ResultsPositionsTab::ApparentXColumn + k);
                        QVERIFY2(shown == p.apparent_sensitivity(k),
                                 failure(QStringLiteral("apparent %1 at row %2").arg(k).arg(row),
                                         shown, p.apparent_sensitivity(k))
                                     .constData());
                        const double A = std::abs(p.A_relative(k));
                        QVERIFY(std::abs(exact(*table, row, ResultsPositionsTab::AxColumn + k) -
                                         A) <= 1e-14 * A);
                        main = A > std::abs(p.A_relative(main)) ? k : main;
                    }
                    QCOMPARE(text(*table, row, ResultsPositionsTab::MainAxisColumn),
                             QString(QLatin1Char("xyz"[main])));
                    ++row;
                }
            }
            QCOMPARE(table->rowCount(), row);
            QVERIFY(row >= 4 * 8);
            QCOMPARE(plot->graphCount(), static_cast<int>(names.size()));
        }
        // The first position's graph: its main axis's apparent sensitivity at every frequency.
        const engine::PositionResult& p0 = first_->frequencies.front().result.positions.front();
        Eigen::Index main = 0;
        p0.A_relative.cwiseAbs().maxCoeff(&main);
        QCPGraph* g = plot->graph(0);
        QCOMPARE(g->dataCount(), 4);
        QCOMPARE(g->data()->at(0)->value, p0.apparent_sensitivity(main));

        QVERIFY(page.export_table_csv(QStringLiteral("apparent"), csv));
        const auto rows = csv_rows(csv);
        QCOMPARE(rows.size(), table->rowCount());
        for (int r = 0; r < table->rowCount(); ++r) {
            for (int k = 0; k < 3; ++k) {
                const int c = ResultsPositionsTab::ApparentXColumn + k;
                QCOMPARE(rows[r][c].toDouble(), exact(*table, r, c));
            }
        }
    }

    void gum_against_monte_carlo_for_all_nine_elements() {
        ResultsPage page(*context_);
        auto* table = page.findChild<QTableWidget*>(QStringLiteral("gumMcTable"));
        QVERIFY(table);
        for (bool fresh : {true, false}) {
            if (fresh) {
                page.show_evaluation(first_);
            } else {
                page.show_session(first_->session.id);
            }
            QCOMPARE(table->rowCount(), 9 * 4);
            int row = 0;
            for (const session::FrequencyEvaluation& fe : first_->frequencies) {
                const engine::CalibrationResult& r = fe.result;
                QVERIFY(r.mc_run);
                for (int i = 0; i < 9; ++i, ++row) {
                    const int a = i / 3, b = i % 3;
                    using T = ResultsGumMcTab;
                    QCOMPARE(exact(*table, row, T::FrequencyColumn), r.frequency_hz);
                    QCOMPARE(text(*table, row, T::ElementColumn),
                             QString::fromStdString(r.gum[static_cast<std::size_t>(i)].name));
                    QCOMPARE(exact(*table, row, T::ValueColumn), r.S(a, b));
                    QCOMPARE(exact(*table, row, T::UGumColumn), r.u_S(a, b));
                    QCOMPARE(exact(*table, row, T::UMcColumn), r.mc_u_S(a, b));
                    QCOMPARE(exact(*table, row, T::UExpandedColumn), r.U_S(a, b));
                    QCOMPARE(exact(*table, row, T::KColumn), r.k_S(a, b));
                    QCOMPARE(exact(*table, row, T::RatioColumn), r.mc_u_S(a, b) / r.u_S(a, b));
                    const engine::McOutput& mc = r.mc[static_cast<std::size_t>(i)];
                    QCOMPARE(exact(*table, row, T::McLowColumn), mc.interval_symmetric_low);
                    QCOMPARE(exact(*table, row, T::McHighColumn), mc.interval_symmetric_high);
                    QCOMPARE(exact(*table, row, T::McShortestLowColumn), mc.interval_shortest_low);
                    QCOMPARE(exact(*table, row, T::McShortestHighColumn),
                             mc.interval_shortest_high);
                    const bool validated = r.validation[static_cast<std::size_t>(i)].validated;
                    QCOMPARE(text(*table, row, T::ValidatedColumn),
                             validated ? QStringLiteral("yes") : QStringLiteral("no"));
                    QCOMPARE(table->item(row, T::ValidatedColumn)->background().style() !=
                                 Qt::NoBrush,
                             !validated);
                }
            }
        }
        const QString csv = dir_.filePath(QStringLiteral("gum_mc.csv"));
        QVERIFY(page.export_table_csv(QStringLiteral("gum_mc"), csv));
        const auto rows = csv_rows(csv);
        QCOMPARE(rows.size(), 36);
        const engine::CalibrationResult& last = first_->frequencies.back().result;
        QCOMPARE(rows[35][ResultsGumMcTab::UGumColumn].toDouble(), last.u_S(2, 2));
        QCOMPARE(rows[35][ResultsGumMcTab::UMcColumn].toDouble(), last.mc_u_S(2, 2));
        QCOMPARE(rows[1][ResultsGumMcTab::ElementColumn], QByteArray("Sxy"));
        auto* plot = page.findChild<QCustomPlot*>(QStringLiteral("gumMcPlot"));
        QVERIFY(plot);
        QCOMPARE(plot->graphCount(), 9);
        QCOMPARE(plot->graph(0)->dataCount(), 4);
    }

    void comparison_with_the_earlier_calibration() {
        ResultsPage page(*context_);
        auto* tab = page.findChild<ResultsComparisonTab*>();
        auto* table = page.findChild<QTableWidget*>(QStringLiteral("comparisonTable"));
        auto* plot = page.findChild<QCustomPlot*>(QStringLiteral("comparisonPlot"));
        QVERIFY(tab && table && plot);
        page.show_evaluation(second_);
        QTRY_VERIFY_WITH_TIMEOUT(!tab->loading(), 20000);
        QCOMPARE(tab->candidates().size(), std::size_t{1});
        QCOMPARE(tab->candidates().front().session_id, first_->session.id);
        QCOMPARE(table->rowCount(), 0);
        QCOMPARE(plot->graphCount(), 3);
        QVERIFY(tab->select(first_->session.id));
        QCOMPARE(plot->graphCount(), 6);
        QCOMPARE(table->rowCount(), 4 * 3);
        int highlighted = 0;
        int row = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            const store::FrequencyResult& now = second_->frequencies[i].stored;
            const store::FrequencyResult& then = first_->frequencies[i].stored;
            QCOMPARE(now.frequency_hz, then.frequency_hz);
            for (int a = 0; a < 3; ++a, ++row) {
                using T = ResultsComparisonTab;
                const double en =
                    (now.S(a, a) - then.S(a, a)) / std::hypot(now.U_S(a, a), then.U_S(a, a));
                const double shown = exact(*table, row, T::EnColumn);
                QVERIFY2(std::abs(shown - en) <= 1e-12 * std::max(1.0, std::abs(en)),
                         failure(QStringLiteral("E_n at row %1").arg(row), shown, en).constData());
                QCOMPARE(exact(*table, row, T::FrequencyColumn), now.frequency_hz);
                QCOMPARE(exact(*table, row, T::SThisColumn), now.S(a, a));
                QCOMPARE(exact(*table, row, T::SEarlierColumn), then.S(a, a));
                QCOMPARE(exact(*table, row, T::UEarlierColumn), then.U_S(a, a));
                const bool flagged = std::abs(en) > 1.0;
                highlighted += flagged ? 1 : 0;
                QCOMPARE(text(*table, row, T::AgreesColumn),
                         flagged ? QStringLiteral("no") : QStringLiteral("yes"));
                for (int c = 0; c < T::ColumnCount; ++c) {
                    QCOMPARE(table->item(row, c)->background().style() != Qt::NoBrush, flagged);
                }
                // The drift is in Sxx only.
                QVERIFY2(
                    flagged == (a == 0),
                    failure(QStringLiteral("E_n of axis %1 at %2 Hz").arg(a).arg(now.frequency_hz),
                            en, a == 0 ? 2.0 : 0.0)
                        .constData());
            }
        }
        QCOMPARE(highlighted, 4);

        const QString csv = dir_.filePath(QStringLiteral("comparison.csv"));
        QVERIFY(page.export_table_csv(QStringLiteral("comparison"), csv));
        const auto rows = csv_rows(csv);
        QCOMPARE(rows.size(), 12);
        for (int r = 0; r < 12; ++r) {
            QCOMPARE(rows[r][ResultsComparisonTab::EnColumn].toDouble(),
                     exact(*table, r, ResultsComparisonTab::EnColumn));
            QCOMPARE(rows[r][ResultsComparisonTab::CalibrationColumn].toLongLong(),
                     first_->session.id);
        }

        // Unticked: nothing compared; and the saved first session lists the second.
        QVERIFY(tab->select(first_->session.id, false));
        QCOMPARE(table->rowCount(), 0);
        page.show_session(first_->session.id);
        QVERIFY(tab->loading());
        QTRY_VERIFY_WITH_TIMEOUT(!tab->loading(), 20000);
        QCOMPARE(tab->candidates().size(), std::size_t{1});
        QCOMPARE(tab->candidates().front().session_id, second_->session.id);
    }

    void every_plot_exports_png_svg_and_pdf() {
        ResultsPage page(*context_);
        auto* tab = page.findChild<ResultsComparisonTab*>();
        page.show_evaluation(second_);
        QTRY_VERIFY_WITH_TIMEOUT(!tab->loading(), 20000);
        QVERIFY(tab->select(first_->session.id));
        for (const char* which : {"main", "transverse", "apparent", "gum_mc", "comparison"}) {
            for (const char* ext : {"png", "svg", "pdf"}) {
                const QString path = dir_.filePath(
                    QStringLiteral("%1.%2").arg(QLatin1String(which), QLatin1String(ext)));
                const auto written = page.export_plot(QLatin1String(which), path);
                QVERIFY2(written, written ? "" : written.error().message.c_str());
                QVERIFY2(QFile(path).size() > 1000, qPrintable(path));
            }
        }
        QVERIFY(
            !page.export_plot(QStringLiteral("nonsense"), dir_.filePath(QStringLiteral("x.png"))));
        QVERIFY(!page.export_table_csv(QStringLiteral("nonsense"),
                                       dir_.filePath(QStringLiteral("x.csv"))));
        for (const char* which : {"matrix", "budget"}) {
            QVERIFY(page.export_table_csv(
                QLatin1String(which),
                dir_.filePath(QLatin1String(which) + QStringLiteral(".csv"))));
        }
    }
};

QTEST_MAIN(TestGuiResults)
#include "test_gui_results.moc"
