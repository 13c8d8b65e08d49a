// Runs a calibration job (the sequencer and the evaluation, which block) on a worker thread of
// its own, with its own database connection, and reports to the GUI thread through queued
// signals: progress, prompts the operator must answer, log lines, every committed point (with
// what the live plots draw, prepared on the worker so the GUI thread only paints), and the end.
// Pause and abort are requests the sequencer takes up between points (abort stops the
// instruments at once). Destroying the runner aborts a running job and waits for it.
//
// It also runs plane characterisations (start_characterisation), which share the prompts,
// progress and abort; their sequencer cannot pause (nothing of a characterisation is stored
// until its last point), so the runner holds such a sweep before its next point instead.
#pragma once

#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/evaluation.hpp>
#include <triaxcal/session/sequencer.hpp>

#include <QMetaType>
#include <QObject>
#include <QString>
#include <QVector>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace triaxcal::ui {

/// One committed point as the live plots show it: a few periods of the reference and of the
/// MEMS axes, the spectrum of the MEMS axis with the largest output, and the output per unit
/// reference acceleration of each axis.
struct PointView {
    QString plane;
    double rotation_deg = 0.0;
    double frequency_hz = 0.0;
    int attempt = 1;
    bool accepted = false;
    QString reject_reason;
    QVector<double> t_ms, reference_ms2;      ///< reference acceleration, m/s²
    QVector<double> t_mems_ms;                ///< MEMS sample times
    std::array<QVector<double>, 3> mems_lsb;  ///< x, y, z, mean removed
    QVector<double> spectrum_hz, spectrum_db; ///< main MEMS axis, dB re its peak
    std::array<double, 3> output_per_a_ref{}; ///< |o_k| / a_ref, LSB/(m/s²)
};

/// What a job leaves behind: the session and, when it completed and was evaluated, its result.
struct RunEnd {
    bool ok = false;
    QString error; ///< when not ok: what went wrong and what to do
    std::int64_t session_id = 0;
    session::RunOutcome outcome = session::RunOutcome::completed;
    QString reason; ///< why it paused, was aborted or failed
    std::shared_ptr<const session::SessionEvaluation> evaluation; ///< completed sessions only
    /// Plane characterisations: the one stored (outcome completed), or 0. Aborted: outcome
    /// aborted; a prompt answered "not now": outcome paused. Neither stores anything.
    std::int64_t characterisation_id = 0;
};

class CalibrationRunner : public QObject {
    Q_OBJECT

public:
    /// The job runs on the worker with the worker's own Database; it reports through the hooks.
    using Job = std::function<Result<session::DemoRun>(
        store::Database&, const session::SequencerHooks&, session::SequencerControl&)>;

    /// A plane characterisation job, run the same way.
    using CharacterisationJob = std::function<Result<session::CharacterisationReport>(
        store::Database&, const session::SequencerHooks&, session::SequencerControl&)>;

    explicit CalibrationRunner(QString database_path, QObject* parent = nullptr);
    ~CalibrationRunner() override;

    /// Starts `job`; with `evaluate`, a completed session is evaluated (`evaluation`) and
    /// saved as a result revision by `actor`. Returns false when a job is already running.
    bool start(Job job, store::Actor actor, bool evaluate,
               session::EvaluationOptions evaluation = {});
    /// Starts a plane characterisation; request_pause() holds it before its next point (held)
    /// until resume_held(). Returns false when a job is already running.
    bool start_characterisation(CharacterisationJob job);
    bool running() const { return running_; }

    void request_pause();
    /// Lets a held characterisation go on.
    void resume_held();
    void request_abort();
    /// The operator's answer to the last prompt: done (true) or not now (false: pauses).
    void answer_prompt(bool done);

signals:
    void progressed(const triaxcal::session::Progress& progress);
    void prompted(const triaxcal::session::Prompt& prompt);
    void logged(const QString& line);
    void pointRecorded(const triaxcal::ui::PointView& point);
    void evaluating(double frequency_hz, int index, int count);
    void finished(const triaxcal::ui::RunEnd& end);
    /// A characterisation is held before its next point (after request_pause()).
    void held();

private:
    bool begin_job();
    void run(Job job, store::Actor actor, bool evaluate, session::EvaluationOptions evaluation);
    void run_characterisation(CharacterisationJob job);
    session::SequencerHooks make_hooks(bool hold_on_pause);
    void report_end(RunEnd end);
    bool wait_for_answer(const session::Prompt& prompt);
    void hold();

    QString database_path_;
    std::thread worker_;
    bool running_ = false; ///< GUI thread only
    std::unique_ptr<session::SequencerControl> control_;
    std::mutex mutex_;
    std::condition_variable answered_;
    std::optional<bool> answer_;
    bool abort_prompt_ = false;
    bool held_ = false;
};

/// The live plots' view of a recorded point (exposed for tests).
PointView make_point_view(const session::RecordedPoint& point);

} // namespace triaxcal::ui

Q_DECLARE_METATYPE(triaxcal::session::Progress)
Q_DECLARE_METATYPE(triaxcal::session::Prompt)
Q_DECLARE_METATYPE(triaxcal::ui::PointView)
Q_DECLARE_METATYPE(triaxcal::ui::RunEnd)
