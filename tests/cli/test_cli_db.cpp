// `triaxcal-cli db check | backup | audit` end to end (FORMATS.md §1, docs/database.md): the real
// binary against a database this test writes with the store API (users, a device, a reference
// sensor with its calibration, a plane characterisation with raw LDV records), then damages
// behind the program's back: a raw file flipped or deleted on disk, an audit row edited through
// another SQLite connection. Checks exit codes, the JSON findings naming the damaged record, the
// backup and its check, the audit listing against the actors and reasons the test wrote, and
// that a missing --db is reported, not created.
#include "cli_process.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/raw_records.hpp>
#include <triaxcal/store/raw_store.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/users.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QUuid>

#include <complex>
#include <set>
#include <string>
#include <vector>

using namespace triaxcal;

using triaxcal::test::parse_json;
using triaxcal::test::Run;
using triaxcal::test::run_cli;

namespace {

QByteArray describe(const Run& run) {
    return "exit " + QByteArray::number(run.exit_code) + "\nstdout: " + run.out +
           "\nstderr: " + run.err.toUtf8();
}

/// What the test wrote, to compare the CLI's output with.
struct Lab {
    QString path;
    std::int64_t alice = 0; ///< users.id of the metrologist who writes most rows
    std::int64_t device_id = 0;
    std::int64_t sensor_id = 0;
    std::int64_t plane_id = 0;
    std::int64_t calibration_id = 0;
    std::int64_t characterisation_id = 0;
    std::vector<std::string> raw_sha; ///< the LDV records of the characterisation
    qint64 audit_rows = 0;
    std::string head_hash;
    QString raw_file(std::size_t i) const {
        return store::RawStore(path + QStringLiteral(".raw")).file_path(raw_sha.at(i));
    }
};

#define REQUIRE_OK(expr)                                                                           \
    do {                                                                                           \
        const auto& r_ = (expr);                                                                   \
        QVERIFY2(r_.ok(), r_ ? "" : r_.error().message.c_str());                                   \
    } while (false)

/// Writes the laboratory at `path` and closes it (the CLI is then the only user).
void build_lab(Lab& lab, const QString& path) {
    lab.path = path;
    auto db = store::Database::open(path);
    REQUIRE_OK(db);
    const store::Actor admin{std::nullopt, "admin", "setting up the laboratory"};
    store::User u;
    u.username = "alice";
    u.full_name = "Alice Metrologist";
    u.role = store::Role::metrologist;
    auto uid = store::insert_user(*db, admin, u);
    REQUIRE_OK(uid);
    lab.alice = *uid;
    const store::Actor alice{lab.alice, "alice", "new device received for calibration"};

    store::Device d;
    d.manufacturer = "ST";
    d.model = "LSM6DSO";
    d.serial = "SN-0042";
    d.lsb_per_g = 16384;
    d.range_g = 2;
    d.odr_hz = 6660;
    auto did = store::insert_device(*db, alice, d);
    REQUIRE_OK(did);
    lab.device_id = *did;

    store::ReferenceSensor s;
    s.manufacturer = "PCB";
    s.model = "080A199";
    s.serial = "R-7";
    auto sid = store::insert_reference_sensor(
        *db, store::Actor{lab.alice, "alice", "reference bought"}, s);
    REQUIRE_OK(sid);
    lab.sensor_id = *sid;
    store::ReferenceCalibration cal;
    cal.sensor_id = lab.sensor_id;
    cal.certificate_number = "DKD-123/2026";
    cal.calibrated_by = "PTB";
    cal.calibrated_on = "2026-01-15";
    cal.due_on = "2027-01-15";
    cal.points = {{80.0, 0.01012, 0.1, 0.5, 2.0}, {160.0, 0.01011, -0.2, 0.5, 2.0}};
    auto cid = store::add_reference_calibration(
        *db, store::Actor{lab.alice, "alice", "certificate DKD-123 entered"}, cal);
    REQUIRE_OK(cid);
    lab.calibration_id = *cid;

    store::Plane plane;
    plane.code = "P35";
    plane.tilt_deg = 35.0;
    const store::Actor bob{std::nullopt, "bob", "plane P35 characterised with the vibrometer"};
    auto pid = store::insert_plane(*db, bob, plane);
    REQUIRE_OK(pid);
    lab.plane_id = *pid;
    store::PlaneCharacterisationRecord r;
    r.plane_id = *pid;
    r.measured_at = "2026-11-02";
    r.characterisation.a_ref_rms = 10.0;
    for (double f : {80.0, 160.0}) {
        engine::PlanePoint p;
        p.frequency_hz = f;
        p.phasors.x = std::polar(0.012, 0.6);
        p.phasors.y = std::polar(0.004, -1.0);
        p.phasors.z = Complex(1.001, 0.003);
        p.u_amplitude_ms2 = 0.00144;
        p.u_phase_deg = 2.0;
        r.characterisation.points.push_back(p);
        store::CharacterisationRaw raw;
        for (std::optional<store::RawRecord>* axis : {&raw.x, &raw.z}) {
            // Distinct, deterministic bytes per frequency and axis (a few kB, like an LDV record).
            QByteArray bytes(4096, '\0');
            for (int i = 0; i < bytes.size(); ++i) {
                bytes[i] = static_cast<char>(
                    (i * 31 + static_cast<int>(f) + (axis == &raw.x ? 7 : 101)) & 0xff);
            }
            auto rec =
                store::store_raw_record(*db, bytes, "float64le", R"({"sample_rate_hz":50000})");
            REQUIRE_OK(rec);
            lab.raw_sha.push_back(rec->sha256);
            *axis = *rec;
        }
        r.raw.push_back(raw);
    }
    auto chid = store::add_plane_characterisation(*db, bob, r);
    REQUIRE_OK(chid);
    lab.characterisation_id = *chid;

    auto head = store::list_audit(*db, store::AuditFilter{{}, {}, {}, 1, true});
    REQUIRE_OK(head);
    QVERIFY(!head->empty());
    lab.head_hash = head->front().hash;
    lab.audit_rows = head->front().id;
}

/// A second connection that edits the file behind the program's back.
class Tamperer {
public:
    explicit Tamperer(const QString& path)
        : name_(QUuid::createUuid().toString(QUuid::WithoutBraces)) {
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
    /// Runs one statement; returns the error text (empty on success).
    QString exec(const QString& sql) {
        QSqlQuery q(db_);
        return q.exec(sql) ? QString() : q.lastError().text();
    }
    QString value(const QString& sql) {
        QSqlQuery q(db_);
        return q.exec(sql) && q.next() ? q.value(0).toString() : QString();
    }

private:
    QString name_;
    QSqlDatabase db_;
};

/// The error findings of a `db check --json` output.
std::vector<QJsonObject> errors_of(const QJsonObject& report) {
    std::vector<QJsonObject> out;
    for (const QJsonValue& v : report[QStringLiteral("findings")].toArray()) {
        if (v.toObject()[QStringLiteral("severity")].toString() == QLatin1String("error")) {
            out.push_back(v.toObject());
        }
    }
    return out;
}

} // namespace

class TestCliDb : public QObject {
    Q_OBJECT

private slots:
    void a_healthy_database_passes();
    void a_damaged_raw_record_is_named_data();
    void a_damaged_raw_record_is_named();
    void a_tampered_audit_row_is_named_data();
    void a_tampered_audit_row_is_named();
    void backup_makes_a_copy_that_passes_check_data();
    void backup_makes_a_copy_that_passes_check();
    void backup_never_overwrites();
    void audit_lists_who_did_what_and_why();
    void audit_filters();
    void audit_values_are_never_rounded();
    void a_missing_database_is_not_created_data();
    void a_missing_database_is_not_created();
    void without_db_the_shared_default_is_used();
};

void TestCliDb::a_healthy_database_passes() {
    QTemporaryDir dir;
    Lab lab;
    build_lab(lab, dir.filePath(QStringLiteral("lab.db")));
    if (QTest::currentTestFailed()) {
        return;
    }
    const Run run = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("db"),
                             QStringLiteral("check"), QStringLiteral("--json")});
    QVERIFY2(run.exit_code == 0, describe(run).constData());
    const QJsonObject o = parse_json(run);
    QCOMPARE(o[QStringLiteral("ok")].toBool(false), true);
    QCOMPARE(o[QStringLiteral("audit_rows")].toInteger(), lab.audit_rows);
    QCOMPARE(o[QStringLiteral("raw_records")].toInteger(), qint64(lab.raw_sha.size()));
    QCOMPARE(o[QStringLiteral("audit_head_hash")].toString().toStdString(), lab.head_hash);
    QVERIFY(errors_of(o).empty());
    QVERIFY(o[QStringLiteral("findings")].isArray());

    // The human text says the same.
    const Run text =
        run_cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), lab.path});
    QVERIFY2(text.exit_code == 0, describe(text).constData());
    QVERIFY(text.out.contains("OK: 0 error(s)"));
    QVERIFY(text.out.contains(QByteArray::fromStdString(lab.head_hash)));
}

