// The database schema as an ordered list of migration steps (docs/database.md).
//
// Step N turns a database at user_version N−1 into one at N. Database::open applies the missing
// steps one by one, each inside its own transaction together with its user_version bump and an
// audit row, so a crash leaves the database at a whole version, never between two. A step is a
// list of single SQL statements (Qt's SQLite driver runs one statement per exec, and a trigger
// body holds semicolons, so the steps are not split from one text). Released steps are never
// edited: a change to the schema is a new step at the end.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace triaxcal::store {

struct Migration {
    int version = 0;              ///< the user_version after this step (1, 2, …, consecutive)
    std::string_view description; ///< recorded in the audit trail
    std::span<const std::string_view> statements;
};

/// PRAGMA application_id of every TriaxCal database ("TXC1"): a SQLite file with another
/// non-zero id is some other program's and is refused.
inline constexpr std::int32_t application_id = 0x54584331;

/// The program's migrations, oldest first.
std::span<const Migration> schema_migrations();

/// The version the last step leaves (0 for an empty list).
int latest_schema_version(std::span<const Migration> migrations);
inline int latest_schema_version() {
    return latest_schema_version(schema_migrations());
}

/// Names of the triggers that protect immutable rows (audit trail, raw records, issued
/// certificates, signatures, …). check() reports any that is missing: dropping one is how rows
/// would be altered behind the program's back.
std::span<const std::string_view> protective_triggers();

} // namespace triaxcal::store
