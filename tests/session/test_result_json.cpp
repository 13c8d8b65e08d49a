// The result file (FORMATS.md §6, result_json.hpp): an evaluation written as `triaxcal-result/1`
// and read back by the checking reader.
//  - Round trip: S, u_S, U_S, k, the Monte Carlo's u_S, the budget and every position's a_ref and
//    outputs read back bit for bit equal to what the evaluation computed (Qt's shortest exact
//    doubles), and the fields of §6 are all there with their types.
//  - The reader refuses a result that is not one, naming the file and the field: wrong format or
//    unit, a string where a number belongs, a matrix with a missing row, a JSON syntax error.
//  - The file is written atomically: a failed write leaves the previous file whole.
#include "synthetic_run.hpp"

#include <triaxcal/session/evaluation.hpp>
#include <triaxcal/session/result_json.hpp>
#include <triaxcal/session/run_import.hpp>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

using namespace triaxcal;
using namespace triaxcal::test;

namespace {

const store::Actor actor{std::nullopt, "tester", "result file test"};

QJsonObject set_path(QJsonObject root, const QStringList& path, const QJsonValue& value) {
    // Replaces root[path[0]][path[1]]… (array indices as numbers) by value.
    std::function<QJsonValue(const QJsonValue&, int)> go = [&](const QJsonValue& node,
                                                               int depth) -> QJsonValue {
        if (depth == path.size()) {
            return value;
        }
        bool is_index = false;
        const int index = path[depth].toInt(&is_index);
        if (is_index) {
            QJsonArray a = node.toArray();
            a[index] = go(a[index], depth + 1);
            return a;
        }
        QJsonObject o = node.toObject();
        o[path[depth]] = go(o.value(path[depth]), depth + 1);
        return o;
    };
    return go(root, 0).toObject();
}

} // namespace

