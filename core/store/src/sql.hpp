// Helpers shared by the repositories (private to core/store): running statements with errors
// that say what was being done, converting between std:: and Qt values, and recording a row's
// change in the audit trail.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <QJsonObject>
#include <QJsonValue>
#include <QSqlQuery>
#include <QString>
#include <QVariant>
#include <QVariantList>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace triaxcal::store::detail {

inline QString qs(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}
inline std::string str(const QVariant& v) {
    return v.toString().toStdString();
}
std::optional<std::string> opt_str(const QVariant& v);
std::optional<std::int64_t> opt_int(const QVariant& v);
std::optional<double> opt_double(const QVariant& v);
QVariant var(const std::optional<std::int64_t>& v);
QVariant var(const std::optional<std::string>& v);
QVariant var(const std::optional<double>& v);
inline QVariant var(std::string_view text) {
    return QVariant(qs(text));
}
inline QVariant var(const std::string& text) {
    return QVariant(qs(text));
}
inline QVariant var(const char* text) {
    return QVariant(QString::fromUtf8(text));
}
inline QVariant var(std::int64_t v) {
    return QVariant(static_cast<qlonglong>(v));
}
inline QVariant var(int v) {
    return QVariant(static_cast<qlonglong>(v));
}
inline QVariant var(double v) {
    return QVariant(v);
}
inline QVariant var(bool v) {
    return QVariant(static_cast<qlonglong>(v ? 1 : 0));
}

/// The driver's message for a failed query, with a hint for the usual constraint failures.
std::string describe_sql_error(const QSqlQuery& query);

/// Prepares and runs `sql` with positional `args`. An error reads "<what>: <the database's
/// message> (<hint>)".
Result<QSqlQuery> run(QSqlDatabase& connection, std::string_view what, const QString& sql,
                      const QVariantList& args = {});
inline Result<QSqlQuery> run(Database& db, std::string_view what, const QString& sql,
                             const QVariantList& args = {}) {
    return run(db.connection(), what, sql, args);
}

/// run() for an INSERT; returns the new rowid.
Result<std::int64_t> run_insert(Database& db, std::string_view what, const QString& sql,
                                const QVariantList& args);

/// A single integer from a query such as SELECT count(*) (or a PRAGMA).
Result<std::int64_t> query_int(QSqlDatabase& connection, std::string_view what, const QString& sql,
                               const QVariantList& args = {});

/// Every write needs who and why.
Result<bool> check_actor(const Actor& actor, std::string_view what);

/// Errors for values a repository refuses before the database would.
Result<bool> require_finite(double value, std::string_view field, std::string_view what);
Result<bool> require_positive(double value, std::string_view field, std::string_view what);
Result<bool> require_text(std::string_view value, std::string_view field, std::string_view what);
bool is_iso_date(std::string_view text);      ///< YYYY-MM-DD, a real date
bool is_iso_timestamp(std::string_view text); ///< ISO 8601 date-time (or a bare date)

/// Row `key` of `table` as a JSON object for the audit trail: every column by name, *_json
/// columns embedded as JSON, password_hash replaced by "[redacted <16 hex digits of its SHA-256>]".
/// Nothing when absent.
Result<std::optional<QJsonObject>> row_json(Database& db, std::string_view table,
                                            std::string_view key_column, const QVariant& key);
/// The current row of a query in the same form as row_json.
QJsonObject record_json(const QSqlQuery& query);

/// Compact JSON text (object keys sorted, numbers in their shortest exact form).
std::string compact_json(const QJsonValue& value);

/// Appends the audit entry of a change to row `row_id` of `table`: `before` (nothing for an
/// insert) and the row as it is now, merged with `extra` (e.g. its child rows).
Result<bool> audit_row(Database& db, const Actor& actor, std::string_view action,
                       std::string_view table, std::int64_t row_id,
                       const std::optional<QJsonObject>& before, const QJsonObject& extra = {});

/// In one transaction (joining the caller's): checks the actor, inserts with `sql`/`args`, and
/// audits the new row. Returns its id.
Result<std::int64_t> audited_insert(Database& db, const Actor& actor, std::string_view what,
                                    std::string_view table, const QString& sql,
                                    const QVariantList& args);

/// In one transaction: reads row `id` of `table` (an error "there is no <noun> <id>" when absent),
/// runs `write()` (returning Result<bool>), and audits the change from the row before.
template <class F>
Result<bool> audited_update(Database& db, const Actor& actor, std::string_view what,
                            std::string_view table, std::string_view noun, std::int64_t id,
                            F&& write) {
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    return db.transaction([&]() -> Result<bool> {
        auto before = row_json(db, table, "id", var(id));
        if (!before) {
            return before.error();
        }
        if (!*before) {
            return make_error(std::string(what) + ": there is no " + std::string(noun) + " " +
                              std::to_string(id));
        }
        if (auto written = write(); !written) {
            return written.error();
        }
        return audit_row(db, actor, "update", table, id, *before);
    });
}

/// A number with 17 significant digits, for error messages.
std::string format_double(double v);

} // namespace triaxcal::store::detail
