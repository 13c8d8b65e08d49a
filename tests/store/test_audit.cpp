// The audit trail: every write leaves who/what/when/old/new/why, the table refuses UPDATE and
// DELETE, and the hash chain names a row changed behind the program's back.
#include "store_fixture.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/check.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/migrations.hpp>
#include <triaxcal/store/users.hpp>

#include <QCryptographicHash>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QUuid>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

namespace {

/// Audit row n of a database whose schema had one step: the migrations' rows come first, one
/// per step, so the rows a test writes follow them.
qint64 audit_row(qint64 n) {
    return n - 1 + latest_schema_version();
}
QString row_sql(const char* sql, qint64 n) {
    return QString::fromUtf8(sql) + QString::number(audit_row(n));
}

QJsonObject json(const std::optional<std::string>& text) {
    return text ? QJsonDocument::fromJson(QByteArray::fromStdString(*text)).object()
                : QJsonObject();
}

/// A second connection that does what a tamperer would: drop the protective trigger, edit.
class Tamperer {
public:
    explicit Tamperer(const QString& path) : name_(QUuid::createUuid().toString()) {
        db_ = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name_);
        db_.setDatabaseName(path);
        db_.open();
    }
    ~Tamperer() {
        db_.close();
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(name_);
    }
    Tamperer(const Tamperer&) = delete;
    Tamperer& operator=(const Tamperer&) = delete;
    QString exec(const QString& sql) {
        QSqlQuery q(db_);
        return q.exec(sql) ? QString() : q.lastError().databaseText();
    }

private:
    QString name_;
    QSqlDatabase db_;
};

struct Filled {
    QTemporaryDir dir;
    QString path;
    std::optional<Database> db;
};

/// A database with a few audited changes: ids 1 (migrate) … 7.
void fill(Filled& f) {
    f.path = f.dir.filePath(QStringLiteral("lab.db"));
    auto db = Database::open(f.path);
    QVERIFY(db.ok());
    f.db.emplace(std::move(*db));
    for (const char* name : {"Alpha", "Bravo", "Charlie"}) {
        QVERIFY(insert_customer(*f.db, tester("new customer"), Customer{0, name, "", "", ""}).ok());
    }
    QVERIFY(
        update_customer(*f.db, tester("moved"), Customer{2, "Bravo", "Via Roma 1", "", ""}).ok());
    QVERIFY(update_customer(*f.db, tester("typo"), Customer{3, "Charly", "", "", ""}).ok());
    QVERIFY(update_customer(*f.db, tester("typo again"), Customer{3, "Charlie", "", "", ""}).ok());
}

} // namespace

class TestAudit : public QObject {
    Q_OBJECT
private slots:
    void canonical_text_matches_the_documented_form() {
        // Written out by hand from docs/database.md, independent of the implementation.
        AuditEntry e;
        e.id = 12;
        e.at = "2026-12-13T09:41:07.123Z";
        e.user_id = 3;
        e.user_name = "mario";
        e.action = "update";
        e.table_name = "customers";
        e.row_id = 7;
        e.old_value = R"({"name":"Ä"})";
        e.new_value = std::nullopt;
        e.reason = "typo";
        e.prev_hash = std::string(64, 'a');
        const std::string expected =
            "triaxcal-audit/1;i12;s24:2026-12-13T09:41:07.123Z;i3;s5:mario;"
            "s6:update;s9:customers;i7;s13:{\"name\":\"Ä\"};n;s4:typo;s64:" +
            std::string(64, 'a') + ";";
        QCOMPARE(QString::fromStdString(audit_canonical_text(e)), QString::fromStdString(expected));
        const QByteArray digest = QCryptographicHash::hash(QByteArray::fromStdString(expected),
                                                           QCryptographicHash::Sha256)
                                      .toHex();
        QCOMPARE(QString::fromStdString(audit_hash(e)), QString::fromLatin1(digest));
        e.user_id.reset(); // a null is not the same as any value
        QVERIFY(audit_hash(e) != digest.toStdString());
    }

