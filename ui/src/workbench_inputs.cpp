// The workbench's inputs and correlations (workbench_inputs.hpp).
#include "workbench_inputs.hpp"

#include "workbench_distributions.hpp"
#include "workbench_format.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace triaxcal::ui {

using engine::DistributionKind;
using workbench::default_parameters;
using workbench::distribution_parameter_label;
using workbench::exact_text;
using workbench::parameters_like;
using workbench::parse_number;
using workbench::qs;

namespace {

constexpr int parameter_columns = 3;

QTableWidgetItem* read_only_item(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    return item;
}

/// A parameter's cell: its name and a field for the number.
QWidget* parameter_cell(QWidget* parent) {
    auto* cell = new QWidget(parent);
    auto* layout = new QHBoxLayout(cell);
    layout->setContentsMargins(3, 0, 3, 0);
    layout->setSpacing(4);
    auto* label = new QLabel(cell);
    label->setObjectName(QStringLiteral("parameterLabel"));
    auto* edit = new QLineEdit(cell);
    edit->setObjectName(QStringLiteral("parameterEdit"));
    edit->setFrame(false);
    edit->setMinimumWidth(60);
    label->setBuddy(edit);
    layout->addWidget(label);
    layout->addWidget(edit, 1);
    return cell;
}

QTableWidget* make_table(QWidget* parent, const QString& object_name, const QStringList& header) {
    auto* table = new QTableWidget(0, static_cast<int>(header.size()), parent);
    table->setObjectName(object_name);
    table->setHorizontalHeaderLabels(header);
    table->verticalHeader()->hide();
    table->setSelectionBehavior(QAbstractItemView::SelectItems);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->horizontalHeader()->setStretchLastSection(true);
    return table;
}

QPushButton* button(const QString& text, const QString& object_name, QWidget* parent) {
    auto* b = new QPushButton(text, parent);
    b->setObjectName(object_name);
    return b;
}

QString item_text(const QTableWidget& table, int row, int column) {
    const QTableWidgetItem* item = table.item(row, column);
    return item ? item->text().trimmed() : QString();
}

} // namespace

WorkbenchInputs::WorkbenchInputs(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("workbenchInputs"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    inputs_ = make_table(this, QStringLiteral("inputsTable"),
                         {tr("Name"), tr("Distribution"), tr("Parameters"), QString(), QString(),
                          tr("dof (empty: ∞)"), tr("Expectation"), tr("Standard uncertainty")});
    inputs_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    inputs_->setColumnWidth(NameColumn, 70);
    inputs_->setColumnWidth(DistributionColumn, 150);
    for (int c = FirstParameterColumn; c <= ThirdParameterColumn; ++c) {
        inputs_->setColumnWidth(c, 130);
    }
    inputs_->setColumnWidth(DofColumn, 95);
    inputs_->setColumnWidth(ExpectationColumn, 85);
    inputs_->horizontalHeaderItem(DofColumn)->setToolTip(
        tr("Degrees of freedom of the input's standard uncertainty for the GUM "
           "framework; leave empty for ∞ (known exactly)."));
    auto* add_input = button(tr("Add &input"), QStringLiteral("addInputButton"), this);
    auto* add_missing =
        button(tr("Add &missing inputs"), QStringLiteral("addMissingInputsButton"), this);
    add_missing->setToolTip(tr("Adds the names the expressions use that are not inputs yet"));
    remove_input_ = button(tr("Remove i&nput"), QStringLiteral("removeInputButton"), this);
    auto* input_buttons = new QHBoxLayout;
    input_buttons->addWidget(add_input);
    input_buttons->addWidget(add_missing);
    input_buttons->addWidget(remove_input_);
    input_buttons->addStretch(1);

    correlations_ = make_table(this, QStringLiteral("correlationsTable"),
                               {tr("Input"), tr("Input"), tr("Correlation coefficient r")});
    correlations_->setColumnWidth(FirstInputColumn, 120);
    correlations_->setColumnWidth(SecondInputColumn, 120);
    auto* add_correlation =
        button(tr("Add corre&lation"), QStringLiteral("addCorrelationButton"), this);
    remove_correlation_ =
        button(tr("Remove correlation"), QStringLiteral("removeCorrelationButton"), this);
    auto* correlation_buttons = new QHBoxLayout;
    correlation_buttons->addWidget(add_correlation);
    correlation_buttons->addWidget(remove_correlation_);
    correlation_buttons->addStretch(1);

    auto* inputs_label = new QLabel(tr("<b>Inputs</b>"), this);
    auto* correlations_label = new QLabel(tr("<b>Correlations</b> (between normal inputs for "
                                             "Monte Carlo)"),
                                          this);
    layout->addWidget(inputs_label);
    layout->addWidget(inputs_, 3);
    layout->addLayout(input_buttons);
    layout->addWidget(correlations_label);
    layout->addWidget(correlations_, 1);
    layout->addLayout(correlation_buttons);

    connect(inputs_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() == NameColumn || item->column() == DofColumn) {
            emit edited();
        }
    });
    connect(correlations_, &QTableWidget::itemChanged, this, [this] { emit edited(); });
    connect(add_input, &QPushButton::clicked, this, [this] {
        int n = inputs_->rowCount() + 1;
        std::string name = "X" + std::to_string(n);
        while (!inputs_->findItems(qs(name), Qt::MatchExactly).isEmpty()) {
            name = "X" + std::to_string(++n);
        }
        add_inputs({name});
    });
    connect(add_missing, &QPushButton::clicked, this, &WorkbenchInputs::addMissingRequested);
    connect(remove_input_, &QPushButton::clicked, this, [this] {
        if (const int row = inputs_->currentRow(); row >= 0) {
            inputs_->removeRow(row);
            emit edited();
        }
    });
    connect(add_correlation, &QPushButton::clicked, this, [this] {
        engine::ModelCorrelation c;
        if (inputs_->rowCount() >= 2) {
            c.first = item_text(*inputs_, 0, NameColumn).toStdString();
            c.second = item_text(*inputs_, 1, NameColumn).toStdString();
        }
        append_correlation(c);
        correlations_->setCurrentCell(correlations_->rowCount() - 1, RColumn);
        emit edited();
    });
    connect(remove_correlation_, &QPushButton::clicked, this, [this] {
        if (const int row = correlations_->currentRow(); row >= 0) {
            correlations_->removeRow(row);
            emit edited();
        }
    });
}