void TestCliDb::a_damaged_raw_record_is_named_data() {
    QTest::addColumn<bool>("remove");
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("code");
    QTest::newRow("byte flipped") << false << 1 << "raw_corrupt";
    QTest::newRow("file deleted") << true << 2 << "raw_missing";
}

void TestCliDb::a_damaged_raw_record_is_named() {
    QFETCH(bool, remove);
    QFETCH(int, which);
    QFETCH(QString, code);
    QTemporaryDir dir;
    Lab lab;
    build_lab(lab, dir.filePath(QStringLiteral("lab.db")));
    if (QTest::currentTestFailed()) {
        return;
    }
    const auto index = static_cast<std::size_t>(which);
    const QString file = lab.raw_file(index);
    QVERIFY2(QFileInfo::exists(file), qPrintable(file));
    if (remove) {
        QVERIFY(QFile::remove(file));
    } else {
        // Raw files are read-only; a careless hand (or a failing disk) changes one byte.
        QVERIFY(QFile::setPermissions(file, QFile::permissions(file) | QFileDevice::WriteOwner));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.seek(1000));
        char c = 0;
        QVERIFY(f.getChar(&c));
        QVERIFY(f.seek(1000));
        QVERIFY(f.putChar(static_cast<char>(c ^ 0x01)));
        f.close();
    }
    const Run run = run_cli({QStringLiteral("--json"), QStringLiteral("db"),
                             QStringLiteral("check"), QStringLiteral("--db=") + lab.path});
    QVERIFY2(run.exit_code == 1, describe(run).constData());
    const QJsonObject o = parse_json(run);
    QCOMPARE(o[QStringLiteral("ok")].toBool(true), false);
    const auto errors = errors_of(o);
    QCOMPARE(errors.size(), std::size_t(1)); // only the damaged record, not its neighbours
    const QJsonObject& e = errors.front();
    QCOMPARE(e[QStringLiteral("code")].toString(), code);
    QCOMPARE(e[QStringLiteral("sha256")].toString().toStdString(), lab.raw_sha[index]);
    QCOMPARE(e[QStringLiteral("table")].toString(), QStringLiteral("raw_records"));
    QVERIFY(e[QStringLiteral("message")].toString().contains(
        QString::fromStdString(lab.raw_sha[index])));
    QVERIFY2(run.err.contains(code), qPrintable(run.err));
}

