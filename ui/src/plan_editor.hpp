// The plan of a calibration in the wizard: a choice of the built-in full and short sweeps and
// the laboratory's saved templates, and, to make a plan of one's own, the positions (plane and
// rotation ω) and the 1/3-octave frequencies as check lists. Every change is checked at once
// (session::check_plan: can the positions determine the matrix?) and the verdict is shown; a
// plan can be saved as a named template (audited in the store) and a template deleted.
#pragma once

#include <triaxcal/session/plan.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QToolButton;

namespace triaxcal::ui {

class PlanEditor : public QWidget {
    Q_OBJECT

public:
    explicit PlanEditor(AppContext& context, QWidget* parent = nullptr);

    /// Reads the saved templates again (keeps the current choice when it still exists).
    void refresh();
    /// The plan as chosen and checked; valid() says whether check_plan accepts it.
    session::CalibrationPlan plan() const;
    bool valid() const { return valid_; }
    /// Chooses a preset: 0 the full sweep, 1 the short sweep, 2… the templates by name.
    void choose(int index);
    /// Saves the current plan as template `name` (also what the Save button does).
    Result<bool> save_template(const QString& name);

signals:
    void planChanged();

private:
    void show_plan(const session::CalibrationPlan& plan);
    void changed();
    int add_position(const session::PlannedPosition& position);
    int add_frequency(double frequency_hz);

    AppContext& context_;
    QComboBox* preset_ = nullptr;
    QToolButton* customise_ = nullptr;
    QWidget* lists_ = nullptr;
    QListWidget* positions_ = nullptr;
    QListWidget* frequencies_ = nullptr;
    QLineEdit* template_name_ = nullptr;
    QPushButton* save_ = nullptr;
    QPushButton* delete_ = nullptr;
    QLabel* verdict_ = nullptr;
    std::vector<session::PlannedPosition> candidates_; ///< one per positions_ row
    std::vector<session::CalibrationPlan> presets_;    ///< one per preset_ item
    session::MeasurementRules rules_;
    bool valid_ = false;
    bool updating_ = false; ///< while show_plan sets the checks
};

} // namespace triaxcal::ui
