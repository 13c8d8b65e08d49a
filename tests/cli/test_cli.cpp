// triaxcal-cli end to end (FORMATS.md §1): `correct` and `fit` against the published examples of
// tests/data/EXAMPLES.md, JSON shape, exit codes and error messages.
#include "cli_process.hpp"
#include "near.hpp"

#include <triaxcal/rig/signal_file.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using triaxcal::test::parse_json;
using triaxcal::test::Run;
using triaxcal::test::run_cli;

namespace {

// EXAMPLES.md, sine approximation: y = 2·sin(2π·100·t + 1) + 0.2, fs = 10 kHz, N = 10 000.
std::vector<double> example_sine() {
    std::vector<double> y(10000);
    for (std::size_t n = 0; n < y.size(); ++n) {
        const double t = static_cast<double>(n) / 10000.0;
        y[n] = 2.0 * std::sin(2.0 * std::numbers::pi * 100.0 * t + 1.0) + 0.2;
    }
    return y;
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void correct_reproduces_the_published_example_data() {
        QTest::addColumn<QString>("model");
        QTest::addColumn<double>("ax");
        QTest::addColumn<double>("ay");
        QTest::addColumn<double>("az");
        QTest::newRow("rotation") << "rotation" << 0.390250 << 0.332915 << 0.881460;
        QTest::newRow("imeko2020") << "imeko2020" << 0.616735 << 0.411841 << 0.881460;
    }
    void correct_reproduces_the_published_example() {
        QFETCH(QString, model);
        QFETCH(double, ax);
        QFETCH(double, ay);
        QFETCH(double, az);
        const Run run =
            run_cli({QStringLiteral("correct"), QStringLiteral("--tilt"), QStringLiteral("35"),
                     QStringLiteral("--rotation"), QStringLiteral("30"), QStringLiteral("--x"),
                     QStringLiteral("0.1,20"), QStringLiteral("--y"), QStringLiteral("0.1,20"),
                     QStringLiteral("--z"), QStringLiteral("1.01,0"), QStringLiteral("--model"),
                     model, QStringLiteral("--json")});
        QCOMPARE(run.exit_code, 0);
        const QJsonObject o = parse_json(run);
        const QJsonArray magnitude = o.value(QStringLiteral("magnitude")).toArray();
        const QJsonArray a = o.value(QStringLiteral("A")).toArray();
        QCOMPARE(magnitude.size(), 3);
        QCOMPARE(a.size(), 3);
        const double expected[3] = {ax, ay, az};
        for (int k = 0; k < 3; ++k) {
            // The published values carry six decimals.
            TC_COMPARE_ABS(magnitude[k].toDouble(), expected[k], 5e-7);
            const QJsonArray c = a[k].toArray();
            QCOMPARE(c.size(), 2);
            TC_COMPARE_REL(std::hypot(c[0].toDouble(), c[1].toDouble()), magnitude[k].toDouble(),
                           1e-12);
        }
    }

    void correct_without_spurious_motion_is_eq_1_to_3() {
        const Run run =
            run_cli({QStringLiteral("--json"), QStringLiteral("correct"), QStringLiteral("--tilt"),
                     QStringLiteral("55"), QStringLiteral("--rotation"), QStringLiteral("45")});
        QCOMPARE(run.exit_code, 0);
        const QJsonArray m = parse_json(run).value(QStringLiteral("magnitude")).toArray();
        const double a = 55.0 * std::numbers::pi / 180.0;
        const double w = 45.0 * std::numbers::pi / 180.0;
        TC_COMPARE_ABS(m[0].toDouble(), std::abs(std::sin(a) * std::cos(w)), 1e-15);
        TC_COMPARE_ABS(m[1].toDouble(), std::abs(std::sin(a) * std::sin(w)), 1e-15);
        TC_COMPARE_ABS(m[2].toDouble(), std::abs(std::cos(a)), 1e-15);
    }

    void correct_prints_readable_text_without_json() {
        const Run run =
            run_cli({QStringLiteral("correct"), QStringLiteral("--tilt"), QStringLiteral("35"),
                     QStringLiteral("--rotation"), QStringLiteral("30"), QStringLiteral("--x"),
                     QStringLiteral("0.1,20"), QStringLiteral("--y"), QStringLiteral("0.1,20"),
                     QStringLiteral("--z"), QStringLiteral("1.01,0")});
        QCOMPARE(run.exit_code, 0);
        const QString text = QString::fromUtf8(run.out);
        QVERIFY2(text.contains(QStringLiteral("|A| 0.390250")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("|A| 0.881460")), qPrintable(text));
    }

    void fit_reproduces_the_published_example_data() {
        QTest::addColumn<QString>("format");
        QTest::newRow("wav") << "wav";
        QTest::newRow("csv") << "csv";
    }
    void fit_reproduces_the_published_example() {
        QFETCH(QString, format);
        const std::vector<double> y = example_sine();
        const QString path = dir_.filePath(QStringLiteral("example.") + format);
        if (format == QLatin1String("wav")) {
            QVERIFY(triaxcal::rig::write_wav_file(path, 10000.0, {y}).ok());
        } else {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("time_s,signal_v\n");
            for (std::size_t n = 0; n < y.size(); ++n) {
                f.write(QByteArray::number(static_cast<double>(n) / 10000.0, 'g', 17) + ',' +
                        QByteArray::number(y[n], 'g', 17) + '\n');
            }
        }
        const Run run = run_cli({QStringLiteral("fit"), path, QStringLiteral("--freq"),
                                 QStringLiteral("100"), QStringLiteral("--json")});
        QVERIFY2(run.exit_code == 0, qPrintable(run.err));
        const QJsonObject o = parse_json(run);
        TC_COMPARE_REL(o.value(QStringLiteral("amplitude_peak")).toDouble(), 2.0, 1e-9);
        TC_COMPARE_REL(o.value(QStringLiteral("amplitude_rms")).toDouble(), std::sqrt(2.0), 1e-9);
        TC_COMPARE_REL(o.value(QStringLiteral("phase_deg")).toDouble(), 180.0 / std::numbers::pi,
                       1e-9);
        TC_COMPARE_REL(o.value(QStringLiteral("offset")).toDouble(), 0.2, 1e-9);
        TC_COMPARE_REL(o.value(QStringLiteral("frequency_hz")).toDouble(), 100.0, 1e-12);
        QVERIFY(o.value(QStringLiteral("residual_rms")).toDouble() < 1e-9);
        for (const char* key : {"thd_percent", "snr_db"}) {
            QVERIFY2(o.contains(QLatin1String(key)), key);
        }

        const Run four =
            run_cli({QStringLiteral("fit"), path, QStringLiteral("--freq"), QStringLiteral("100.2"),
                     QStringLiteral("--four-param"), QStringLiteral("--json")});
        QVERIFY2(four.exit_code == 0, qPrintable(four.err));
        TC_COMPARE_REL(parse_json(four).value(QStringLiteral("frequency_hz")).toDouble(), 100.0,
                       1e-9);
        // Without --freq the spectrum's peak starts the 4-parameter fit.
        const Run peak = run_cli({QStringLiteral("fit"), path, QStringLiteral("--json")});
        QVERIFY2(peak.exit_code == 0, qPrintable(peak.err));
        TC_COMPARE_REL(parse_json(peak).value(QStringLiteral("frequency_hz")).toDouble(), 100.0,
                       1e-9);
    }

    void bad_usage_exits_2_with_a_message_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("expected");
        QTest::newRow("unknown command") << QStringList{"frobnicate"} << "unknown command";
        QTest::newRow("no command") << QStringList{} << "Usage";
        QTest::newRow("bad phasor")
            << QStringList{"correct", "--tilt", "35", "--rotation", "0", "--x", "0.1"}
            << "--x: expected AMP,PHASE";
        QTest::newRow("missing tilt") << QStringList{"correct", "--rotation", "0"} << "--tilt";
        QTest::newRow("bad model")
            << QStringList{"correct", "--tilt", "1", "--rotation", "0", "--model", "eq8"}
            << "--model";
        QTest::newRow("bad axes") << QStringList{"correct", "--tilt", "1",    "--rotation",
                                                 "0",       "--axes", "x,x,z"}
                                  << "--axes";
        QTest::newRow("missing file")
            << QStringList{"fit", "/nonexistent/a.wav"} << "/nonexistent/a.wav: no such file";
        QTest::newRow("bad freq") << QStringList{"fit", "x.wav", "--freq", "abc"}
                                  << "--freq: expected a number";
        QTest::newRow("unknown option") << QStringList{"fit", "x.wav", "--bogus"} << "bogus";
    }
    void bad_usage_exits_2_with_a_message() {
        QFETCH(QStringList, args);
        QFETCH(QString, expected);
        const Run run = run_cli(args);
        QCOMPARE(run.exit_code, 2);
        QVERIFY2(run.err.contains(expected), qPrintable(run.err));
    }

