// Opening the database, its pragmas, the migrations and transactions (database.hpp).
#include "sql.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/database.hpp>

#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QSqlError>
#include <QStandardPaths>
#include <QUuid>

namespace triaxcal::store {

using detail::qs;
using detail::query_int;
using detail::run;

struct Database::Impl {
    explicit Impl(const QString& p) : path(p), raw(p + QStringLiteral(".raw")) {}
    ~Impl() {
        if (connection.isValid()) {
            connection.close();
        }
        connection = QSqlDatabase();
        if (!connection_name.isEmpty()) {
            QSqlDatabase::removeDatabase(connection_name);
        }
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    QString path;
    QString connection_name;
    QSqlDatabase connection;
    RawStore raw;
    std::function<QDateTime()> clock;
    int version = 0;
    int depth = 0; ///< open transaction levels: 1 = BEGIN, 2+ = savepoints
};

namespace {

std::string where(const QString& path) {
    return "database " + path.toStdString();
}

Result<std::string> pragma_text(QSqlDatabase& c, const QString& path, const QString& sql) {
    auto q = run(c, "setting " + sql.toStdString() + " on " + where(path), sql);
    if (!q) {
        return q.error();
    }
    return q->next() ? q->value(0).toString().toLower().toStdString() : std::string();
}

Result<bool> validate_migrations(std::span<const Migration> migrations) {
    for (std::size_t i = 0; i < migrations.size(); ++i) {
        if (migrations[i].version != static_cast<int>(i) + 1) {
            return make_error("the program's schema steps are not numbered 1, 2, 3, …: step " +
                              std::to_string(i + 1) + " has version " +
                              std::to_string(migrations[i].version) + " (a bug in TriaxCal)");
        }
    }
    return true;
}

} // namespace

Database::Database(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Database::Database(Database&&) noexcept = default;
Database& Database::operator=(Database&&) noexcept = default;
Database::~Database() = default;

const QString& Database::path() const {
    return impl_->path;
}
int Database::schema_version() const {
    return impl_->version;
}
const RawStore& Database::raw() const {
    return impl_->raw;
}
QSqlDatabase& Database::connection() {
    return impl_->connection;
}
bool Database::in_transaction() const {
    return impl_->depth > 0;
}

std::string Database::now() const {
    const QDateTime t = impl_->clock ? impl_->clock() : QDateTime::currentDateTimeUtc();
    return t.toUTC().toString(Qt::ISODateWithMs).toStdString();
}

std::string Database::today() const {
    return now().substr(0, 10);
}

Result<bool> Database::begin() {
    const int level = impl_->depth;
    const QString sql = level == 0 ? QStringLiteral("BEGIN IMMEDIATE")
                                   : QStringLiteral("SAVEPOINT triaxcal_sp_%1").arg(level);
    auto q = run(impl_->connection, "starting a transaction on " + where(impl_->path), sql);
    if (!q) {
        return q.error();
    }
    ++impl_->depth;
    return true;
}

Result<bool> Database::commit() {
    const int level = impl_->depth - 1;
    if (level < 0) {
        return make_error("commit without a transaction on " + where(impl_->path) +
                          " (a bug in TriaxCal)");
    }
    const QString sql =
        level == 0 ? QStringLiteral("COMMIT") : QStringLiteral("RELEASE triaxcal_sp_%1").arg(level);
    auto q = run(impl_->connection, "committing to " + where(impl_->path), sql);
    if (!q) {
        rollback();
        return make_error(q.error().message + "; nothing of this change was saved");
    }
    --impl_->depth;
    return true;
}

void Database::rollback() {
    const int level = impl_->depth - 1;
    if (level < 0) {
        return;
    }
    if (level == 0) {
        (void)run(impl_->connection, "rolling back", QStringLiteral("ROLLBACK"));
    } else {
        const QString name = QStringLiteral("triaxcal_sp_%1").arg(level);
        (void)run(impl_->connection, "rolling back", QStringLiteral("ROLLBACK TO ") + name);
        (void)run(impl_->connection, "rolling back", QStringLiteral("RELEASE ") + name);
    }
    --impl_->depth;
}

QString default_database_path() {
    return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
           QStringLiteral("/TriaxCal/triaxcal.sqlite");
}

Result<Database> Database::open(const QString& path, const DatabaseOptions& options) {
    if (path.isEmpty()) {
        return make_error("no database path given");
    }
    if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QSQLITE"))) {
        return make_error("Qt's SQLite driver is not installed (Debian package libqt6sql6-sqlite)");
    }
    if (auto valid = validate_migrations(options.migrations); !valid) {
        return valid.error();
    }
    const QFileInfo info(path);
    if (info.exists() && !info.isFile()) {
        return make_error(where(path) + " is not a file");
    }
    if (!info.exists()) {
        if (!options.create) {
            return make_error(where(path) + " does not exist");
        }
        if (!QDir().mkpath(info.absolutePath())) {
            return make_error("cannot create the folder " + info.absolutePath().toStdString() +
                              " for " + where(path));
        }
    }

    auto impl = std::make_unique<Impl>(path);
    impl->clock = options.clock;
    impl->connection_name =
        QStringLiteral("triaxcal-store-") + QUuid::createUuid().toString(QUuid::WithoutBraces);
    impl->connection = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), impl->connection_name);
    impl->connection.setDatabaseName(path);
    if (!impl->connection.open()) {
        return make_error("cannot open " + where(path) + ": " +
                          impl->connection.lastError().text().toStdString());
    }
    QSqlDatabase& c = impl->connection;

