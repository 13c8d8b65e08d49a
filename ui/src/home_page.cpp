// Home (home_page.hpp).
#include "home_page.hpp"

#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/users.hpp>

#include <QDate>
#include <QDateTime>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace triaxcal::ui {

namespace {

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

QListWidget* list_in_box(QWidget* parent, QVBoxLayout* layout, const QString& title,
                         const QString& name) {
    auto* box = new QGroupBox(title, parent);
    auto* box_layout = new QVBoxLayout(box);
    auto* list = new QListWidget(box);
    list->setObjectName(name);
    box_layout->addWidget(list);
    layout->addWidget(box, 1);
    return list;
}

} // namespace

HomePage::HomePage(AppContext& context, QWidget* parent) : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("homePage"));
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    greeting_ = new QLabel(this);
    greeting_->setObjectName(QStringLiteral("greetingLabel"));
    auto* start = new QPushButton(tr("&New calibration"), this);
    start->setObjectName(QStringLiteral("homeNewCalibrationButton"));
    top->addWidget(greeting_, 1);
    top->addWidget(start);
    layout->addLayout(top);
    getting_started_ = build_getting_started();
    layout->addWidget(getting_started_);
    resumable_ = list_in_box(this, layout, tr("Continue"), QStringLiteral("resumableList"));
    recent_ = list_in_box(this, layout, tr("Recent calibrations"), QStringLiteral("recentList"));
    warnings_ = list_in_box(this, layout, tr("Warnings"), QStringLiteral("warningsList"));

    connect(start, &QPushButton::clicked, this, &HomePage::newCalibrationRequested);
    connect(resumable_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        emit continueRequested(item->data(Qt::UserRole).toLongLong());
    });
    connect(recent_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        emit resultsRequested(item->data(Qt::UserRole).toLongLong());
    });
    connect(&context_, &AppContext::databaseChanged, this, &HomePage::refresh);
    connect(&context_, &AppContext::userChanged, this, &HomePage::refresh);
    refresh();
}

void HomePage::refresh() {
    store::Database& db = context_.db();
    const auto& user = context_.user();
    greeting_->setText(user ? tr("<h2>Welcome, %1</h2>").arg(q(user->full_name).toHtmlEscaped())
                            : tr("<h2>Welcome</h2>"));
    // The bench as Settings saved it (the simulated rig when nothing was), read once: the
    // checklist and the warnings say what to do on it.
    const Result<rig::RigConfig> saved_bench = stored_rig_config(db);
    const bool simulated_bench = !saved_bench || saved_bench->fully_simulated();
    refresh_getting_started(saved_bench);

    resumable_->clear();
    store::SessionFilter open;
    open.states = {store::SessionState::running, store::SessionState::paused,
                   store::SessionState::failed};
    auto sessions = store::list_sessions(db, open);
    for (const auto& s : sessions ? *sessions : std::vector<store::SessionSummary>{}) {
        const int done = s.progress.accepted + s.progress.given_up;
        auto* item = new QListWidgetItem(tr("Continue the calibration of %1, %2 of %3 points done")
                                             .arg(q(s.device_label))
                                             .arg(done)
                                             .arg(s.progress.planned),
                                         resumable_);
        item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(s.session.id));
        if (!s.session.state_reason.empty()) {
            item->setToolTip(q(s.session.state_reason));
        }
    }
    if (resumable_->count() == 0) {
        resumable_->addItem(tr("No calibration is waiting to be continued."));
        resumable_->item(0)->setFlags(Qt::NoItemFlags);
    }

    recent_->clear();
    store::SessionFilter completed;
    completed.states = {store::SessionState::completed};
    completed.limit = 10;
    auto done = store::list_sessions(db, completed);
    for (const auto& s : done ? *done : std::vector<store::SessionSummary>{}) {
        auto* item = new QListWidgetItem(
            tr("%1, completed %2")
                .arg(q(s.device_label))
                .arg(QDateTime::fromString(q(s.session.finished_at.value_or("")), Qt::ISODateWithMs)
                         .toLocalTime()
                         .toString(QStringLiteral("yyyy-MM-dd HH:mm"))),
            recent_);
        item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(s.session.id));
    }

    warnings_->clear();
    const std::string today = db.today();
    auto due = store::list_reference_sensors_due(db, today, reference_warning_days);
    for (const auto& r : due ? *due : std::vector<store::ReferenceDue>{}) {
        const QString sensor = q(r.sensor.model + " " + r.sensor.serial);
        if (!r.days_left) {
            warnings_->addItem(tr("Reference sensor %1 has no valid calibration.").arg(sensor));
        } else if (*r.days_left <= 0) { // due today is due: the sequencer refuses it
            warnings_->addItem(tr("Reference sensor %1 was due for calibration on %2: it cannot be "
                                  "used until it is recalibrated.")
                                   .arg(sensor, q(r.due_on.value_or(""))));
        } else {
            warnings_->addItem(tr("Reference sensor %1 is due for calibration in %n day(s), on %2.",
                                  nullptr, *r.days_left)
                                   .arg(sensor, q(r.due_on.value_or(""))));
        }
    }
    auto planes = store::list_plane_status(db);
    const QDate now = QDate::fromString(q(today), Qt::ISODate);
    for (const auto& p : planes ? *planes : std::vector<store::PlaneStatus>{}) {
        const QString code = q(p.plane.code);
        if (!p.measured_at) {
            warnings_->addItem(
                (simulated_bench
                     ? tr("Plane %1 has no characterisation: it is characterised before its "
                          "first calibration.")
                     : tr("Plane %1 has no characterisation: characterise it under Planes "
                          "before a calibration uses it."))
                    .arg(code));
            continue;
        }
        const QDate measured = QDate::fromString(q(p.measured_at->substr(0, 10)), Qt::ISODate);
        if (measured.isValid() && measured.daysTo(now) > characterisation_warning_days) {
            warnings_->addItem(tr("Plane %1 was last characterised on %2, over a year ago.")
                                   .arg(code, measured.toString(Qt::ISODate)));
        }
    }
    if (warnings_->count() == 0) {
        warnings_->addItem(tr("Nothing needs attention."));
    }
}

