// The wizard's plan (plan_editor.hpp).
#include "plan_editor.hpp"

#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/plan_templates.hpp>

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace triaxcal::ui {

namespace {

constexpr int builtin_presets = 2;

QString position_label(const session::PlannedPosition& p) {
    return PlanEditor::tr("%1 (α = %2°), ω = %3°")
        .arg(QString::fromStdString(p.plane_id))
        .arg(p.tilt_deg)
        .arg(p.rotation_deg);
}

bool same(const session::PlannedPosition& a, const session::PlannedPosition& b) {
    return a.plane_id == b.plane_id && a.rotation_deg == b.rotation_deg && a.axes == b.axes;
}

} // namespace

PlanEditor::PlanEditor(AppContext& context, QWidget* parent) : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("planEditor"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* top = new QHBoxLayout;
    preset_ = new QComboBox(this);
    preset_->setObjectName(QStringLiteral("planCombo"));
    customise_ = new QToolButton(this);
    customise_->setObjectName(QStringLiteral("customisePlanButton"));
    customise_->setText(tr("Positions and &frequencies…"));
    customise_->setCheckable(true);
    top->addWidget(preset_, 1);
    top->addWidget(customise_);
    layout->addLayout(top);

    lists_ = new QWidget(this);
    auto* lists_layout = new QVBoxLayout(lists_);
    lists_layout->setContentsMargins(0, 0, 0, 0);
    auto* columns = new QHBoxLayout;
    positions_ = new QListWidget(lists_);
    positions_->setObjectName(QStringLiteral("planPositionsList"));
    frequencies_ = new QListWidget(lists_);
    frequencies_->setObjectName(QStringLiteral("planFrequenciesList"));
    auto* position_column = new QVBoxLayout;
    auto* positions_label = new QLabel(tr("P&ositions:"), lists_);
    positions_label->setBuddy(positions_);
    position_column->addWidget(positions_label);
    position_column->addWidget(positions_);
    auto* frequency_column = new QVBoxLayout;
    auto* frequencies_label = new QLabel(tr("Fre&quencies (Hz):"), lists_);
    frequencies_label->setBuddy(frequencies_);
    frequency_column->addWidget(frequencies_label);
    frequency_column->addWidget(frequencies_);
    columns->addLayout(position_column, 2);
    columns->addLayout(frequency_column, 1);
    lists_layout->addLayout(columns);
    auto* save_row = new QHBoxLayout;
    template_name_ = new QLineEdit(lists_);
    template_name_->setObjectName(QStringLiteral("templateNameEdit"));
    template_name_->setPlaceholderText(tr("Name of the template"));
    save_ = new QPushButton(tr("Sa&ve as template"), lists_);
    save_->setObjectName(QStringLiteral("saveTemplateButton"));
    delete_ = new QPushButton(tr("Delete this te&mplate"), lists_);
    delete_->setObjectName(QStringLiteral("deleteTemplateButton"));
    save_row->addWidget(template_name_, 1);
    save_row->addWidget(save_);
    save_row->addWidget(delete_);
    lists_layout->addLayout(save_row);
    lists_->setVisible(false);
    layout->addWidget(lists_);

    verdict_ = new QLabel(this);
    verdict_->setObjectName(QStringLiteral("planVerdict"));
    verdict_->setWordWrap(true);
    layout->addWidget(verdict_);

    // Every position the bench's planes allow: the table and the bracket at ω = 0° and 90°,
    // the inclined planes at every 45°.
    for (double tilt : {0.0, 15.0, 35.0, 55.0, 75.0, 90.0}) {
        const std::string id =
            tilt == 0.0 ? std::string("P00") : "P" + std::to_string(static_cast<int>(tilt));
        const bool inclined = tilt > 0.0 && tilt < 90.0;
        for (double w : inclined ? std::vector<double>{0, 45, 90, 135, 180, 225, 270, 315}
                                 : std::vector<double>{0, 90}) {
            add_position({id, tilt, w, "x,y,z"});
        }
    }
    for (double f : session::third_octave_frequencies(5.0, 3150.0)) {
        add_frequency(f);
    }

    connect(preset_, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (index >= 0 && index < static_cast<int>(presets_.size())) {
            show_plan(presets_[static_cast<std::size_t>(index)]);
            template_name_->setText(index >= builtin_presets ? preset_->currentText() : QString());
            delete_->setEnabled(index >= builtin_presets);
        }
    });
    connect(customise_, &QToolButton::toggled, lists_, &QWidget::setVisible);
    connect(positions_, &QListWidget::itemChanged, this, &PlanEditor::changed);
    connect(frequencies_, &QListWidget::itemChanged, this, &PlanEditor::changed);
    connect(save_, &QPushButton::clicked, this, [this] {
        auto saved = save_template(template_name_->text().trimmed());
        if (!saved) {
            verdict_->setText(tr("Not saved: %1").arg(QString::fromStdString(saved.error().message)));
        }
    });
    connect(delete_, &QPushButton::clicked, this, [this] {
        const int index = preset_->currentIndex();
        if (index < builtin_presets) {
            return;
        }
        auto gone = session::delete_plan_template(
            context_.db(), context_.actor("plan template deleted in the calibration wizard"),
            preset_->currentText().toStdString());
        if (!gone) {
            verdict_->setText(
                tr("Not deleted: %1").arg(QString::fromStdString(gone.error().message)));
            return;
        }
        refresh();
        choose(0);
    });
    refresh();
    choose(context_.fast_sweep() ? 1 : 0);
}

