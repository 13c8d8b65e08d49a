// The audit trail of one record (audit_view.hpp).
#include "audit_view.hpp"

#include <triaxcal/store/audit.hpp>

#include <QDateTime>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>

namespace triaxcal::ui {

namespace {

QString action_text(const QString& action) {
    if (action == QLatin1String("insert")) {
        return AuditView::tr("Insert");
    }
    if (action == QLatin1String("update")) {
        return AuditView::tr("Update");
    }
    if (action == QLatin1String("delete")) {
        return AuditView::tr("Delete");
    }
    QString text = action;
    text.replace(QLatin1Char('_'), QLatin1Char(' '));
    if (!text.isEmpty()) {
        text[0] = text[0].toUpper();
    }
    return text;
}

QString value_text(const QJsonValue& value) {
    if (value.isUndefined() || value.isNull()) {
        return {};
    }
    if (value.isObject()) {
        return QString::fromUtf8(QJsonDocument(value.toObject()).toJson(QJsonDocument::Compact));
    }
    if (value.isArray()) {
        return QString::fromUtf8(QJsonDocument(value.toArray()).toJson(QJsonDocument::Compact));
    }
    if (value.isBool()) {
        return value.toBool() ? AuditView::tr("yes") : AuditView::tr("no");
    }
    return value.toVariant().toString();
}

std::optional<QJsonObject> as_object(const std::optional<std::string>& json) {
    if (!json) {
        return std::nullopt;
    }
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(*json));
    if (!doc.isObject()) {
        return std::nullopt;
    }
    return doc.object();
}

struct FieldChange {
    QString field;
    QString old_value;
    QString new_value;
};

/// The fields an entry changed: every set field of an insert or a delete, the differing ones of
/// an update; the raw values when they are not JSON objects (events).
QList<FieldChange> changes_of(const store::AuditEntry& entry) {
    const auto before = as_object(entry.old_value);
    const auto after = as_object(entry.new_value);
    QList<FieldChange> out;
    if (!before && !after) {
        out.append(FieldChange{QString(), QString::fromStdString(entry.old_value.value_or("")),
                               QString::fromStdString(entry.new_value.value_or(""))});
        return out;
    }
    QStringList keys = before ? before->keys() : QStringList();
    if (after) {
        for (const QString& key : after->keys()) {
            if (!keys.contains(key)) {
                keys.append(key);
            }
        }
    }
    for (const QString& key : keys) {
        const QJsonValue old_value =
            before ? before->value(key) : QJsonValue(QJsonValue::Undefined);
        const QJsonValue new_value = after ? after->value(key) : QJsonValue(QJsonValue::Undefined);
        if (before && after && old_value == new_value) {
            continue;
        }
        const QString old_text = value_text(old_value);
        const QString new_text = value_text(new_value);
        if (old_text.isEmpty() && new_text.isEmpty()) {
            continue; // an empty field of an insert or delete says nothing
        }
        QString field = key;
        field.replace(QLatin1Char('_'), QLatin1Char(' '));
        out.append(FieldChange{field, old_text, new_text});
    }
    if (out.isEmpty()) {
        out.append(FieldChange{}); // an update that changed nothing visible still happened
    }
    return out;
}

QStandardItem* item(const QString& text) {
    auto* it = new QStandardItem(text);
    it->setEditable(false);
    it->setToolTip(text);
    return it;
}

} // namespace

AuditView::AuditView(AppContext& context, QWidget* parent) : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("auditView"));
    model_ = new QStandardItemModel(0, ColumnCount, this);
    model_->setHorizontalHeaderLabels({tr("When"), tr("Who"), tr("What"), tr("Field"),
                                       tr("Old value"), tr("New value"), tr("Reason")});
    table_view_ = new QTableView(this);
    table_view_->setObjectName(QStringLiteral("auditTable"));
    table_view_->setModel(model_);
    table_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_view_->setAlternatingRowColors(true);
    table_view_->setWordWrap(false);
    table_view_->verticalHeader()->hide();
    table_view_->horizontalHeader()->setStretchLastSection(true);
    table_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);

    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("auditMessage"));
    message_->setWordWrap(true);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(message_);
    layout->addWidget(table_view_, 1);

    connect(&context_, &AppContext::databaseChanged, this, &AuditView::reload);
    clear();
}

void AuditView::show_record(QString table, qint64 row_id) {
    table_ = std::move(table);
    row_id_ = row_id;
    reload();
}

void AuditView::clear() {
    table_.clear();
    row_id_.reset();
    reload();
}

void AuditView::reload() {
    model_->removeRows(0, model_->rowCount());
    if (!row_id_) {
        message_->setText(tr("Select a record to see its history."));
        return;
    }
    store::AuditFilter filter;
    filter.table_name = table_.toStdString();
    filter.row_id = *row_id_;
    filter.newest_first = true;
    // One record's history is short: reading it here stays well inside a frame.
    auto entries = store::list_audit(context_.db(), filter);
    if (!entries) {
        message_->setText(tr("The history could not be read: %1")
                              .arg(QString::fromStdString(entries.error().message)));
        return;
    }
    message_->setText(entries->empty() ? tr("This record has no history yet.")
                                       : tr("%n change(s), newest first.", nullptr,
                                            static_cast<int>(entries->size())));
    for (const store::AuditEntry& entry : *entries) {
        const QString at_utc = QString::fromStdString(entry.at);
        const QDateTime at = QDateTime::fromString(at_utc, Qt::ISODateWithMs);
        const QString when = at.isValid()
                                 ? at.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))
                                 : at_utc;
        for (const FieldChange& change : changes_of(entry)) {
            QList<QStandardItem*> row;
            row << item(when) << item(QString::fromStdString(entry.user_name))
                << item(action_text(QString::fromStdString(entry.action))) << item(change.field)
                << item(change.old_value) << item(change.new_value)
                << item(QString::fromStdString(entry.reason));
            row[When]->setToolTip(at_utc);
            model_->appendRow(row);
        }
    }
    table_view_->resizeColumnsToContents();
}

} // namespace triaxcal::ui
