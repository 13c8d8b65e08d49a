// Plans (plan.hpp): the default plan of the issue, JSON round trip with errors naming the field,
// the refusal of plans that cannot determine the matrix, and saved plan templates.
#include <triaxcal/session/plan.hpp>
#include <triaxcal/session/plan_templates.hpp>
#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/settings.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

using namespace triaxcal;
using namespace triaxcal::session;

class TestPlan : public QObject {
    Q_OBJECT
private slots:
    void third_octaves_are_iso_266() {
        const std::vector<double> f = third_octave_frequencies(5.0, 3150.0);
        QCOMPARE(static_cast<int>(f.size()), 29);
        QCOMPARE(f.front(), 5.0);
        QCOMPARE(f[1], 6.3);
        QCOMPARE(f[8], 31.5);
        QCOMPARE(f.back(), 3150.0);
        for (std::size_t i = 1; i < f.size(); ++i) {
            // Each step is a third of an octave within the rounding of the preferred numbers.
            QVERIFY(std::abs(std::log2(f[i] / f[i - 1]) - 1.0 / 3.0) < 0.03);
        }
    }

    void default_plan_is_the_issues() {
        const CalibrationPlan plan = default_calibration_plan();
        QCOMPARE(static_cast<int>(plan.positions.size()), 10);
        QCOMPARE(QString::fromStdString(plan.positions.front().id()), QStringLiteral("P00_r0"));
        QCOMPARE(QString::fromStdString(plan.positions[4].id()), QStringLiteral("P35_r45"));
        QCOMPARE(plan.positions[4].tilt_deg, 35.0);
        QCOMPARE(QString::fromStdString(plan.positions.back().id()), QStringLiteral("P90_r0"));
        QCOMPARE(static_cast<int>(plan.point_count()), 290);
        QVERIFY(check_plan(plan).ok());
    }

    void json_round_trip() {
        CalibrationPlan plan = default_calibration_plan();
        plan.rules.target_a_ref_rms = 5.0;
        plan.rules.max_attempts = 2;
        plan.positions[3].axes = "x,-y,-z";
        const auto back = calibration_plan_from_json(to_json(plan));
        QVERIFY2(back.ok(), back ? "" : back.error().message.c_str());
        QCOMPARE(to_json(*back), to_json(plan));
        QCOMPARE(back->rules.max_attempts, 2);
        QCOMPARE(QString::fromStdString(back->positions[3].axes), QStringLiteral("x,-y,-z"));
    }

    void bad_plans_data() {
        QTest::addColumn<QString>("edit");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no positions") << "positions=[]" << "plan.positions: expected a list";
        QTest::newRow("bad rotation") << "rotation" << "plan.positions[1].rotation_deg: expected a number";
        QTest::newRow("bad axes") << "axes" << "plan.positions[0].axes: ";
        QTest::newRow("negative frequency") << "frequency" << "plan.frequencies_hz[2]: expected a positive";
        QTest::newRow("twice") << "twice" << "plan.frequencies_hz[1]: 5 Hz is listed twice";
        QTest::newRow("zero attempts") << "attempts" << "plan.rules.max_attempts: 0 is below";
    }

    void bad_plans() {
        QFETCH(QString, edit);
        QFETCH(QString, expected);
        QJsonObject json = to_json(default_calibration_plan());
        QJsonArray positions = json.value(QStringLiteral("positions")).toArray();
        QJsonArray frequencies = json.value(QStringLiteral("frequencies_hz")).toArray();
        QJsonObject rules = json.value(QStringLiteral("rules")).toObject();
        if (edit == QLatin1String("positions=[]")) {
            positions = QJsonArray();
        } else if (edit == QLatin1String("rotation")) {
            QJsonObject p = positions[1].toObject();
            p.insert(QStringLiteral("rotation_deg"), QStringLiteral("45"));
            positions[1] = p;
        } else if (edit == QLatin1String("axes")) {
            QJsonObject p = positions[0].toObject();
            p.insert(QStringLiteral("axes"), QStringLiteral("x,y,w"));
            positions[0] = p;
        } else if (edit == QLatin1String("frequency")) {
            frequencies[2] = -8.0;
        } else if (edit == QLatin1String("twice")) {
            frequencies[1] = 5.0;
        } else if (edit == QLatin1String("attempts")) {
            rules.insert(QStringLiteral("max_attempts"), 0);
        }
        json.insert(QStringLiteral("positions"), positions);
        json.insert(QStringLiteral("frequencies_hz"), frequencies);
        json.insert(QStringLiteral("rules"), rules);
        const auto plan = calibration_plan_from_json(json);
        QVERIFY(!plan.ok());
        QVERIFY2(QString::fromStdString(plan.error().message).startsWith(expected),
                 plan.error().message.c_str());
    }

