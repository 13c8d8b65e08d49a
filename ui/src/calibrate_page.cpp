// The guided calibration (calibrate_page.hpp).
#include "calibrate_page.hpp"

#include "live_plots.hpp"
#include "mounting_view.hpp"
#include "plan_editor.hpp"

#include <triaxcal/rig/rig.hpp>
#include <triaxcal/session/calibration_setup.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QUuid>
#include <QVBoxLayout>

#include <cmath>

namespace triaxcal::ui {

namespace {

QString duration(double s) {
    const auto total = static_cast<long long>(std::llround(s));
    return total >= 60 ? CalibratePage::tr("%1 min %2 s").arg(total / 60).arg(total % 60)
                       : CalibratePage::tr("%1 s").arg(total);
}

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

/// Resumes session `id` on a bench built from the rig configuration stored with it.
CalibrationRunner::Job resume_job(std::int64_t id, store::Actor actor) {
    return [id, actor](store::Database& db, const session::SequencerHooks& hooks,
                       session::SequencerControl& control) -> Result<session::DemoRun> {
        auto s = store::get_session(db, id);
        if (!s) {
            return s.error();
        }
        const QJsonObject json =
            QJsonDocument::fromJson(QByteArray::fromStdString(s->rig_config_json)).object();
        auto config =
            rig::rig_config_from_json(json, QStringLiteral("the session's rig configuration"));
        if (!config) {
            return config.error();
        }
        auto bench = rig::Rig::create(*config, QStringLiteral("the session's rig configuration"));
        if (!bench) {
            return bench.error();
        }
        auto report = session::run_calibration(**bench, db, actor, id, hooks, control);
        if (!report) {
            return report.error();
        }
        session::DemoRun run;
        run.session_id = id;
        run.resumed = true;
        run.report = *report;
        return run;
    };
}

/// Creates the session the operator set up, then runs it as a resumed one would be run: on a
/// bench built from the rig configuration stored with it.
CalibrationRunner::Job new_session_job(session::CalibrationRequest request, store::Actor actor) {
    return [request, actor](store::Database& db, const session::SequencerHooks& hooks,
                            session::SequencerControl& control) -> Result<session::DemoRun> {
        auto id = session::create_calibration_session(db, actor, request);
        if (!id) {
            return id.error();
        }
        auto run = resume_job(*id, actor)(db, hooks, control);
        if (run) {
            run->resumed = false;
        }
        return run;
    };
}

} // namespace

CalibratePage::CalibratePage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context),
      runner_(new CalibrationRunner(context.database_path(), this)) {
    setObjectName(QStringLiteral("calibratePage"));
    auto* outer = new QVBoxLayout(this);
    steps_ = new QStackedWidget(this);
    steps_->setObjectName(QStringLiteral("calibrateSteps"));
    outer->addWidget(steps_);

    // ---- step 1: what is calibrated, against what, how
    auto* setup = new QWidget(steps_);
    auto* setup_layout = new QVBoxLayout(setup);
    auto* title = new QLabel(tr("<h2>New calibration</h2>"), setup);
    setup_layout->addWidget(title);
    auto* form = new QFormLayout;
    device_ = new QComboBox(setup);
    device_->setObjectName(QStringLiteral("deviceCombo"));
    customer_ = new QComboBox(setup);
    customer_->setObjectName(QStringLiteral("customerCombo"));
    reference_ = new QComboBox(setup);
    reference_->setObjectName(QStringLiteral("referenceCombo"));
    plan_ = new PlanEditor(context_, setup);
    temperature_ = new QDoubleSpinBox(setup);
    temperature_->setObjectName(QStringLiteral("temperatureSpin"));
    temperature_->setRange(10.0, 40.0);
    temperature_->setDecimals(1);
    temperature_->setValue(23.0);
    temperature_->setSuffix(tr(" °C"));
    humidity_ = new QDoubleSpinBox(setup);
    humidity_->setObjectName(QStringLiteral("humiditySpin"));
    humidity_->setRange(0.0, 100.0);
    humidity_->setDecimals(0);
    humidity_->setValue(45.0);
    humidity_->setSuffix(tr(" %RH"));
    form->addRow(tr("&Device under test:"), device_);
    form->addRow(tr("C&ustomer:"), customer_);
    form->addRow(tr("&Reference sensor:"), reference_);
    form->addRow(tr("&Plan:"), plan_);
    form->addRow(tr("&Temperature:"), temperature_);
    form->addRow(tr("&Humidity:"), humidity_);
    setup_layout->addLayout(form);
    setup_message_ = new QLabel(setup);
    setup_message_->setObjectName(QStringLiteral("setupMessage"));
    setup_message_->setWordWrap(true);
    setup_layout->addWidget(setup_message_);
    start_ = new QPushButton(tr("&Start the calibration"), setup);
    start_->setObjectName(QStringLiteral("startButton"));
    start_->setDefault(true);
    setup_layout->addWidget(start_, 0, Qt::AlignLeft);
    setup_layout->addStretch(1);
    steps_->addWidget(setup);

    // ---- step 2: mounting prompts and the sweep
    auto* run = new QWidget(steps_);
    auto* run_layout = new QVBoxLayout(run);
    auto* prompt_box = new QGroupBox(tr("Operator"), run);
    auto* prompt_layout = new QHBoxLayout(prompt_box);
    mounting_ = new MountingView(prompt_box);
    prompt_layout->addWidget(mounting_, 2);
    auto* prompt_side = new QVBoxLayout;
    instruction_ = new QLabel(tr("Preparing…"), prompt_box);
    instruction_->setObjectName(QStringLiteral("instructionLabel"));
    instruction_->setWordWrap(true);
    prompt_done_ = new QPushButton(tr("&Done, continue"), prompt_box);
    prompt_done_->setObjectName(QStringLiteral("promptDoneButton"));
    prompt_later_ = new QPushButton(tr("&Not now (pause)"), prompt_box);
    prompt_later_->setObjectName(QStringLiteral("promptLaterButton"));
    prompt_side->addWidget(instruction_);
    prompt_side->addWidget(prompt_done_);
    prompt_side->addWidget(prompt_later_);
    prompt_side->addStretch(1);
    prompt_layout->addLayout(prompt_side, 1);
    run_layout->addWidget(prompt_box);

    auto* bar = new QHBoxLayout;
    progress_ = new QProgressBar(run);
    progress_->setObjectName(QStringLiteral("sweepProgress"));
    status_ = new QLabel(run);
    status_->setObjectName(QStringLiteral("statusLabel"));
    pause_ = new QPushButton(tr("&Pause"), run);
    pause_->setObjectName(QStringLiteral("pauseButton"));
    abort_ = new QPushButton(tr("&Abort"), run);
    abort_->setObjectName(QStringLiteral("abortButton"));
    bar->addWidget(progress_, 2);
    bar->addWidget(status_, 2);
    bar->addWidget(pause_);
    bar->addWidget(abort_);
    run_layout->addLayout(bar);

    auto* split = new QSplitter(Qt::Horizontal, run);
    plots_ = new LivePlots(split);
    log_ = new QListWidget(split);
    log_->setObjectName(QStringLiteral("runLog"));
    split->addWidget(plots_);
    split->addWidget(log_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    run_layout->addWidget(split, 1);
    steps_->addWidget(run);

    // ---- step 3: the end
    auto* done = new QWidget(steps_);
    auto* done_layout = new QVBoxLayout(done);
    outcome_ = new QLabel(done);
    outcome_->setObjectName(QStringLiteral("outcomeLabel"));
    outcome_->setWordWrap(true);
    show_results_ = new QPushButton(tr("Show the &results"), done);
    show_results_->setObjectName(QStringLiteral("showResultsButton"));
    resume_ = new QPushButton(tr("&Continue the calibration"), done);
    resume_->setObjectName(QStringLiteral("resumeButton"));
    given_up_ = new QLabel(done);
    given_up_->setObjectName(QStringLiteral("givenUpLabel"));
    given_up_->setWordWrap(true);
    remeasure_ = new QPushButton(tr("Re-&measure the given-up points"), done);
    remeasure_->setObjectName(QStringLiteral("remeasureButton"));
    auto* again = new QPushButton(tr("&New calibration"), done);
    again->setObjectName(QStringLiteral("newCalibrationButton"));
    auto* end_box = new QGroupBox(tr("Environmental conditions at the end"), done);
    auto* end_form = new QFormLayout(end_box);
    end_temperature_ = new QDoubleSpinBox(end_box);
    end_temperature_->setObjectName(QStringLiteral("endTemperatureSpin"));
    end_temperature_->setRange(10.0, 40.0);
    end_temperature_->setDecimals(1);
    end_temperature_->setSuffix(tr(" °C"));
    end_humidity_ = new QDoubleSpinBox(end_box);
    end_humidity_->setObjectName(QStringLiteral("endHumiditySpin"));
    end_humidity_->setRange(0.0, 100.0);
    end_humidity_->setDecimals(0);
    end_humidity_->setSuffix(tr(" %RH"));
    record_end_ = new QPushButton(tr("Record the con&ditions"), end_box);
    record_end_->setObjectName(QStringLiteral("recordEndConditionsButton"));
    end_message_ = new QLabel(end_box);
    end_message_->setObjectName(QStringLiteral("endConditionsMessage"));
    end_message_->setWordWrap(true);
    end_form->addRow(tr("T&emperature:"), end_temperature_);
    end_form->addRow(tr("H&umidity:"), end_humidity_);
    end_form->addRow(record_end_, end_message_);
    done_layout->addWidget(outcome_);
    done_layout->addWidget(end_box);
    done_layout->addWidget(show_results_, 0, Qt::AlignLeft);
    done_layout->addWidget(resume_, 0, Qt::AlignLeft);
    done_layout->addWidget(given_up_);
    done_layout->addWidget(remeasure_, 0, Qt::AlignLeft);
    done_layout->addWidget(again, 0, Qt::AlignLeft);
    done_layout->addStretch(1);
    steps_->addWidget(done);

    connect(start_, &QPushButton::clicked, this, &CalibratePage::start);
    connect(prompt_done_, &QPushButton::clicked, this, [this] {
        set_running_controls(true);
        instruction_->setText(tr("Measuring…"));
        runner_->answer_prompt(true);
    });
    connect(prompt_later_, &QPushButton::clicked, this, [this] { runner_->answer_prompt(false); });
    connect(pause_, &QPushButton::clicked, this, [this] {
        runner_->request_pause();
        pause_->setEnabled(false);
        status_->setText(tr("Pausing after the point being measured…"));
    });
    connect(abort_, &QPushButton::clicked, this, [this] { runner_->request_abort(); });
    connect(show_results_, &QPushButton::clicked, this, [this] {
        if (evaluation_) {
            emit resultsReady(evaluation_);
        }
    });
    connect(resume_, &QPushButton::clicked, this, [this] { resume(session_id_); });
    connect(remeasure_, &QPushButton::clicked, this, &CalibratePage::remeasure_given_up);
    connect(again, &QPushButton::clicked, this, [this] {
        refresh();
        steps_->setCurrentIndex(0);
    });
    connect(runner_, &CalibrationRunner::prompted, this, &CalibratePage::on_prompt);
    connect(runner_, &CalibrationRunner::progressed, this, &CalibratePage::on_progress);
    connect(runner_, &CalibrationRunner::logged, this, [this](const QString& line) {
        log_->addItem(line);
        log_->scrollToBottom();
    });
    connect(runner_, &CalibrationRunner::pointRecorded, this, [this](const PointView& p) {
        plots_->add_point(p);
        if (!p.accepted) {
            log_->addItem(tr("%1 ω=%2° at %3 Hz, attempt %4 rejected: %5")
                              .arg(p.plane)
                              .arg(p.rotation_deg)
                              .arg(p.frequency_hz)
                              .arg(p.attempt)
                              .arg(p.reject_reason));
        }
    });
    connect(runner_, &CalibrationRunner::evaluating, this, [this](double f, int i, int n) {
        status_->setText(tr("Evaluating %1 Hz (%2 of %3)…").arg(f).arg(i + 1).arg(n));
        progress_->setRange(0, n);
        progress_->setValue(i);
    });
    connect(runner_, &CalibrationRunner::finished, this, &CalibratePage::on_finished);
    connect(reference_, &QComboBox::currentIndexChanged, this, &CalibratePage::check_reference);
    connect(plan_, &PlanEditor::planChanged, this, &CalibratePage::check_can_start);
    connect(device_, &QComboBox::currentIndexChanged, this, &CalibratePage::check_can_start);
    connect(record_end_, &QPushButton::clicked, this, &CalibratePage::record_end_conditions);
    refresh();
}

bool CalibratePage::running() const {
    return runner_->running();
}

namespace {
constexpr int days_left_role = Qt::UserRole + 1;
}

void CalibratePage::check_reference() {
    // Due today counts as overdue, as the sequencer counts it (due_on <= today is refused).
    reference_overdue_ =
        reference_->count() > 0 && reference_->currentData(days_left_role).toInt() <= 0;
    check_can_start();
}

void CalibratePage::check_can_start() {
    // With real instruments the records must exist already: the device, the reference's
    // certificate, and (checked when the session starts) characterised planes.
    const bool simulated = context_.rig_config().fully_simulated();
    const bool records =
        simulated || (device_->currentData().isValid() && reference_->currentData().isValid());
    start_->setEnabled(records && !reference_overdue_ && plan_->valid());
    if (!records) {
        setup_message_->setText(tr("With real instruments, choose a device and a reference "
                                   "sensor entered under Devices and customers and Reference "
                                   "sensors."));
    } else if (reference_overdue_) {
        setup_message_->setText(tr("This reference sensor is past its due date: have it "
                                   "recalibrated and enter its new certificate under "
                                   "Reference sensors, or choose another."));
    } else {
        setup_message_->clear();
    }
}

void CalibratePage::show_given_up() {
    auto progress = session_id_ != 0 ? store::session_progress(context_.db(), session_id_)
                                     : Result<store::SessionProgress>(store::SessionProgress{});
    const int given_up = progress ? progress->given_up : 0;
    given_up_->setVisible(given_up > 0);
    remeasure_->setVisible(given_up > 0);
    if (given_up > 0) {
        given_up_->setText(tr("%1 point(s) of this calibration were given up after every "
                              "attempt was rejected (the log above says why). Once the cause "
                              "is fixed, they can be measured again: one more attempt each.")
                               .arg(given_up));
    }
}

void CalibratePage::remeasure_given_up() {
    auto reopened = store::remeasure_given_up_points(
        context_.db(), context_.actor("given-up points re-measured from the calibration wizard"),
        session_id_);
    if (!reopened) {
        given_up_->setText(
            tr("They cannot be measured again: %1").arg(q(reopened.error().message)));
        remeasure_->setVisible(false);
        return;
    }
    emit context_.databaseChanged();
    resume(session_id_);
}

void CalibratePage::record_end_conditions() {
    store::ConditionsReading reading;
    reading.session_id = session_id_;
    reading.stage = store::ConditionsStage::end;
    reading.temperature_c = end_temperature_->value();
    reading.relative_humidity_percent = end_humidity_->value();
    auto id =
        store::record_conditions(context_.db(), context_.actor("conditions at the end"), reading);
    end_message_->setText(id ? tr("Recorded.") : tr("Not recorded: %1").arg(q(id.error().message)));
    record_end_->setEnabled(!id);
}

void CalibratePage::refresh() {
    if (running()) {
        return;
    }
    store::Database& db = context_.db();
    const rig::sim::SimConfig sim = session::demo_sim_config(1, db.today());
    device_->clear();
    auto devices = store::list_devices(db);
    for (const auto& d : devices ? *devices : std::vector<store::Device>{}) {
        device_->addItem(q(d.manufacturer + " " + d.model + " " + d.serial),
                         QVariant::fromValue(d.id));
    }
    if (device_->count() == 0) {
        device_->addItem(tr("%1 %2 (the simulated rig's MEMS, entered at start)")
                             .arg(q(sim.mems.identity.vendor), q(sim.mems.identity.part)));
    }
    customer_->clear();
    customer_->addItem(tr("(none: the laboratory's own)"));
    auto customers = store::list_customers(db);
    for (const auto& c : customers ? *customers : std::vector<store::Customer>{}) {
        customer_->addItem(q(c.name), QVariant::fromValue(c.id));
    }
    reference_->clear();
    reference_overdue_ = false;
    auto due = store::list_reference_sensors_due(db, db.today(), 365 * 100);
    for (const auto& r : due ? *due : std::vector<store::ReferenceDue>{}) {
        const QString when = r.due_on ? tr("due %1").arg(q(*r.due_on)) : tr("no calibration");
        reference_->addItem(q(r.sensor.model + " " + r.sensor.serial) + " — " + when,
                            r.calibration_id ? QVariant::fromValue(*r.calibration_id) : QVariant());
        reference_->setItemData(reference_->count() - 1,
                                QVariant::fromValue(r.days_left.value_or(-1)), days_left_role);
    }
    if (reference_->count() == 0) {
        reference_->addItem(tr("%1 %2 (the simulated reference, entered at start)")
                                .arg(q(sim.reference.model), q(sim.reference.serial)));
        reference_->setItemData(0, QVariant::fromValue(365), days_left_role);
    }
    plan_->refresh();
    plan_->choose(context_.fast_sweep() ? 1 : 0);
    check_reference();
}

void CalibratePage::start() {
    if (reference_overdue_) {
        return;
    }
    session::DemoOptions options;
    options.seed = 1;
    // A new session each time (the tag is never reused); an interrupted one is continued from
    // Home or from step 3, by its id.
    options.tag = "gui " + QUuid::createUuid().toString(QUuid::WithoutBraces).toStdString();
    options.actor = context_.actor("calibration from the desktop application");
    if (device_->currentData().isValid()) {
        options.device_id = device_->currentData().toLongLong();
    }
    if (customer_->currentData().isValid()) {
        options.customer_id = customer_->currentData().toLongLong();
    }
    if (reference_->currentData().isValid()) {
        options.reference_calibration_id = reference_->currentData().toLongLong();
    }
    options.plan = plan_->plan();
    store::ConditionsReading conditions;
    conditions.temperature_c = temperature_->value();
    conditions.relative_humidity_percent = humidity_->value();
    options.conditions = conditions;
    end_temperature_->setValue(temperature_->value());
    end_humidity_->setValue(humidity_->value());
    record_end_->setEnabled(true);
    end_message_->clear();
    log_->clear();
    log_->addItem(
        tr("Environment: %1 °C, %2 %RH").arg(temperature_->value()).arg(humidity_->value()));
    if (!context_.rig_config().fully_simulated()) {
        if (!options.device_id || !options.reference_calibration_id) {
            return; // check_can_start says what is missing
        }
        session::CalibrationRequest request;
        request.device_id = *options.device_id;
        request.customer_id = options.customer_id;
        request.reference_calibration_id = *options.reference_calibration_id;
        request.operator_id = context_.user() ? context_.user()->id : 0;
        request.plan = *options.plan;
        request.rig_config = context_.rig_config();
        request.conditions = options.conditions;
        log_->addItem(tr("On the bench configured under Settings"));
        start_job(new_session_job(std::move(request), *options.actor));
        return;
    }
    start_job([options](store::Database& db, const session::SequencerHooks& hooks,
                        session::SequencerControl& control) {
        return session::run_demo(db, options, hooks, control);
    });
}

void CalibratePage::resume(std::int64_t session_id) {
    session_id_ = session_id;
    log_->clear();
    log_->addItem(tr("Continuing the calibration from its last committed point"));
    start_job(
        resume_job(session_id, context_.actor("calibration resumed from the desktop application")));
}

void CalibratePage::start_job(CalibrationRunner::Job job) {
    plots_->clear();
    evaluation_.reset();
    progress_->setRange(0, 0);
    status_->setText(tr("Starting…"));
    instruction_->setText(tr("Preparing…"));
    set_running_controls(true);
    steps_->setCurrentIndex(1);
    session::EvaluationOptions evaluation;
    evaluation.trials = 100'000;
    if (!runner_->start(std::move(job), context_.actor("calibration"), true, evaluation)) {
        status_->setText(tr("A calibration is already running."));
    }
}

void CalibratePage::set_running_controls(bool running) {
    prompt_done_->setEnabled(false);
    prompt_later_->setEnabled(false);
    pause_->setEnabled(running);
    abort_->setEnabled(running);
}

void CalibratePage::on_prompt(const session::Prompt& prompt) {
    instruction_->setText(q(prompt.text));
    if (prompt.kind == session::Prompt::Kind::mount_position) {
        mounting_->set_position(q(prompt.plane_id), prompt.tilt_deg, prompt.rotation_deg);
    }
    prompt_done_->setEnabled(true);
    prompt_later_->setEnabled(true);
    prompt_done_->setFocus();
}

void CalibratePage::on_progress(const session::Progress& p) {
    progress_->setRange(0, std::max(1, p.total));
    progress_->setValue(p.done);
    QString text = p.stage == "calibrating"
                       ? tr("%1 of %2 points").arg(p.done).arg(p.total)
                       : tr("%1: %2 of %3").arg(q(p.stage)).arg(p.done).arg(p.total);
    if (!p.point.empty()) {
        text += QStringLiteral(" — ") + q(p.point);
    }
    if (p.remaining_s) {
        text += tr(", about %1 left").arg(duration(*p.remaining_s));
    }
    status_->setText(text);
}

void CalibratePage::on_finished(const RunEnd& end) {
    set_running_controls(false);
    session_id_ = end.session_id;
    record_end_->parentWidget()->setVisible(session_id_ != 0);
    evaluation_ = end.evaluation;
    show_results_->setVisible(static_cast<bool>(evaluation_));
    resume_->setVisible(end.ok && end.outcome == session::RunOutcome::paused);
    show_given_up();
    if (!end.ok) {
        outcome_->setText(tr("<b>The calibration stopped.</b> %1").arg(end.error.toHtmlEscaped()));
    } else {
        switch (end.outcome) {
        case session::RunOutcome::completed:
            outcome_->setText(tr("<b>The calibration is complete.</b> Every point is recorded "
                                 "and the results are evaluated."));
            break;
        case session::RunOutcome::paused:
            outcome_->setText(tr("<b>The calibration is paused</b> (%1). Everything measured so "
                                 "far is kept; continue when ready.")
                                  .arg(end.reason.toHtmlEscaped()));
            break;
        case session::RunOutcome::aborted:
            outcome_->setText(tr("<b>The calibration was aborted.</b> The points measured are "
                                 "kept in the database."));
            break;
        }
    }
    if (evaluation_) {
        progress_->setValue(progress_->maximum());
        status_->setText(tr("Recorded and evaluated."));
    }
    steps_->setCurrentIndex(2);
    emit context_.databaseChanged();
}

} // namespace triaxcal::ui