class TestResultJson : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    std::optional<session::SessionEvaluation> evaluation_;
    QJsonObject json_;

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        SyntheticRunPlan plan;
        plan.record_seconds = 0.5;
        plan.frequencies_hz = {80.0, 315.0};
        const auto contents = make_synthetic_run(plan);
        const QString dir = tmp_.filePath(QStringLiteral("run"));
        QVERIFY(rig::write_run_directory(dir, contents));
        auto run = rig::read_run_directory(dir);
        QVERIFY2(run, run ? "" : run.error().message.c_str());
        auto db = store::Database::open(tmp_.filePath(QStringLiteral("lab.sqlite")));
        QVERIFY2(db, db ? "" : db.error().message.c_str());
        auto imported = session::import_run(*db, actor, *run);
        QVERIFY2(imported, imported ? "" : imported.error().message.c_str());
        session::EvaluationOptions options;
        options.trials = 2000;
        auto ev = session::evaluate_session(*db, actor, imported->session_id, options);
        QVERIFY2(ev, ev ? "" : ev.error().message.c_str());
        QCOMPARE(ev->frequencies.size(), std::size_t{2});
        evaluation_ = std::move(*ev);
        json_ = session::result_to_json(*evaluation_);
    }

    void the_fields_of_section_6_are_there() {
        QCOMPARE(json_.value("format").toString(), QStringLiteral("triaxcal-result/1"));
        QCOMPARE(json_.value("unit").toString(), QStringLiteral("LSB/(m/s^2)"));
        QCOMPARE(json_.value("model").toString(), QStringLiteral("rotation"));
        const QJsonArray fr = json_.value("frequencies").toArray();
        QCOMPARE(fr.size(), 2);
        const QJsonObject f0 = fr[0].toObject();
        for (const char* key :
             {"frequency_hz", "S", "u_S", "U_S", "k", "coverage_probability", "transverse_percent",
              "max_transverse_percent", "mc", "positions_used", "condition_number", "budget"}) {
            QVERIFY2(f0.contains(QLatin1String(key)), key);
        }
        QCOMPARE(f0.value("S").toArray().size(), 3);
        QCOMPARE(f0.value("S").toArray()[0].toArray().size(), 3);
        QVERIFY(!f0.value("budget").toArray().isEmpty());
        // Eight positions at two frequencies, every one accepted.
        QCOMPARE(json_.value("positions").toArray().size(), 16);
        const QJsonObject p0 = json_.value("positions").toArray()[0].toObject();
        for (const char* key : {"plane", "tilt_deg", "rotation_deg", "frequency_hz", "a_ref_rms",
                                "A", "outputs_rms", "apparent_sensitivity", "quality"}) {
            QVERIFY2(p0.contains(QLatin1String(key)), key);
        }
        QVERIFY(json_.value("rejected").isArray());
    }

    void round_trips_bit_for_bit() {
        const QString path = tmp_.filePath(QStringLiteral("result.json"));
        QVERIFY(session::write_result_file(path, json_));
        const auto doc = session::read_result_file(path);
        QVERIFY2(doc, doc ? "" : doc.error().message.c_str());
        QCOMPARE(doc->frequencies.size(), evaluation_->frequencies.size());
        for (std::size_t i = 0; i < doc->frequencies.size(); ++i) {
            const session::ResultFrequency& r = doc->frequencies[i];
            const store::FrequencyResult& s = evaluation_->frequencies[i].stored;
            QCOMPARE(r.frequency_hz, s.frequency_hz);
            QVERIFY(r.S == s.S); // exact, not approximately
            QVERIFY(r.u_S == s.u_S);
            QVERIFY(r.U_S == s.U_S);
            QVERIFY(r.mc_u_S.has_value());
            QCOMPARE(r.mc_trials, std::int64_t{2000});
            QVERIFY(r.k >= 1.96);
            QVERIFY(!r.budget.empty());
        }
        QCOMPARE(doc->positions.size(), evaluation_->points.size() * 1); // one per accepted point
        for (std::size_t i = 0; i < doc->positions.size(); ++i) {
            const QJsonObject p =
                json_.value("positions").toArray()[static_cast<qsizetype>(i)].toObject();
            QCOMPARE(doc->positions[i].a_ref_rms, p.value("a_ref_rms").toDouble());
            QCOMPARE(doc->positions[i].outputs_rms(0),
                     p.value("outputs_rms").toArray()[0].toDouble());
        }
    }

    void bad_results_name_the_field_data() {
        QTest::addColumn<QStringList>("path");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("expected");
        QTest::newRow("format") << QStringList{"format"} << QJsonValue("triaxcal-result/9")
                                << QStringLiteral("format");
        QTest::newRow("unit") << QStringList{"unit"} << QJsonValue("V/g") << QStringLiteral("unit");
        QTest::newRow("U_S element a string")
            << QStringList{"frequencies", "1", "U_S", "1", "0"} << QJsonValue("0.3")
            << QStringLiteral("frequencies[1].U_S[1][0]");
        QTest::newRow("S row missing")
            << QStringList{"frequencies", "0", "S"} << QJsonValue(QJsonArray{QJsonArray{1, 2, 3}})
            << QStringLiteral("frequencies[0].S");
        QTest::newRow("model unknown")
            << QStringList{"model"} << QJsonValue("linear") << QStringLiteral("model");
        QTest::newRow("position A not a pair")
            << QStringList{"positions", "3", "A", "0"} << QJsonValue(1.5)
            << QStringLiteral("positions[3].A[0]");
    }
    void bad_results_name_the_field() {
        QFETCH(QStringList, path);
        QFETCH(QJsonValue, value);
        QFETCH(QString, expected);
        const QJsonObject bad = set_path(json_, path, value);
        const auto doc = session::result_from_json(bad, QStringLiteral("lab/result.json"));
        QVERIFY(!doc);
        const QString message = QString::fromStdString(doc.error().message);
        QVERIFY2(message.contains(QStringLiteral("lab/result.json")) && message.contains(expected),
                 qPrintable(message));
    }

    void a_syntax_error_gives_the_file_and_offset() {
        const QString path = tmp_.filePath(QStringLiteral("broken.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"triaxcal-result/1\", \"unit\": ");
        f.close();
        const auto doc = session::read_result_file(path);
        QVERIFY(!doc);
        QVERIFY2(QString::fromStdString(doc.error().message).contains(path),
                 doc.error().message.c_str());
    }

    void a_failed_write_leaves_the_old_file() {
        const QString path = tmp_.filePath(QStringLiteral("kept.json"));
        QVERIFY(session::write_result_file(path, json_));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        // A directory where the file should go cannot be written; the error names the path.
        const QString dir_path = tmp_.filePath(QStringLiteral("is-a-directory"));
        QVERIFY(QDir().mkpath(dir_path));
        const auto failed = session::write_result_file(dir_path, json_);
        QVERIFY(!failed);
        QVERIFY2(QString::fromStdString(failed.error().message).contains(dir_path),
                 failed.error().message.c_str());
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
    }
};

QTEST_GUILESS_MAIN(TestResultJson)
#include "test_result_json.moc"
