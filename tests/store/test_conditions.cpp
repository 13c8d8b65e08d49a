// Environmental conditions of a session (schema v2, conditions.hpp): round trip in recording
// order, the ranges a certificate states, values out of range refused by name, readings that
// can be neither changed nor deleted, and every reading in the audit trail.
#include "store_fixture.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/migrations.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

class TestConditions : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    std::optional<Database> db_;
    std::int64_t session_ = 0;

    static ConditionsReading reading(std::int64_t session, ConditionsStage stage, double t,
                                     std::optional<double> rh, std::optional<double> p) {
        ConditionsReading r;
        r.session_id = session;
        r.stage = stage;
        r.temperature_c = t;
        r.relative_humidity_percent = rh;
        r.pressure_hpa = p;
        return r;
    }

private slots:
    void init() {
        db_.reset();
        auto opened = Database::open(dir_.filePath(QStringLiteral("lab-%1.db")
                                                       .arg(QTest::currentTestFunction())));
        QVERIFY2(opened.ok(), opened ? "" : opened.error().message.c_str());
        db_.emplace(std::move(*opened));
        auto s = seed(*db_, "c1", 1, 1, {80.0});
        QVERIFY2(s.ok(), s ? "" : s.error().message.c_str());
        session_ = s->session_id;
    }

    void readings_round_trip_in_order_with_their_range() {
        const Actor a{std::nullopt, "tester", "conditions at start"};
        auto first = record_conditions(*db_, a,
                                       reading(session_, ConditionsStage::start, 22.8, 41.0, std::nullopt));
        QVERIFY2(first.ok(), first ? "" : first.error().message.c_str());
        auto r2 = reading(session_, ConditionsStage::end, 23.6, 44.5, 1009.5);
        r2.notes = "air conditioning cycled";
        QVERIFY(record_conditions(*db_, a, r2).ok());

        auto list = list_conditions(*db_, session_);
        QVERIFY2(list.ok(), list ? "" : list.error().message.c_str());
        QCOMPARE(list->size(), std::size_t(2));
        QCOMPARE((*list)[0].stage, ConditionsStage::start);
        QCOMPARE((*list)[0].temperature_c, 22.8);
        QCOMPARE((*list)[0].relative_humidity_percent, std::optional<double>(41.0));
        QVERIFY(!(*list)[0].pressure_hpa);
        QVERIFY(!(*list)[0].recorded_at.empty());
        QCOMPARE((*list)[1].stage, ConditionsStage::end);
        QCOMPARE((*list)[1].notes, std::string("air conditioning cycled"));

        auto range = conditions_range(*list);
        QVERIFY(range.has_value());
        QCOMPARE(range->readings, 2);
        QCOMPARE(range->temperature_min_c, 22.8);
        QCOMPARE(range->temperature_max_c, 23.6);
        QCOMPARE(range->humidity_min_percent, std::optional<double>(41.0));
        QCOMPARE(range->humidity_max_percent, std::optional<double>(44.5));
        QCOMPARE(range->pressure_min_hpa, std::optional<double>(1009.5));
        QCOMPARE(range->pressure_max_hpa, std::optional<double>(1009.5));
        QVERIFY(!conditions_range({}).has_value());

        AuditFilter filter;
        filter.table_name = "session_conditions";
        auto audit = list_audit(*db_, filter);
        QVERIFY(audit.ok());
        QCOMPARE(audit->size(), std::size_t(2));
        QCOMPARE(audit->front().row_id, std::optional<std::int64_t>(*first));
        QCOMPARE(audit->front().reason, std::string("conditions at start"));
        QVERIFY(audit->front().new_value->find("22.8") != std::string::npos);
    }

    void out_of_range_values_are_refused_by_name() {
        const Actor a = tester();
        struct Case {
            ConditionsReading r;
            const char* names;
        };
        const Case cases[] = {
            {reading(session_, ConditionsStage::start, 95.0, 40.0, std::nullopt), "temperature"},
            {reading(session_, ConditionsStage::start, 23.0, 130.0, std::nullopt),
             "relative humidity"},
            {reading(session_, ConditionsStage::start, 23.0, 40.0, 101325.0), "air pressure"},
            {reading(session_, ConditionsStage::start, std::nan(""), 40.0, std::nullopt),
             "temperature"},
            {reading(session_ + 100, ConditionsStage::start, 23.0, 40.0, std::nullopt),
             "no calibration session"},
        };
        for (const auto& c : cases) {
            auto id = record_conditions(*db_, a, c.r);
            QVERIFY(!id.ok());
            QVERIFY2(id.error().message.find(c.names) != std::string::npos,
                     id.error().message.c_str());
        }
        auto list = list_conditions(*db_, session_);
        QVERIFY(list.ok());
        QVERIFY(list->empty());
        QVERIFY(!parse_conditions_stage("halfway").ok());
        QCOMPARE(*parse_conditions_stage("during"), ConditionsStage::during);
    }

    void readings_are_never_changed_or_deleted() {
        QVERIFY(record_conditions(*db_, tester(),
                                  reading(session_, ConditionsStage::start, 23.0, 40.0, 1013.0))
                    .ok());
        QSqlQuery q(db_->connection());
        QVERIFY(!q.exec(QStringLiteral("UPDATE session_conditions SET temperature_c = 20")));
        QVERIFY(q.lastError().databaseText().contains(QStringLiteral("never changed")));
        QVERIFY(!q.exec(QStringLiteral("DELETE FROM session_conditions")));
        QVERIFY(q.lastError().databaseText().contains(QStringLiteral("never deleted")));
        auto list = list_conditions(*db_, session_);
        QVERIFY(list.ok());
        QCOMPARE(list->size(), std::size_t(1));
        QCOMPARE(list->front().temperature_c, 23.0);
    }

    // A laboratory's database from the release before (schema 1) opens with the new program:
    // step 2 is applied, what was there stays, and check() finds the new triggers in place.
    void a_version_1_database_is_upgraded_keeping_its_rows() {
        const QString path = dir_.filePath(QStringLiteral("v1.db"));
        std::int64_t customer = 0;
        {
            DatabaseOptions v1;
            const auto all = schema_migrations();
            v1.migrations = all.first(1);
            auto old = Database::open(path, v1);
            QVERIFY2(old.ok(), old ? "" : old.error().message.c_str());
            QCOMPARE(old->schema_version(), 1);
            Customer c;
            c.name = "Laboratorio Rossi";
            auto id = insert_customer(*old, tester(), c);
            QVERIFY(id.ok());
            customer = *id;
            QSqlQuery q(old->connection());
            QVERIFY(!q.exec(QStringLiteral("SELECT count(*) FROM session_conditions")));
        }
        auto db = Database::open(path);
        QVERIFY2(db.ok(), db ? "" : db.error().message.c_str());
        QCOMPARE(db->schema_version(), latest_schema_version());
        auto back = get_customer(*db, customer);
        QVERIFY(back.ok());
        QCOMPARE(back->name, std::string("Laboratorio Rossi"));
        QSqlQuery q(db->connection());
        QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM session_conditions")));
        for (std::string_view trigger : protective_triggers()) {
            QSqlQuery t(db->connection());
            QVERIFY(t.exec(QStringLiteral("SELECT count(*) FROM sqlite_master WHERE type = "
                                          "'trigger' AND name = '%1'")
                               .arg(QString::fromLatin1(trigger.data(),
                                                        static_cast<qsizetype>(trigger.size())))));
            QVERIFY(t.next());
            QVERIFY2(t.value(0).toInt() == 1, trigger.data());
        }
    }
};

QTEST_GUILESS_MAIN(TestConditions)
#include "test_conditions.moc"
