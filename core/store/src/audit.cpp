// The hash-chained audit trail (audit.hpp).
#include "sql.hpp"

#include <triaxcal/store/audit.hpp>

#include <QCryptographicHash>
#include <QJsonDocument>

namespace triaxcal::store {

using detail::opt_int;
using detail::opt_str;
using detail::qs;
using detail::run;
using detail::str;
using detail::var;

namespace {

void put_null(std::string& out) {
    out += "n;";
}
void put_int(std::string& out, std::int64_t v) {
    out += "i" + std::to_string(v) + ";";
}
void put_text(std::string& out, std::string_view v) {
    out += "s" + std::to_string(v.size()) + ":";
    out += v;
    out += ";";
}
void put_opt_int(std::string& out, const std::optional<std::int64_t>& v) {
    v ? put_int(out, *v) : put_null(out);
}
void put_opt_text(std::string& out, const std::optional<std::string>& v) {
    v ? put_text(out, *v) : put_null(out);
}

bool valid_json(const std::string& text) {
    QJsonParseError error{};
    (void)QJsonDocument::fromJson(QByteArray::fromStdString(text), &error);
    if (error.error == QJsonParseError::NoError) {
        return true;
    }
    // QJsonDocument only takes objects and arrays; a scalar is valid wrapped in an array.
    (void)QJsonDocument::fromJson(QByteArray::fromStdString("[" + text + "]"), &error);
    return error.error == QJsonParseError::NoError;
}

const QString select_columns = QStringLiteral(
    "SELECT id, at, user_id, user_name, action, table_name, row_id, old_value, new_value, "
    "reason, prev_hash, hash FROM audit");

AuditEntry read_entry(const QSqlQuery& q) {
    AuditEntry e;
    e.id = q.value(0).toLongLong();
    e.at = str(q.value(1));
    e.user_id = opt_int(q.value(2));
    e.user_name = str(q.value(3));
    e.action = str(q.value(4));
    e.table_name = str(q.value(5));
    e.row_id = opt_int(q.value(6));
    e.old_value = opt_str(q.value(7));
    e.new_value = opt_str(q.value(8));
    e.reason = str(q.value(9));
    e.prev_hash = str(q.value(10));
    e.hash = str(q.value(11));
    return e;
}

} // namespace

std::string audit_canonical_text(const AuditEntry& e) {
    std::string out = "triaxcal-audit/1;";
    put_int(out, e.id);
    put_text(out, e.at);
    put_opt_int(out, e.user_id);
    put_text(out, e.user_name);
    put_text(out, e.action);
    put_text(out, e.table_name);
    put_opt_int(out, e.row_id);
    put_opt_text(out, e.old_value);
    put_opt_text(out, e.new_value);
    put_text(out, e.reason);
    put_text(out, e.prev_hash);
    return out;
}

std::string audit_hash(const AuditEntry& entry) {
    const std::string text = audit_canonical_text(entry);
    return QCryptographicHash::hash(
               QByteArrayView(text.data(), static_cast<qsizetype>(text.size())),
               QCryptographicHash::Sha256)
        .toHex()
        .toStdString();
}

Result<std::int64_t> append_audit(Database& db, const Actor& actor, std::string_view action,
                                  std::string_view table_name, std::optional<std::int64_t> row_id,
                                  const std::optional<std::string>& old_value,
                                  const std::optional<std::string>& new_value) {
    const std::string what = "recording " + std::string(action) + " of " + std::string(table_name) +
                             " in the audit trail";
    if (auto ok = detail::check_actor(actor, what); !ok) {
        return ok.error();
    }
    if (action.empty()) {
        return make_error(what + ": no action named");
    }
    for (const auto* v : {&old_value, &new_value}) {
        if (*v && !valid_json(**v)) {
            return make_error(what + ": the value '" + **v + "' is not JSON");
        }
    }
    return db.transaction([&]() -> Result<std::int64_t> {
        AuditEntry e;
        {
            auto last = run(db, what,
                            QStringLiteral("SELECT id, hash FROM audit ORDER BY id DESC LIMIT 1"));
            if (!last) {
                return last.error();
            }
            if (last->next()) {
                e.id = last->value(0).toLongLong() + 1;
                e.prev_hash = str(last->value(1));
            } else {
                e.id = 1;
                e.prev_hash = std::string(audit_genesis_hash);
            }
        }
        e.at = db.now();
        e.user_id = actor.user_id;
        e.user_name = actor.user_name;
        e.action = std::string(action);
        e.table_name = std::string(table_name);
        e.row_id = row_id;
        e.old_value = old_value;
        e.new_value = new_value;
        e.reason = actor.reason;
        e.hash = audit_hash(e);
        auto inserted = run(db, what,
                            QStringLiteral("INSERT INTO audit (id, at, user_id, user_name, action, "
                                           "table_name, row_id, old_value, new_value, reason, "
                                           "prev_hash, hash) VALUES (?,?,?,?,?,?,?,?,?,?,?,?)"),
                            {var(e.id), var(e.at), var(e.user_id), var(e.user_name), var(e.action),
                             var(e.table_name), var(e.row_id), var(e.old_value), var(e.new_value),
                             var(e.reason), var(e.prev_hash), var(e.hash)});
        if (!inserted) {
            return inserted.error();
        }
        return e.id;
    });
}

Result<std::vector<AuditEntry>> list_audit(Database& db, const AuditFilter& filter) {
    QString sql = select_columns + QStringLiteral(" WHERE 1");
    QVariantList args;
    if (filter.table_name) {
        sql += QStringLiteral(" AND table_name = ?");
        args << var(*filter.table_name);
    }
    if (filter.row_id) {
        sql += QStringLiteral(" AND row_id = ?");
        args << var(*filter.row_id);
    }
    if (filter.after_id) {
        sql += QStringLiteral(" AND id > ?");
        args << var(*filter.after_id);
    }
    sql +=
        filter.newest_first ? QStringLiteral(" ORDER BY id DESC") : QStringLiteral(" ORDER BY id");
    if (filter.limit > 0) {
        sql += QStringLiteral(" LIMIT %1").arg(filter.limit);
    }
    auto q = run(db, "listing the audit trail of " + db.path().toStdString(), sql, args);
    if (!q) {
        return q.error();
    }
    std::vector<AuditEntry> entries;
    while (q->next()) {
        entries.push_back(read_entry(*q));
    }
    return entries;
}

Result<AuditChainReport> verify_audit_chain(QSqlDatabase& connection) {
    auto q =
        run(connection, "reading the audit trail", select_columns + QStringLiteral(" ORDER BY id"));
    if (!q) {
        return q.error();
    }
    AuditChainReport report;
    report.head_hash = std::string(audit_genesis_hash);
    std::int64_t previous_id = 0;
    while (q->next()) {
        const AuditEntry e = read_entry(*q);
        ++report.rows;
        const std::string row = "audit row " + std::to_string(e.id);
        if (e.id != previous_id + 1) {
            const std::string missing =
                e.id - 1 == previous_id + 1
                    ? "audit row " + std::to_string(previous_id + 1) + " is missing"
                    : "audit rows " + std::to_string(previous_id + 1) + " to " +
                          std::to_string(e.id - 1) + " are missing";
            report.problems.push_back(
                {e.id, "before " + row + ", " + missing + ": deleted behind TriaxCal's back"});
        }
        if (e.prev_hash != report.head_hash) {
            report.problems.push_back(
                {e.id, row + " does not link to the row before it (prev_hash " + e.prev_hash +
                           ", expected " + report.head_hash +
                           "): the row before it was changed and its hash recomputed, or rows "
                           "were removed or inserted"});
        }
        const std::string expected = audit_hash(e);
        if (expected != e.hash) {
            report.problems.push_back(
                {e.id, row + " (" + e.action + " of " + e.table_name +
                           (e.row_id ? " row " + std::to_string(*e.row_id) : std::string()) +
                           " at " + e.at +
                           ") was changed after it was written: its content hashes to " + expected +
                           ", not to its recorded hash " + e.hash});
        }
        report.head_hash = e.hash;
        previous_id = e.id;
    }
    return report;
}

} // namespace triaxcal::store
