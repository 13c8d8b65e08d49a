// The laboratory database: one SQLite file, its raw-record folder beside it, the schema kept
// up to date by migrations, and transactions that either happen whole or not at all
// (docs/database.md).
//
// Threading: a Database is used from ONE thread, the one that opened it (Qt's QSqlDatabase
// connections are bound to their thread). The sequencer owns one on its own thread; the GUI
// opens its own for reading. Several Database objects (in this or other processes) may use the
// same file: SQLite's WAL lets readers work while one writer writes, and writes wait up to
// busy_timeout_ms for each other.
//
// Durability: journal_mode=WAL with synchronous=FULL (a committed transaction survives a power
// cut), foreign_keys=ON, every write in a transaction (BEGIN IMMEDIATE, so a write never has to
// be retried half-way), raw files made durable before the row that refers to them is committed.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/migrations.hpp>
#include <triaxcal/store/raw_store.hpp>

#include <QDateTime>
#include <QSqlDatabase>
#include <QString>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>

namespace triaxcal::store {

/// Who makes a change and why: a parameter of every write, recorded in the audit trail.
struct Actor {
    std::optional<std::int64_t> user_id; ///< users.id of the person, when known
    std::string user_name;               ///< required: the username, or "system", "demo", …
    std::string reason;                  ///< required: why the change is made
};

/// The program itself acting (migrations, automatic steps) for `reason`.
inline Actor system_actor(std::string reason) {
    return Actor{std::nullopt, "system", std::move(reason)};
}

struct DatabaseOptions {
    bool create = true;          ///< create the file (and its folder) when it does not exist
    int busy_timeout_ms = 10000; ///< how long a write waits for another writer
    /// The time recorded in rows and audit entries (UTC). Default: the system clock.
    std::function<QDateTime()> clock;
    /// The schema steps to apply; tests inject their own list.
    std::span<const Migration> migrations = schema_migrations();
};

/// The database triaxcal and triaxcal-cli open when none is named (--db): triaxcal.sqlite in
/// the per-user data folder, `TriaxCal/` under QStandardPaths::GenericDataLocation
/// (~/.local/share/TriaxCal/triaxcal.sqlite on Linux). Both programs use this one function, so
/// they share the default whatever their application names are. The folder is not created
/// here; Database::open creates it.
QString default_database_path();

class Database {
public:
    /// Opens (or creates) the database at `path`, sets its pragmas, checks that it is a TriaxCal
    /// database this program understands (a newer schema is refused with a message saying to
    /// update TriaxCal; the file is left unchanged) and applies the missing migrations.
    static Result<Database> open(const QString& path, const DatabaseOptions& options = {});

    Database(Database&&) noexcept;
    Database& operator=(Database&&) noexcept;
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;
    ~Database();

    const QString& path() const;
    /// The user_version after open (the schema version in use).
    int schema_version() const;
    /// The raw-record folder, path() + ".raw".
    const RawStore& raw() const;

    /// The current time as stored: UTC ISO 8601 with milliseconds, "2026-12-13T09:41:07.123Z".
    std::string now() const;
    /// Today's date in UTC, "YYYY-MM-DD".
    std::string today() const;

    /// The Qt connection, for the repositories and for tests; use only from the owning thread.
    QSqlDatabase& connection();

    /// Runs `fn` (returning Result<T>) in a transaction: commits when it returns a value, rolls
    /// back when it returns an error (or throws) and returns what it returned; a failed commit
    /// is rolled back and returned as an error. Nested calls become savepoints, so a repository
    /// write inside a caller's transaction commits or rolls back with it.
    template <class F> auto transaction(F&& fn) -> std::invoke_result_t<F&>;
    bool in_transaction() const;

private:
    struct Impl;
    explicit Database(std::unique_ptr<Impl> impl);
    Result<bool> begin();
    Result<bool> commit();
    void rollback();

    std::unique_ptr<Impl> impl_;
};

template <class F> auto Database::transaction(F&& fn) -> std::invoke_result_t<F&> {
    using R = std::invoke_result_t<F&>;
    if (auto began = begin(); !began) {
        return R(began.error());
    }
    // Rolls back if fn throws; set to false once the outcome is decided.
    struct Guard {
        Database* db;
        bool armed = true;
        ~Guard() {
            if (armed) {
                db->rollback();
            }
        }
    } guard{this};
    R result = fn();
    guard.armed = false;
    if (!result) {
        rollback();
        return result;
    }
    if (auto committed = commit(); !committed) {
        return R(committed.error());
    }
    return result;
}

} // namespace triaxcal::store