void TestCliDb::a_tampered_audit_row_is_named_data() {
    QTest::addColumn<QString>("column");
    QTest::addColumn<QString>("value");
    // Row 2 is the device's insert (row 1 the user's).
    QTest::newRow("reason") << "reason"
                            << "'routine maintenance'";
    QTest::newRow("new value") << "new_value"
                               << "replace(new_value, 'SN-0042', 'SN-0043')";
}

void TestCliDb::a_tampered_audit_row_is_named() {
    QFETCH(QString, column);
    QFETCH(QString, value);
    QTemporaryDir dir;
    Lab lab;
    build_lab(lab, dir.filePath(QStringLiteral("lab.db")));
    if (QTest::currentTestFailed()) {
        return;
    }
    // The migration writes audit row 1; find the device's insert rather than assume its id.
    qint64 row = 0;
    {
        Tamperer t(lab.path);
        row = t.value(QStringLiteral("SELECT id FROM audit WHERE table_name = 'devices' AND "
                                     "action = 'insert'"))
                  .toLongLong();
        QVERIFY(row > 0);
        const QString trigger =
            t.value(QStringLiteral("SELECT sql FROM sqlite_master WHERE type = 'trigger' AND name "
                                   "= 'audit_refuse_update'"));
        QVERIFY2(!trigger.isEmpty(), "the audit table has no audit_refuse_update trigger");
        // The trigger refuses the edit; dropping it is what a tamperer must do first.
        QVERIFY(!t.exec(QStringLiteral("UPDATE audit SET %1 = %2 WHERE id = %3")
                            .arg(column, value)
                            .arg(row))
                     .isEmpty());
        QCOMPARE(t.exec(QStringLiteral("DROP TRIGGER audit_refuse_update")), QString());
        QCOMPARE(t.exec(QStringLiteral("UPDATE audit SET %1 = %2 WHERE id = %3")
                            .arg(column, value)
                            .arg(row)),
                 QString());
        // Put the trigger back, so what shows is the edit itself, not a missing trigger.
        QCOMPARE(t.exec(trigger), QString());
    }
    const Run run = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("--json"),
                             QStringLiteral("db"), QStringLiteral("check")});
    QVERIFY2(run.exit_code == 1, describe(run).constData());
    const QJsonObject o = parse_json(run);
    QCOMPARE(o[QStringLiteral("ok")].toBool(true), false);
    bool named = false;
    for (const QJsonObject& e : errors_of(o)) {
        QVERIFY2(e[QStringLiteral("code")].toString() != QLatin1String("trigger_missing"),
                 qPrintable(e[QStringLiteral("message")].toString()));
        if (e[QStringLiteral("code")].toString() == QLatin1String("audit_chain")) {
            QCOMPARE(e[QStringLiteral("row_id")].toInteger(), row);
            QCOMPARE(e[QStringLiteral("table")].toString(), QStringLiteral("audit"));
            named = true;
        }
    }
    QVERIFY2(named, run.out.constData());
    if (column == QLatin1String("reason")) {
        // Only the audit row was touched: exactly one error, at that row.
        QCOMPARE(errors_of(o).size(), std::size_t(1));
    }

    // The listing shows the same break.
    const Run audit = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("--json"),
                               QStringLiteral("db"), QStringLiteral("audit")});
    QVERIFY2(audit.exit_code == 1, describe(audit).constData());
    const QJsonObject a = parse_json(audit);
    QCOMPARE(a[QStringLiteral("chain_ok")].toBool(true), false);
    const QJsonArray problems = a[QStringLiteral("chain_problems")].toArray();
    QCOMPARE(problems.size(), qsizetype(1));
    QCOMPARE(problems[0].toObject()[QStringLiteral("id")].toInteger(), row);
    QVERIFY2(audit.err.contains(QStringLiteral("row %1").arg(row)), qPrintable(audit.err));
}

