// The calibration runner (calibration_runner.hpp).
#include "calibration_runner.hpp"

#include <triaxcal/engine/quality.hpp>

#include <QMetaObject>

#include <algorithm>
#include <cmath>

namespace triaxcal::ui {

namespace {

constexpr int periods_shown = 4;

/// Mean and RMS about it.
std::pair<double, double> mean_rms(std::span<const double> y) {
    if (y.empty()) {
        return {0.0, 0.0};
    }
    double mean = 0.0;
    for (double v : y) {
        mean += v;
    }
    mean /= static_cast<double>(y.size());
    double ss = 0.0;
    for (double v : y) {
        ss += (v - mean) * (v - mean);
    }
    return {mean, std::sqrt(ss / static_cast<double>(y.size()))};
}

std::size_t shown_samples(double rate_hz, double frequency_hz, std::size_t available) {
    const double n = periods_shown * rate_hz / std::max(frequency_hz, 1.0);
    return std::min<std::size_t>(available, static_cast<std::size_t>(std::max(8.0, n)));
}

} // namespace

PointView make_point_view(const session::RecordedPoint& p) {
    PointView v;
    v.plane = QString::fromStdString(p.plane_id);
    v.rotation_deg = p.rotation_deg;
    v.frequency_hz = p.frequency_hz;
    v.attempt = p.attempt;
    v.accepted = p.accepted;
    v.reject_reason = QString::fromStdString(p.reject_reason);

    // The reference in m/s², scaled by what the analysis found (a_ref over the record's RMS).
    const auto [ref_mean, ref_rms] = mean_rms(p.reference_volts);
    const double scale = ref_rms > 0.0 ? p.a_ref_rms / ref_rms : 0.0;
    const std::size_t nr =
        shown_samples(p.sample_rate_hz, p.frequency_hz, p.reference_volts.size());
    v.t_ms.reserve(static_cast<qsizetype>(nr));
    v.reference_ms2.reserve(static_cast<qsizetype>(nr));
    for (std::size_t k = 0; k < nr; ++k) {
        v.t_ms.append(1e3 * static_cast<double>(k) / p.sample_rate_hz);
        v.reference_ms2.append((p.reference_volts[k] - ref_mean) * scale);
    }

    const std::size_t n = p.mems_samples.size() / 3;
    std::array<std::vector<double>, 3> axes;
    for (int a = 0; a < 3; ++a) {
        axes[static_cast<std::size_t>(a)].resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            axes[static_cast<std::size_t>(a)][k] =
                p.mems_samples[3 * k + static_cast<std::size_t>(a)];
        }
    }
    const std::size_t nm = p.odr_hz > 0 ? shown_samples(p.odr_hz, p.frequency_hz, n) : 0;
    int main_axis = 0;
    for (int a = 0; a < 3; ++a) {
        const auto [mean, rms] = mean_rms(axes[static_cast<std::size_t>(a)]);
        (void)rms;
        for (std::size_t k = 0; k < nm; ++k) {
            v.mems_lsb[static_cast<std::size_t>(a)].append(axes[static_cast<std::size_t>(a)][k] -
                                                           mean);
        }
        if (p.outputs_rms_lsb(a) > p.outputs_rms_lsb(main_axis)) {
            main_axis = a;
        }
        v.output_per_a_ref[static_cast<std::size_t>(a)] =
            p.a_ref_rms > 0 ? p.outputs_rms_lsb(a) / p.a_ref_rms : 0.0;
    }
    for (std::size_t k = 0; k < nm; ++k) {
        v.t_mems_ms.append(1e3 * static_cast<double>(k) / p.odr_hz);
    }

