// The uncertainty workbench's model editor (workbench_page.hpp): the title, the outputs as
// `NAME = expression` lines (muParser syntax), the inputs and correlations
// (workbench_inputs.hpp) and the settings (coverage probability, Monte Carlo trials or adaptive
// with its significant digits, seed, the GUM framework's higher-order terms).
//
// The model is checked 300 ms after the last edit (engine::check_model only parses, so the GUI
// thread is fine): every problem is listed with its field and message, and an expression's is
// underlined in red at its position in the editor; clicking a problem goes there.
#pragma once

#include <triaxcal/engine/uncertainty_model.hpp>

#include <QWidget>

#include <string>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QPlainTextEdit;
class QSpinBox;
class QTimer;

namespace triaxcal::ui {

class WorkbenchInputs;

class WorkbenchEditor : public QWidget {
    Q_OBJECT

public:
    explicit WorkbenchEditor(QWidget* parent = nullptr);

    /// Shows `model` (and checks it at once).
    void set_model(const engine::UncertaintyModel& model);
    /// The model as the editor holds it at the last check; it can run when problems() is empty.
    const engine::UncertaintyModel& model() const { return model_; }
    const std::vector<engine::ModelProblem>& problems() const { return problems_; }
    bool runnable() const { return problems_.empty(); }
    /// Checks now instead of after the pause (what the timer does).
    void check_now();
    /// Whether an edit waits for its check.
    bool check_pending() const;

    /// Goes to where a listed problem is: the character in the editor, or the table cell.
    void go_to_problem(int index);
    /// Adds the names the expressions use that are not inputs (the button's action); how many.
    int add_missing_inputs();

    QPlainTextEdit& outputs_editor() const { return *outputs_; }
    QListWidget& problem_list() const { return *problem_list_; }
    WorkbenchInputs& inputs() const { return *inputs_; }

signals:
    /// A check ended: model() and problems() are new.
    void checked();

private:
    /// One output line as typed: where its expression starts in the editor.
    struct OutputLine {
        std::string name;
        int block = 0;            ///< line in the editor, 0-based
        int expression_start = 0; ///< column of the expression's first character
        QString expression;
    };
    void edited();
    /// The editor position (document character) of a problem, with the characters to mark;
    /// false when it is not an expression's.
    bool locate(const engine::ModelProblem& problem, int& position, int& length) const;
    void show_problems();

    engine::UncertaintyModel model_;
    std::vector<engine::ModelProblem> problems_;
    std::vector<OutputLine> lines_;
    QLineEdit* title_ = nullptr;
    QPlainTextEdit* outputs_ = nullptr;
    QListWidget* problem_list_ = nullptr;
    WorkbenchInputs* inputs_ = nullptr;
    QDoubleSpinBox* coverage_ = nullptr;
    QSpinBox* trials_ = nullptr;
    QCheckBox* adaptive_ = nullptr;
    QSpinBox* digits_ = nullptr;
    QSpinBox* max_trials_ = nullptr;
    QLineEdit* seed_ = nullptr;
    QCheckBox* higher_order_ = nullptr;
    QTimer* check_timer_ = nullptr;
};

} // namespace triaxcal::ui