// Getting started --------------------------------------------------------------------------------

namespace {

/// The instrument kinds as Settings names them, for "which instruments are configured".
QString instrument_name(rig::InstrumentKind kind) {
    switch (kind) {
    case rig::InstrumentKind::exciter:
        return HomePage::tr("exciter");
    case rig::InstrumentKind::daq:
        return HomePage::tr("DAQ");
    case rig::InstrumentKind::vibrometer:
        return HomePage::tr("vibrometer");
    case rig::InstrumentKind::mems_board:
        return HomePage::tr("MEMS board");
    case rig::InstrumentKind::fixture:
        break;
    }
    return HomePage::tr("planes and mounting");
}

constexpr std::array<rig::InstrumentKind, 5> instrument_kinds{
    rig::InstrumentKind::exciter, rig::InstrumentKind::daq, rig::InstrumentKind::vibrometer,
    rig::InstrumentKind::mems_board, rig::InstrumentKind::fixture};

bool is_role(const std::optional<store::User>& user, store::Role role) {
    return user && user->active && user->role == role;
}

} // namespace

QGroupBox* HomePage::build_getting_started() {
    auto* box = new QGroupBox(tr("Getting started"), this);
    box->setObjectName(QStringLiteral("gettingStartedBox"));
    auto* layout = new QVBoxLayout(box);
    auto* intro = new QLabel(tr("What a new laboratory does before its first calibration. This "
                                "list disappears once a calibration has been completed."),
                             box);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto* grid = new QGridLayout;
    grid->setColumnStretch(2, 1);
    grid->setHorizontalSpacing(12);
    layout->addLayout(grid);

    struct Definition {
        const char* key;
        QString title;
        QString button;
    };
    const std::array<Definition, StepCount> definitions{{
        {"bench", tr("The bench"), tr("Settings")},
        {"reference", tr("A reference sensor"), tr("Reference sensors")},
        {"users", tr("Operators and metrologists"), tr("Users")},
        {"device", tr("The device and its customer"), tr("Devices and customers")},
        {"calibration", tr("The first calibration"), tr("Calibrate")},
    }};
    for (int i = 0; i < StepCount; ++i) {
        const Definition& d = definitions[static_cast<std::size_t>(i)];
        const QString key = QString::fromLatin1(d.key);
        StepRow& row = steps_[static_cast<std::size_t>(i)];
        row.state = new QLabel(box);
        row.state->setObjectName(key + QStringLiteral("StepState"));
        auto* title = new QLabel(QStringLiteral("%1. %2").arg(i + 1).arg(d.title), box);
        QFont bold = title->font();
        bold.setBold(true);
        title->setFont(bold);
        row.detail = new QLabel(box);
        row.detail->setObjectName(key + QStringLiteral("StepDetail"));
        row.detail->setTextFormat(Qt::PlainText); // names from the database, never markup
        row.detail->setWordWrap(true);
        row.button = new QPushButton(d.button, box);
        row.button->setObjectName(key + QStringLiteral("StepButton"));
        grid->addWidget(row.state, i, 0, Qt::AlignTop);
        grid->addWidget(title, i, 1, Qt::AlignTop);
        grid->addWidget(row.detail, i, 2, Qt::AlignTop);
        grid->addWidget(row.button, i, 3, Qt::AlignTop);
    }
    connect(steps_[BenchStep].button, &QPushButton::clicked, this, &HomePage::settingsRequested);
    connect(steps_[ReferenceStep].button, &QPushButton::clicked, this,
            &HomePage::referencesRequested);
    connect(steps_[UsersStep].button, &QPushButton::clicked, this, &HomePage::usersRequested);
    connect(steps_[DeviceStep].button, &QPushButton::clicked, this, &HomePage::devicesRequested);
    connect(steps_[CalibrationStep].button, &QPushButton::clicked, this,
            &HomePage::newCalibrationRequested);
    return box;
}