void TestCliDb::backup_makes_a_copy_that_passes_check_data() {
    QTest::addColumn<bool>("hard_link");
    QTest::newRow("copy") << false;
    QTest::newRow("hard links") << true;
}

void TestCliDb::backup_makes_a_copy_that_passes_check() {
    QFETCH(bool, hard_link);
    QTemporaryDir dir;
    Lab lab;
    build_lab(lab, dir.filePath(QStringLiteral("lab.db")));
    if (QTest::currentTestFailed()) {
        return;
    }
    const QString target = dir.filePath(QStringLiteral("backups/2026-12-13/lab.db"));
    QStringList args{QStringLiteral("--db"),   lab.path, QStringLiteral("db"),
                     QStringLiteral("backup"), target,   QStringLiteral("--json")};
    if (hard_link) {
        args << QStringLiteral("--hard-link");
    }
    const Run run = run_cli(args);
    QVERIFY2(run.exit_code == 0, describe(run).constData());
    const QJsonObject o = parse_json(run);
    QCOMPARE(o[QStringLiteral("ok")].toBool(false), true);
    QCOMPARE(o[QStringLiteral("database_path")].toString(), QFileInfo(target).absoluteFilePath());
    QCOMPARE(o[QStringLiteral("raw_path")].toString(),
             QFileInfo(target).absoluteFilePath() + QStringLiteral(".raw"));
    const qint64 copied = o[QStringLiteral("raw_files_copied")].toInteger(-1);
    const qint64 linked = o[QStringLiteral("raw_files_linked")].toInteger(-1);
    QCOMPARE(copied + linked, qint64(lab.raw_sha.size()));
    if (!hard_link) {
        QCOMPARE(linked, qint64(0));
    }
    const QJsonObject copy_check = o[QStringLiteral("check")].toObject();
    QCOMPARE(copy_check[QStringLiteral("ok")].toBool(false), true);
    QCOMPARE(copy_check[QStringLiteral("audit_head_hash")].toString().toStdString(), lab.head_hash);
    for (std::size_t i = 0; i < lab.raw_sha.size(); ++i) {
        QVERIFY(QFileInfo::exists(
            store::RawStore(target + QStringLiteral(".raw")).file_path(lab.raw_sha[i])));
    }

    // The copy stands on its own: with the original's raw folder gone, it still passes.
    QVERIFY(QDir(lab.path + QStringLiteral(".raw")).removeRecursively());
    const Run check = run_cli({QStringLiteral("--db"), target, QStringLiteral("--json"),
                               QStringLiteral("db"), QStringLiteral("check")});
    QVERIFY2(check.exit_code == 0, describe(check).constData());
    const QJsonObject c = parse_json(check);
    QCOMPARE(c[QStringLiteral("ok")].toBool(false), true);
    QCOMPARE(c[QStringLiteral("raw_records")].toInteger(), qint64(lab.raw_sha.size()));
    QCOMPARE(c[QStringLiteral("audit_rows")].toInteger(), lab.audit_rows);
    QCOMPARE(c[QStringLiteral("audit_head_hash")].toString().toStdString(), lab.head_hash);
    // ... while the original, without its raw records, does not.
    const Run original = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("--json"),
                                  QStringLiteral("db"), QStringLiteral("check")});
    QVERIFY2(original.exit_code == 1, describe(original).constData());
    QCOMPARE(errors_of(parse_json(original)).size(), lab.raw_sha.size());
}

