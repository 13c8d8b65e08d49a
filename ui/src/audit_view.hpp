// The audit trail of one record (a user, a reference sensor, a device …) as a read-only table:
// when, who, what (insert, update, delete or an event), which field, its old and new value, and
// the reason. One line per changed field. Any record page embeds it and calls show_record().
#pragma once

#include <triaxcal/ui/app_context.hpp>

#include <QString>
#include <QWidget>

#include <optional>

class QLabel;
class QStandardItemModel;
class QTableView;

namespace triaxcal::ui {

class AuditView : public QWidget {
    Q_OBJECT

public:
    enum Column { When, Who, What, Field, OldValue, NewValue, Reason, ColumnCount };

    explicit AuditView(AppContext& context, QWidget* parent = nullptr);

    /// Shows the history of row `row_id` of `table` (a store table name, e.g. "users"), newest
    /// first, and follows it when the database changes.
    void show_record(QString table, qint64 row_id);
    /// Shows nothing.
    void clear();

    /// The lines shown (read-only), for pages and tests that inspect them.
    const QStandardItemModel& model() const { return *model_; }

private:
    void reload();

    AppContext& context_;
    QString table_;
    std::optional<qint64> row_id_;
    QLabel* message_ = nullptr;
    QTableView* table_view_ = nullptr;
    QStandardItemModel* model_ = nullptr;
};

} // namespace triaxcal::ui
