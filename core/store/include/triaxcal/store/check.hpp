// `db check` and `db backup` (docs/database.md).
//
// check() runs SQLite's integrity_check and foreign_key_check, verifies every raw file a row
// refers to (present, hashing to its name), verifies the audit chain and that the protective
// triggers are in place, and lists orphan and stray files in the raw folder as information.
// backup() makes an online copy with VACUUM INTO (a consistent snapshot while others keep
// writing), copies the raw folder beside it and checks the copy.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <QString>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

enum class Severity {
    info,    ///< worth knowing, nothing is wrong (orphan raw files, stray temporary files)
    warning, ///< not damage, but needs attention
    error,   ///< the database or its raw records are damaged or were tampered with
};
std::string_view to_string(Severity severity);

struct Finding {
    Severity severity = Severity::error;
    /// Machine-readable kind: "integrity", "foreign_key", "raw_missing", "raw_corrupt",
    /// "raw_unreadable", "raw_orphan", "raw_stray", "audit_chain", "trigger_missing",
    /// "schema_version".
    std::string code;
    std::string message; ///< what is wrong and what to do
    std::string table;   ///< the table concerned, when there is one
    std::optional<std::int64_t> row_id;
    std::string sha256; ///< the raw record concerned, when there is one
};

struct CheckReport {
    std::vector<Finding> findings;
    std::int64_t audit_rows = 0;  ///< audit rows verified
    std::int64_t raw_records = 0; ///< raw records verified (rows of raw_records)
    std::string audit_head_hash;  ///< hash of the last audit row
    bool ok() const;              ///< no finding of severity error
    std::size_t count(Severity severity) const;
};

/// Checks an open database. An Error means the check itself could not run (e.g. the file cannot
/// be read); damage is reported as findings.
Result<CheckReport> check(Database& db);

enum class RawCopyMode {
    copy,      ///< read, verify and write each file (the backup survives the original disk)
    hard_link, ///< hard-link each file (instant; same filesystem only, falls back to copy)
};

struct BackupOptions {
    RawCopyMode raw = RawCopyMode::copy;
};

struct BackupReport {
    QString database_path; ///< the copy
    QString raw_path;      ///< its raw folder, database_path + ".raw"
    std::int64_t raw_files_copied = 0;
    std::int64_t raw_files_linked = 0;
    CheckReport copy_check; ///< check of the copy (integrity, foreign keys, raw files, audit)
};

/// Online backup to `target` (which must not exist, nor target + ".raw"): VACUUM INTO, fsync,
/// then the raw files that the copy's rows refer to (they are immutable and were durable before
/// the snapshot, so copying after it gets all of them), then a check of the copy through a
/// read-only connection. A copy that fails its check is an error naming the findings.
Result<BackupReport> backup(Database& db, const QString& target, const BackupOptions& options = {});

} // namespace triaxcal::store
