// Home (home_page.hpp).
#include "home_page.hpp"

#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QDate>
#include <QDateTime>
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
        } else if (*r.days_left < 0) {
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
            warnings_->addItem(tr("Plane %1 has no characterisation: it is characterised before "
                                  "its first calibration.")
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

} // namespace triaxcal::ui