void TestCliDb::backup_never_overwrites() {
    QTemporaryDir dir;
    Lab lab;
    build_lab(lab, dir.filePath(QStringLiteral("lab.db")));
    if (QTest::currentTestFailed()) {
        return;
    }
    const QString existing = dir.filePath(QStringLiteral("precious.db"));
    {
        QFile f(existing);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("an older backup");
    }
    Run run = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("db"),
                       QStringLiteral("backup"), existing});
    QVERIFY2(run.exit_code == 2, describe(run).constData());
    QVERIFY2(run.err.contains(QStringLiteral("already exists")), qPrintable(run.err));
    QVERIFY2(run.err.contains(existing), qPrintable(run.err));
    QFile f(existing);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray("an older backup"));

    // A raw folder of that name counts as existing too.
    const QString raw_only = dir.filePath(QStringLiteral("other.db"));
    QVERIFY(QDir().mkpath(raw_only + QStringLiteral(".raw")));
    run = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("db"), QStringLiteral("backup"),
                   raw_only});
    QVERIFY2(run.exit_code == 2, describe(run).constData());
    QVERIFY(!QFileInfo::exists(raw_only));

    // Without FILE: a usage error that names what is missing.
    run =
        run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("db"), QStringLiteral("backup")});
    QVERIFY2(run.exit_code == 2, describe(run).constData());
    QVERIFY2(run.err.contains(QStringLiteral("FILE")), qPrintable(run.err));
}