void WorkbenchInputs::set_inputs(const std::vector<engine::ModelInputSpec>& inputs,
                                 const std::vector<engine::ModelCorrelation>& correlations) {
    {
        const QSignalBlocker block_inputs(inputs_);
        const QSignalBlocker block_correlations(correlations_);
        inputs_->setRowCount(0);
        correlations_->setRowCount(0);
        for (const engine::ModelInputSpec& input : inputs) {
            append_input(input);
        }
        for (const engine::ModelCorrelation& c : correlations) {
            append_correlation(c);
        }
    }
    emit edited();
}

void WorkbenchInputs::append_input(const engine::ModelInputSpec& input) {
    const QSignalBlocker block(inputs_);
    const int row = inputs_->rowCount();
    inputs_->insertRow(row);
    inputs_->setItem(row, NameColumn, new QTableWidgetItem(qs(input.name)));
    auto* combo = new QComboBox(inputs_);
    combo->setObjectName(QStringLiteral("distributionCombo"));
    for (DistributionKind kind : engine::all_distribution_kinds()) {
        combo->addItem(qs(engine::distribution_file_name(kind)), static_cast<int>(kind));
        combo->setItemData(combo->count() - 1, workbench::distribution_description(kind),
                           Qt::ToolTipRole);
    }
    combo->setCurrentIndex(std::max(0, combo->findData(static_cast<int>(input.distribution.kind))));
    inputs_->setCellWidget(row, DistributionColumn, combo);
    for (int i = 0; i < parameter_columns; ++i) {
        QWidget* cell = parameter_cell(inputs_);
        inputs_->setCellWidget(row, FirstParameterColumn + i, cell);
        connect(cell->findChild<QLineEdit*>(), &QLineEdit::textEdited, this, [this, cell, i] {
            update_derived(row_of(cell, FirstParameterColumn + i));
            emit edited();
        });
    }
    inputs_->setItem(
        row, DofColumn,
        new QTableWidgetItem(std::isinf(input.dof) ? QString() : exact_text(input.dof)));
    inputs_->setItem(row, ExpectationColumn, read_only_item(QString()));
    inputs_->setItem(row, UColumn, read_only_item(QString()));
    set_parameters(row, input.distribution.kind,
                   engine::distribution_parameter_values(input.distribution));
    connect(combo, &QComboBox::currentIndexChanged, this, [this, combo] { kind_changed(combo); });
}

void WorkbenchInputs::append_correlation(const engine::ModelCorrelation& c) {
    const QSignalBlocker block(correlations_);
    const int row = correlations_->rowCount();
    correlations_->insertRow(row);
    correlations_->setItem(row, FirstInputColumn, new QTableWidgetItem(qs(c.first)));
    correlations_->setItem(row, SecondInputColumn, new QTableWidgetItem(qs(c.second)));
    correlations_->setItem(row, RColumn, new QTableWidgetItem(exact_text(c.r)));
}

