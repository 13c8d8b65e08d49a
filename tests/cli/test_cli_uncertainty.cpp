// `triaxcal-cli uncertainty` end to end (FORMATS.md §1, §7): the published examples of
// tests/data/EXAMPLES.md from their model files, the output JSON, --trials/--seed/--out, and
// exit codes with messages that name the file and the problem.
#include "cli_process.hpp"
#include "near.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using triaxcal::test::parse_json;
using triaxcal::test::Run;
using triaxcal::test::run_cli;

namespace {

QString data(const char* name) {
    return QStringLiteral(TRIAXCAL_TEST_DATA "/") + QString::fromLatin1(name);
}

double at(const QJsonObject& o, const char* output, const char* part, const char* key) {
    return o.value(QLatin1String(output))
        .toObject()
        .value(QLatin1String(part))
        .toObject()
        .value(QLatin1String(key))
        .toDouble(std::nan(""));
}

double interval(const QJsonObject& o, const char* output, const char* part, const char* key,
                int end) {
    return o.value(QLatin1String(output))
        .toObject()
        .value(QLatin1String(part))
        .toObject()
        .value(QLatin1String(key))
        .toArray()
        .at(end)
        .toDouble(std::nan(""));
}

} // namespace

class TestCliUncertainty : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

    QString write(const char* name, const QByteArray& text) {
        const QString path = dir_.filePath(QLatin1String(name));
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

private slots:
    // GUM H.2 (JCGM 100): R = 127.732 Ω, u = 0.070 Ω; X = 219.847 Ω, u = 0.296 Ω;
    // Z = 254.260 Ω, u = 0.237 Ω; r(R,X) = −0.591, r(X,Z) = 0.993; Monte Carlo agrees to two
    // significant digits in u. With --trials and --seed overriding the file's.
    void gum_h2_impedance() {
        const Run run = run_cli({QStringLiteral("uncertainty"), data("gum_h2_impedance.model.json"),
                                 QStringLiteral("--trials"), QStringLiteral("200000"),
                                 QStringLiteral("--seed"), QStringLiteral("5")});
        QCOMPARE(run.exit_code, 0);
        const QJsonObject o = parse_json(run);
        QCOMPARE(o.keys(), (QStringList{"R", "X", "Z"}));
        const struct {
            const char* name;
            double y, u;
        } published[] = {{"R", 127.732, 0.070}, {"X", 219.847, 0.296}, {"Z", 254.260, 0.237}};
        for (const auto& p : published) {
            TC_COMPARE_ABS(at(o, p.name, "gum", "estimate"), p.y, 0.0005);
            TC_COMPARE_ABS(at(o, p.name, "gum", "u"), p.u, 0.0005);
            TC_COMPARE_ABS(at(o, p.name, "mc", "u"), p.u,
                           0.5 * std::pow(10.0, std::floor(std::log10(p.u)) - 1));
            QCOMPARE(at(o, p.name, "mc", "trials"), 200000.0);
            QCOMPARE(at(o, p.name, "mc", "seed"), 5.0);
        }
        const QJsonObject r = o.value(QLatin1String("R")).toObject();
        TC_COMPARE_ABS(r.value(QLatin1String("gum"))
                           .toObject()
                           .value(QLatin1String("correlations"))
                           .toObject()
                           .value(QLatin1String("X"))
                           .toDouble(),
                       -0.591, 0.0005);
        const QJsonArray budget = r.value(QLatin1String("budget")).toArray();
        QCOMPARE(budget.size(), 3);
        QCOMPARE(budget.at(0).toObject().value(QLatin1String("input")).toString(),
                 QStringLiteral("V"));
        QVERIFY(r.value(QLatin1String("gum_validated")).isBool());
    }

    // JCGM 101 §9.2.3 from its file (10⁶ trials, seed 1): GUM 0.00, u = 2.00, ±3.92;
    // Monte Carlo u = 2.00, ±3.88.
    void jcgm101_rectangular() {
        const Run run = run_cli(
            {QStringLiteral("uncertainty"), data("jcgm101_9_2_additive_rectangular.model.json")});
        QCOMPARE(run.exit_code, 0);
        const QJsonObject o = parse_json(run);
        TC_COMPARE_ABS(at(o, "Y", "gum", "u"), 2.00, 0.005);
        TC_COMPARE_ABS(interval(o, "Y", "gum", "interval", 1), 3.92, 0.005);
        TC_COMPARE_ABS(at(o, "Y", "mc", "u"), 2.00, 0.005);
        TC_COMPARE_ABS(interval(o, "Y", "mc", "interval_symmetric", 0), -3.88, 0.01);
        TC_COMPARE_ABS(interval(o, "Y", "mc", "interval_symmetric", 1), 3.88, 0.01);
        QCOMPARE(at(o, "Y", "mc", "trials"), 1e6);
        QVERIFY(o.value(QLatin1String("Y"))
                    .toObject()
                    .value(QLatin1String("gum"))
                    .toObject()
                    .value(QLatin1String("nu_eff"))
                    .isNull()); // ∞
    }

    // The same seed gives the same result; another seed another Monte Carlo; --out writes
    // what stdout shows, with or without --json.
    void seed_and_out() {
        const QString model = data("jcgm101_9_2_additive_rectangular.model.json");
        const QString out = dir_.filePath(QStringLiteral("result.json"));
        const Run a = run_cli({QStringLiteral("uncertainty"), model, QStringLiteral("--trials"),
                               QStringLiteral("50000"), QStringLiteral("--out"), out});
        const Run b = run_cli({QStringLiteral("--json"), QStringLiteral("uncertainty"), model,
                               QStringLiteral("--trials"), QStringLiteral("50000")});
        const Run c =
            run_cli({QStringLiteral("uncertainty"), model, QStringLiteral("--trials"),
                     QStringLiteral("50000"), QStringLiteral("--seed"), QStringLiteral("2")});
        QCOMPARE(a.exit_code, 0);
        QCOMPARE(a.out, b.out);
        QVERIFY(at(parse_json(a), "Y", "mc", "u") != at(parse_json(c), "Y", "mc", "u"));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), a.out);
    }

    void errors_data() {
        QTest::addColumn<QString>("file");    // written to the temporary folder, or a path
        QTest::addColumn<QByteArray>("text"); // empty: use `file` as it is
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("expected");
        const QByteArray inputs =
            R"({"X1": {"dist": "normal", "mean": 1, "sd": 0.1}, "X2": {"dist": "normal", "mean": -2, "sd": 0.1}})";
        const auto model = [&](const QByteArray& outputs) {
            return QByteArray(R"({"format": "triaxcal-model/1", "outputs": )") + outputs +
                   R"(, "inputs": )" + inputs + "}";
        };
        QTest::newRow("missing file")
            << "/nonexistent/m.model.json" << QByteArray() << QStringList{} << 2
            << "/nonexistent/m.model.json: cannot read";
        QTest::newRow("unknown input")
            << "unknown.model.json" << model(R"({"Y": "X1 + X3"})") << QStringList{} << 2
            << "unknown.model.json: outputs.Y, position 6: unknown name 'X3'";
        QTest::newRow("bad trials") << "ok.model.json" << model(R"({"Y": "X1 + X2"})")
                                    << QStringList{"--trials", "5"} << 2 << "--trials: at least";
        QTest::newRow("too many trials")
            << "ok3.model.json" << model(R"({"Y": "X1 + X2"})")
            << QStringList{"--trials", "10000000000"} << 2 << "--trials: at most 200000000 trials";
        QTest::newRow("not a number")
            << "ok2.model.json" << model(R"({"Y": "X1 + X2"})") << QStringList{"--seed", "-1"} << 2
            << "--seed: expected a whole number";
        // sqrt of a negative number: at the expectations (the GUM framework), or only in some
        // trials (the Monte Carlo names the output and the trial).
        QTest::newRow("NaN at the estimate")
            << "nan.model.json" << model(R"m({"Y": "sqrt(X2)"})m") << QStringList{} << 1
            << "GUM framework: model output 'Y' is NaN at the input values";
        QTest::newRow("NaN in a trial")
            << "nan2.model.json" << model(R"m({"Y": "sqrt(X1 - 0.8)"})m")
            << QStringList{"--trials", "1000"} << 1
            << "Monte Carlo: model output 'Y' is NaN in trial";
    }
    void errors() {
        QFETCH(QString, file);
        QFETCH(QByteArray, text);
        QFETCH(QStringList, extra);
        QFETCH(int, code);
        QFETCH(QString, expected);
        const QString path = text.isEmpty() ? file : write(qPrintable(file), text);
        const Run run = run_cli(QStringList{QStringLiteral("uncertainty"), path} + extra);
        QCOMPARE(run.exit_code, code);
        QVERIFY2(run.err.contains(expected), qPrintable(run.err));
        QVERIFY(run.out.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestCliUncertainty)
#include "test_cli_uncertainty.moc"