int PlanEditor::add_position(const session::PlannedPosition& position) {
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
        if (same(candidates_[i], position)) {
            return static_cast<int>(i);
        }
    }
    // Kept by plane (tilt) and rotation: the mounting order goes plane by plane, turning the
    // sensor on each, as the default plan does.
    const auto at = std::find_if(candidates_.begin(), candidates_.end(),
                                 [&](const session::PlannedPosition& c) {
                                     return c.tilt_deg > position.tilt_deg ||
                                            (c.tilt_deg == position.tilt_deg &&
                                             c.rotation_deg > position.rotation_deg);
                                 });
    const int row = static_cast<int>(at - candidates_.begin());
    candidates_.insert(at, position);
    auto* item = new QListWidgetItem(position_label(position));
    item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    item->setCheckState(Qt::Unchecked);
    positions_->insertItem(row, item);
    return row;
}

int PlanEditor::add_frequency(double f) {
    for (int i = 0; i < frequencies_->count(); ++i) {
        if (frequencies_->item(i)->data(Qt::UserRole).toDouble() == f) {
            return i;
        }
    }
    // Kept in increasing order: a template's frequency between two third-octaves goes between.
    int row = 0;
    while (row < frequencies_->count() && frequencies_->item(row)->data(Qt::UserRole).toDouble() < f) {
        ++row;
    }
    auto* item = new QListWidgetItem(QString::number(f));
    item->setData(Qt::UserRole, f);
    item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    item->setCheckState(Qt::Unchecked);
    frequencies_->insertItem(row, item);
    return row;
}

void PlanEditor::refresh() {
    const QString current = preset_->currentText();
    const QSignalBlocker block(preset_);
    preset_->clear();
    presets_.clear();
    presets_.push_back(session::default_calibration_plan());
    preset_->addItem(tr("Full sweep: six planes, ω = 0° and 45°, 29 frequencies 5 Hz to 3150 Hz"));
    session::DemoOptions fast;
    fast.fast = true;
    presets_.push_back(session::demo_plan(fast));
    preset_->addItem(tr("Short sweep: six planes, ω = 0° and 45°, 10, 80, 630 and 2500 Hz"));
    auto templates = session::list_plan_templates(context_.db());
    if (!templates) {
        verdict_->setText(tr("The saved templates cannot be read: %1")
                              .arg(QString::fromStdString(templates.error().message)));
        return;
    }
    for (const auto& t : *templates) {
        presets_.push_back(t.plan);
        preset_->addItem(QString::fromStdString(t.name));
    }
    const int again = preset_->findText(current);
    if (again >= 0) {
        preset_->setCurrentIndex(again);
    }
}

void PlanEditor::choose(int index) {
    if (index < 0 || index >= preset_->count()) {
        return;
    }
    if (preset_->currentIndex() == index) {
        // currentIndexChanged does not fire: show it anyway (e.g. after refresh).
        show_plan(presets_[static_cast<std::size_t>(index)]);
        delete_->setEnabled(index >= builtin_presets);
        return;
    }
    preset_->setCurrentIndex(index);
}

void PlanEditor::show_plan(const session::CalibrationPlan& plan) {
    updating_ = true;
    rules_ = plan.rules;
    for (int i = 0; i < positions_->count(); ++i) {
        positions_->item(i)->setCheckState(Qt::Unchecked);
    }
    for (int i = 0; i < frequencies_->count(); ++i) {
        frequencies_->item(i)->setCheckState(Qt::Unchecked);
    }
    for (const auto& p : plan.positions) {
        positions_->item(add_position(p))->setCheckState(Qt::Checked);
    }
    for (double f : plan.frequencies_hz) {
        frequencies_->item(add_frequency(f))->setCheckState(Qt::Checked);
    }
    updating_ = false;
    changed();
}

session::CalibrationPlan PlanEditor::plan() const {
    session::CalibrationPlan plan;
    plan.rules = rules_;
    // Positions in the list's order (the mounting order); frequencies upwards (the sweep).
    for (int i = 0; i < positions_->count(); ++i) {
        if (positions_->item(i)->checkState() == Qt::Checked) {
            plan.positions.push_back(candidates_[static_cast<std::size_t>(i)]);
        }
    }
    for (int i = 0; i < frequencies_->count(); ++i) {
        if (frequencies_->item(i)->checkState() == Qt::Checked) {
            plan.frequencies_hz.push_back(frequencies_->item(i)->data(Qt::UserRole).toDouble());
        }
    }
    return plan;
}

void PlanEditor::changed() {
    if (updating_) {
        return;
    }
    const session::CalibrationPlan p = plan();
    auto ok = session::check_plan(p);
    valid_ = ok.ok();
    save_->setEnabled(valid_);
    if (valid_) {
        verdict_->setText(tr("%1 points: %2 positions × %3 frequencies.")
                              .arg(p.point_count())
                              .arg(p.positions.size())
                              .arg(p.frequencies_hz.size()));
    } else {
        verdict_->setText(tr("This plan cannot be measured: %1")
                              .arg(QString::fromStdString(ok.error().message)));
    }
    emit planChanged();
}

Result<bool> PlanEditor::save_template(const QString& name) {
    auto saved = session::save_plan_template(
        context_.db(), context_.actor("plan template saved in the calibration wizard"),
        {name.toStdString(), plan()});
    if (!saved) {
        return saved.error();
    }
    refresh();
    choose(preset_->findText(name));
    verdict_->setText(tr("Saved as the template “%1”.").arg(name));
    return true;
}

} // namespace triaxcal::ui