int WorkbenchInputs::add_inputs(const std::vector<std::string>& names) {
    int added = 0;
    for (const std::string& name : names) {
        bool present = false;
        for (int row = 0; row < inputs_->rowCount(); ++row) {
            present = present || item_text(*inputs_, row, NameColumn) == qs(name);
        }
        if (present) {
            continue;
        }
        engine::ModelInputSpec input;
        input.name = name;
        input.distribution = *engine::Distribution::normal(0.0, 1.0);
        append_input(input);
        ++added;
    }
    if (added > 0) {
        inputs_->setCurrentCell(inputs_->rowCount() - added, NameColumn);
        emit edited();
    }
    return added;
}

void WorkbenchInputs::set_parameters(int row, DistributionKind kind,
                                     const std::vector<double>& values) {
    const auto names = engine::distribution_parameters(kind);
    for (int i = 0; i < parameter_columns; ++i) {
        QWidget* cell = inputs_->cellWidget(row, FirstParameterColumn + i);
        auto* label = cell->findChild<QLabel*>();
        auto* edit = cell->findChild<QLineEdit*>();
        const auto index = static_cast<std::size_t>(i);
        const bool used = index < names.size();
        label->setText(used ? distribution_parameter_label(names[index]) : QString());
        edit->setText(used && index < values.size() ? exact_text(values[index]) : QString());
        label->setVisible(used);
        edit->setVisible(used);
        edit->setAccessibleName(label->text());
    }
    update_derived(row);
}

void WorkbenchInputs::kind_changed(QComboBox* combo) {
    const int row = row_of(combo, DistributionColumn);
    if (row < 0) {
        return;
    }
    // Keep the input's expectation and u from the parameters shown under the kind before.
    double mean = std::numeric_limits<double>::quiet_NaN();
    double u = mean;
    if (const QTableWidgetItem* e = inputs_->item(row, ExpectationColumn)) {
        mean = e->data(Qt::UserRole).isValid() ? e->data(Qt::UserRole).toDouble() : mean;
    }
    if (const QTableWidgetItem* s = inputs_->item(row, UColumn)) {
        u = s->data(Qt::UserRole).isValid() ? s->data(Qt::UserRole).toDouble() : u;
    }
    const DistributionKind k = kind(row);
    set_parameters(row, k,
                   std::isfinite(mean) && std::isfinite(u) ? parameters_like(k, mean, u)
                                                           : default_parameters(k));
    emit edited();
}

void WorkbenchInputs::update_derived(int row) {
    if (row < 0) {
        return;
    }
    const DistributionKind k = kind(row);
    std::vector<double> values;
    QString problem;
    for (std::size_t i = 0; i < engine::distribution_parameters(k).size(); ++i) {
        const auto v = parse_number(parameter_edit(row, static_cast<int>(i))->text());
        if (!v) {
            problem = tr("Type a number for each parameter.");
            break;
        }
        values.push_back(*v);
    }
    QTableWidgetItem* e = inputs_->item(row, ExpectationColumn);
    QTableWidgetItem* s = inputs_->item(row, UColumn);
    const QSignalBlocker block(inputs_);
    if (problem.isEmpty()) {
        auto d = engine::make_distribution(k, values);
        if (d) {
            const double mean = d->mean();
            const double u = d->standard_uncertainty();
            e->setText(QString::number(mean, 'g', 6));
            e->setData(Qt::UserRole, mean);
            s->setText(std::isinf(u) ? QStringLiteral("∞") : QString::number(u, 'g', 4));
            s->setData(Qt::UserRole, u);
            e->setToolTip(exact_text(mean));
            s->setToolTip(exact_text(u));
            return;
        }
        problem = qs(d.error().message);
    }
    for (QTableWidgetItem* item : {e, s}) {
        item->setText(QStringLiteral("—"));
        item->setData(Qt::UserRole, QVariant());
        item->setToolTip(problem);
    }
}

