// The guided plane characterisation (characterisation_wizard.hpp).
#include "characterisation_wizard.hpp"

#include "aim_view.hpp"
#include "live_plots.hpp"
#include "plane_plots.hpp"

#include <triaxcal/rig/rig.hpp>
#include <triaxcal/rig/sim/sim_config.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/reference_sensors.hpp>

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace triaxcal::ui {

namespace {

enum FrequencyChoice { full_sweep = 0, short_sweep = 1 };
enum SweepGraph { planned_graph = 0, measured_graph = 1, rejected_graph = 2 };

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

QString duration(double s) {
    const auto total = static_cast<long long>(std::llround(s));
    return total >= 60 ? CharacterisationWizard::tr("%1 min %2 s").arg(total / 60).arg(total % 60)
                       : CharacterisationWizard::tr("%1 s").arg(total);
}

QString axis_name(rig::TableAxis axis) {
    switch (axis) {
    case rig::TableAxis::x:
        return QStringLiteral("x′");
    case rig::TableAxis::y:
        return QStringLiteral("y′");
    case rig::TableAxis::z:
        break;
    }
    return QStringLiteral("z′");
}

/// What the worker needs to characterise a plane; copied to it.
struct Setup {
    bool simulated = true;
    rig::RigConfig rig_config; ///< the instruments, when not simulated
    std::string plane_code;
    std::int64_t reference_calibration_id = 0; ///< 0: the simulated bench's reference
    std::vector<double> frequencies_hz;
    store::Actor actor;
};

/// On the worker thread: the bench, the plane and the reference table, then the sequencer.
Result<session::CharacterisationReport> characterise(store::Database& db, const Setup& setup,
                                                     const session::SequencerHooks& hooks,
                                                     session::SequencerControl& control) {
    rig::RigConfig config = setup.rig_config;
    std::int64_t calibration_id = setup.reference_calibration_id;
    std::optional<std::int64_t> plane_id;
    if (setup.simulated) {
        // The bench the calibration wizard uses, so its planes' characterisations serve it.
        const rig::sim::SimConfig sim = session::demo_sim_config(1, db.today());
        auto lab = session::prepare_demo_lab(db, sim);
        if (!lab) {
            return lab.error();
        }
        config = rig::RigConfig{};
        config.simulation = rig::sim::to_json(sim);
        if (auto it = lab->planes.find(setup.plane_code); it != lab->planes.end()) {
            plane_id = it->second;
        }
        if (calibration_id == 0) {
            calibration_id = lab->reference_calibration_id;
        }
    } else {
        auto found = store::find_plane(db, setup.plane_code);
        if (!found) {
            return found.error();
        }
        if (*found) {
            plane_id = (*found)->id;
        }
    }
    if (!plane_id) {
        return make_error("the plane " + setup.plane_code + " is not on this bench: choose another");
    }
    auto plane = store::get_plane(db, *plane_id);
    if (!plane) {
        return plane.error();
    }
    auto calibration = store::get_reference_calibration(db, calibration_id);
    if (!calibration) {
        return calibration.error();
    }
    if (calibration->status != store::RecordStatus::valid || calibration->due_on <= db.today()) {
        return make_error("the reference calibration " + calibration->certificate_number +
                          " is withdrawn or past its due date: enter a valid one under "
                          "Reference sensors");
    }
    auto sensor = store::get_reference_sensor(db, calibration->sensor_id);
    if (!sensor) {
        return sensor.error();
    }
    auto history = store::list_plane_characterisations(db, *plane_id);
    if (!history) {
        return history.error();
    }
    auto bench = rig::Rig::create(config, QStringLiteral("the rig configuration"));
    if (!bench) {
        return bench.error();
    }
    session::CharacterisationPlan plan{plane->code, plane->tilt_deg, setup.frequencies_hz,
                                       session::default_calibration_plan().rules};
    // Keys of its own for each characterisation of each plane: on the simulated bench a repeated
    // characterisation is then a new measurement, not a replay of the previous one. Kept below
    // 10⁵: the simulated world restarts each point at 120 s × key, and a larger virtual time
    // costs the signals' timing precision (a full sweep takes 3 × 29 × 3 keys).
    const std::uint64_t key_base =
        10'000 + ((static_cast<std::uint64_t>(*plane_id) % 10) * 8 + history->size() % 8) * 1'000;
    return session::characterise_plane(**bench, db, setup.actor, plan, *plane_id,
                                       session::reference_table(*sensor, *calibration), key_base,
                                       hooks, control);
}

} // namespace

CharacterisationWizard::CharacterisationWizard(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context),
      runner_(new CalibrationRunner(context.database_path(), this)) {
    setObjectName(QStringLiteral("characterisationWizard"));
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    steps_ = new QStackedWidget(this);
    steps_->setObjectName(QStringLiteral("characteriseSteps"));
    outer->addWidget(steps_);

    // ---- step 1: which plane, against which reference, at which frequencies
    auto* setup = new QWidget(steps_);
    auto* setup_layout = new QVBoxLayout(setup);
    setup_layout->addWidget(new QLabel(tr("<h2>Characterise a plane</h2>"), setup));
    auto* explain = new QLabel(tr("The laser vibrometer measures the plane's motion at the MEMS "
                                  "position along x′, then y′, then z′, at every frequency: the "
                                  "spurious components the calibrations correct for."),
                               setup);
    explain->setWordWrap(true);
    setup_layout->addWidget(explain);
    auto* form = new QFormLayout;
    plane_ = new QComboBox(setup);
    plane_->setObjectName(QStringLiteral("characterisePlaneCombo"));
    reference_ = new QComboBox(setup);
    reference_->setObjectName(QStringLiteral("characteriseReferenceCombo"));
    frequencies_ = new QComboBox(setup);
    frequencies_->setObjectName(QStringLiteral("characteriseFrequenciesCombo"));
    frequencies_->insertItem(full_sweep, tr("Full sweep: 29 frequencies, 5 Hz to 3150 Hz"));
    frequencies_->insertItem(short_sweep, tr("Short sweep: 10, 80, 630 and 2500 Hz"));
    form->addRow(tr("P&lane:"), plane_);
    form->addRow(tr("&Reference sensor:"), reference_);
    form->addRow(tr("&Frequencies:"), frequencies_);
    setup_layout->addLayout(form);
    setup_message_ = new QLabel(setup);
    setup_message_->setObjectName(QStringLiteral("characteriseSetupMessage"));
    setup_message_->setWordWrap(true);
    setup_layout->addWidget(setup_message_);
    start_ = new QPushButton(tr("&Start the characterisation"), setup);
    start_->setObjectName(QStringLiteral("characteriseStartButton"));
    setup_layout->addWidget(start_, 0, Qt::AlignLeft);
    setup_layout->addStretch(1);
    steps_->addWidget(setup);

    // ---- step 2: aim the laser, sweep
    auto* run = new QWidget(steps_);
    auto* run_layout = new QVBoxLayout(run);
    auto* prompt_box = new QGroupBox(tr("Operator"), run);
    auto* prompt_layout = new QHBoxLayout(prompt_box);
    aim_ = new AimView(prompt_box);
    prompt_layout->addWidget(aim_, 2);
    auto* prompt_side = new QVBoxLayout;
    instruction_ = new QLabel(tr("Preparing…"), prompt_box);
    instruction_->setObjectName(QStringLiteral("aimInstruction"));
    instruction_->setWordWrap(true);
    done_ = new QPushButton(tr("&Done, the laser is aimed"), prompt_box);
    done_->setObjectName(QStringLiteral("aimDoneButton"));
    later_ = new QPushButton(tr("&Not now (stop)"), prompt_box);
    later_->setObjectName(QStringLiteral("aimLaterButton"));
    prompt_side->addWidget(instruction_);
    prompt_side->addWidget(done_);
    prompt_side->addWidget(later_);
    prompt_side->addStretch(1);
    prompt_layout->addLayout(prompt_side, 1);
    run_layout->addWidget(prompt_box);

    auto* bar = new QHBoxLayout;
    progress_ = new QProgressBar(run);
    progress_->setObjectName(QStringLiteral("characteriseProgress"));
    status_ = new QLabel(run);
    status_->setObjectName(QStringLiteral("characteriseStatus"));
    pause_ = new QPushButton(tr("&Pause"), run);
    pause_->setObjectName(QStringLiteral("characterisePauseButton"));
    abort_ = new QPushButton(tr("&Abort"), run);
    abort_->setObjectName(QStringLiteral("characteriseAbortButton"));
    bar->addWidget(progress_, 2);
    bar->addWidget(status_, 2);
    bar->addWidget(pause_);
    bar->addWidget(abort_);
    run_layout->addLayout(bar);

    auto* split = new QSplitter(Qt::Horizontal, run);
    sweep_plot_ = make_plot(split, QStringLiteral("characterisationSweepPlot"));
    sweep_plot_->xAxis->setLabel(tr("Frequency (Hz)"));
    sweep_plot_->xAxis->setScaleType(QCPAxis::stLogarithmic);
    sweep_plot_->xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    sweep_plot_->yAxis->setLabel(tr("Laser along"));
    auto axes_ticker = QSharedPointer<QCPAxisTickerText>(new QCPAxisTickerText);
    axes_ticker->addTick(3, QStringLiteral("x′"));
    axes_ticker->addTick(2, QStringLiteral("y′"));
    axes_ticker->addTick(1, QStringLiteral("z′"));
    sweep_plot_->yAxis->setTicker(axes_ticker);
    sweep_plot_->yAxis->setRange(0.4, 3.6);
    const QColor ink = palette().color(QPalette::WindowText);
    const std::array<std::pair<QString, QCPScatterStyle>, 3> graphs{
        std::pair{tr("planned"), QCPScatterStyle(QCPScatterStyle::ssCircle,
                                                 palette().color(QPalette::Mid), 8)},
        std::pair{tr("measured"), QCPScatterStyle(QCPScatterStyle::ssDisc,
                                                  palette().color(QPalette::Highlight), 8)},
        std::pair{tr("rejected, measured again"),
                  QCPScatterStyle(QCPScatterStyle::ssCross, ink, 10)}};
    for (const auto& [name, style] : graphs) {
        QCPGraph* g = sweep_plot_->addGraph();
        g->setName(name);
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(style);
    }
    sweep_plot_->legend->setVisible(true);
    sweep_plot_->legend->setFillOrder(QCPLegend::foColumnsFirst);
    sweep_plot_->legend->setWrap(3);
    sweep_plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    log_ = new QListWidget(split);
    log_->setObjectName(QStringLiteral("characterisationLog"));
    split->addWidget(sweep_plot_);
    split->addWidget(log_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    run_layout->addWidget(split, 1);
    steps_->addWidget(run);

    // ---- step 3: how it ended, what was stored
    auto* end = new QWidget(steps_);
    auto* end_layout = new QVBoxLayout(end);
    outcome_ = new QLabel(end);
    outcome_->setObjectName(QStringLiteral("characterisationOutcome"));
    outcome_->setWordWrap(true);
    end_layout->addWidget(outcome_);
    result_ = new PlanePlots(QStringLiteral("characterisationResult"), end);
    end_layout->addWidget(result_, 1);
    auto* again = new QPushButton(tr("C&haracterise another plane"), end);
    again->setObjectName(QStringLiteral("characteriseAgainButton"));
    end_layout->addWidget(again, 0, Qt::AlignLeft);
    steps_->addWidget(end);

    connect(start_, &QPushButton::clicked, this, &CharacterisationWizard::start);
    connect(done_, &QPushButton::clicked, this, [this] {
        set_running_controls(true);
        instruction_->setText(tr("Measuring…"));
        runner_->answer_prompt(true);
    });
    connect(later_, &QPushButton::clicked, this, [this] {
        set_running_controls(true);
        runner_->answer_prompt(false);
    });
    connect(pause_, &QPushButton::clicked, this, [this] {
        if (held_) {
            held_ = false;
            pause_->setText(tr("&Pause"));
            status_->setText(tr("Continuing…"));
            runner_->resume_held();
            return;
        }
        runner_->request_pause();
        pausing_ = true;
        pause_->setEnabled(false);
        status_->setText(tr("Pausing after the point being measured…"));
    });
    connect(abort_, &QPushButton::clicked, this, [this] {
        abort_->setEnabled(false);
        status_->setText(tr("Aborting…"));
        runner_->request_abort();
    });
    connect(again, &QPushButton::clicked, this, [this] {
        refresh();
        steps_->setCurrentIndex(SetupStep);
    });
    connect(runner_, &CalibrationRunner::prompted, this, &CharacterisationWizard::on_prompt);
    connect(runner_, &CalibrationRunner::progressed, this, &CharacterisationWizard::on_progress);
    connect(runner_, &CalibrationRunner::held, this, [this] {
        held_ = true;
        pausing_ = false;
        pause_->setText(tr("&Resume"));
        pause_->setEnabled(true);
        status_->setText(tr("Paused before the next point: resume when ready."));
    });
    connect(runner_, &CalibrationRunner::logged, this, [this](const QString& line) {
        log_->addItem(line);
        log_->scrollToBottom();
    });
    connect(runner_, &CalibrationRunner::finished, this, &CharacterisationWizard::on_finished);
    refresh();
}

bool CharacterisationWizard::running() const {
    return runner_->running();
}

void CharacterisationWizard::refresh() {
    if (running()) {
        return;
    }
    store::Database& db = context_.db();
    const bool simulated = context_.rig_config().fully_simulated();
    const QString keep = plane_->currentData().toString();
    plane_->clear();
    reference_->clear();
    if (simulated) {
        const rig::sim::SimConfig sim = session::demo_sim_config(1, db.today());
        for (const auto& p : sim.planes) {
            plane_->addItem(tr("%1 (%2°)").arg(q(p.id)).arg(p.tilt_deg), q(p.id));
        }
        // The simulated bench measures with its own reference: no other table fits its signal.
        reference_->addItem(tr("%1 %2 (the simulated reference)")
                                .arg(q(sim.reference.model), q(sim.reference.serial)),
                            QVariant::fromValue(qint64{0}));
    } else {
        auto planes = store::list_planes(db);
        for (const auto& p : planes ? *planes : std::vector<store::Plane>{}) {
            if (p.active) {
                plane_->addItem(tr("%1 (%2°)").arg(q(p.code)).arg(p.tilt_deg), q(p.code));
            }
        }
        auto due = store::list_reference_sensors_due(db, db.today(), 365 * 100);
        for (const auto& r : due ? *due : std::vector<store::ReferenceDue>{}) {
            if (r.calibration_id && r.days_left.value_or(-1) > 0) {
                reference_->addItem(tr("%1 %2, due %3")
                                        .arg(q(r.sensor.model), q(r.sensor.serial),
                                             q(r.due_on.value_or(std::string()))),
                                    QVariant::fromValue(qint64{*r.calibration_id}));
            }
        }
    }
    reference_->setEnabled(!simulated);
    select_plane(keep);
    frequencies_->setCurrentIndex(context_.fast_sweep() ? short_sweep : full_sweep);
    QString problem;
    if (plane_->count() == 0) {
        problem = tr("There is no plane to characterise: add the bench's planes first.");
    } else if (reference_->count() == 0) {
        problem = tr("No reference sensor has a valid calibration: enter its certificate under "
                     "Reference sensors.");
    }
    setup_message_->setText(problem);
    start_->setEnabled(problem.isEmpty());
}

void CharacterisationWizard::select_plane(const QString& code) {
    const int index = plane_->findData(code);
    if (index >= 0) {
        plane_->setCurrentIndex(index);
    }
}

void CharacterisationWizard::start() {
    if (running() || plane_->count() == 0 || reference_->count() == 0) {
        return;
    }
    Setup setup;
    setup.simulated = context_.rig_config().fully_simulated();
    setup.rig_config = context_.rig_config();
    setup.plane_code = plane_->currentData().toString().toStdString();
    setup.reference_calibration_id = reference_->currentData().toLongLong();
    setup.frequencies_hz = frequencies_->currentIndex() == short_sweep
                               ? session::fast_demo_frequencies()
                               : session::default_calibration_plan().frequencies_hz;
    setup.actor = context_.actor("plane characterisation from the desktop application");
    running_frequencies_ = setup.frequencies_hz;
    running_plane_ = plane_->currentData().toString();
    log_->clear();
    reset_progress_plot();
    progress_->setRange(0, 3 * static_cast<int>(running_frequencies_.size()));
    progress_->setValue(0);
    status_->setText(tr("Starting…"));
    instruction_->setText(tr("Preparing…"));
    held_ = false;
    pausing_ = false;
    pause_->setText(tr("&Pause"));
    set_running_controls(true);
    steps_->setCurrentIndex(RunStep);
    if (!runner_->start_characterisation(
            [setup](store::Database& db, const session::SequencerHooks& hooks,
                    session::SequencerControl& control) {
                return characterise(db, setup, hooks, control);
            })) {
        status_->setText(tr("A characterisation is already running."));
    }
}

void CharacterisationWizard::reset_progress_plot() {
    measured_ = 0;
    rejected_ = 0;
    for (int g = 0; g < sweep_plot_->graphCount(); ++g) {
        sweep_plot_->graph(g)->data()->clear();
    }
    for (int a = 0; a < 3; ++a) {
        for (double f : running_frequencies_) {
            sweep_plot_->graph(planned_graph)->addData(f, 3 - a);
        }
    }
    if (!running_frequencies_.empty()) {
        const auto [lo, hi] =
            std::minmax_element(running_frequencies_.begin(), running_frequencies_.end());
        sweep_plot_->xAxis->setRange(*lo / 1.5, *hi * 1.5);
    }
    sweep_plot_->replot(QCustomPlot::rpQueuedReplot);
}

void CharacterisationWizard::mark_measured(int done, int rejected) {
    const int nf = static_cast<int>(running_frequencies_.size());
    if (nf == 0) {
        return;
    }
    const auto place = [this, nf](int index) {
        return std::pair{running_frequencies_[static_cast<std::size_t>(index % nf)],
                         3.0 - index / nf};
    };
    done = std::min(done, 3 * nf);
    for (; measured_ < done; ++measured_) {
        const auto [f, row] = place(measured_);
        sweep_plot_->graph(measured_graph)->addData(f, row);
    }
    for (; rejected_ < rejected && measured_ < 3 * nf; ++rejected_) {
        const auto [f, row] = place(measured_); // the point being measured again
        sweep_plot_->graph(rejected_graph)->addData(f, row);
    }
    sweep_plot_->replot(QCustomPlot::rpQueuedReplot);
}

void CharacterisationWizard::set_running_controls(bool running) {
    done_->setEnabled(false);
    later_->setEnabled(false);
    pause_->setEnabled(running && !pausing_); // a pause asked for during a prompt stays asked
    abort_->setEnabled(running);
}

void CharacterisationWizard::on_prompt(const session::Prompt& prompt) {
    if (prompt.kind != session::Prompt::Kind::aim_laser) {
        instruction_->setText(q(prompt.text));
    } else {
        aim_->set_aim(q(prompt.plane_id), prompt.tilt_deg, prompt.aim);
        instruction_->setText(tr("Aim the laser vibrometer at plane %1 along %2, on the target at "
                                 "the MEMS position. The reference accelerometer stays on the "
                                 "table.")
                                  .arg(q(prompt.plane_id), axis_name(prompt.aim)));
    }
    done_->setEnabled(true);
    later_->setEnabled(true);
    done_->setFocus();
}

void CharacterisationWizard::on_progress(const session::Progress& p) {
    progress_->setRange(0, std::max(1, p.total));
    progress_->setValue(p.done);
    mark_measured(p.done, p.rejected);
    if (held_ || pausing_) {
        return; // keep saying it is paused, or pausing
    }
    QString text = tr("%1 of %2 points").arg(p.done).arg(p.total);
    if (!p.point.empty()) {
        text += QStringLiteral(" — ") + q(p.point);
    }
    if (p.remaining_s) {
        text += tr(", about %1 left").arg(duration(*p.remaining_s));
    }
    status_->setText(text);
}

void CharacterisationWizard::on_finished(const RunEnd& end) {
    held_ = false;
    pausing_ = false;
    set_running_controls(false);
    result_->set_planes({});
    result_->setVisible(false);
    if (!end.ok) {
        outcome_->setText(tr("<b>The characterisation stopped.</b> %1 Nothing was stored; "
                             "characterise the plane again.")
                              .arg(end.error.toHtmlEscaped()));
    } else if (end.outcome == session::RunOutcome::aborted) {
        outcome_->setText(tr("<b>The characterisation was aborted.</b> Nothing was stored; the "
                             "plane keeps its previous characterisation."));
    } else if (end.outcome == session::RunOutcome::paused) {
        outcome_->setText(tr("<b>The characterisation was stopped</b> when the laser could not "
                             "be aimed. Nothing was stored; start again when ready."));
    } else {
        mark_measured(3 * static_cast<int>(running_frequencies_.size()), rejected_);
        progress_->setValue(progress_->maximum());
        auto stored = store::get_plane_characterisation(context_.db(), end.characterisation_id);
        if (stored) {
            result_->set_planes({{running_plane_, stored->characterisation}});
            result_->setVisible(true);
            outcome_->setText(tr("<b>Plane %1 is characterised</b> at %n frequencies; this is now "
                                 "its current characterisation.",
                                 nullptr, static_cast<int>(stored->characterisation.points.size()))
                                  .arg(running_plane_));
        } else {
            outcome_->setText(tr("<b>The characterisation was stored</b>, but it cannot be read "
                                 "back: %1")
                                  .arg(q(stored.error().message).toHtmlEscaped()));
        }
        emit characterised(end.characterisation_id);
    }
    steps_->setCurrentIndex(EndStep);
    emit context_.databaseChanged();
}

} // namespace triaxcal::ui