void TestCliDb::audit_lists_who_did_what_and_why() {
    QTemporaryDir dir;
    Lab lab;
    build_lab(lab, dir.filePath(QStringLiteral("lab.db")));
    if (QTest::currentTestFailed()) {
        return;
    }
    const Run run = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("--json"),
                             QStringLiteral("db"), QStringLiteral("audit")});
    QVERIFY2(run.exit_code == 0, describe(run).constData());
    const QJsonObject o = parse_json(run);
    QCOMPARE(o[QStringLiteral("chain_ok")].toBool(false), true);
    QCOMPARE(o[QStringLiteral("chain_rows")].toInteger(), lab.audit_rows);
    QCOMPARE(o[QStringLiteral("audit_head_hash")].toString().toStdString(), lab.head_hash);
    const QJsonArray entries = o[QStringLiteral("entries")].toArray();
    QCOMPARE(entries.size(), qsizetype(lab.audit_rows));

    // One row per write of build_lab(), with its actor and reason, in order.
    struct Expected {
        const char* table;
        std::int64_t row_id;
        const char* user;
        bool with_user_id;
        const char* reason;
    };
    const Expected expected[] = {
        {"users", lab.alice, "admin", false, "setting up the laboratory"},
        {"devices", lab.device_id, "alice", true, "new device received for calibration"},
        {"reference_sensors", lab.sensor_id, "alice", true, "reference bought"},
        {"reference_calibrations", lab.calibration_id, "alice", true,
         "certificate DKD-123 entered"},
        {"planes", lab.plane_id, "bob", false, "plane P35 characterised with the vibrometer"},
        {"plane_characterisations", lab.characterisation_id, "bob", false,
         "plane P35 characterised with the vibrometer"},
    };
    // Rows before the first expected one are the schema's (migrations); ids run without gaps.
    qsizetype first = -1;
    for (qsizetype i = 0; i < entries.size(); ++i) {
        const QJsonObject e = entries[i].toObject();
        QCOMPARE(e[QStringLiteral("id")].toInteger(), qint64(i + 1));
        QCOMPARE(e[QStringLiteral("hash")].toString().size(), qsizetype(64));
        if (first < 0 && e[QStringLiteral("table")].toString() == QLatin1String("users")) {
            first = i;
        }
    }
    QVERIFY(first >= 0);
    QCOMPARE(entries.size() - first, qsizetype(std::size(expected)));
    for (std::size_t k = 0; k < std::size(expected); ++k) {
        const Expected& x = expected[k];
        const QJsonObject e = entries[first + static_cast<qsizetype>(k)].toObject();
        QCOMPARE(e[QStringLiteral("action")].toString(), QStringLiteral("insert"));
        QCOMPARE(e[QStringLiteral("table")].toString(), QString::fromLatin1(x.table));
        QCOMPARE(e[QStringLiteral("row_id")].toInteger(), qint64(x.row_id));
        QCOMPARE(e[QStringLiteral("user_name")].toString(), QString::fromLatin1(x.user));
        if (x.with_user_id) {
            QCOMPARE(e[QStringLiteral("user_id")].toInteger(), qint64(lab.alice));
        } else {
            QVERIFY(e[QStringLiteral("user_id")].isNull());
        }
        QCOMPARE(e[QStringLiteral("reason")].toString(), QString::fromLatin1(x.reason));
        QVERIFY(e[QStringLiteral("old_value")].isNull()); // an insert has no "before"
        QVERIFY2(e[QStringLiteral("new_value")].isObject(), x.table);
    }
    // new_value is the row as written, as a JSON object (not a string holding JSON).
    const QJsonObject device =
        entries[first + 1].toObject()[QStringLiteral("new_value")].toObject();
    QCOMPARE(device[QStringLiteral("serial")].toString(), QStringLiteral("SN-0042"));
    QCOMPARE(device[QStringLiteral("model")].toString(), QStringLiteral("LSM6DSO"));
    QCOMPARE(device[QStringLiteral("odr_hz")].toDouble(), 6660.0);
    const QJsonObject calibration =
        entries[first + 3].toObject()[QStringLiteral("new_value")].toObject();
    QCOMPARE(calibration[QStringLiteral("certificate_number")].toString(),
             QStringLiteral("DKD-123/2026"));
    // The links: each row's prev_hash is the hash of the row before.
    for (qsizetype i = 1; i < entries.size(); ++i) {
        QCOMPARE(entries[i].toObject()[QStringLiteral("prev_hash")].toString(),
                 entries[i - 1].toObject()[QStringLiteral("hash")].toString());
    }

    // Text: one line per row naming the actor, the action, table/row and the reason.
    const Run text =
        run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("db"), QStringLiteral("audit")});
    QVERIFY2(text.exit_code == 0, describe(text).constData());
    QVERIFY2(text.out.contains(QStringLiteral("alice (user %1) insert devices/%2: new device "
                                              "received for calibration")
                                   .arg(lab.alice)
                                   .arg(lab.device_id)
                                   .toUtf8()),
             text.out.constData());
    QVERIFY(text.out.contains("verifies"));
}

