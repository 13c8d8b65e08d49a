// The calibration budget defaults tab (workbench_budget.hpp).
#include "workbench_budget.hpp"

#include "sign_in_page.hpp"

#include <triaxcal/session/budget_defaults.hpp>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace triaxcal::ui {

namespace {

struct FieldSpec {
    const char* object_name;
    double engine::BudgetDefaults::*member;
    const char* label;
    const char* unit; ///< the spin box's suffix
    const char* what;
    double scale;
    int decimals;
    double low;
    double high;
};

// The texts are translated where they are shown (QT_TRANSLATE_NOOP marks them for lupdate).
const FieldSpec specs[] = {
    {"budgetReferenceSensitivity", &engine::BudgetDefaults::reference_sensitivity,
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab", "Reference sensitivity S_ref"), "",
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab",
                       "The reference sensor's sensitivity from its certificate (normal); the "
                       "model uses ratios, so any unit."),
     1.0, 6, 0.0, 1e9},
    {"budgetReferenceU", &engine::BudgetDefaults::reference_U_rel_percent,
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab", "Reference expanded uncertainty"), " %",
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab",
                       "U of S_ref relative to it, as its certificate states."),
     1.0, 3, 0.0, 100.0},
    {"budgetReferenceK", &engine::BudgetDefaults::reference_k,
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab", "Reference coverage factor k"), "",
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab",
                       "The coverage factor of that U: u(S_ref) = U/k."),
     1.0, 2, 0.0, 10.0},
    {"budgetDaqGain", &engine::BudgetDefaults::daq_gain_halfwidth_rel,
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab", "DAQ gain half-width"), " %",
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab",
                       "The DAQ's voltage ratio between its channels, rectangular ± this."),
     100.0, 4, 0.0, 100.0},
    {"budgetTilt", &engine::BudgetDefaults::tilt_halfwidth_deg,
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab", "Tilt α half-width"), " °",
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab",
                       "Each inclined plane's tilt, rectangular ± this."),
     1.0, 3, 0.0, 90.0},
    {"budgetRotation", &engine::BudgetDefaults::rotation_halfwidth_deg,
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab", "Rotation ω half-width"), " °",
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab",
                       "The sensor's rotation on the plane, rectangular ± this."),
     1.0, 3, 0.0, 180.0},
    {"budgetSpuriousAmplitude", &engine::BudgetDefaults::spurious_amplitude_halfwidth_ms2,
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab", "Spurious amplitude half-width"),
     " m/s²",
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab",
                       "Spurious amplitudes X, Y, Z when the plane's characterisation states no "
                       "uncertainty, rectangular ± this (the paper: 0.0025 m/s²)."),
     1.0, 5, 0.0, 100.0},
    {"budgetSpuriousPhaseU", &engine::BudgetDefaults::spurious_phase_u_deg,
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab", "Spurious phase uncertainty"), " °",
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab",
                       "Standard uncertainty of the spurious phases φx′, φy′, φz′ when the "
                       "characterisation states none (normal; the paper: 2°)."),
     1.0, 3, 0.0, 180.0},
    {"budgetSpuriousPhaseDof", &engine::BudgetDefaults::spurious_phase_dof,
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab", "Spurious phase degrees of freedom"), "",
     QT_TRANSLATE_NOOP("triaxcal::ui::WorkbenchBudgetTab",
                       "Degrees of freedom of that uncertainty (five repeats: 4)."),
     1.0, 1, 0.0, 1e6},
};

} // namespace