void HomePage::set_step(Step step, bool done, const QString& detail) {
    StepRow& row = steps_[static_cast<std::size_t>(step)];
    row.state->setText(done ? tr("✓ Done") : tr("To do"));
    row.state->setProperty("done", done);
    QFont font = row.state->font();
    font.setBold(!done);
    row.state->setFont(font);
    row.detail->setText(detail);
}

void HomePage::refresh_getting_started(const Result<rig::RigConfig>& bench) {
    store::Database& db = context_.db();
    store::SessionFilter completed;
    completed.states = {store::SessionState::completed};
    completed.limit = 1;
    const auto done = store::list_sessions(db, completed);
    // Hidden only once a completed calibration is read: a database that cannot be read now
    // leaves the checklist shown.
    if (done && !done->empty()) {
        getting_started_->hide();
        return;
    }
    getting_started_->show();
    const auto& user = context_.user();
    const bool operator_only = !user || user->role == store::Role::operator_;
    const QString ask_metrologist =
        tr("A metrologist or an administrator does this; you are signed in as an operator.");

    // 1. The bench: what Settings saved (the simulated rig when nothing was).
    {
        QString detail;
        bool configured = false;
        if (!bench) {
            detail = tr("The saved bench cannot be read (%1): correct it under Settings.")
                         .arg(q(bench.error().message));
        } else if (bench->fully_simulated()) {
            detail = tr("The simulated rig is in use: it is the default until the instruments "
                        "are configured under Settings. Calibrations on it are demonstrations.");
        } else {
            configured = true;
            QStringList real;
            QStringList simulated;
            for (rig::InstrumentKind kind : instrument_kinds) {
                const std::string& driver = bench->backend(kind).driver;
                if (driver == "simulated") {
                    simulated << instrument_name(kind);
                } else {
                    real << tr("%1: %2").arg(instrument_name(kind), q(driver));
                }
            }
            detail = tr("Configured: %1.").arg(real.join(QStringLiteral(", ")));
            if (!simulated.isEmpty()) {
                detail += QLatin1Char(' ') +
                          tr("Still simulated: %1.").arg(simulated.join(QStringLiteral(", ")));
            }
        }
        if (!configured && operator_only) {
            detail += QLatin1Char(' ') + ask_metrologist;
        }
        set_step(BenchStep, configured, detail);
    }

    const bool simulated_bench = !bench || bench->fully_simulated();
    // 2. A reference sensor whose current calibration certificate is not past its due date.
    {
        const std::string today = db.today();
        auto sensors = store::list_reference_sensors_due(db, today, 365 * 100);
        std::optional<store::ReferenceDue> valid;
        bool any = false;
        for (const auto& r : sensors ? *sensors : std::vector<store::ReferenceDue>{}) {
            any = true;
            if (r.calibration_id && r.days_left && *r.days_left > 0) {
                valid = r;
                break;
            }
        }
        QString detail;
        if (valid) {
            auto calibration = store::get_reference_calibration(db, *valid->calibration_id);
            detail = tr("%1 %2, certificate %3, valid until %4.")
                         .arg(q(valid->sensor.model), q(valid->sensor.serial),
                              calibration ? q(calibration->certificate_number) : QString(),
                              q(valid->due_on.value_or("")));
        } else {
            detail = any ? tr("No reference sensor has a valid calibration certificate: enter "
                              "its new certificate (the sensitivity table) under Reference "
                              "sensors.")
                         : tr("Enter the reference accelerometer and its calibration "
                              "certificate (the sensitivity table) under Reference sensors.");
            if (simulated_bench) {
                detail += QLatin1Char(' ') + tr("On the simulated rig, the first calibration "
                                                "enters the simulated reference if there is none.");
            }
            if (operator_only) {
                detail += QLatin1Char(' ') + ask_metrologist;
            }
        }
        set_step(ReferenceStep, valid.has_value(), detail);
    }

    // 3. At least one operator and one metrologist besides the administrator.
    {
        auto users = store::list_users(db);
        int operators = 0;
        int metrologists = 0;
        QStringList administrators;
        for (const auto& u : users ? *users : std::vector<store::User>{}) {
            if (!u.active) {
                continue;
            }
            operators += u.role == store::Role::operator_ ? 1 : 0;
            metrologists += u.role == store::Role::metrologist ? 1 : 0;
            if (u.role == store::Role::administrator) {
                administrators << q(u.full_name.empty() ? u.username : u.full_name);
            }
        }
        const bool ok = operators > 0 && metrologists > 0;
        QString detail;
        if (ok) {
            detail = tr("Operators: %1; metrologists: %2.").arg(operators).arg(metrologists);
        } else {
            detail = tr("Add at least one operator, who runs the calibrations, and one "
                        "metrologist, who reviews and approves them, besides the "
                        "administrator.");
            if (operators > 0 || metrologists > 0) {
                detail += QLatin1Char(' ') + (operators == 0 ? tr("An operator is missing.")
                                                             : tr("A metrologist is missing."));
            }
            if (!is_role(user, store::Role::administrator)) {
                detail +=
                    QLatin1Char(' ') + (administrators.isEmpty()
                                            ? tr("Ask an administrator to add them.")
                                            : tr("Ask the administrator (%1) to add them.")
                                                  .arg(administrators.join(QStringLiteral(", "))));
            }
        }
        set_step(UsersStep, ok, detail);
    }

    // 4. The device to calibrate and its customer (none: the laboratory's own).
    {
        auto devices = store::list_devices(db);
        const bool any = devices && !devices->empty();
        QString detail;
        if (any) {
            const store::Device& d = devices->back();
            QString customer = tr("the laboratory's own");
            if (d.customer_id) {
                if (auto c = store::get_customer(db, *d.customer_id)) {
                    customer = tr("customer %1").arg(q(c->name));
                }
            }
            detail = tr("%1 %2 %3 (%4).")
                         .arg(q(d.manufacturer), q(d.model), q(d.serial), customer)
                         .simplified();
            if (devices->size() > 1) {
                detail += QLatin1Char(' ') +
                          tr("%n device(s) in all.", nullptr, static_cast<int>(devices->size()));
            }
        } else {
            detail = tr("Enter the accelerometer to calibrate under Devices and customers, with "
                        "its customer unless it is the laboratory's own.");
            if (simulated_bench) {
                detail += QLatin1Char(' ') + tr("On the simulated rig, the first calibration "
                                                "enters the simulated MEMS if there is none.");
            }
        }
        set_step(DeviceStep, any, detail);
    }

    // 5. The first calibration (done: the checklist is hidden).
    {
        store::SessionFilter open;
        open.states = {store::SessionState::running, store::SessionState::paused,
                       store::SessionState::failed};
        open.limit = 1;
        auto started = store::list_sessions(db, open);
        // The simulated bench characterises the planes a calibration needs as it goes; a real
        // bench needs them characterised first (calibration_setup.hpp refuses otherwise).
        QString detail =
            simulated_bench
                ? tr("Under Calibrate, choose the device, the reference sensor and the plan, "
                     "then follow the prompts. The planes are characterised with the laser "
                     "vibrometer during the calibration when they need it.")
                : tr("First characterise each plane the plan uses under Planes (the laser "
                     "vibrometer along x′, y′, z′); then, under Calibrate, choose the device, "
                     "the reference sensor and the plan, and follow the prompts.");
        if (started && !started->empty()) {
            detail += QLatin1Char(' ') +
                      tr("A calibration has been started: continue it from the list below.");
        }
        set_step(CalibrationStep, false, detail);
    }

    // Every screen opens for every role (MainWindow lists them all; a screen a role may not
    // edit says so), but only an administrator manages users: the others are told whom to ask.
    steps_[UsersStep].button->setVisible(is_role(user, store::Role::administrator));
}

} // namespace triaxcal::ui