    void fit_of_a_missing_channel_names_the_file() {
        const QString path = dir_.filePath(QStringLiteral("one.wav"));
        QVERIFY(triaxcal::rig::write_wav_file(path, 10000.0, {example_sine()}).ok());
        const Run run =
            run_cli({QStringLiteral("fit"), path, QStringLiteral("--channel"), QStringLiteral("3"),
                     QStringLiteral("--freq"), QStringLiteral("100")});
        QCOMPARE(run.exit_code, 2);
        QVERIFY2(run.err.contains(QStringLiteral("has 1 channel")), qPrintable(run.err));
    }

    void db_option_is_accepted_before_and_after_the_command() {
        const QString db = dir_.filePath(QStringLiteral("t.sqlite"));
        const Run before =
            run_cli({QStringLiteral("--db"), db, QStringLiteral("correct"),
                     QStringLiteral("--tilt"), QStringLiteral("0"), QStringLiteral("--rotation"),
                     QStringLiteral("0"), QStringLiteral("--json")});
        QCOMPARE(before.exit_code, 0);
        const Run after =
            run_cli({QStringLiteral("correct"), QStringLiteral("--tilt"), QStringLiteral("0"),
                     QStringLiteral("--rotation"), QStringLiteral("0"), QStringLiteral("--db"), db,
                     QStringLiteral("--json")});
        QCOMPARE(after.exit_code, 0);
        QCOMPARE(before.out, after.out);
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