WorkbenchBudgetTab::WorkbenchBudgetTab(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("budgetDefaultsTab"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(
        tr("<p>The uncertainty budget every new calibration starts from (METHOD.md §6). A "
           "calibration keeps the defaults in force when it is set up: a change here applies to "
           "calibrations set up from now on, never to one already measured.</p>"),
        this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    read_only_ = new QLabel(tr("Only a metrologist changes the calibration budget defaults: "
                               "they are shown read-only."),
                            this);
    read_only_->setObjectName(QStringLiteral("budgetReadOnly"));
    read_only_->setWordWrap(true);
    layout->addWidget(read_only_);

    auto* box = new QGroupBox(tr("Budget defaults"), this);
    auto* grid = new QGridLayout(box);
    grid->setColumnStretch(2, 1);
    int row = 0;
    for (const FieldSpec& spec : specs) {
        auto* spin = new QDoubleSpinBox(box);
        spin->setObjectName(QString::fromLatin1(spec.object_name));
        spin->setDecimals(spec.decimals);
        spin->setRange(spec.low, spec.high);
        spin->setSuffix(QString::fromUtf8(spec.unit));
        spin->setMinimumWidth(130);
        auto* label = new QLabel(tr(spec.label) + QLatin1Char(':'), box);
        label->setBuddy(spin);
        auto* what = new QLabel(tr(spec.what), box);
        what->setWordWrap(true);
        grid->addWidget(label, row, 0);
        grid->addWidget(spin, row, 1);
        grid->addWidget(what, row, 2);
        fields_.push_back({spec.member, spec.scale, spin, 0.0});
        ++row;
    }
    thd_model_ = new QComboBox(box);
    thd_model_->setObjectName(QStringLiteral("budgetThdModel"));
    thd_model_->addItem(tr("THD²/2: fundamental against total RMS"),
                        static_cast<int>(engine::ThdModel::rms_difference));
    thd_model_->addItem(tr("THD: a bound that covers nonlinearity"),
                        static_cast<int>(engine::ThdModel::fundamental_bound));
    auto* thd_label = new QLabel(tr("Harmonic distortion:"), box);
    thd_label->setBuddy(thd_model_);
    auto* thd_what = new QLabel(
        tr("How THD enters the budget, as a relative rectangular half-width on the outputs over "
           "a_ref: THD²/2 (the sine fits return the fundamentals), or THD itself (conservative)."),
        box);
    thd_what->setWordWrap(true);
    grid->addWidget(thd_label, row, 0);
    grid->addWidget(thd_model_, row, 1);
    grid->addWidget(thd_what, row, 2);
    layout->addWidget(box);

    reason_ = new QLineEdit(this);
    reason_->setObjectName(QStringLiteral("budgetReason"));
    reason_->setPlaceholderText(tr("Required: why the budget changes"));
    save_ = new QPushButton(tr("Save the &defaults"), this);
    save_->setObjectName(QStringLiteral("saveBudgetButton"));
    auto* save_row = new QHBoxLayout;
    auto* reason_label = new QLabel(tr("&Reason for the change:"), this);
    reason_label->setBuddy(reason_);
    save_row->addWidget(reason_label);
    save_row->addWidget(reason_, 1);
    save_row->addWidget(save_);
    layout->addLayout(save_row);
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("budgetMessage"));
    message_->setWordWrap(true);
    layout->addWidget(message_);
    error_ = make_error_label(this, QStringLiteral("budgetError"));
    layout->addWidget(error_);
    layout->addStretch(1);

    connect(save_, &QPushButton::clicked, this, [this] { save(); });
    connect(reason_, &QLineEdit::returnPressed, this, [this] { save(); });
    connect(&context_, &AppContext::userChanged, this, &WorkbenchBudgetTab::refresh);
    refresh();
}

void WorkbenchBudgetTab::refresh() {
    auto defaults = session::budget_defaults(context_.db());
    if (!defaults) {
        show_error(error_,
                   tr("The budget defaults cannot be read: %1").arg(sentence(defaults.error())));
        stored_ = engine::BudgetDefaults{};
    } else {
        stored_ = *defaults;
    }
    for (Field& f : fields_) {
        f.spin->setValue(stored_.*f.member * f.scale);
        f.shown = f.spin->value(); // as rounded to the spin box's decimals
    }
    thd_model_->setCurrentIndex(
        std::max(0, thd_model_->findData(static_cast<int>(stored_.thd_model))));
    update_editable();
}

void WorkbenchBudgetTab::update_editable() {
    const auto& user = context_.user();
    const bool may = user && session::may_change_budget_defaults(*user);
    for (Field& f : fields_) {
        f.spin->setReadOnly(!may);
        f.spin->setButtonSymbols(may ? QAbstractSpinBox::UpDownArrows
                                     : QAbstractSpinBox::NoButtons);
    }
    thd_model_->setEnabled(may);
    reason_->setEnabled(may);
    save_->setEnabled(may);
    read_only_->setVisible(!may);
}

engine::BudgetDefaults WorkbenchBudgetTab::shown_defaults() const {
    engine::BudgetDefaults d = stored_;
    for (const Field& f : fields_) {
        // An untouched field keeps its stored value exactly, not as the spin box rounds it.
        if (f.spin->value() != f.shown) {
            d.*f.member = f.spin->value() / f.scale;
        }
    }
    d.thd_model = static_cast<engine::ThdModel>(thd_model_->currentData().toInt());
    return d;
}

Result<bool> WorkbenchBudgetTab::save() {
    message_->clear();
    show_error(error_, {});
    const auto& user = context_.user();
    if (!user) {
        const QString text = tr("Not saved: sign in as a metrologist to change the defaults.");
        show_error(error_, text);
        return make_error(text.toStdString());
    }
    auto saved = session::change_budget_defaults(context_.db(), *user, shown_defaults(),
                                                 reason_->text().trimmed().toStdString());
    if (!saved) {
        show_error(error_, tr("Not saved: %1").arg(sentence(saved.error())));
        return saved.error();
    }
    reason_->clear();
    refresh();
    message_->setText(tr("Saved. The new defaults apply to calibrations set up from now on; "
                         "calibrations already set up keep the budget they were set up with."));
    emit context_.databaseChanged();
    return true;
}

} // namespace triaxcal::ui
