// Opening a database: pragmas, migrations from empty and step by step, refusal of a newer or a
// foreign file, transactions that leave nothing behind when they fail.
#include "store_fixture.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/migrations.hpp>

#include <QFile>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QTimeZone>
#include <QUuid>

#include <array>
#include <string_view>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

namespace {

/// A plain Qt connection to a file, for poking at it from outside the store.
class RawConnection {
public:
    explicit RawConnection(const QString& path) : name_(QUuid::createUuid().toString()) {
        db_ = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name_);
        db_.setDatabaseName(path);
        db_.open();
    }
    ~RawConnection() {
        db_.close();
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(name_);
    }
    RawConnection(const RawConnection&) = delete;
    RawConnection& operator=(const RawConnection&) = delete;
    QSqlDatabase& db() { return db_; }
    bool exec(const QString& sql) {
        QSqlQuery q(db_);
        return q.exec(sql);
    }

private:
    QString name_;
    QSqlDatabase db_;
};

constexpr std::string_view v2_ok[] = {
    "CREATE TABLE test_v2 (id INTEGER PRIMARY KEY, note TEXT NOT NULL) STRICT",
    "INSERT INTO test_v2 (note) VALUES ('made by step 2')",
};
constexpr std::string_view v2_bad[] = {
    "CREATE TABLE test_v2 (id INTEGER PRIMARY KEY) STRICT",
    "THIS IS NOT SQL",
};

std::vector<Migration> with_step(std::span<const std::string_view> statements) {
    std::vector<Migration> steps(schema_migrations().begin(), schema_migrations().end());
    steps.push_back({latest_schema_version() + 1, "test step", statements});
    return steps;
}

} // namespace

