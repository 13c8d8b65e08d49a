// The workbench's "Calibration budget" tab (workbench_page.hpp): the laboratory's defaults of
// METHOD.md §6 that every new calibration copies when it is set up (session/budget_defaults.hpp),
// each field with its unit and what it is. A metrologist changes them with a reason (audited);
// anyone else sees them read-only with a note saying who changes them. A change applies to the
// calibrations set up from then on, never to one already measured.
#pragma once

#include <triaxcal/engine/calibration.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

#include <functional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace triaxcal::ui {

class WorkbenchBudgetTab : public QWidget {
    Q_OBJECT

public:
    explicit WorkbenchBudgetTab(AppContext& context, QWidget* parent = nullptr);

    /// Reads the defaults in force again and shows whether the signed-in user may change them.
    void refresh();
    /// The defaults as shown (unchanged fields keep their stored value exactly).
    engine::BudgetDefaults shown_defaults() const;
    /// Saves what is shown with the reason typed (the Save button's action).
    Result<bool> save();

private:
    /// One number of engine::BudgetDefaults: its spin box shows the value times `scale`.
    struct Field {
        double engine::BudgetDefaults::*member = nullptr;
        double scale = 1.0;
        QDoubleSpinBox* spin = nullptr;
        double shown = 0.0; ///< what the spin box was set to, to tell an edited field
    };
    void update_editable();

    AppContext& context_;
    engine::BudgetDefaults stored_;
    std::vector<Field> fields_;
    QComboBox* thd_model_ = nullptr;
    QLineEdit* reason_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* read_only_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* error_ = nullptr;
};

} // namespace triaxcal::ui