    if (auto busy = pragma_text(
            c, path, QStringLiteral("PRAGMA busy_timeout = %1").arg(options.busy_timeout_ms));
        !busy) {
        return busy.error();
    }
    // Reading the schema is the first access to the file's content: a file that is not SQLite
    // fails here.
    auto tables = query_int(c, "reading " + where(path),
                            QStringLiteral("SELECT count(*) FROM sqlite_master"));
    if (!tables) {
        const bool damaged = tables.error().message.find("malformed") != std::string::npos;
        return make_error(tables.error().message +
                          (damaged ? ": the file is damaged; restore the latest backup"
                                   : " (is it a TriaxCal database?)"));
    }
    auto app_id = query_int(c, "reading " + where(path), QStringLiteral("PRAGMA application_id"));
    auto user_version =
        query_int(c, "reading " + where(path), QStringLiteral("PRAGMA user_version"));
    if (!app_id || !user_version) {
        return (!app_id ? app_id : user_version).error();
    }
    const int latest = latest_schema_version(options.migrations);
    if (*app_id != 0 && *app_id != application_id) {
        return make_error(where(path) + " belongs to another program (SQLite application_id " +
                          std::to_string(*app_id) + "), not TriaxCal");
    }
    if (*app_id == 0 && (*tables > 0 || *user_version != 0)) {
        return make_error(where(path) +
                          " is a SQLite database but not a TriaxCal one; choose another file");
    }
    if (*user_version > latest) {
        return make_error(where(path) + " has schema version " + std::to_string(*user_version) +
                          ", newer than this TriaxCal knows (up to " + std::to_string(latest) +
                          "): it was written by a newer TriaxCal. Update TriaxCal to open it; "
                          "the database was left unchanged");
    }

    auto journal = pragma_text(c, path, QStringLiteral("PRAGMA journal_mode = WAL"));
    if (!journal) {
        return journal.error();
    }
    if (*journal != "wal") {
        return make_error(where(path) + ": cannot use write-ahead logging (journal mode is '" +
                          *journal + "'); put the database on a local disk");
    }
    if (auto s = pragma_text(c, path, QStringLiteral("PRAGMA synchronous = FULL")); !s) {
        return s.error();
    }
    if (auto f = pragma_text(c, path, QStringLiteral("PRAGMA foreign_keys = ON")); !f) {
        return f.error();
    }
    auto sync = query_int(c, "reading " + where(path), QStringLiteral("PRAGMA synchronous"));
    auto fk = query_int(c, "reading " + where(path), QStringLiteral("PRAGMA foreign_keys"));
    if (!sync || !fk || *sync != 2 || *fk != 1) {
        return make_error(where(path) + ": SQLite refused synchronous=FULL or foreign_keys=ON");
    }

    Database db(std::move(impl));
    db.impl_->version = static_cast<int>(*user_version);
    for (const Migration& step : options.migrations) {
        if (step.version <= db.impl_->version) {
            continue;
        }
        auto applied = db.transaction([&]() -> Result<bool> {
            // Another process may have applied the step while this one waited for the lock.
            auto now_version =
                query_int(c, "reading " + where(path), QStringLiteral("PRAGMA user_version"));
            if (!now_version) {
                return now_version.error();
            }
            if (*now_version >= step.version) {
                return true;
            }
            for (std::size_t i = 0; i < step.statements.size(); ++i) {
                auto q = run(c,
                             "applying schema step " + std::to_string(step.version) +
                                 ", statement " + std::to_string(i + 1),
                             qs(step.statements[i]));
                if (!q) {
                    return q.error();
                }
            }
            for (const QString& pragma :
                 {QStringLiteral("PRAGMA user_version = %1").arg(step.version),
                  QStringLiteral("PRAGMA application_id = %1").arg(application_id)}) {
                if (auto q = run(c, "applying schema step " + std::to_string(step.version), pragma);
                    !q) {
                    return q.error();
                }
            }
            QJsonObject value;
            value.insert(QStringLiteral("user_version"), step.version);
            value.insert(QStringLiteral("description"), qs(step.description));
            auto audited = append_audit(db, system_actor("schema migration"), "migrate", "schema",
                                        step.version, std::nullopt, detail::compact_json(value));
            if (!audited) {
                return audited.error();
            }
            return true;
        });
        if (!applied) {
            return make_error(applied.error().message + "; " + where(path) +
                              " was left at schema version " + std::to_string(db.impl_->version));
        }
        db.impl_->version = step.version;
    }
    return db;
}

} // namespace triaxcal::store
