// The desktop application end to end, offscreen, by clicks and keys (issue 5's must-show): the
// laboratory's administrator signs in, starts a calibration with the short sweep on the
// simulated rig, confirms every prompt (aim the laser, mount the plane), watches the live plots
// and the progress, and opens the results. The results screen must show what `triaxcal-cli
// demo` computes for the same bench (same seed, same plan) in its result.json: the GUI and the
// CLI share the sequencer, so the records and the GUM results are the same bit for bit, and
// the Monte Carlo differs only by its trial count. Also: the exported result file and CSV.
#include "calibrate_page.hpp"
#include "live_plots.hpp"
#include "results_page.hpp"

#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QStackedWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace triaxcal;

namespace {

template <class T> T* find(QWidget& root, const char* name) {
    T* w = root.findChild<T*>(QString::fromLatin1(name));
    if (!w) {
        qWarning("no %s named %s", T::staticMetaObject.className(), name);
    }
    return w;
}

QJsonObject read_json(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object()
                                       : QJsonObject{};
}

double element(const QJsonObject& frequency, const char* matrix, int r, int c) {
    return frequency.value(QLatin1String(matrix)).toArray()[r].toArray()[c].toDouble();
}

} // namespace

class TestGuiCalibration : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void a_calibration_by_clicks_shows_the_cli_results() {
        QVERIFY(dir_.isValid());
        // The CLI's demo of the same bench, into another database.
        QProcess cli;
        cli.start(QStringLiteral(TRIAXCAL_CLI),
                  {QStringLiteral("--db"), dir_.filePath(QStringLiteral("cli.sqlite")),
                   QStringLiteral("demo"), QStringLiteral("--fast"), QStringLiteral("--seed"),
                   QStringLiteral("1"), QStringLiteral("--out"),
                   dir_.filePath(QStringLiteral("cli"))});
        QVERIFY(cli.waitForFinished(900'000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().right(2000).constData());
        const QJsonObject expected = read_json(dir_.filePath(QStringLiteral("cli/result.json")));
        QCOMPARE(expected.value(QStringLiteral("frequencies")).toArray().size(), 4);

        // The laboratory as its first start leaves it: a laboratory and its administrator.
        auto db = store::Database::open(dir_.filePath(QStringLiteral("gui.sqlite")));
        QVERIFY(db);
        store::Laboratory lab;
        lab.name = "Vibration laboratory";
        auto admin = session::create_first_administrator(*db, lab, "ada", "Ada Rossi",
                                                         "correct horse battery");
        QVERIFY2(admin, admin ? "" : admin.error().message.c_str());

        ui::AppContext context(*db, dir_.filePath(QStringLiteral("gui.sqlite")), rig::RigConfig{});
        context.set_fast_sweep(true);
        ui::MainWindow window(context);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));

        // Sign in by keys.
        auto* user = find<QLineEdit>(window, "signInUsername");
        auto* password = find<QLineEdit>(window, "signInPassword");
        QVERIFY(user && password);
        user->setFocus();
        QTest::keyClicks(user, QStringLiteral("ada"));
        QTest::keyClicks(password, QStringLiteral("correct horse battery"));
        QTest::keyClick(password, Qt::Key_Return);
        QTRY_VERIFY_WITH_TIMEOUT(context.user().has_value(), 30000);

        // Home → new calibration → the wizard's first step, short sweep chosen.
        auto* new_calibration = find<QPushButton>(window, "homeNewCalibrationButton");
        QVERIFY(new_calibration);
        QTRY_VERIFY(new_calibration->isVisible());
        QTest::mouseClick(new_calibration, Qt::LeftButton);
        auto* plan = find<QComboBox>(window, "planCombo");
        auto* start = find<QPushButton>(window, "startButton");
        QVERIFY(plan && start);
        QTRY_VERIFY(start->isVisible());
        QCOMPARE(plan->currentIndex(), 1);
        QVERIFY(start->isEnabled());
        QTest::mouseClick(start, Qt::LeftButton);

