// db check on a healthy and a damaged database; db backup: an online copy that opens, holds the
// same rows and raw files, and passes its own check; never overwriting anything.
#include "store_fixture.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/certificates.hpp>
#include <triaxcal/store/check.hpp>
#include <triaxcal/store/migrations.hpp>
#include <triaxcal/store/results.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlQuery>
#include <QSqlError>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

namespace {

#define REQUIRE_OK(expr)                                                                           \
    do {                                                                                           \
        const auto& r_ = (expr);                                                                   \
        QVERIFY2(r_.ok(), r_ ? "" : r_.error().message.c_str());                                   \
    } while (false)

/// A database with a session, 6 measured points (some rejected), results and an issued
/// certificate.
void fill(Database& db, Seeded& s) {
    auto seeded = seed(db, "b1", 1, 2, {80.0, 160.0, 320.0});
    REQUIRE_OK(seeded);
    s = *seeded;
    REQUIRE_OK(set_session_state(db, tester(), s.session_id, SessionState::running));
    for (;;) {
        auto next = next_point(db, s.session_id);
        REQUIRE_OK(next);
        if (!*next) {
            break;
        }
        auto p = make_point(db, s.session_id, **next);
        REQUIRE_OK(p);
        REQUIRE_OK(insert_point(db, tester(), *p));
    }
    REQUIRE_OK(set_session_state(db, tester(), s.session_id, SessionState::completed));
    FrequencyResult r;
    r.frequency_hz = 80.0;
    r.S = Eigen::Matrix3d::Identity() * 1670.0;
    r.positions_used = 2;
    r.condition_number = 1.5;
    REQUIRE_OK(save_results(db, tester(), s.session_id, {r}));
    Certificate c;
    c.number = "TXC-1";
    c.session_id = s.session_id;
    c.result_revision = 1;
    auto cid = create_certificate(db, tester(), c);
    REQUIRE_OK(cid);
    REQUIRE_OK(issue_certificate(db, tester(), *cid, s.operator_id, sample_issue("C-" + std::to_string(*cid))));
}

std::vector<QString> tables(QSqlDatabase& c) {
    std::vector<QString> out;
    QSqlQuery q(c);
    q.exec(QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name"));
    while (q.next()) {
        out.push_back(q.value(0).toString());
    }
    return out;
}

} // namespace

class TestCheckBackup : public QObject {
    Q_OBJECT
private slots:
    void a_healthy_database_passes() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        Seeded s;
        fill(*db, s);
        if (QTest::currentTestFailed()) {
            return;
        }
        auto report = check(*db);
        REQUIRE_OK(report);
        QVERIFY(report->ok());
        QVERIFY2(report->findings.empty(),
                 report->findings.empty() ? "" : report->findings.front().message.c_str());
        QCOMPARE(report->audit_rows, sql_count(db->connection(), "audit"));
        QCOMPARE(report->raw_records, sql_count(db->connection(), "raw_records"));
        QVERIFY(report->raw_records >= 12);
        QCOMPARE(report->audit_head_hash,
                 list_audit(*db, AuditFilter{{}, {}, {}, 1, true})->front().hash);
    }

