// Home: what to do next. Until the laboratory has completed its first calibration, a "Getting
// started" checklist (the bench, a reference sensor with a valid certificate, operators and
// metrologists, the device and its customer, the first calibration), each step done or to do as
// the database says, with a button to the screen where it is done. Then the sessions that can be
// continued ("continue the calibration of …, 14 of 58 points done"), the recent calibrations,
// and warnings: reference sensors near or past their due date, planes whose characterisation is
// missing or old.
#pragma once

#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

#include <array>

class QGroupBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace triaxcal::ui {

class HomePage : public QWidget {
    Q_OBJECT

public:
    explicit HomePage(AppContext& context, QWidget* parent = nullptr);

    /// Reads the lists again from the database.
    void refresh();

    /// A reference sensor due within this many days is warned about.
    static constexpr int reference_warning_days = 30;
    /// A plane characterisation older than this many days is warned about.
    static constexpr int characterisation_warning_days = 365;

signals:
    void continueRequested(std::int64_t session_id);
    void newCalibrationRequested();
    void resultsRequested(std::int64_t session_id);
    /// A Getting started step's button: the screen where the step is done.
    void settingsRequested();
    void referencesRequested();
    void usersRequested();
    void devicesRequested();

private:
    /// The Getting started steps, in the order shown.
    enum Step { BenchStep, ReferenceStep, UsersStep, DeviceStep, CalibrationStep, StepCount };
    struct StepRow {
        QLabel* state = nullptr;  ///< "Done" or "To do" (its "done" property says which)
        QLabel* detail = nullptr; ///< what is there, or what to do and where
        QPushButton* button = nullptr;
    };
    QGroupBox* build_getting_started();
    /// Shows the checklist while no calibration is completed, each step read from the database.
    /// `bench`: the one Settings saved (stored_rig_config), which step 1 shows and the other
    /// steps' advice follows.
    void refresh_getting_started(const Result<rig::RigConfig>& bench);
    void set_step(Step step, bool done, const QString& detail);

    AppContext& context_;
    QLabel* greeting_ = nullptr;
    QGroupBox* getting_started_ = nullptr;
    std::array<StepRow, StepCount> steps_{};
    QListWidget* resumable_ = nullptr;
    QListWidget* recent_ = nullptr;
    QListWidget* warnings_ = nullptr;
};

} // namespace triaxcal::ui
