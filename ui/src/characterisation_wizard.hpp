// The guided plane characterisation (METHOD.md §7.1, issue 5), in the calibration wizard's
// style. Step 1 chooses the plane, the reference sensor and the frequencies; step 2 runs the
// sequencer's characterise_plane() on the calibration runner's thread: for x′, y′ and z′ in turn
// the aiming illustration with the instruction and "Done" / "Not now", then the sweep with a
// progress bar, the time remaining, a plot of the points measured so far (it grows point by
// point; the sequencer reports the phasors only once the whole characterisation is stored),
// pause (held before the next point) and abort; step 3 says how it ended and plots what was
// stored. Nothing is stored unless every point was measured.
//
// On the simulated rig (the default) the bench is the demonstration's (demo_sim_config(1,
// today)), its planes and reference entered when the first characterisation starts; with real
// instruments the bench is the configured one and the reference the sensor chosen.
#pragma once

#include "calibration_runner.hpp"

#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

#include <vector>

class QComboBox;
class QCustomPlot;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QStackedWidget;

namespace triaxcal::ui {

class AimView;
class PlanePlots;

class CharacterisationWizard : public QWidget {
    Q_OBJECT

public:
    enum Step { SetupStep, RunStep, EndStep };

    explicit CharacterisationWizard(AppContext& context, QWidget* parent = nullptr);

    /// Fills the choices from the database (call when shown; ignored while running).
    void refresh();
    /// Chooses the plane with this code, if offered.
    void select_plane(const QString& code);
    bool running() const;
    CalibrationRunner& runner() { return *runner_; }
    /// Points of the sweep finished so far (each axis × frequency once).
    int points_measured() const { return measured_; }

signals:
    /// A characterisation was stored.
    void characterised(std::int64_t characterisation_id);

private:
    void start();
    void on_prompt(const session::Prompt& prompt);
    void on_progress(const session::Progress& progress);
    void on_finished(const RunEnd& end);
    void set_running_controls(bool running);
    void mark_measured(int done, int rejected);
    void reset_progress_plot();

    AppContext& context_;
    CalibrationRunner* runner_ = nullptr;
    QStackedWidget* steps_ = nullptr;
    // Step 1
    QComboBox* plane_ = nullptr;
    QComboBox* reference_ = nullptr;
    QComboBox* frequencies_ = nullptr;
    QLabel* setup_message_ = nullptr;
    QPushButton* start_ = nullptr;
    // Step 2
    AimView* aim_ = nullptr;
    QLabel* instruction_ = nullptr;
    QPushButton* done_ = nullptr;
    QPushButton* later_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QPushButton* pause_ = nullptr;
    QPushButton* abort_ = nullptr;
    QCustomPlot* sweep_plot_ = nullptr;
    QListWidget* log_ = nullptr;
    // Step 3
    QLabel* outcome_ = nullptr;
    PlanePlots* result_ = nullptr;

    std::vector<double> running_frequencies_; ///< of the characterisation running
    QString running_plane_;
    int measured_ = 0;
    int rejected_ = 0;
    bool pausing_ = false; ///< asked to pause, not yet held
    bool held_ = false;
};

} // namespace triaxcal::ui