    void every_write_records_who_what_when_old_new_why() {
        Filled f;
        fill(f);
        auto history = list_audit(*f.db, AuditFilter{std::string("customers"), 3, {}, 0, false});
        QVERIFY(history.ok());
        QCOMPARE(history->size(), std::size_t(3));
        const AuditEntry& insert = (*history)[0];
        QCOMPARE(QString::fromStdString(insert.action), QStringLiteral("insert"));
        QVERIFY(!insert.old_value);
        QCOMPARE(json(insert.new_value).value("name").toString(), QStringLiteral("Charlie"));
        const AuditEntry& typo = (*history)[1];
        QCOMPARE(QString::fromStdString(typo.action), QStringLiteral("update"));
        QCOMPARE(QString::fromStdString(typo.user_name), QStringLiteral("tester"));
        QCOMPARE(QString::fromStdString(typo.reason), QStringLiteral("typo"));
        QCOMPARE(json(typo.old_value).value("name").toString(), QStringLiteral("Charlie"));
        QCOMPARE(json(typo.new_value).value("name").toString(), QStringLiteral("Charly"));
        QVERIFY(
            QDateTime::fromString(QString::fromStdString(typo.at), Qt::ISODateWithMs).isValid());
        QVERIFY(typo.at.ends_with('Z'));
        // Chained: each row's prev_hash is the previous row's hash.
        auto all = list_audit(*f.db);
        QVERIFY(all.ok());
        for (std::size_t i = 1; i < all->size(); ++i) {
            QCOMPARE((*all)[i].prev_hash, (*all)[i - 1].hash);
            QCOMPARE((*all)[i].id, (*all)[i - 1].id + 1);
        }
        auto newest = list_audit(*f.db, AuditFilter{{}, {}, {}, 2, true});
        QVERIFY(newest.ok());
        QCOMPARE(newest->size(), std::size_t(2));
        QCOMPARE(newest->front().id, all->back().id);
    }