        // Every prompt confirmed by a click, until the session ends.
        auto* steps = find<QStackedWidget>(window, "calibrateSteps");
        auto* done = find<QPushButton>(window, "promptDoneButton");
        auto* instruction = find<QLabel>(window, "instructionLabel");
        auto* progress = find<QProgressBar>(window, "sweepProgress");
        auto* plots = window.findChild<ui::LivePlots*>();
        QVERIFY(steps && done && instruction && progress && plots);
        int prompts = 0, mountings = 0;
        while (steps->currentIndex() != 2) {
            QTRY_VERIFY_WITH_TIMEOUT(done->isEnabled() || steps->currentIndex() == 2, 900'000);
            if (steps->currentIndex() == 2) {
                break;
            }
            ++prompts;
            mountings += instruction->text().startsWith(QStringLiteral("Mount")) ? 1 : 0;
            QTest::mouseClick(done, Qt::LeftButton);
            QVERIFY(!done->isEnabled());
        }
        QCOMPARE(prompts, 6 * 3 + 10); // aim x', y', z' on six planes; ten mountings
        QCOMPARE(mountings, 10);
        QVERIFY(plots->points_shown() >= 40);
        QCOMPARE(progress->value(), progress->maximum());
        auto* outcome = find<QLabel>(window, "outcomeLabel");
        QVERIFY2(outcome->text().contains(QStringLiteral("complete")), qPrintable(outcome->text()));

        // The results screen.
        auto* show = find<QPushButton>(window, "showResultsButton");
        QVERIFY(show && show->isVisible());
        QTest::mouseClick(show, Qt::LeftButton);
        auto* table = find<QTableWidget>(window, "matrixTable");
        QVERIFY(table);
        const QJsonArray freqs = expected.value(QStringLiteral("frequencies")).toArray();
        QCOMPARE(table->rowCount(), static_cast<int>(freqs.size()));
        for (int row = 0; row < table->rowCount(); ++row) {
            const QJsonObject f = freqs[row].toObject();
            QCOMPARE(table->item(row, 0)->data(Qt::UserRole).toDouble(),
                     f.value(QStringLiteral("frequency_hz")).toDouble());
            for (int a = 0; a < 3; ++a) {
                const double s = element(f, "S", a, a);
                const double U = element(f, "U_S", a, a);
                // What is shown (rounded) and what is held (exact) are result.json's numbers.
                QCOMPARE(table->item(row, 1 + 2 * a)->text(), QString::number(s, 'f', 3));
                QCOMPARE(table->item(row, 2 + 2 * a)->text(), QString::number(U, 'f', 3));
                QCOMPARE(table->item(row, 1 + 2 * a)->data(Qt::UserRole).toDouble(), s);
                QCOMPARE(table->item(row, 2 + 2 * a)->data(Qt::UserRole).toDouble(), U);
            }
        }
        auto* results = window.findChild<ui::ResultsPage*>();
        QVERIFY(results);
        const QString mine = dir_.filePath(QStringLiteral("gui-result.json"));
        QVERIFY(results->export_result_file(mine));
        const QJsonArray gui_freqs = read_json(mine).value(QStringLiteral("frequencies")).toArray();
        QCOMPARE(gui_freqs.size(), freqs.size());
        for (qsizetype i = 0; i < freqs.size(); ++i) {
            QCOMPARE(gui_freqs[i].toObject().value(QStringLiteral("S")),
                     freqs[i].toObject().value(QStringLiteral("S")));
            QCOMPARE(gui_freqs[i].toObject().value(QStringLiteral("U_S")),
                     freqs[i].toObject().value(QStringLiteral("U_S")));
        }
        for (const char* ext : {"png", "svg", "pdf"}) {
            const QString path = dir_.filePath(QStringLiteral("main.") + QLatin1String(ext));
            QVERIFY(results->export_plot(QStringLiteral("main"), path));
            QVERIFY(QFile(path).size() > 1000);
        }
        const QString csv = dir_.filePath(QStringLiteral("matrix.csv"));
        QVERIFY(results->export_table_csv(QStringLiteral("matrix"), csv));
        QFile csv_file(csv);
        QVERIFY(csv_file.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = csv_file.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + freqs.size());
        QCOMPARE(lines[1].split(',')[1].toDouble(), element(freqs[0].toObject(), "S", 0, 0));
    }
};

QTEST_MAIN(TestGuiCalibration)
#include "test_gui_calibration.moc"
