// The audit trail: who changed what, when, from which value to which, and why (docs/database.md).
//
// Every repository write appends one audit row in the same transaction as the change, so a
// change and its record exist together or not at all. The table is append-only (triggers refuse
// UPDATE and DELETE) and hash-chained: each row's hash is SHA-256 over a canonical serialisation
// of its fields and the previous row's hash, so editing, removing or reordering a row (after
// dropping the triggers behind the program's back) breaks the chain at that row, and check()
// names it.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

struct AuditEntry {
    std::int64_t id = 0;                  ///< 1, 2, 3, … without gaps
    std::string at;                       ///< UTC ISO 8601 with milliseconds
    std::optional<std::int64_t> user_id;  ///< Actor::user_id
    std::string user_name;                ///< Actor::user_name
    std::string action;                   ///< "insert", "update", "delete", "migrate", or an event
    std::string table_name;               ///< the table changed ("schema" for migrations)
    std::optional<std::int64_t> row_id;   ///< the row's id in that table, when it has one
    std::optional<std::string> old_value; ///< the row before, compact JSON; none for an insert
    std::optional<std::string> new_value; ///< the row after, compact JSON; none for a delete
    std::string reason;                   ///< Actor::reason
    std::string prev_hash;                ///< the previous row's hash (audit_genesis_hash first)
    std::string hash;                     ///< audit_hash(this row)
};

/// prev_hash of the first row: 64 zeros.
inline constexpr std::string_view audit_genesis_hash =
    "0000000000000000000000000000000000000000000000000000000000000000";

/// The canonical serialisation hashed into AuditEntry::hash (docs/database.md): the tag
/// "triaxcal-audit/1", then id, at, user_id, user_name, action, table_name, row_id, old_value,
/// new_value, reason, prev_hash, each as "n;" (null), "i<decimal>;" (integer) or
/// "s<UTF-8 byte count>:<bytes>;" (text).
std::string audit_canonical_text(const AuditEntry& entry);
/// Lowercase hex SHA-256 of audit_canonical_text(entry) (entry.hash itself is not part of it).
std::string audit_hash(const AuditEntry& entry);

/// Appends an audit row (in a transaction of its own unless one is open). Repositories call it
/// for every write; call it directly for events that change no row (e.g. "login_failed",
/// "session_resumed"). `old_value`/`new_value` must be JSON texts. Returns the row's id.
Result<std::int64_t> append_audit(Database& db, const Actor& actor, std::string_view action,
                                  std::string_view table_name, std::optional<std::int64_t> row_id,
                                  const std::optional<std::string>& old_value,
                                  const std::optional<std::string>& new_value);

struct AuditFilter {
    std::optional<std::string> table_name;
    std::optional<std::int64_t> row_id;   ///< with table_name: the history of one record
    std::optional<std::int64_t> after_id; ///< only rows with a larger id
    std::size_t limit = 0;                ///< 0: all
    bool newest_first = false;
};

/// Audit rows in id order (or newest first).
Result<std::vector<AuditEntry>> list_audit(Database& db, const AuditFilter& filter = {});

/// One row at which the chain does not verify.
struct AuditChainProblem {
    std::int64_t id = 0;
    std::string message; ///< what is wrong at that row
};

struct AuditChainReport {
    std::int64_t rows = 0; ///< rows read
    std::vector<AuditChainProblem> problems;
    std::string head_hash; ///< the last row's hash (audit_genesis_hash when empty)
};

/// Recomputes every row's hash and checks the links and that ids have no gaps.
Result<AuditChainReport> verify_audit_chain(QSqlDatabase& connection);

} // namespace triaxcal::store