    void password_hashes_never_reach_the_audit_trail() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        User u;
        u.username = "mario";
        u.role = Role::metrologist;
        u.password_hash = "$argon2id$v=19$m=65536,t=2,p=1$c2FsdA$secret-hash-1";
        auto id = insert_user(*db, tester(), u);
        QVERIFY(id.ok());
        QVERIFY(set_password_hash(*db, tester("password changed"), *id,
                                  "$argon2id$v=19$m=65536,t=2,p=1$c2FsdA$secret-hash-2")
                    .ok());
        auto all = list_audit(*db);
        QVERIFY(all.ok());
        for (const AuditEntry& e : *all) {
            for (const auto& v : {e.old_value, e.new_value}) {
                QVERIFY(!v || v->find("secret-hash") == std::string::npos);
            }
        }
        const QString shown = json(all->back().new_value).value("password_hash").toString();
        QVERIFY2(shown.startsWith(QStringLiteral("[redacted ")), qPrintable(shown));
        QVERIFY(shown != json(all->back().old_value).value("password_hash").toString());
        // A hash swapped behind the program's back (to log in as someone else) is noticed.
        QSqlQuery swap(db->connection());
        QVERIFY(swap.exec(QStringLiteral("UPDATE users SET password_hash = 'attacker' WHERE id = %1").arg(*id)));
        auto report = check(*db);
        QVERIFY(report.ok());
        QVERIFY(!report->ok());
        QCOMPARE(QString::fromStdString(report->findings.front().code), QStringLiteral("data_changed"));
        QCOMPARE(report->findings.front().row_id, std::optional<std::int64_t>(*id));
    }

    void triggers_refuse_update_and_delete() {
        Filled f;
        fill(f);
        Tamperer other(f.path);
        for (QSqlDatabase* c : {&f.db->connection()}) {
            QSqlQuery q(*c);
            QVERIFY(!q.exec(row_sql("UPDATE audit SET reason = 'x' WHERE id = ", 2)));
            QVERIFY(q.lastError().databaseText().contains(QStringLiteral("append-only")));
            QVERIFY(!q.exec(row_sql("DELETE FROM audit WHERE id = ", 7)));
            QVERIFY(q.lastError().databaseText().contains(QStringLiteral("append-only")));
        }
        QVERIFY(
            other.exec(QStringLiteral("UPDATE audit SET reason = 'x'")).contains("append-only"));
        QVERIFY(other.exec(QStringLiteral("DELETE FROM audit")).contains("append-only"));
        QCOMPARE(sql_count(f.db->connection(), "audit"), audit_row(7));
        auto report = check(*f.db);
        QVERIFY(report.ok());
        QVERIFY2(report->ok(),
                 report->findings.empty() ? "" : report->findings.front().message.c_str());
        QCOMPARE(report->audit_rows, audit_row(7));
    }

    void a_tampered_row_is_named_data() {
        QTest::addColumn<QString>("tamper");
        QTest::addColumn<qint64>("named_row");
        QTest::newRow("reason edited")
            << row_sql("UPDATE audit SET reason = 'nothing to see' WHERE id = ", 4) << audit_row(4);
        QTest::newRow("new value edited")
            << row_sql("UPDATE audit SET new_value = replace(new_value, 'Charly', 'Charlie') WHERE id = ", 6)
            << audit_row(6);
        QTest::newRow("time edited")
            << row_sql("UPDATE audit SET at = '2020-01-01T00:00:00.000Z' WHERE id = ", 3) << audit_row(3);
        QTest::newRow("user edited")
            << row_sql("UPDATE audit SET user_name = 'someone else' WHERE id = ", 5) << audit_row(5);
        QTest::newRow("null made value")
            << row_sql("UPDATE audit SET old_value = '{}' WHERE id = ", 2) << audit_row(2);
        // Recomputing the edited row's hash (below) moves the break to the next row's link.
        QTest::newRow("hash recomputed")
            << row_sql("UPDATE audit SET reason = 'x' WHERE id = ", 5) << audit_row(6);
        QTest::newRow("row deleted") << row_sql("DELETE FROM audit WHERE id = ", 4) << audit_row(5);
        QTest::newRow("last row deleted") << row_sql("DELETE FROM audit WHERE id = ", 7) << qint64(-1);
    }
    void a_tampered_row_is_named() {
        QFETCH(QString, tamper);
        QFETCH(qint64, named_row);
        Filled f;
        fill(f);
        {
            Tamperer t(f.path);
            QCOMPARE(t.exec(QStringLiteral("DROP TRIGGER audit_refuse_update")), QString());
            QCOMPARE(t.exec(QStringLiteral("DROP TRIGGER audit_refuse_delete")), QString());
            QCOMPARE(t.exec(tamper), QString());
            if (QString::fromLatin1(QTest::currentDataTag()) == QLatin1String("hash recomputed")) {
                auto rows = list_audit(*f.db, AuditFilter{{}, {}, audit_row(4), 1, false});
                QVERIFY(rows.ok() && rows->size() == 1);
                QCOMPARE(t.exec(row_sql("UPDATE audit SET hash = '%1' WHERE id = ", 5)
                                    .arg(QString::fromStdString(audit_hash(rows->front())))),
                         QString());
            }
        }
        if (named_row < 0) {
            // Removing the newest rows leaves a shorter chain that still verifies; what shows
            // is that customer 3 is no longer as its last remaining audit row (6) left it.
            auto report = check(*f.db);
            QVERIFY(report.ok());
            QCOMPARE(report->audit_rows, audit_row(6));
            QVERIFY(!report->ok());
            bool found = false;
            for (const Finding& finding : report->findings) {
                QVERIFY(finding.code != "audit_chain");
                if (finding.code == "data_changed") {
                    QCOMPARE(QString::fromStdString(finding.table), QStringLiteral("customers"));
                    QCOMPARE(finding.row_id, std::optional<std::int64_t>(3));
                    QVERIFY2(finding.message.find("audit row " + std::to_string(audit_row(6))) != std::string::npos,
                             finding.message.c_str());
                    found = true;
                }
            }
            QVERIFY(found);
            return;
        }
        auto report = check(*f.db);
        QVERIFY(report.ok());
        QVERIFY(!report->ok());
        bool named = false;
        bool trigger_reported = false;
        for (const Finding& finding : report->findings) {
            if (finding.code == "audit_chain") {
                QCOMPARE(finding.severity, Severity::error);
                QCOMPARE(QString::fromStdString(finding.table), QStringLiteral("audit"));
                QVERIFY2(finding.message.find("audit row " + std::to_string(named_row)) !=
                             std::string::npos,
                         finding.message.c_str());
                named = named || finding.row_id == std::optional<std::int64_t>(named_row);
            }
            trigger_reported = trigger_reported ||
                               (finding.code == "trigger_missing" &&
                                finding.message.find("audit_refuse_update") != std::string::npos);
        }
        QVERIFY2(named, "the check did not name the tampered row");
        QVERIFY(trigger_reported);
        // Only the tampered row is named: the rows before and after it verify.
        for (const Finding& finding : report->findings) {
            if (finding.code == "audit_chain") {
                QCOMPARE(finding.row_id, std::optional<std::int64_t>(named_row));
            }
        }
    }

    void a_data_row_changed_behind_the_programs_back_is_named_data() {
        QTest::addColumn<QString>("tamper");
        QTest::addColumn<QString>("table");
        QTest::addColumn<qint64>("row");
        QTest::newRow("edited") << "UPDATE customers SET address = 'elsewhere' WHERE id = 2"
                                << "customers" << qint64(2);
        QTest::newRow("added") << "INSERT INTO customers (name, created_at) VALUES ('ghost', 'now')"
                               << "customers" << qint64(4);
        QTest::newRow("deleted") << "DELETE FROM customers WHERE id = 1"
                                 << "customers" << qint64(1);
    }
    void a_data_row_changed_behind_the_programs_back_is_named() {
        QFETCH(QString, tamper);
        QFETCH(QString, table);
        QFETCH(qint64, row);
        Filled f;
        fill(f);
        {
            Tamperer t(f.path);
            QCOMPARE(t.exec(tamper), QString());
        }
        auto report = check(*f.db);
        QVERIFY(report.ok());
        QVERIFY(!report->ok());
        QCOMPARE(report->findings.size(), std::size_t(1));
        const Finding& finding = report->findings.front();
        QVERIFY(finding.code == "data_changed" || finding.code == "audit_missing");
        QCOMPARE(QString::fromStdString(finding.table), table);
        QCOMPARE(finding.row_id, std::optional<std::int64_t>(row));
    }

    void append_audit_records_events_and_checks_json() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        auto id = append_audit(*db, tester("operator resumed the session"), "session_resumed",
                               "sessions", 4, std::nullopt, std::string(R"({"at_point":14})"));
        QVERIFY(id.ok());
        QCOMPARE(*id, audit_row(2));
        auto bad =
            append_audit(*db, tester(), "x", "sessions", 4, std::nullopt, std::string("{oops"));
        QVERIFY(!bad.ok());
        QVERIFY(bad.error().message.find("not JSON") != std::string::npos);
        auto chain = verify_audit_chain(db->connection());
        QVERIFY(chain.ok());
        QCOMPARE(chain->rows, audit_row(2));
        QVERIFY(chain->problems.empty());
    }
};

QTEST_GUILESS_MAIN(TestAudit)
#include "test_audit.moc"