    // Schema step 3 added columns to certificates: rows audited before it hold the new
    // columns' defaults, which the check must not take for a change behind TriaxCal's back.
    void a_version_2_certificate_is_upgraded_and_still_checks() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("v2.db"));
        std::int64_t cid = 0;
        {
            DatabaseOptions v2;
            v2.migrations = schema_migrations().first(2);
            auto db = Database::open(path, v2);
            REQUIRE_OK(db);
            auto s = seed(*db, "v2", 1, 2, {80.0});
            REQUIRE_OK(s);
            FrequencyResult r;
            r.frequency_hz = 80.0;
            r.S = Eigen::Matrix3d::Identity() * 1670.0;
            REQUIRE_OK(save_results(*db, tester(), s->session_id, {r}));
            Certificate c;
            c.number = "OLD-1";
            c.session_id = s->session_id;
            c.result_revision = 1;
            auto id = create_certificate(*db, tester(), c);
            REQUIRE_OK(id);
            cid = *id;
        }
        auto db = Database::open(path);
        REQUIRE_OK(db);
        QCOMPARE(db->schema_version(), latest_schema_version());
        auto c = get_certificate(*db, cid);
        REQUIRE_OK(c);
        QCOMPARE(c->content_json, std::string("{}"));
        QVERIFY(!c->content_sha256);
        auto report = check(*db);
        REQUIRE_OK(report);
        for (const Finding& f : report->findings) {
            QVERIFY2(f.severity != Severity::error, f.message.c_str());
        }
        // The draft takes its content and is issued; a draft without it cannot be.
        QSqlQuery q(db->connection());
        QVERIFY(!q.exec(QStringLiteral("UPDATE certificates SET status = 'issued', issued_at = "
                                       "'2026-12-18T00:00:00.000Z', issued_by = 1")));
        QVERIFY(q.lastError().databaseText().contains(QStringLiteral("with its content")));
        REQUIRE_OK(issue_certificate(*db, tester(), cid, 1, sample_issue("OLD-1")));
        report = check(*db);
        REQUIRE_OK(report);
        QVERIFY(report->ok());
    }

    void a_damaged_file_does_not_pass() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.db"));
        {
            auto db = Database::open(path);
            QVERIFY(db.ok());
            Seeded s;
            fill(*db, s);
            if (QTest::currentTestFailed()) {
                return;
            }
        } // the last connection checkpoints the WAL into the file
        QVERIFY(!QFileInfo::exists(path + QStringLiteral("-wal")) ||
                QFileInfo(path + QStringLiteral("-wal")).size() == 0);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadWrite));
        const qint64 pages = file.size() / 4096;
        QVERIFY(pages > 8);
        // The last pages hold the newest rows (audit, points), not the schema.
        for (qint64 page = pages - 3; page < pages; ++page) {
            file.seek(page * 4096 + 100);
            file.write(QByteArray(600, '\x5a'));
        }
        file.close();
        // The schema is intact, so the database opens; the check must not pass it.
        auto db = Database::open(path);
        REQUIRE_OK(db);
        auto report = check(*db);
        REQUIRE_OK(report);
        QVERIFY(!report->ok());
        bool integrity = false;
        for (const Finding& f : report->findings) {
            integrity = integrity || (f.code == "integrity" && f.severity == Severity::error);
        }
        QVERIFY(integrity);
    }

    void backup_is_a_complete_checked_copy() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        Seeded s;
        fill(*db, s);
        if (QTest::currentTestFailed()) {
            return;
        }
        const QString target = dir.filePath(QStringLiteral("backups/2026-12-13/lab.db"));
        auto report = backup(*db, target);
        REQUIRE_OK(report);
        QCOMPARE(report->database_path, QFileInfo(target).absoluteFilePath());
        QCOMPARE(report->raw_path, QFileInfo(target).absoluteFilePath() + QStringLiteral(".raw"));
        QCOMPARE(report->raw_files_copied, sql_count(db->connection(), "raw_records"));
        QCOMPARE(report->raw_files_linked, std::int64_t(0));
        QVERIFY(report->copy_check.ok());
        QCOMPARE(report->copy_check.audit_head_hash, check(*db)->audit_head_hash);

        // The copy opens as a database of its own and holds the same rows.
        auto copy = Database::open(target, DatabaseOptions{false, 10000, {}, schema_migrations()});
        REQUIRE_OK(copy);
        const auto names = tables(db->connection());
        QCOMPARE(tables(copy->connection()), names);
        for (const QString& t : names) {
            QCOMPARE(sql_count(copy->connection(), t), sql_count(db->connection(), t));
        }
        auto original_points = list_points(*db, s.session_id);
        auto copied_points = list_points(*copy, s.session_id);
        REQUIRE_OK(original_points);
        REQUIRE_OK(copied_points);
        QCOMPARE(copied_points->size(), original_points->size());
        for (std::size_t i = 0; i < copied_points->size(); ++i) {
            const Point& a = (*original_points)[i];
            const Point& b = (*copied_points)[i];
            QCOMPARE(b.id, a.id);
            QVERIFY(b.measurement.outputs_rms == a.measurement.outputs_rms);
            QCOMPARE(b.reference_raw.has_value(), a.reference_raw.has_value());
            if (b.reference_raw) {
                auto bytes = read_raw_record(*copy, b.reference_raw->sha256);
                REQUIRE_OK(bytes);
                QCOMPARE(RawStore::sha256_hex(*bytes), a.reference_raw->sha256);
            }
        }
        auto copy_check = check(*copy);
        REQUIRE_OK(copy_check);
        QVERIFY(copy_check->ok());
        QVERIFY(copy_check->findings.empty());
        // Its files are its own: deleting the original's raw folder leaves the copy intact.
        QVERIFY(QDir(db->raw().root()).removeRecursively());
        copy_check = check(*copy);
        REQUIRE_OK(copy_check);
        QVERIFY(copy_check->ok());
    }

    void backup_with_hard_links() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        Seeded s;
        fill(*db, s);
        if (QTest::currentTestFailed()) {
            return;
        }
        const QString target = dir.filePath(QStringLiteral("linked.db"));
        auto report = backup(*db, target, BackupOptions{RawCopyMode::hard_link});
        REQUIRE_OK(report);
        QCOMPARE(report->raw_files_linked + report->raw_files_copied,
                 sql_count(db->connection(), "raw_records"));
        QVERIFY(report->raw_files_linked > 0); // same filesystem
        auto first = list_points(*db, s.session_id);
        REQUIRE_OK(first);
        const std::string sha = first->front().mems_raw->sha256;
        struct stat a {};
        struct stat b {};
        QCOMPARE(::stat(QFile::encodeName(db->raw().file_path(sha)).constData(), &a), 0);
        QCOMPARE(
            ::stat(QFile::encodeName(RawStore(report->raw_path).file_path(sha)).constData(), &b),
            0);
        QCOMPARE(a.st_ino, b.st_ino);
        QVERIFY(report->copy_check.ok());
    }

    void backup_never_overwrites() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        const QString target = dir.filePath(QStringLiteral("copy.db"));
        {
            QFile f(target);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("precious");
        }
        auto refused = backup(*db, target);
        QVERIFY(!refused.ok());
        QVERIFY2(refused.error().message.find("never overwrites") != std::string::npos,
                 refused.error().message.c_str());
        QFile f(target);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("precious"));
        const QString other = dir.filePath(QStringLiteral("other.db"));
        QVERIFY(QDir().mkpath(other + QStringLiteral(".raw")));
        QVERIFY(!backup(*db, other).ok());
        QVERIFY(!QFileInfo::exists(other));
        QVERIFY(!backup(*db, db->path()).ok());
        auto inside = db->transaction([&]() -> Result<bool> {
            auto r = backup(*db, dir.filePath(QStringLiteral("x.db")));
            return r ? Result<bool>(true) : Result<bool>(r.error());
        });
        QVERIFY(!inside.ok());
    }

    void backup_of_a_damaged_raw_folder_says_it_is_incomplete() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        Seeded s;
        fill(*db, s);
        if (QTest::currentTestFailed()) {
            return;
        }
        auto points = list_points(*db, s.session_id);
        REQUIRE_OK(points);
        const std::string lost = points->back().reference_raw->sha256;
        QVERIFY(QFile::remove(db->raw().file_path(lost)));
        auto report = backup(*db, dir.filePath(QStringLiteral("copy.db")));
        QVERIFY(!report.ok());
        const std::string& m = report.error().message;
        QVERIFY2(m.find("not complete") != std::string::npos && m.find(lost) != std::string::npos,
                 m.c_str());
    }
};

QTEST_GUILESS_MAIN(TestCheckBackup)
#include "test_check_backup.moc"
