// Statement helpers and the generic audit of a row (sql.hpp).
#include "sql.hpp"

#include <triaxcal/store/audit.hpp>

#include <QCryptographicHash>
#include <QDate>
#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlError>
#include <QSqlField>
#include <QSqlRecord>

#include <cmath>
#include <sstream>

namespace triaxcal::store::detail {

std::optional<std::string> opt_str(const QVariant& v) {
    if (v.isNull()) {
        return std::nullopt;
    }
    return v.toString().toStdString();
}

std::optional<std::int64_t> opt_int(const QVariant& v) {
    if (v.isNull()) {
        return std::nullopt;
    }
    return v.toLongLong();
}

std::optional<double> opt_double(const QVariant& v) {
    if (v.isNull()) {
        return std::nullopt;
    }
    return v.toDouble();
}

QVariant var(const std::optional<std::int64_t>& v) {
    return v ? QVariant(static_cast<qlonglong>(*v)) : QVariant(QMetaType::fromType<qlonglong>());
}

QVariant var(const std::optional<std::string>& v) {
    return v ? QVariant(qs(*v)) : QVariant(QMetaType::fromType<QString>());
}

QVariant var(const std::optional<double>& v) {
    return v ? QVariant(*v) : QVariant(QMetaType::fromType<double>());
}

std::string describe_sql_error(const QSqlQuery& query) {
    const QSqlError e = query.lastError();
    std::string text =
        e.databaseText().isEmpty() ? e.text().toStdString() : e.databaseText().toStdString();
    if (text.find("UNIQUE constraint failed") != std::string::npos) {
        text += " (a record with these values already exists)";
    } else if (text.find("FOREIGN KEY constraint failed") != std::string::npos) {
        text += " (it refers to a record that does not exist, or is still referred to)";
    } else if (text.find("CHECK constraint failed") != std::string::npos) {
        text += " (a value is missing or out of range)";
    } else if (text.find("database is locked") != std::string::npos ||
               text.find("database is busy") != std::string::npos) {
        text += " (another program kept the database busy for too long; try again)";
    } else if (text.find("readonly") != std::string::npos) {
        text += " (the database file or its folder is not writable)";
    }
    return text;
}

Result<QSqlQuery> run(QSqlDatabase& connection, std::string_view what, const QString& sql,
                      const QVariantList& args) {
    QSqlQuery query(connection);
    query.setForwardOnly(true);
    if (!query.prepare(sql)) {
        return make_error(std::string(what) + ": " + describe_sql_error(query));
    }
    for (const QVariant& a : args) {
        query.addBindValue(a);
    }
    if (!query.exec()) {
        return make_error(std::string(what) + ": " + describe_sql_error(query));
    }
    return query;
}

Result<std::int64_t> run_insert(Database& db, std::string_view what, const QString& sql,
                                const QVariantList& args) {
    auto q = run(db, what, sql, args);
    if (!q) {
        return q.error();
    }
    return static_cast<std::int64_t>(q->lastInsertId().toLongLong());
}

Result<std::int64_t> query_int(QSqlDatabase& connection, std::string_view what, const QString& sql,
                               const QVariantList& args) {
    auto q = run(connection, what, sql, args);
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return make_error(std::string(what) + ": the database returned no row");
    }
    return static_cast<std::int64_t>(q->value(0).toLongLong());
}

Result<bool> check_actor(const Actor& actor, std::string_view what) {
    if (actor.user_name.empty()) {
        return make_error(std::string(what) +
                          ": no user given; every change records who made it (Actor::user_name)");
    }
    if (actor.reason.empty()) {
        return make_error(
            std::string(what) +
            ": no reason given; every change records why it was made (Actor::reason)");
    }
    return true;
}

Result<bool> require_finite(double value, std::string_view field, std::string_view what) {
    if (!std::isfinite(value)) {
        return make_error(std::string(what) + ": " + std::string(field) + " is " +
                          format_double(value) + ", expected a finite number");
    }
    return true;
}

Result<bool> require_positive(double value, std::string_view field, std::string_view what) {
    if (!(std::isfinite(value) && value > 0.0)) {
        return make_error(std::string(what) + ": " + std::string(field) + " is " +
                          format_double(value) + ", expected a number > 0");
    }
    return true;
}

Result<bool> require_text(std::string_view value, std::string_view field, std::string_view what) {
    if (value.empty()) {
        return make_error(std::string(what) + ": " + std::string(field) + " is empty");
    }
    return true;
}

