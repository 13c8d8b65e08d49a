// `db check` (check.hpp): SQLite's own checks, the raw files, the protective triggers and the
// audit chain, each finding saying what is wrong and what to do.
#include "check_impl.hpp"
#include "sql.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/check.hpp>
#include <triaxcal/store/migrations.hpp>

#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <map>
#include <set>

namespace triaxcal::store {

using detail::query_int;
using detail::run;
using detail::str;

std::string_view to_string(Severity severity) {
    switch (severity) {
    case Severity::info:
        return "info";
    case Severity::warning:
        return "warning";
    case Severity::error:
        return "error";
    }
    return "error";
}

bool CheckReport::ok() const {
    return count(Severity::error) == 0;
}

std::size_t CheckReport::count(Severity severity) const {
    return static_cast<std::size_t>(
        std::count_if(findings.begin(), findings.end(),
                      [&](const Finding& f) { return f.severity == severity; }));
}

namespace detail {

namespace {

constexpr const char* restore_hint =
    " Restore the latest good backup (db backup makes one) and re-enter what changed since.";

Result<bool> check_sqlite(QSqlDatabase& c, const std::string& what, CheckReport& report) {
    auto integrity = run(c, "integrity check of " + what, QStringLiteral("PRAGMA integrity_check"));
    if (!integrity) {
        return integrity.error();
    }
    while (integrity->next()) {
        const std::string line = str(integrity->value(0));
        if (line != "ok") {
            report.findings.push_back({Severity::error,
                                       "integrity",
                                       "SQLite integrity check of " + what + ": " + line +
                                           ". The database file is damaged." + restore_hint,
                                       {},
                                       std::nullopt,
                                       {}});
        }
    }
    auto fk = run(c, "foreign key check of " + what, QStringLiteral("PRAGMA foreign_key_check"));
    if (!fk) {
        return fk.error();
    }
    while (fk->next()) {
        const std::string table = str(fk->value(0));
        const std::optional<std::int64_t> rowid = opt_int(fk->value(1));
        const std::string parent = str(fk->value(2));
        report.findings.push_back(
            {Severity::error,
             "foreign_key",
             table + " row " + (rowid ? std::to_string(*rowid) : std::string("?")) +
                 " refers to a row of " + parent +
                 " that does not exist: rows were deleted or changed behind TriaxCal's back." +
                 restore_hint,
             table,
             rowid,
             {}});
    }
    return true;
}

Result<bool> check_triggers(QSqlDatabase& c, const std::string& what, CheckReport& report) {
    auto q = run(c, "reading the schema of " + what,
                 QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'trigger'"));
    if (!q) {
        return q.error();
    }
    std::set<std::string> present;
    while (q->next()) {
        present.insert(str(q->value(0)));
    }
    for (std::string_view name : protective_triggers()) {
        if (!present.contains(std::string(name))) {
            report.findings.push_back(
                {Severity::error,
                 "trigger_missing",
                 "the protective trigger " + std::string(name) + " of " + what +
                     " is missing: someone altered the schema, so the rows it protects may have "
                     "been changed (the audit chain and raw-file checks show which)." +
                     restore_hint,
                 "sqlite_master",
                 std::nullopt,
                 {}});
        }
    }
    return true;
}

Result<bool> check_raw(QSqlDatabase& c, const RawStore& raw, const std::string& what,
                       CheckReport& report) {
    auto q = run(c, "reading the raw records of " + what,
                 QStringLiteral("SELECT sha256, size_bytes FROM raw_records ORDER BY sha256"));
    if (!q) {
        return q.error();
    }
    std::set<std::string> referenced;
    while (q->next()) {
        const std::string sha = str(q->value(0));
        const std::int64_t size = q->value(1).toLongLong();
        referenced.insert(sha);
        ++report.raw_records;
        const QString path = RawStore::is_valid_hash(sha) ? raw.file_path(sha) : QString();
        switch (raw.verify(sha, size)) {
        case RawFileState::ok:
            break;
        case RawFileState::missing:
            report.findings.push_back(
                {Severity::error, "raw_missing",
                 "raw record " + sha + " (" + path.toStdString() +
                     ") is missing: copy it back from the raw folder of a backup (the file name "
                     "is its hash)",
                 "raw_records", std::nullopt, sha});
            break;
        case RawFileState::corrupt:
            report.findings.push_back(
                {Severity::error, "raw_corrupt",
                 "raw record " + sha + " (" + path.toStdString() +
                     ") is corrupt: its content no longer hashes to its name. Replace it with the "
                     "file of the same name from a backup's raw folder",
                 "raw_records", std::nullopt, sha});
            break;
        case RawFileState::unreadable:
            report.findings.push_back(
                {Severity::error, "raw_unreadable",
                 "raw record " + sha + " (" + path.toStdString() +
                     ") cannot be read: check the file's permissions and the disk",
                 "raw_records", std::nullopt, sha});
            break;
        }
    }
    for (const std::string& sha : raw.list()) {
        if (!referenced.contains(sha)) {
            report.findings.push_back(
                {Severity::info,
                 "raw_orphan",
                 "raw file " + raw.file_path(sha).toStdString() +
                     " is not referred to by any row: a write was interrupted before its row was "
                     "committed. Harmless; it may stay or be deleted",
                 {},
                 std::nullopt,
                 sha});
        }
    }
    for (const QString& path : raw.stray_files()) {
        report.findings.push_back(
            {Severity::info,
             "raw_stray",
             "file " + path.toStdString() +
                 " in the raw folder is not a raw record (a temporary file left by an "
                 "interrupted write, or put there by hand). Harmless; it may be deleted",
             {},
             std::nullopt,
             {}});
    }
    return true;
}

Result<bool> check_audit(QSqlDatabase& c, const std::string& what, CheckReport& report) {
    auto chain = verify_audit_chain(c);
    if (!chain) {
        return make_error(chain.error().message + " (" + what + ")");
    }
    report.audit_rows = chain->rows;
    report.audit_head_hash = chain->head_hash;
    for (const AuditChainProblem& p : chain->problems) {
        report.findings.push_back(
            {Severity::error,
             "audit_chain",
             p.message + ". The audit trail of " + what +
                 " was tampered with; compare with a backup to see what was changed",
             "audit",
             p.id,
             {}});
    }
    return true;
}

/// A table whose rows are audited one by one, keyed by `key` (the audit's row_id, or for
/// settings the "key" member of the audited value).
struct AuditedTable {
    const char* name;
    const char* key;
    bool insert_audited; ///< every row has an audited insert of its own
};

constexpr AuditedTable audited_tables[] = {
    {"laboratory", "id", true},
    {"users", "id", true},
    {"customers", "id", true},
    {"devices", "id", true},
    {"reference_sensors", "id", true},
    {"reference_calibrations", "id", true},
    {"planes", "id", true},
    {"plane_characterisations", "id", true},
    {"sessions", "id", true},
    {"positions", "id", false},
    {"points", "id", true},
    {"results", "id", true},
    {"certificates", "id", true},
    {"signatures", "id", true},
    {"settings", "key", true},
};

/// The defaults of the columns later schema steps added to audited tables (NULL, '{}').
bool is_added_column_default(const QJsonValue& value) {
    return value.isNull() || value == QJsonValue(QStringLiteral("{}")) ||
           (value.isObject() && value.toObject().isEmpty());
}

/// Every audited row must be as its last audit entry left it: a row changed, added or removed
/// behind the program's back (or audit rows removed from the end of the chain, which the chain
/// itself cannot see) shows here.
Result<bool> check_rows_against_audit(QSqlDatabase& c, const std::string& what,
                                      CheckReport& report) {
    for (const AuditedTable& t : audited_tables) {
        const QString table = QLatin1String(t.name);
        const bool by_key = std::string_view(t.key) != "id";
        std::map<QString, std::pair<std::int64_t, std::optional<QJsonObject>>> last; // key → entry
        {
            auto q = run(c, "reading the audit trail of " + what,
                         QStringLiteral("SELECT id, row_id, new_value, old_value FROM audit WHERE "
                                        "table_name = ? ORDER BY id"),
                         {table});
            if (!q) {
                return q.error();
            }
            while (q->next()) {
                const auto value = [](const QVariant& v) -> std::optional<QJsonObject> {
                    if (v.isNull()) {
                        return std::nullopt;
                    }
                    return QJsonDocument::fromJson(v.toString().toUtf8()).object();
                };
                const std::optional<QJsonObject> now = value(q->value(2));
                QString key;
                if (by_key) {
                    const std::optional<QJsonObject> either = now ? now : value(q->value(3));
                    key = either ? either->value(QLatin1String(t.key)).toString() : QString();
                } else {
                    key = q->value(1).toString();
                }
                last[key] = {q->value(0).toLongLong(), now};
            }
        }
        auto rows = run(c, "reading " + std::string(t.name) + " of " + what,
                        QStringLiteral("SELECT * FROM %1").arg(table));
        if (!rows) {
            return rows.error();
        }
        std::set<QString> present;
        while (rows->next()) {
            const QJsonObject row = record_json(*rows);
            const QJsonValue key_value = row.value(QLatin1String(t.key));
            const QString key =
                by_key ? key_value.toString() : QString::number(key_value.toInteger());
            present.insert(key);
            const std::string label = std::string(t.name) + " row " + key.toStdString();
            const std::optional<std::int64_t> row_id =
                by_key ? std::nullopt : std::optional<std::int64_t>(key_value.toInteger());
            auto it = last.find(key);
            if (it == last.end()) {
                if (t.insert_audited) {
                    report.findings.push_back(
                        {Severity::error,
                         "audit_missing",
                         label +
                             " has no entry in the audit trail: it was added behind "
                             "TriaxCal's back, or the audit rows recording it were removed." +
                             std::string(restore_hint),
                         t.name,
                         row_id,
                         {}});
                }
                continue;
            }
            if (!it->second.second) {
                report.findings.push_back(
                    {Severity::error,
                     "data_changed",
                     label + " exists although audit row " + std::to_string(it->second.first) +
                         " records its deletion: it was put back behind TriaxCal's back",
                     t.name,
                     row_id,
                     {}});
                continue;
            }
            const QJsonObject& audited = *it->second.second;
            for (auto col = row.begin(); col != row.end(); ++col) {
                // A column added by a later schema step (e.g. certificates.content_json in v3)
                // is absent from audit rows written before it, and holds its default there.
                if (!audited.contains(col.key()) && is_added_column_default(col.value())) {
                    continue;
                }
                if (audited.value(col.key()) != col.value()) {
                    report.findings.push_back(
                        {Severity::error,
                         "data_changed",
                         label + " differs from what audit row " +
                             std::to_string(it->second.first) + " recorded (column " +
                             col.key().toStdString() +
                             "): it was changed behind TriaxCal's "
                             "back, or the audit rows recording the change were removed." +
                             std::string(restore_hint),
                         t.name,
                         row_id,
                         {}});
                    break;
                }
            }
        }
        for (const auto& [key, entry] : last) {
            if (entry.second && !present.contains(key)) {
                report.findings.push_back(
                    {Severity::error,
                     "data_changed",
                     std::string(t.name) + " row " + key.toStdString() +
                         " is gone although the audit trail (row " + std::to_string(entry.first) +
                         ") records it: it was deleted behind TriaxCal's back." +
                         std::string(restore_hint),
                     t.name,
                     by_key ? std::nullopt : std::optional<std::int64_t>(key.toLongLong()),
                     {}});
            }
        }
    }
    return true;
}

} // namespace

Result<CheckReport> check_connection(QSqlDatabase& connection, const RawStore& raw,
                                     const std::string& what) {
    CheckReport report;
    auto version = query_int(connection, "reading " + what, QStringLiteral("PRAGMA user_version"));
    if (!version) {
        return version.error();
    }
    if (*version != latest_schema_version()) {
        report.findings.push_back(
            {Severity::warning,
             "schema_version",
             what + " has schema version " + std::to_string(*version) + ", this TriaxCal uses " +
                 std::to_string(latest_schema_version()) +
                 ": open it with TriaxCal (which migrates it) before relying on this check",
             {},
             std::nullopt,
             {}});
    }
    for (auto step : {check_sqlite, check_triggers, check_audit, check_rows_against_audit}) {
        if (auto ok = step(connection, what, report); !ok) {
            // A damaged file that SQLite already reported may also fail a later step's reads:
            // that is more of the same damage, a finding, not a check that could not run.
            if (report.count(Severity::error) == 0) {
                return ok.error();
            }
            report.findings.push_back({Severity::error,
                                       "integrity",
                                       ok.error().message + ": restore the database from a backup",
                                       {},
                                       std::nullopt,
                                       {}});
        }
    }
    if (auto ok = check_raw(connection, raw, what, report); !ok) {
        return ok.error();
    }
    return report;
}

} // namespace detail

Result<CheckReport> check(Database& db) {
    if (db.in_transaction()) {
        return make_error("db check cannot run inside a transaction (a bug in TriaxCal)");
    }
    return detail::check_connection(db.connection(), db.raw(),
                                    "database " + db.path().toStdString());
}

} // namespace triaxcal::store