class TestDatabase : public QObject {
    Q_OBJECT
private slots:
    void creates_the_schema_from_empty() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("sub/lab.db"));
        auto db = Database::open(path);
        QVERIFY2(db.ok(), db ? "" : db.error().message.c_str());
        QCOMPARE(db->schema_version(), latest_schema_version());
        QSqlDatabase& c = db->connection();
        QCOMPARE(sql_value(c, "PRAGMA user_version").toInt(), latest_schema_version());
        QCOMPARE(sql_value(c, "PRAGMA application_id").toInt(), application_id);
        QCOMPARE(sql_value(c, "PRAGMA journal_mode").toString(), QStringLiteral("wal"));
        QCOMPARE(sql_value(c, "PRAGMA synchronous").toInt(), 2); // FULL
        QCOMPARE(sql_value(c, "PRAGMA foreign_keys").toInt(), 1);
        QVERIFY(sql_value(c, "PRAGMA busy_timeout").toInt() > 0);
        for (const char* table : {"laboratory",
                                  "users",
                                  "customers",
                                  "devices",
                                  "raw_records",
                                  "reference_sensors",
                                  "reference_calibrations",
                                  "reference_calibration_points",
                                  "planes",
                                  "plane_characterisations",
                                  "plane_characterisation_points",
                                  "sessions",
                                  "session_frequencies",
                                  "positions",
                                  "points",
                                  "results",
                                  "certificates",
                                  "signatures",
                                  "settings",
                                  "audit"}) {
            QVERIFY2(sql_value(c, QStringLiteral("SELECT count(*) FROM sqlite_master WHERE "
                                                 "type = 'table' AND name = '%1'")
                                      .arg(QLatin1String(table)))
                             .toInt() == 1,
                     table);
        }
        for (std::string_view trigger : protective_triggers()) {
            QCOMPARE(sql_value(c, QStringLiteral("SELECT count(*) FROM sqlite_master WHERE type = "
                                                 "'trigger' AND name = '%1'")
                                      .arg(QString::fromUtf8(
                                          trigger.data(), static_cast<qsizetype>(trigger.size()))))
                         .toInt(),
                     1);
        }
        auto audit = list_audit(*db);
        QVERIFY(audit.ok());
        // One "migrate" row per schema step, in order.
        QCOMPARE(audit->size(), static_cast<std::size_t>(latest_schema_version()));
        for (std::size_t i = 0; i < audit->size(); ++i) {
            QCOMPARE(QString::fromStdString((*audit)[i].action), QStringLiteral("migrate"));
            QCOMPARE((*audit)[i].row_id, std::optional<std::int64_t>(i + 1));
        }
        QCOMPARE(audit->front().row_id, std::optional<std::int64_t>(1));
        QCOMPARE(QString::fromStdString(audit->front().prev_hash),
                 QString::fromLatin1(audit_genesis_hash.data(), 64));
    }

    void reopening_applies_nothing_again() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.db"));
        { QVERIFY(Database::open(path).ok()); }
        auto db = Database::open(path);
        QVERIFY(db.ok());
        QCOMPARE(sql_count(db->connection(), "audit"), qint64(latest_schema_version()));
    }

    void does_not_create_when_told_not_to() {
        QTemporaryDir dir;
        DatabaseOptions options;
        options.create = false;
        auto db = Database::open(dir.filePath(QStringLiteral("missing.db")), options);
        QVERIFY(!db.ok());
        QVERIFY(db.error().message.find("does not exist") != std::string::npos);
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("missing.db"))));
    }

    void steps_are_applied_one_by_one() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.db"));
        { QVERIFY(Database::open(path).ok()); }
        const auto steps = with_step(v2_ok);
        DatabaseOptions options;
        options.migrations = steps;
        auto db = Database::open(path, options);
        QVERIFY2(db.ok(), db ? "" : db.error().message.c_str());
        QCOMPARE(db->schema_version(), latest_schema_version() + 1);
        QCOMPARE(sql_value(db->connection(), "PRAGMA user_version").toInt(),
                 latest_schema_version() + 1);
        QCOMPARE(sql_value(db->connection(), "SELECT note FROM test_v2").toString(),
                 QStringLiteral("made by step 2"));
        auto audit = list_audit(*db, AuditFilter{std::string("schema"), {}, {}, 0, false});
        QVERIFY(audit.ok());
        QCOMPARE(audit->size(), static_cast<std::size_t>(latest_schema_version() + 1));
        QCOMPARE(audit->back().row_id, std::optional<std::int64_t>(latest_schema_version() + 1));
    }

    void a_failing_step_leaves_the_previous_version() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.db"));
        { QVERIFY(Database::open(path).ok()); }
        const auto steps = with_step(v2_bad);
        DatabaseOptions options;
        options.migrations = steps;
        auto failed = Database::open(path, options);
        QVERIFY(!failed.ok());
        const std::string& m = failed.error().message;
        QVERIFY2(m.find("schema step " + std::to_string(latest_schema_version() + 1)) !=
                         std::string::npos &&
                     m.find("statement 2") != std::string::npos &&
                     m.find("left at schema version " + std::to_string(latest_schema_version())) !=
                         std::string::npos,
                 m.c_str());
        auto db = Database::open(path);
        QVERIFY(db.ok());
        QCOMPARE(db->schema_version(), latest_schema_version());
        // The step's first statement was rolled back with the rest.
        QCOMPARE(
            sql_value(db->connection(), "SELECT count(*) FROM sqlite_master WHERE name = 'test_v2'")
                .toInt(),
            0);
        QCOMPARE(sql_count(db->connection(), "audit"), qint64(latest_schema_version()));
    }

    void refuses_a_newer_schema_and_leaves_it_alone() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.db"));
        { QVERIFY(Database::open(path).ok()); }
        {
            RawConnection raw(path);
            QVERIFY(raw.exec(
                QStringLiteral("PRAGMA user_version = %1").arg(latest_schema_version() + 5)));
        }
        auto db = Database::open(path);
        QVERIFY(!db.ok());
        const std::string& m = db.error().message;
        QVERIFY2(m.find("newer") != std::string::npos &&
                     m.find("Update TriaxCal") != std::string::npos,
                 m.c_str());
        RawConnection raw(path);
        QCOMPARE(sql_value(raw.db(), "PRAGMA user_version").toInt(), latest_schema_version() + 5);
        QCOMPARE(sql_count(raw.db(), "audit"), qint64(latest_schema_version()));
    }

    void refuses_files_that_are_not_triaxcal_databases() {
        QTemporaryDir dir;
        const QString text = dir.filePath(QStringLiteral("notes.txt"));
        {
            QFile f(text);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QByteArray(4096, 'x'));
        }
        auto a = Database::open(text);
        QVERIFY(!a.ok());
        QVERIFY2(a.error().message.find("TriaxCal") != std::string::npos,
                 a.error().message.c_str());

        const QString other = dir.filePath(QStringLiteral("other.db"));
        {
            RawConnection raw(other);
            QVERIFY(raw.exec(QStringLiteral("CREATE TABLE t (x)")));
        }
        auto b = Database::open(other);
        QVERIFY(!b.ok());
        QVERIFY2(b.error().message.find("not a TriaxCal one") != std::string::npos,
                 b.error().message.c_str());

        const QString foreign = dir.filePath(QStringLiteral("foreign.db"));
        {
            RawConnection raw(foreign);
            QVERIFY(raw.exec(QStringLiteral("PRAGMA application_id = 42")));
        }
        auto c = Database::open(foreign);
        QVERIFY(!c.ok());
        QVERIFY2(c.error().message.find("another program") != std::string::npos,
                 c.error().message.c_str());
    }

    void a_failed_transaction_leaves_nothing_not_even_audit() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        const qint64 audit_before = sql_count(db->connection(), "audit");
        auto r = db->transaction([&]() -> Result<int> {
            auto id = insert_customer(*db, tester(), Customer{0, "ACME", "", "", ""});
            if (!id) {
                return id.error();
            }
            // The customer and its audit row exist inside the transaction …
            if (sql_count(db->connection(), "customers") != 1 ||
                sql_count(db->connection(), "audit") != audit_before + 1) {
                return make_error("write not visible inside its transaction");
            }
            return make_error("a later step failed");
        });
        QVERIFY(!r.ok());
        QCOMPARE(QString::fromStdString(r.error().message), QStringLiteral("a later step failed"));
        QVERIFY(!db->in_transaction());
        // … and neither after the rollback.
        QCOMPARE(sql_count(db->connection(), "customers"), qint64(0));
        QCOMPARE(sql_count(db->connection(), "audit"), audit_before);
        auto chain = verify_audit_chain(db->connection());
        QVERIFY(chain.ok());
        QVERIFY(chain->problems.empty());
    }

    void a_failed_inner_write_rolls_back_only_itself() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        auto r = db->transaction([&]() -> Result<bool> {
            if (auto a = insert_customer(*db, tester(), Customer{0, "first", "", "", ""}); !a) {
                return a.error();
            }
            auto inner = db->transaction([&]() -> Result<bool> {
                if (auto b = insert_customer(*db, tester(), Customer{0, "second", "", "", ""});
                    !b) {
                    return b.error();
                }
                return make_error("inner step failed");
            });
            if (inner.ok()) {
                return make_error("inner transaction should have failed");
            }
            return true;
        });
        QVERIFY2(r.ok(), r ? "" : r.error().message.c_str());
        auto all = list_customers(*db);
        QVERIFY(all.ok());
        QCOMPARE(all->size(), std::size_t(1));
        QCOMPARE(QString::fromStdString(all->front().name), QStringLiteral("first"));
        // the migrations and the first write
        QCOMPARE(sql_count(db->connection(), "audit"), qint64(latest_schema_version() + 1));
    }

    void a_refused_write_records_nothing() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        const qint64 audit_before = sql_count(db->connection(), "audit");
        auto no_reason =
            insert_customer(*db, Actor{std::nullopt, "tester", ""}, Customer{0, "A", "", "", ""});
        QVERIFY(!no_reason.ok());
        QVERIFY(no_reason.error().message.find("reason") != std::string::npos);
        auto no_user =
            insert_customer(*db, Actor{std::nullopt, "", "why"}, Customer{0, "A", "", "", ""});
        QVERIFY(!no_user.ok());
        auto no_name = insert_customer(*db, tester(), Customer{0, "", "", "", ""});
        QVERIFY(!no_name.ok());
        QVERIFY(no_name.error().message.find("name") != std::string::npos);
        QCOMPARE(sql_count(db->connection(), "customers"), qint64(0));
        QCOMPARE(sql_count(db->connection(), "audit"), audit_before);
    }

    void times_come_from_the_clock_in_utc_with_milliseconds() {
        QTemporaryDir dir;
        DatabaseOptions options;
        options.clock = [] {
            return QDateTime(QDate(2026, 12, 13), QTime(10, 41, 7, 123), QTimeZone(3600));
        };
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")), options);
        QVERIFY(db.ok());
        QCOMPARE(QString::fromStdString(db->now()), QStringLiteral("2026-12-13T09:41:07.123Z"));
        auto id = insert_customer(*db, tester(), Customer{0, "ACME", "", "", ""});
        QVERIFY(id.ok());
        auto c = get_customer(*db, *id);
        QVERIFY(c.ok());
        QCOMPARE(QString::fromStdString(c->created_at), QStringLiteral("2026-12-13T09:41:07.123Z"));
        auto audit = list_audit(*db, AuditFilter{std::string("customers"), *id, {}, 0, false});
        QVERIFY(audit.ok() && audit->size() == 1);
        QCOMPARE(QString::fromStdString(audit->front().at),
                 QStringLiteral("2026-12-13T09:41:07.123Z"));
    }

    void two_connections_share_the_file() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.db"));
        auto a = Database::open(path);
        auto b = Database::open(path);
        QVERIFY(a.ok() && b.ok());
        QVERIFY(insert_customer(*a, tester(), Customer{0, "from a", "", "", ""}).ok());
        QVERIFY(insert_customer(*b, tester(), Customer{0, "from b", "", "", ""}).ok());
        auto all = list_customers(*a);
        QVERIFY(all.ok());
        QCOMPARE(all->size(), std::size_t(2));
        auto chain = verify_audit_chain(b->connection());
        QVERIFY(chain.ok());
        QCOMPARE(chain->rows, std::int64_t(latest_schema_version() + 2)); // migrations, a, b
        QVERIFY(chain->problems.empty());
    }
};

QTEST_GUILESS_MAIN(TestDatabase)
#include "test_database.moc"
