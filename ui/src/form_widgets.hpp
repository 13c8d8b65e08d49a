// Small builders the record pages share for their inline forms and lists: a named line edit, a
// label that is its buddy (so its &-mnemonic focuses the field), and a read-only table view that
// selects whole rows.
#pragma once

#include <QAbstractItemView>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QTableView>

namespace triaxcal::ui {

inline QLineEdit* line_edit(QWidget* parent, const QString& object_name, bool password = false) {
    auto* edit = new QLineEdit(parent);
    edit->setObjectName(object_name);
    if (password) {
        edit->setEchoMode(QLineEdit::Password);
    }
    return edit;
}

inline QLabel* buddy_label(const QString& text, QWidget* buddy, QWidget* parent) {
    auto* label = new QLabel(text, parent);
    label->setBuddy(buddy);
    return label;
}

inline QTableView* read_only_table(QWidget* parent, const QString& object_name) {
    auto* table = new QTableView(parent);
    table->setObjectName(object_name);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setStretchLastSection(true);
    return table;
}

} // namespace triaxcal::ui