WorkbenchInputs::Read WorkbenchInputs::read() const {
    Read r;
    for (int row = 0; row < inputs_->rowCount(); ++row) {
        engine::ModelInputSpec input;
        input.name = item_text(*inputs_, row, NameColumn).toStdString();
        const std::string field =
            "inputs." + (input.name.empty() ? "row " + std::to_string(row + 1) : input.name);
        const DistributionKind k = kind(row);
        const auto names = engine::distribution_parameters(k);
        std::vector<double> values;
        bool numbers = true;
        for (std::size_t i = 0; i < names.size(); ++i) {
            const auto v = parse_number(parameter_edit(row, static_cast<int>(i))->text());
            if (!v) {
                r.problems.push_back(
                    {field + "." + std::string(names[i]), -1, 0, 0,
                     tr("'%1' is not a number: type the %2 as a number (e.g. 0.5 or 1e-3)")
                         .arg(parameter_edit(row, static_cast<int>(i))->text(),
                              workbench::distribution_parameter_label(names[i]))
                         .toStdString()});
                numbers = false;
                continue;
            }
            values.push_back(*v);
        }
        input.distribution = engine::Distribution::constant(0.0);
        if (numbers) {
            auto d = engine::make_distribution(k, values);
            if (d) {
                input.distribution = *d;
            } else {
                r.problems.push_back({field, -1, 0, 0, d.error().message});
            }
        }
        const QString dof = item_text(*inputs_, row, DofColumn);
        if (!dof.isEmpty()) {
            if (const auto v = parse_number(dof)) {
                input.dof = *v;
            } else {
                r.problems.push_back({field + ".dof", -1, 0, 0,
                                      tr("'%1' is not a number: type the degrees of "
                                         "freedom, or leave the cell empty for ∞")
                                          .arg(dof)
                                          .toStdString()});
            }
        }
        r.inputs.push_back(std::move(input));
    }
    for (int row = 0; row < correlations_->rowCount(); ++row) {
        engine::ModelCorrelation c;
        c.first = item_text(*correlations_, row, FirstInputColumn).toStdString();
        c.second = item_text(*correlations_, row, SecondInputColumn).toStdString();
        const QString r_text = item_text(*correlations_, row, RColumn);
        if (const auto v = parse_number(r_text)) {
            c.r = *v;
        } else {
            r.problems.push_back(
                {"correlations[" + std::to_string(row) + "]", -1, 0, 0,
                 tr("'%1' is not a number: type r between −1 and 1").arg(r_text).toStdString()});
        }
        r.correlations.push_back(std::move(c));
    }
    return r;
}

bool WorkbenchInputs::focus_field(const std::string& field) {
    const QString f = qs(field);
    if (f.startsWith(QLatin1String("correlations["))) {
        const int row = f.mid(13, f.indexOf(QLatin1Char(']')) - 13).toInt();
        if (row < 0 || row >= correlations_->rowCount()) {
            return false;
        }
        correlations_->setCurrentCell(row, RColumn);
        correlations_->setFocus();
        return true;
    }
    if (!f.startsWith(QLatin1String("inputs."))) {
        return false;
    }
    const QStringList parts = f.mid(7).split(QLatin1Char('.'));
    for (int row = 0; row < inputs_->rowCount(); ++row) {
        const bool by_name = item_text(*inputs_, row, NameColumn) == parts.value(0);
        const bool by_row = parts.value(0) == QStringLiteral("row %1").arg(row + 1);
        if (!by_name && !by_row) {
            continue;
        }
        const QString what = parts.value(1);
        if (what == QLatin1String("dof")) {
            inputs_->setCurrentCell(row, DofColumn);
            inputs_->setFocus();
            return true;
        }
        const auto names = engine::distribution_parameters(kind(row));
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (qs(names[i]) == what) {
                inputs_->setCurrentCell(row, FirstParameterColumn + static_cast<int>(i));
                parameter_edit(row, static_cast<int>(i))->setFocus();
                return true;
            }
        }
        inputs_->setCurrentCell(
            row, what.isEmpty() || what == QLatin1String("name") ? NameColumn : DistributionColumn);
        inputs_->setFocus();
        return true;
    }
    return false;
}

QComboBox* WorkbenchInputs::distribution_combo(int row) const {
    return qobject_cast<QComboBox*>(inputs_->cellWidget(row, DistributionColumn));
}

QLineEdit* WorkbenchInputs::parameter_edit(int row, int index) const {
    QWidget* cell = inputs_->cellWidget(row, FirstParameterColumn + index);
    return cell ? cell->findChild<QLineEdit*>() : nullptr;
}

QString WorkbenchInputs::parameter_label(int row, int index) const {
    QWidget* cell = inputs_->cellWidget(row, FirstParameterColumn + index);
    auto* label = cell ? cell->findChild<QLabel*>() : nullptr;
    return label && label->isVisibleTo(cell) ? label->text() : QString();
}

int WorkbenchInputs::row_of(const QWidget* cell_widget, int column) const {
    for (int row = 0; row < inputs_->rowCount(); ++row) {
        if (inputs_->cellWidget(row, column) == cell_widget) {
            return row;
        }
    }
    return -1;
}

DistributionKind WorkbenchInputs::kind(int row) const {
    const QComboBox* combo = distribution_combo(row);
    return combo ? static_cast<DistributionKind>(combo->currentData().toInt())
                 : DistributionKind::constant;
}

} // namespace triaxcal::ui