bool is_iso_date(std::string_view text) {
    if (text.size() != 10) {
        return false;
    }
    return QDate::fromString(qs(text), Qt::ISODate).isValid();
}

bool is_iso_timestamp(std::string_view text) {
    if (is_iso_date(text)) {
        return true;
    }
    return QDateTime::fromString(qs(text), Qt::ISODateWithMs).isValid();
}

std::string format_double(double v) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}

namespace {

QJsonValue column_json(const QString& name, const QVariant& v) {
    if (v.isNull()) {
        return QJsonValue(QJsonValue::Null);
    }
    if (name == QLatin1String("password_hash")) {
        // Never the hash itself; a short fingerprint of it, so that db check still notices a
        // hash replaced behind the program's back.
        const QByteArray fingerprint =
            QCryptographicHash::hash(v.toString().toUtf8(), QCryptographicHash::Sha256).toHex().left(16);
        return QStringLiteral("[redacted ") + QString::fromLatin1(fingerprint) + QLatin1Char(']');
    }
    switch (v.typeId()) {
    case QMetaType::LongLong:
    case QMetaType::Int:
    case QMetaType::ULongLong:
    case QMetaType::UInt:
        return QJsonValue(static_cast<qint64>(v.toLongLong()));
    case QMetaType::Double:
        return QJsonValue(v.toDouble());
    default:
        break;
    }
    const QString text = v.toString();
    if (name.endsWith(QLatin1String("_json"))) {
        QJsonParseError error{};
        const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &error);
        if (error.error == QJsonParseError::NoError) {
            return doc.isArray() ? QJsonValue(doc.array()) : QJsonValue(doc.object());
        }
    }
    return text;
}

} // namespace

Result<std::optional<QJsonObject>> row_json(Database& db, std::string_view table,
                                            std::string_view key_column, const QVariant& key) {
    const QString sql =
        QStringLiteral("SELECT * FROM %1 WHERE %2 = ?").arg(qs(table), qs(key_column));
    auto q = run(db, "reading " + std::string(table) + " for the audit trail", sql, {key});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return std::optional<QJsonObject>{};
    }
    return std::optional<QJsonObject>{record_json(*q)};
}

QJsonObject record_json(const QSqlQuery& query) {
    const QSqlRecord record = query.record();
    QJsonObject object;
    for (int i = 0; i < record.count(); ++i) {
        object.insert(record.fieldName(i), column_json(record.fieldName(i), query.value(i)));
    }
    return object;
}

std::string compact_json(const QJsonValue& value) {
    if (value.isObject()) {
        return QJsonDocument(value.toObject()).toJson(QJsonDocument::Compact).toStdString();
    }
    if (value.isArray()) {
        return QJsonDocument(value.toArray()).toJson(QJsonDocument::Compact).toStdString();
    }
    // A scalar: wrap and strip the brackets, so the text is still the canonical JSON form.
    QJsonArray wrapper;
    wrapper.append(value);
    const std::string text = QJsonDocument(wrapper).toJson(QJsonDocument::Compact).toStdString();
    return text.substr(1, text.size() - 2);
}

Result<bool> audit_row(Database& db, const Actor& actor, std::string_view action,
                       std::string_view table, std::int64_t row_id,
                       const std::optional<QJsonObject>& before, const QJsonObject& extra) {
    auto after = row_json(db, table, "id", var(row_id));
    if (!after) {
        return after.error();
    }
    std::optional<std::string> new_value;
    if (*after) {
        QJsonObject merged = **after;
        for (auto it = extra.begin(); it != extra.end(); ++it) {
            merged.insert(it.key(), it.value());
        }
        new_value = compact_json(merged);
    }
    std::optional<std::string> old_value;
    if (before) {
        old_value = compact_json(*before);
    }
    auto id = append_audit(db, actor, action, table, row_id, old_value, new_value);
    if (!id) {
        return id.error();
    }
    return true;
}

Result<std::int64_t> audited_insert(Database& db, const Actor& actor, std::string_view what,
                                    std::string_view table, const QString& sql,
                                    const QVariantList& args) {
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    return db.transaction([&]() -> Result<std::int64_t> {
        auto id = run_insert(db, what, sql, args);
        if (!id) {
            return id.error();
        }
        if (auto audited = audit_row(db, actor, "insert", table, *id, std::nullopt); !audited) {
            return audited.error();
        }
        return *id;
    });
}

} // namespace triaxcal::store::detail