void TestCliDb::audit_filters() {
    QTemporaryDir dir;
    Lab lab;
    build_lab(lab, dir.filePath(QStringLiteral("lab.db")));
    if (QTest::currentTestFailed()) {
        return;
    }
    Run run =
        run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("--json"), QStringLiteral("db"),
                 QStringLiteral("audit"), QStringLiteral("--table"), QStringLiteral("devices")});
    QVERIFY2(run.exit_code == 0, describe(run).constData());
    QJsonArray entries = parse_json(run)[QStringLiteral("entries")].toArray();
    QCOMPARE(entries.size(), qsizetype(1));
    QCOMPARE(entries[0].toObject()[QStringLiteral("row_id")].toInteger(), qint64(lab.device_id));

    run = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("--json"), QStringLiteral("db"),
                   QStringLiteral("audit"), QStringLiteral("--limit"), QStringLiteral("2"),
                   QStringLiteral("--newest-first")});
    QVERIFY2(run.exit_code == 0, describe(run).constData());
    const QJsonObject o = parse_json(run);
    entries = o[QStringLiteral("entries")].toArray();
    QCOMPARE(entries.size(), qsizetype(2));
    QCOMPARE(entries[0].toObject()[QStringLiteral("id")].toInteger(), lab.audit_rows);
    QCOMPARE(entries[1].toObject()[QStringLiteral("id")].toInteger(), lab.audit_rows - 1);
    // The chain is verified over every row, whatever the listing shows.
    QCOMPARE(o[QStringLiteral("chain_rows")].toInteger(), lab.audit_rows);

    run = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("--json"), QStringLiteral("db"),
                   QStringLiteral("audit"), QStringLiteral("--after"),
                   QString::number(lab.audit_rows - 1)});
    QVERIFY2(run.exit_code == 0, describe(run).constData());
    entries = parse_json(run)[QStringLiteral("entries")].toArray();
    QCOMPARE(entries.size(), qsizetype(1));
    QCOMPARE(entries[0].toObject()[QStringLiteral("table")].toString(),
             QStringLiteral("plane_characterisations"));

    run = run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("db"), QStringLiteral("audit"),
                   QStringLiteral("--limit"), QStringLiteral("-3")});
    QVERIFY2(run.exit_code == 2, describe(run).constData());
    QVERIFY2(run.err.contains(QStringLiteral("--limit")), qPrintable(run.err));
}

