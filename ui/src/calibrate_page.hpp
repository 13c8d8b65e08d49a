// Calibrate: the guided calibration. Step 1 chooses the device under test and its customer,
// the reference sensor (refused when past its due date), the plan and records the
// environmental conditions; step 2 runs the session on the calibration runner's thread: each
// mounting as an illustration with the instruction and a "Done" button, then the sweep with
// live plots, a progress bar with the time remaining, pause, resume and abort, and the log of
// rejected points with their reasons (each re-measured automatically up to the session's
// limit); step 3 says how it ended and opens the results.
//
// On the simulated rig (the default) the laboratory's simulated device, reference and planes
// are entered when the first calibration starts, and the planes are characterised first.
#pragma once

#include "calibration_runner.hpp"

#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QStackedWidget;

namespace triaxcal::ui {

class LivePlots;
class MountingView;
class PlanEditor;

class CalibratePage : public QWidget {
    Q_OBJECT

public:
    CalibratePage(AppContext& context, QWidget* parent = nullptr);

    /// Fills the choices from the database (call when the page is shown).
    void refresh();
    /// Continues an interrupted session from its last committed point.
    void resume(std::int64_t session_id);
    bool running() const;
    CalibrationRunner& runner() { return *runner_; }

signals:
    /// A session ended completed and evaluated: show its results.
    void resultsReady(std::shared_ptr<const triaxcal::session::SessionEvaluation> evaluation);

private:
    void start();
    void start_job(CalibrationRunner::Job job);
    void on_prompt(const session::Prompt& prompt);
    void on_progress(const session::Progress& progress);
    void on_finished(const RunEnd& end);
    void set_running_controls(bool running);
    void check_reference();
    void check_can_start();
    void record_end_conditions();
    void show_given_up();
    void remeasure_given_up();

    AppContext& context_;
    CalibrationRunner* runner_ = nullptr;
    QStackedWidget* steps_ = nullptr;
    // Step 1
    QComboBox* device_ = nullptr;
    QComboBox* customer_ = nullptr;
    QComboBox* reference_ = nullptr;
    PlanEditor* plan_ = nullptr;
    QDoubleSpinBox* temperature_ = nullptr;
    QDoubleSpinBox* humidity_ = nullptr;
    QLabel* setup_message_ = nullptr;
    QPushButton* start_ = nullptr;
    // Step 2
    QLabel* instruction_ = nullptr;
    MountingView* mounting_ = nullptr;
    QPushButton* prompt_done_ = nullptr;
    QPushButton* prompt_later_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QPushButton* pause_ = nullptr;
    QPushButton* abort_ = nullptr;
    LivePlots* plots_ = nullptr;
    QListWidget* log_ = nullptr;
    // Step 3
    QLabel* outcome_ = nullptr;
    QPushButton* show_results_ = nullptr;
    QPushButton* resume_ = nullptr;
    QLabel* given_up_ = nullptr;
    QPushButton* remeasure_ = nullptr;
    QDoubleSpinBox* end_temperature_ = nullptr;
    QDoubleSpinBox* end_humidity_ = nullptr;
    QPushButton* record_end_ = nullptr;
    QLabel* end_message_ = nullptr;
    std::shared_ptr<const session::SessionEvaluation> evaluation_;
    std::int64_t session_id_ = 0;
    bool reference_overdue_ = false;
};

} // namespace triaxcal::ui
