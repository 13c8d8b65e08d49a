// `db backup` (check.hpp): VACUUM INTO, then the raw files the copy refers to, then a check of
// the copy through its own read-only connection.
#include "check_impl.hpp"
#include "sql.hpp"

#include <triaxcal/store/check.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QUuid>

#include <cerrno>
#include <fcntl.h>
#include <unistd.h>

namespace triaxcal::store {

using detail::run;
using detail::str;

namespace {

bool fsync_path(const QString& path, bool directory) {
    const QByteArray name = QFile::encodeName(path);
    const int fd = ::open(name.constData(), O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
    if (fd < 0) {
        return false;
    }
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    return ok;
}

/// A read-only connection to the copy, closed and unregistered when it goes.
class CopyConnection {
public:
    explicit CopyConnection(const QString& path)
        : name_(QStringLiteral("triaxcal-backup-") +
                QUuid::createUuid().toString(QUuid::WithoutBraces)) {
        db_ = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name_);
        db_.setDatabaseName(path);
        db_.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
    }
    ~CopyConnection() {
        db_.close();
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(name_);
    }
    CopyConnection(const CopyConnection&) = delete;
    CopyConnection& operator=(const CopyConnection&) = delete;
    QSqlDatabase& db() { return db_; }

private:
    QString name_;
    QSqlDatabase db_;
};

/// Hard-links one record into the copy's folder; false when the filesystem cannot (the caller
/// copies instead).
bool link_record(const RawStore& from, const RawStore& to, const std::string& sha) {
    const QString target = to.file_path(sha);
    if (!QDir().mkpath(QFileInfo(target).absolutePath())) {
        return false;
    }
    const QByteArray f = QFile::encodeName(from.file_path(sha));
    const QByteArray t = QFile::encodeName(target);
    return ::link(f.constData(), t.constData()) == 0 || errno == EEXIST;
}

} // namespace

Result<BackupReport> backup(Database& db, const QString& target, const BackupOptions& options) {
    const std::string what =
        "backing up " + db.path().toStdString() + " to " + target.toStdString();
    if (db.in_transaction()) {
        return make_error(what + ": cannot run inside a transaction (a bug in TriaxCal)");
    }
    if (target.isEmpty()) {
        return make_error("db backup: no target file given");
    }
    BackupReport report;
    report.database_path = QFileInfo(target).absoluteFilePath();
    report.raw_path = report.database_path + QStringLiteral(".raw");
    if (report.database_path == QFileInfo(db.path()).absoluteFilePath()) {
        return make_error(what + ": the target is the database itself");
    }
    if (QFileInfo::exists(report.database_path) || QFileInfo::exists(report.raw_path)) {
        return make_error(
            what + ": " +
            (QFileInfo::exists(report.database_path) ? report.database_path : report.raw_path)
                .toStdString() +
            " already exists; a backup never overwrites a file: choose a new name");
    }
    const QString dir = QFileInfo(report.database_path).absolutePath();
    if (!QDir().mkpath(dir)) {
        return make_error(what + ": cannot create the folder " + dir.toStdString());
    }

    // A consistent snapshot of the database, taken while other connections may keep writing.
    if (auto q = run(db, what, QStringLiteral("VACUUM INTO ?"), {report.database_path}); !q) {
        return q.error();
    }
    if (!fsync_path(report.database_path, false) || !fsync_path(dir, true)) {
        return make_error(what + ": cannot flush the copy to disk");
    }

    CopyConnection copy(report.database_path);
    if (!copy.db().open()) {
        return make_error(
            what + ": the copy does not open: " + copy.db().lastError().text().toStdString());
    }
    // Every raw file the copy refers to was durable before its row was committed, and files are
    // never changed, so copying them after the snapshot gets them all.
    const RawStore target_raw(report.raw_path);
    std::vector<std::string> hashes;
    {
        auto q =
            run(copy.db(), what, QStringLiteral("SELECT sha256 FROM raw_records ORDER BY sha256"));
        if (!q) {
            return q.error();
        }
        while (q->next()) {
            hashes.push_back(str(q->value(0)));
        }
    }
    std::vector<std::string> failures;
    for (const std::string& sha : hashes) {
        if (!RawStore::is_valid_hash(sha)) {
            failures.push_back("'" + sha + "' is not a hash");
            continue;
        }
        if (options.raw == RawCopyMode::hard_link && link_record(db.raw(), target_raw, sha)) {
            ++report.raw_files_linked;
            continue;
        }
        auto bytes = db.raw().get(sha); // verified against its name
        if (!bytes) {
            failures.push_back(bytes.error().message);
            continue;
        }
        if (auto put = target_raw.put(*bytes); !put) {
            return make_error(what + ": " + put.error().message);
        }
        ++report.raw_files_copied;
    }
    if (options.raw == RawCopyMode::hard_link && report.raw_files_linked > 0) {
        for (const QString& sub :
             QDir(report.raw_path).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
            (void)fsync_path(report.raw_path + QLatin1Char('/') + sub, true);
        }
        (void)fsync_path(report.raw_path, true);
    }

    auto checked = detail::check_connection(copy.db(), target_raw,
                                            "the backup " + report.database_path.toStdString());
    if (!checked) {
        return make_error(what + ": checking the copy: " + checked.error().message);
    }
    report.copy_check = std::move(*checked);
    if (!report.copy_check.ok() || !failures.empty()) {
        std::string message =
            what + ": the copy at " + report.database_path.toStdString() + " is not complete:";
        for (const std::string& f : failures) {
            message += "\n  " + f;
        }
        for (const Finding& f : report.copy_check.findings) {
            if (f.severity == Severity::error) {
                message += "\n  " + f.message;
            }
        }
        return make_error(message + "\nRun db check on the database and repair it first.");
    }
    return report;
}

} // namespace triaxcal::store