    void degenerate_plan_is_refused_naming_the_orientation() {
        CalibrationPlan plan;
        plan.frequencies_hz = {80.0};
        // Only the level table and ω = 0° on one tilt: nothing excites y.
        plan.positions = {{"P00", 0.0, 0.0, "x,y,z"}, {"P35", 35.0, 0.0, "x,y,z"},
                          {"P55", 55.0, 0.0, "x,y,z"}};
        const auto r = check_plan(plan);
        QVERIFY(!r.ok());
        const QString m = QString::fromStdString(r.error().message);
        QVERIFY2(m.startsWith(QStringLiteral("the planned positions cannot determine the sensitivity matrix")),
                 qPrintable(m));
        QVERIFY2(m.contains(QLatin1Char('y')), qPrintable(m));
        plan.positions.push_back({"P35", 35.0, 90.0, "x,y,z"});
        QVERIFY(check_plan(plan).ok());
    }

    void plan_templates_are_saved_replaced_and_deleted() {
        QTemporaryDir dir;
        auto db = store::Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY2(db.ok(), db ? "" : db.error().message.c_str());
        const store::Actor actor = store::system_actor("plan templates");
        auto none = list_plan_templates(*db);
        QVERIFY(none.ok());
        QVERIFY(none->empty());

        CalibrationPlan low = default_calibration_plan();
        low.frequencies_hz = {5.0, 10.0, 20.0};
        low.rules.max_attempts = 5;
        QVERIFY(save_plan_template(*db, actor, {"Low band", low}).ok());
        CalibrationPlan mid = default_calibration_plan();
        mid.frequencies_hz = {160.0};
        QVERIFY(save_plan_template(*db, actor, {"Acceptance", mid}).ok());
        auto two = list_plan_templates(*db);
        QVERIFY(two.ok());
        QCOMPARE(two->size(), std::size_t(2));
        QCOMPARE((*two)[0].name, std::string("Acceptance")); // by name
        QCOMPARE((*two)[1].plan.frequencies_hz, low.frequencies_hz);
        QCOMPARE((*two)[1].plan.rules.max_attempts, 5);
        QCOMPARE((*two)[1].plan.positions.size(), low.positions.size());
        QCOMPARE((*two)[1].plan.positions[3].rotation_deg, low.positions[3].rotation_deg);

        low.frequencies_hz = {8.0};
        QVERIFY(save_plan_template(*db, actor, {"Low band", low}).ok()); // replaces
        auto replaced = list_plan_templates(*db);
        QCOMPARE(replaced->size(), std::size_t(2));
        QCOMPARE((*replaced)[1].plan.frequencies_hz, std::vector<double>{8.0});

        // Refused: no name, or a plan that cannot determine S; nothing changes.
        QVERIFY(!save_plan_template(*db, actor, {"  ", low}).ok());
        CalibrationPlan flat;
        flat.frequencies_hz = {80.0};
        flat.positions = {{"P00", 0.0, 0.0, "x,y,z"}};
        auto refused = save_plan_template(*db, actor, {"Flat", flat});
        QVERIFY(!refused.ok());
        QVERIFY2(refused.error().message.find("Flat") != std::string::npos,
                 refused.error().message.c_str());
        QCOMPARE(list_plan_templates(*db)->size(), std::size_t(2));

        QCOMPARE(*delete_plan_template(*db, actor, "Acceptance"), true);
        QCOMPARE(*delete_plan_template(*db, actor, "Acceptance"), false);
        QCOMPARE(list_plan_templates(*db)->size(), std::size_t(1));

        // Every change is in the audit trail; a damaged setting is reported, not ignored.
        store::AuditFilter filter;
        filter.table_name = "settings";
        QVERIFY(list_audit(*db, filter)->size() >= 3);
        QVERIFY(store::set_setting(*db, actor, plan_templates_key,
                                   R"([{"name": "Broken", "plan": {"positions": 3}}])")
                    .ok());
        auto broken = list_plan_templates(*db);
        QVERIFY(!broken.ok());
        QVERIFY2(broken.error().message.find("Broken") != std::string::npos,
                 broken.error().message.c_str());
    }

    void record_length_covers_enough_periods() {
        MeasurementRules r;
        QCOMPARE(r.record_seconds(80.0), 1.0);
        QCOMPARE(r.record_seconds(5.0), 2.0);
    }
};

QTEST_GUILESS_MAIN(TestPlan)
#include "test_plan.moc"