// A value Qt's JSON reader would round (an integer beyond 64 bits) is listed as the stored
// text; ordinary numbers come back exactly.
void TestCliDb::audit_values_are_never_rounded() {
    QTemporaryDir dir;
    Lab lab;
    build_lab(lab, dir.filePath(QStringLiteral("lab.db")));
    if (QTest::currentTestFailed()) {
        return;
    }
    const std::string huge = R"({"note":"seed 2^64-1","seed":18446744073709551615})";
    const std::string exact =
        R"({"drive_v":0.1,"n":-9007199254740993,"s":"-12345678901234567890"})";
    {
        auto db = store::Database::open(lab.path);
        REQUIRE_OK(db);
        const store::Actor a{lab.alice, "alice", "values for the listing"};
        REQUIRE_OK(store::append_audit(*db, a, "note", "events", std::nullopt, std::nullopt, huge));
        REQUIRE_OK(
            store::append_audit(*db, a, "note", "events", std::nullopt, std::nullopt, exact));
    }
    const Run run =
        run_cli({QStringLiteral("--db"), lab.path, QStringLiteral("--json"), QStringLiteral("db"),
                 QStringLiteral("audit"), QStringLiteral("--table"), QStringLiteral("events")});
    QVERIFY2(run.exit_code == 0, describe(run).constData());
    const QJsonArray entries = parse_json(run)[QStringLiteral("entries")].toArray();
    QCOMPARE(entries.size(), qsizetype(2));
    const QJsonValue first = entries[0].toObject()[QStringLiteral("new_value")];
    QVERIFY(first.isString());
    QCOMPARE(first.toString().toStdString(), huge);
    const QJsonObject second = entries[1].toObject()[QStringLiteral("new_value")].toObject();
    QCOMPARE(second[QStringLiteral("drive_v")].toDouble(), 0.1);
    QCOMPARE(second[QStringLiteral("n")].toInteger(), Q_INT64_C(-9007199254740993));
    QCOMPARE(second[QStringLiteral("s")].toString(), QStringLiteral("-12345678901234567890"));
}

void TestCliDb::a_missing_database_is_not_created_data() {
    QTest::addColumn<QStringList>("command");
    QTest::newRow("check") << QStringList{QStringLiteral("check")};
    QTest::newRow("backup") << QStringList{QStringLiteral("backup"), QStringLiteral("copy.db")};
    QTest::newRow("audit") << QStringList{QStringLiteral("audit")};
}

void TestCliDb::a_missing_database_is_not_created() {
    QFETCH(QStringList, command);
    QTemporaryDir dir;
    const QString missing = dir.filePath(QStringLiteral("nowhere/lab.db"));
    QStringList args{QStringLiteral("--db"), missing, QStringLiteral("--json"),
                     QStringLiteral("db")};
    for (QString a : command) {
        args << (a.endsWith(QLatin1String(".db")) ? dir.filePath(a) : a);
    }
    const Run run = run_cli(args);
    QVERIFY2(run.exit_code == 2, describe(run).constData());
    QVERIFY2(run.err.contains(missing), qPrintable(run.err));
    QVERIFY(!QFileInfo::exists(missing));
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("nowhere"))));
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("copy.db"))));
}

// Without --db the CLI opens the per-user default, the same file the desktop application
// opens (store::default_database_path(): <XDG_DATA_HOME>/TriaxCal/triaxcal.sqlite), created on
// first use.
void TestCliDb::without_db_the_shared_default_is_used() {
    QTemporaryDir home;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("HOME"), home.path());
    env.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(TRIAXCAL_CLI), {QStringLiteral("certificate"), QStringLiteral("key")});
    QVERIFY(p.waitForFinished(120000));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QCOMPARE(p.exitCode(), 1); // a new laboratory has no signing key yet
    QVERIFY2(err.contains(QStringLiteral("no signing key yet")), qPrintable(err));
    const QString expected = home.filePath(QStringLiteral("data/TriaxCal/triaxcal.sqlite"));
    QVERIFY2(QFileInfo::exists(expected), qPrintable(err));

    qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toLocal8Bit());
    QCOMPARE(store::default_database_path(), expected);
    qunsetenv("XDG_DATA_HOME");
}

QTEST_GUILESS_MAIN(TestCliDb)
#include "test_cli_db.moc"