    // The spectrum of the main axis, dB re its largest bin, up to the ODR's Nyquist frequency.
    if (n >= 16 && p.odr_hz > 0) {
        const auto& y = axes[static_cast<std::size_t>(main_axis)];
        const std::size_t len = engine::fft_length(n);
        const auto spectrum = engine::windowed_spectrum(std::span<const double>(y.data(), len),
                                                        engine::SpectrumWindow::blackman_harris);
        double peak = 0.0;
        for (const auto& c : spectrum) {
            peak = std::max(peak, std::abs(c));
        }
        for (std::size_t k = 1; k < spectrum.size(); ++k) {
            const double m = std::abs(spectrum[k]);
            v.spectrum_hz.append(static_cast<double>(k) * p.odr_hz / static_cast<double>(len));
            v.spectrum_db.append(peak > 0 && m > 0 ? 20.0 * std::log10(m / peak) : -200.0);
        }
    }
    return v;
}

CalibrationRunner::CalibrationRunner(QString database_path, QObject* parent)
    : QObject(parent), database_path_(std::move(database_path)) {
    qRegisterMetaType<session::Progress>();
    qRegisterMetaType<session::Prompt>();
    qRegisterMetaType<PointView>();
    qRegisterMetaType<RunEnd>();
}

CalibrationRunner::~CalibrationRunner() {
    if (worker_.joinable()) {
        request_abort();
        worker_.join();
    }
}

bool CalibrationRunner::begin_job() {
    if (running_) {
        return false;
    }
    if (worker_.joinable()) {
        worker_.join(); // the previous job has ended (finished was emitted)
    }
    running_ = true;
    control_ = std::make_unique<session::SequencerControl>();
    std::lock_guard lock(mutex_);
    answer_.reset();
    abort_prompt_ = false;
    held_ = false;
    return true;
}

bool CalibrationRunner::start(Job job, store::Actor actor, bool evaluate,
                              session::EvaluationOptions evaluation) {
    if (!begin_job()) {
        return false;
    }
    worker_ = std::thread(
        [this, job = std::move(job), actor = std::move(actor), evaluate,
         evaluation = std::move(evaluation)] { run(job, actor, evaluate, evaluation); });
    return true;
}

bool CalibrationRunner::start_characterisation(CharacterisationJob job) {
    if (!begin_job()) {
        return false;
    }
    worker_ = std::thread([this, job = std::move(job)] { run_characterisation(job); });
    return true;
}

void CalibrationRunner::request_pause() {
    if (control_) {
        control_->pause_requested = true;
    }
}

void CalibrationRunner::request_abort() {
    if (control_) {
        control_->abort.request_stop();
    }
    std::lock_guard lock(mutex_);
    abort_prompt_ = true;
    answered_.notify_all();
}

void CalibrationRunner::resume_held() {
    std::lock_guard lock(mutex_);
    held_ = false;
    answered_.notify_all();
}

void CalibrationRunner::hold() {
    {
        std::lock_guard lock(mutex_);
        if (abort_prompt_) {
            return;
        }
        held_ = true;
    }
    QMetaObject::invokeMethod(
        this, [this] { emit held(); }, Qt::QueuedConnection);
    std::unique_lock lock(mutex_);
    answered_.wait(lock, [this] { return !held_ || abort_prompt_; });
    held_ = false;
}

void CalibrationRunner::answer_prompt(bool done) {
    std::lock_guard lock(mutex_);
    answer_ = done;
    answered_.notify_all();
}

bool CalibrationRunner::wait_for_answer(const session::Prompt& prompt) {
    {
        std::lock_guard lock(mutex_);
        answer_.reset();
    }
    QMetaObject::invokeMethod(
        this, [this, prompt] { emit prompted(prompt); }, Qt::QueuedConnection);
    std::unique_lock lock(mutex_);
    answered_.wait(lock, [this] { return answer_.has_value() || abort_prompt_; });
    return answer_.value_or(false) && !abort_prompt_;
}

void CalibrationRunner::report_end(RunEnd end) {
    QMetaObject::invokeMethod(
        this,
        [this, end = std::move(end)] {
            running_ = false;
            emit finished(end);
        },
        Qt::QueuedConnection);
}

