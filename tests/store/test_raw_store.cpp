// The content-addressed raw folder: names are SHA-256 of the content, files are written once,
// read back verified, never overwritten; check() reports missing, corrupt and orphan files.
#include "store_fixture.hpp"

#include <triaxcal/store/check.hpp>
#include <triaxcal/store/raw_records.hpp>
#include <triaxcal/store/raw_store.hpp>

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

namespace {

/// Flips one byte of a (read-only) file in place.
bool corrupt_file(const QString& path, qint64 offset) {
    QFile f(path);
    f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    if (!f.open(QIODevice::ReadWrite)) {
        return false;
    }
    f.seek(offset);
    char c = 0;
    f.getChar(&c);
    f.seek(offset);
    return f.putChar(static_cast<char>(c ^ 0x01));
}

std::vector<QString> all_files(const QString& root) {
    std::vector<QString> out;
    QDirIterator it(root, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        out.push_back(it.next());
    }
    return out;
}

} // namespace

class TestRawStore : public QObject {
    Q_OBJECT
private slots:
    void names_are_the_sha256_of_the_content() {
        // FIPS 180-2 test vectors, independent of QCryptographicHash.
        QCOMPARE(
            QString::fromStdString(RawStore::sha256_hex("abc")),
            QStringLiteral("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
        QCOMPARE(
            QString::fromStdString(RawStore::sha256_hex(QByteArrayView())),
            QStringLiteral("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"));
        QTemporaryDir dir;
        const RawStore raw(dir.filePath(QStringLiteral("lab.db.raw")));
        auto ref = raw.put("abc");
        QVERIFY2(ref.ok(), ref ? "" : ref.error().message.c_str());
        QCOMPARE(
            QString::fromStdString(ref->sha256),
            QStringLiteral("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
        QCOMPARE(ref->size_bytes, std::int64_t(3));
        const QString expected = dir.filePath(QStringLiteral(
            "lab.db.raw/ba/7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad.bin"));
        QCOMPARE(raw.file_path(ref->sha256), expected);
        QVERIFY(QFileInfo::exists(expected));
        // Read-only, and nothing else (no temporary file) left in the folder.
        QVERIFY(!(QFileInfo(expected).permissions() &
                  (QFileDevice::WriteOwner | QFileDevice::WriteGroup | QFileDevice::WriteOther)));
        QCOMPARE(all_files(raw.root()).size(), std::size_t(1));
        QVERIFY(raw.stray_files().empty());
        auto back = raw.get(ref->sha256);
        QVERIFY(back.ok());
        QCOMPARE(*back, QByteArray("abc"));
        QCOMPARE(raw.verify(ref->sha256, 3), RawFileState::ok);
        QCOMPARE(raw.list(), std::vector<std::string>{ref->sha256});
    }

    void storing_again_writes_nothing() {
        QTemporaryDir dir;
        const RawStore raw(dir.filePath(QStringLiteral("x.raw")));
        const QByteArray data = pseudo_bytes("record", 100000);
        auto first = raw.put(data);
        QVERIFY(first.ok());
        const QDateTime written = QFileInfo(raw.file_path(first->sha256)).lastModified();
        auto second = raw.put(data);
        QVERIFY(second.ok());
        QCOMPARE(second->sha256, first->sha256);
        QCOMPARE(QFileInfo(raw.file_path(first->sha256)).lastModified(), written);
        QCOMPARE(all_files(raw.root()).size(), std::size_t(1));
        auto empty = raw.put(QByteArrayView());
        QVERIFY(empty.ok());
        QCOMPARE(raw.verify(empty->sha256, 0), RawFileState::ok);
    }

    void corruption_is_detected_and_never_overwritten() {
        QTemporaryDir dir;
        const RawStore raw(dir.filePath(QStringLiteral("x.raw")));
        const QByteArray data = pseudo_bytes("record", 5000);
        auto ref = raw.put(data);
        QVERIFY(ref.ok());
        const QString path = raw.file_path(ref->sha256);
        QVERIFY(corrupt_file(path, 1234));
        QCOMPARE(raw.verify(ref->sha256, ref->size_bytes), RawFileState::corrupt);
        auto read = raw.get(ref->sha256);
        QVERIFY(!read.ok());
        QVERIFY2(read.error().message.find("corrupt") != std::string::npos,
                 read.error().message.c_str());
        auto again = raw.put(data);
        QVERIFY(!again.ok());
        QVERIFY(again.error().message.find("never overwritten") != std::string::npos);
        QFile kept(path);
        QVERIFY(kept.open(QIODevice::ReadOnly));
        QVERIFY(RawStore::sha256_hex(kept.readAll()) != ref->sha256); // the damaged file is kept
        kept.close();
        QVERIFY(QFile::remove(path));
        QCOMPARE(raw.verify(ref->sha256), RawFileState::missing);
        QVERIFY(!raw.get(ref->sha256).ok());
        QVERIFY(!raw.get("not-a-hash").ok());
    }

    void stray_files_are_listed() {
        QTemporaryDir dir;
        const RawStore raw(dir.filePath(QStringLiteral("x.raw")));
        auto ref = raw.put("data");
        QVERIFY(ref.ok());
        const QString sub = QFileInfo(raw.file_path(ref->sha256)).absolutePath();
        QFile tmp(sub + QStringLiteral("/.tmp-abcdef"));
        QVERIFY(tmp.open(QIODevice::WriteOnly));
        tmp.close();
        const auto stray = raw.stray_files();
        QCOMPARE(stray.size(), std::size_t(1));
        QVERIFY(stray.front().endsWith(QStringLiteral(".tmp-abcdef")));
        QCOMPARE(raw.list().size(), std::size_t(1));
    }

    void a_row_cannot_refer_to_a_file_that_is_not_there() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        auto s = seed(*db, "raw", 1, 1, {80.0});
        QVERIFY2(s.ok(), s ? "" : s.error().message.c_str());
        QVERIFY(set_session_state(*db, tester(), s->session_id, SessionState::running).ok());
        auto next = next_point(*db, s->session_id);
        QVERIFY(next.ok() && *next);
        auto p = make_point(*db, s->session_id, **next);
        QVERIFY(p.ok());
        // Pretend the caller skipped store_raw_record(): a hash with no file.
        p->mems_raw->sha256 = RawStore::sha256_hex("never stored");
        auto id = insert_point(*db, tester(), *p);
        QVERIFY(!id.ok());
        QVERIFY2(id.error().message.find("not in the raw folder") != std::string::npos,
                 id.error().message.c_str());
        QCOMPARE(sql_count(db->connection(), "points"), qint64(0));
        QCOMPARE(sql_count(db->connection(), "raw_records"), qint64(0));
    }

    void check_reports_missing_corrupt_and_orphan_files() {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("lab.db")));
        QVERIFY(db.ok());
        auto s = seed(*db, "raw", 1, 2, {80.0});
        QVERIFY(s.ok());
        QVERIFY(set_session_state(*db, tester(), s->session_id, SessionState::running).ok());
        std::vector<Point> points;
        for (int i = 0; i < 2; ++i) {
            auto next = next_point(*db, s->session_id);
            QVERIFY(next.ok() && *next);
            auto p = make_point(*db, s->session_id, **next);
            QVERIFY(p.ok());
            QVERIFY(insert_point(*db, tester(), *p).ok());
            points.push_back(*p);
        }
        // A file whose row never came (an interrupted write): harmless.
        auto orphan = store_raw_record(*db, "orphan bytes", "int16le");
        QVERIFY(orphan.ok());
        auto clean = check(*db);
        QVERIFY(clean.ok());
        QVERIFY(clean->ok());
        QCOMPARE(clean->raw_records, std::int64_t(4));
        QCOMPARE(clean->count(Severity::info), std::size_t(1));
        QCOMPARE(QString::fromStdString(clean->findings.front().code),
                 QStringLiteral("raw_orphan"));
        QCOMPARE(clean->findings.front().sha256, orphan->sha256);

        QVERIFY(corrupt_file(db->raw().file_path(points[0].reference_raw->sha256), 17));
        QVERIFY(QFile::remove(db->raw().file_path(points[1].mems_raw->sha256)));
        auto damaged = check(*db);
        QVERIFY(damaged.ok());
        QVERIFY(!damaged->ok());
        QCOMPARE(damaged->count(Severity::error), std::size_t(2));
        bool corrupt = false;
        bool missing = false;
        for (const Finding& f : damaged->findings) {
            corrupt =
                corrupt || (f.code == "raw_corrupt" && f.sha256 == points[0].reference_raw->sha256);
            missing =
                missing || (f.code == "raw_missing" && f.sha256 == points[1].mems_raw->sha256);
            if (f.severity == Severity::error) {
                QVERIFY2(f.message.find("backup") != std::string::npos, f.message.c_str());
            }
        }
        QVERIFY(corrupt);
        QVERIFY(missing);
        auto read = read_raw_record(*db, points[0].reference_raw->sha256);
        QVERIFY(!read.ok());
    }
};

QTEST_GUILESS_MAIN(TestRawStore)
#include "test_raw_store.moc"
