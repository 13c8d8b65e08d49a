// The uncertainty workbench (issue 7): side budgets (a new plane, a what-if) built in the
// application on the same engine as the calibrations (engine/uncertainty_model.hpp). Its tabs:
// the model editor (workbench_editor.hpp: outputs as expressions, inputs with their
// distributions, correlations, settings), the results (workbench_results.hpp), and the
// laboratory's calibration budget defaults (workbench_budget.hpp). Run evaluates the model with
// the GUM framework and Monte Carlo on a worker thread, with progress and Cancel, while the
// screen stays usable, and shows the results when done. Models are saved and opened as
// `*.model.json` (FORMATS.md §7), and a run is exported as a PDF report (workbench_pdf.hpp).
//
// It starts with the example of FORMATS.md §7 loaded, so the screen shows what a model is.
#pragma once

#include "workbench_results.hpp"

#include <triaxcal/ui/app_context.hpp>

#include <QElapsedTimer>
#include <QPointer>
#include <QThread>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTimer;

namespace triaxcal::ui {

class WorkbenchBudgetTab;
class WorkbenchEditor;

class WorkbenchPage : public QWidget {
    Q_OBJECT

public:
    enum Tab { ModelTab, ResultsTab, BudgetTab };

    explicit WorkbenchPage(AppContext& context, QWidget* parent = nullptr);
    ~WorkbenchPage() override;

    /// Reads what the database holds again (the budget defaults, who may change them).
    void refresh();
    void show_tab(Tab tab);

    /// Evaluates the model shown (the Run button); refused, saying why, when it has problems.
    void run();
    /// Asks the running evaluation to stop (the Cancel button).
    void cancel();
    bool running() const { return !worker_.isNull(); }

    /// The model as a `triaxcal-model/1` file; refused while it has problems (a file with them
    /// could not be opened again).
    Result<bool> save_model(const QString& path);
    /// Shows the model of a file; a bad file's problems are shown with its name.
    Result<bool> open_model(const QString& path);
    /// Writes the last run's report as a PDF (on a worker thread; exporting() until done).
    void export_pdf(const QString& path);
    bool exporting() const { return !exporter_.isNull(); }

    /// The model shown, when it can be kept (MainWindow keeps it across a language switch).
    std::optional<engine::UncertaintyModel> model_to_keep();
    void show_model(const engine::UncertaintyModel& model);

    WorkbenchEditor& editor() const { return *editor_; }
    WorkbenchResults& results() const { return *results_; }
    WorkbenchBudgetTab& budget() const { return *budget_; }

signals:
    /// An evaluation ended: done, cancelled or refused (the status says which).
    void runFinished();
    /// A PDF export ended (the status says how).
    void exportFinished();

private:
    struct RunState {
        std::atomic<bool> cancel{false};
        std::atomic<std::size_t> trials_done{0};
    };
    void run_finished(const engine::UncertaintyModel& model, Result<engine::ModelResult> result);
    void update_progress();
    void update_controls();
    void model_checked();
    void show_status(const QString& status, const QString& error = {});
    void ask_open();
    void ask_save();
    void ask_export();

    AppContext& context_;
    QTabWidget* tabs_ = nullptr;
    QWidget* run_bar_ = nullptr;
    WorkbenchEditor* editor_ = nullptr;
    WorkbenchResults* results_ = nullptr;
    WorkbenchBudgetTab* budget_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QPushButton* export_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* error_ = nullptr;
    QTimer* progress_timer_ = nullptr;
    QElapsedTimer elapsed_;
    std::shared_ptr<RunState> state_; ///< of the running evaluation
    std::size_t total_trials_ = 0;    ///< what the progress bar counts to
    bool adaptive_ = false;
    std::shared_ptr<const WorkbenchRun> last_run_;
    QPointer<QThread> worker_;
    QPointer<QThread> exporter_;
};

} // namespace triaxcal::ui