session::SequencerHooks CalibrationRunner::make_hooks(bool hold_on_pause) {
    session::SequencerHooks hooks;
    hooks.confirm = [this](const session::Prompt& p) {
        return wait_for_answer(p);
    };
    hooks.progress = [this, hold_on_pause](const session::Progress& p) {
        QMetaObject::invokeMethod(
            this, [this, p] { emit progressed(p); }, Qt::QueuedConnection);
        // Called before each point: the one moment a characterisation can wait without losing
        // a measurement.
        if (hold_on_pause && control_->pause_requested.exchange(false)) {
            hold();
        }
    };
    hooks.message = [this](const std::string& line) {
        const QString text = QString::fromStdString(line);
        QMetaObject::invokeMethod(
            this, [this, text] { emit logged(text); }, Qt::QueuedConnection);
    };
    hooks.point_recorded = [this](const session::RecordedPoint& p) {
        PointView view = make_point_view(p); // the FFT and decimation here, not on the GUI thread
        QMetaObject::invokeMethod(
            this, [this, view = std::move(view)] { emit pointRecorded(view); },
            Qt::QueuedConnection);
    };
    return hooks;
}

void CalibrationRunner::run(Job job, store::Actor actor, bool evaluate,
                            session::EvaluationOptions evaluation) {
    RunEnd end;
    auto db = store::Database::open(database_path_);
    if (!db) {
        end.error = tr("The database %1 cannot be opened: %2")
                        .arg(database_path_, QString::fromStdString(db.error().message));
        report_end(std::move(end));
        return;
    }
    const session::SequencerHooks hooks = make_hooks(false);
    auto ran = job(*db, hooks, *control_);
    if (!ran) {
        end.error = QString::fromStdString(ran.error().message);
        report_end(std::move(end));
        return;
    }
    end.ok = true;
    end.session_id = ran->session_id;
    end.outcome = ran->report.outcome;
    end.reason = QString::fromStdString(ran->report.reason);
    if (evaluate && end.outcome == session::RunOutcome::completed) {
        evaluation.progress = [this](const session::EvaluationProgress& p) {
            QMetaObject::invokeMethod(
                this,
                [this, f = p.frequency_hz, i = p.frequency_index, n = p.frequency_count] {
                    emit evaluating(f, i, n);
                },
                Qt::QueuedConnection);
        };
        actor.reason = "evaluation after the calibration";
        auto evaluated = session::evaluate_session(*db, actor, ran->session_id, evaluation);
        if (!evaluated) {
            end.ok = false;
            end.error = tr("The calibration was recorded, but its evaluation failed: %1")
                            .arg(QString::fromStdString(evaluated.error().message));
        } else {
            end.evaluation =
                std::make_shared<const session::SessionEvaluation>(std::move(*evaluated));
        }
    }
    report_end(std::move(end));
}

void CalibrationRunner::run_characterisation(CharacterisationJob job) {
    RunEnd end;
    auto db = store::Database::open(database_path_);
    if (!db) {
        end.error = tr("The database %1 cannot be opened: %2")
                        .arg(database_path_, QString::fromStdString(db.error().message));
        report_end(std::move(end));
        return;
    }
    session::SequencerHooks hooks = make_hooks(true);
    bool declined = false; // worker thread only
    hooks.confirm = [this, &declined](const session::Prompt& p) {
        const bool done = wait_for_answer(p);
        declined = declined || !done;
        return done;
    };
    auto ran = job(*db, hooks, *control_);
    if (ran) {
        end.ok = true;
        end.outcome = session::RunOutcome::completed;
        end.characterisation_id = ran->characterisation_id;
    } else if (control_->abort.stop_requested() || declined) {
        // Stopped on purpose: not an error, and nothing was stored.
        end.ok = true;
        end.outcome = control_->abort.stop_requested() ? session::RunOutcome::aborted
                                                       : session::RunOutcome::paused;
        end.reason = QString::fromStdString(ran.error().message);
    } else {
        end.error = QString::fromStdString(ran.error().message);
    }
    report_end(std::move(end));
}

} // namespace triaxcal::ui
