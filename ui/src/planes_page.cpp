// The plane library and characterisation screen (planes_page.hpp).
#include "planes_page.hpp"

#include "audit_view.hpp"
#include "characterisation_wizard.hpp"
#include "form_widgets.hpp"
#include "plane_plots.hpp"
#include "sign_in_page.hpp" // error labels, sentence()

#include <QDate>
#include <QDateTime>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace triaxcal::ui {

namespace {

constexpr int id_role = Qt::UserRole + 1;

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

QStandardItem* item(const QString& text) {
    auto* i = new QStandardItem(text);
    i->setEditable(false);
    return i;
}

/// measured_at (an ISO date, or a UTC date-time) as the user reads it: local time to the minute.
QString measured_text(const std::string& measured_at) {
    const QString s = q(measured_at);
    if (s.size() <= 10) {
        return s;
    }
    QDateTime t = QDateTime::fromString(s, Qt::ISODateWithMs);
    if (!t.isValid()) {
        t = QDateTime::fromString(s, Qt::ISODate);
    }
    return t.isValid() ? t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")) : s;
}

/// Days from the measurement (its UTC date) to today (the database's UTC date).
QString age_text(const std::string& measured_at, const std::string& today) {
    const QDate measured = QDate::fromString(q(measured_at).left(10), Qt::ISODate);
    const QDate now = QDate::fromString(q(today), Qt::ISODate);
    if (!measured.isValid() || !now.isValid()) {
        return {};
    }
    const auto days = static_cast<int>(measured.daysTo(now));
    return days <= 0 ? PlanesPage::tr("Today") : PlanesPage::tr("%n day(s)", nullptr, days);
}

QString frequencies_text(const engine::PlaneCharacterisation& c) {
    if (c.points.empty()) {
        return PlanesPage::tr("No points");
    }
    const auto [lo, hi] = std::minmax_element(
        c.points.begin(), c.points.end(),
        [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
    return PlanesPage::tr("%n frequencies, %1 Hz to %2 Hz", nullptr,
                          static_cast<int>(c.points.size()))
        .arg(lo->frequency_hz)
        .arg(hi->frequency_hz);
}

} // namespace

PlanesPage::PlanesPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("planesPage"));
    auto* outer = new QVBoxLayout(this);
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("planesTabs"));
    outer->addWidget(tabs_);

    // ---- the library: planes, the selected plane's characterisations, the plots
    auto* library = new QSplitter(Qt::Horizontal, tabs_);
    auto* left = new QWidget(library);
    auto* left_layout = new QVBoxLayout(left);
    left_layout->addWidget(new QLabel(tr("<h2>Plane library</h2>"), left));
    planes_model_ = new QStandardItemModel(0, 6, this);
    planes_model_->setHorizontalHeaderLabels({tr("Plane"), tr("Tilt"),
                                              tr("Current characterisation"), tr("Age"),
                                              tr("Points"), tr("Description")});
    planes_table_ = read_only_table(left, QStringLiteral("planesTable"));
    planes_table_->setModel(planes_model_);
    left_layout->addWidget(planes_table_, 2);
    empty_ = new QLabel(tr("No planes yet. On the simulated rig its six planes are entered when "
                           "the first characterisation or calibration starts."),
                        left);
    empty_->setObjectName(QStringLiteral("planesEmpty"));
    empty_->setWordWrap(true);
    left_layout->addWidget(empty_);
    auto* characterise = new QPushButton(tr("C&haracterise the selected plane…"), left);
    characterise->setObjectName(QStringLiteral("characteriseSelectedButton"));
    left_layout->addWidget(characterise, 0, Qt::AlignLeft);

    auto* history_box = new QGroupBox(tr("Characterisations of the selected plane"), left);
    auto* history_layout = new QVBoxLayout(history_box);
    history_model_ = new QStandardItemModel(0, 6, this);
    history_model_->setHorizontalHeaderLabels({tr("Measured"), tr("Frequencies"), tr("Level"),
                                               tr("Status"), tr("Reason for withdrawal"),
                                               tr("Notes")});
    history_table_ = read_only_table(history_box, QStringLiteral("characterisationsTable"));
    history_table_->setModel(history_model_);
    history_layout->addWidget(history_table_, 1);

    withdraw_box_ = new QWidget(history_box);
    withdraw_reason_ = line_edit(withdraw_box_, QStringLiteral("withdrawCharacterisationReason"));
    withdraw_reason_->setPlaceholderText(tr("e.g. laser aimed at the wrong target"));
    withdraw_ = new QPushButton(tr("&Withdraw the selected characterisation"), withdraw_box_);
    withdraw_->setObjectName(QStringLiteral("withdrawCharacterisationButton"));
    withdraw_error_ = make_error_label(withdraw_box_, QStringLiteral("withdrawCharacterisationError"));
    auto* withdraw_form = new QFormLayout(withdraw_box_);
    withdraw_form->setContentsMargins(0, 0, 0, 0);
    withdraw_form->addRow(
        buddy_label(tr("Reas&on for withdrawal:"), withdraw_reason_, withdraw_box_),
        withdraw_reason_);
    withdraw_form->addRow(QString(), withdraw_);
    withdraw_form->addRow(QString(), withdraw_error_);
    history_layout->addWidget(withdraw_box_);
    withdraw_access_ = new QLabel(tr("Only a metrologist or an administrator can withdraw a "
                                     "characterisation."),
                                  history_box);
    withdraw_access_->setObjectName(QStringLiteral("withdrawCharacterisationAccess"));
    withdraw_access_->setWordWrap(true);
    history_layout->addWidget(withdraw_access_);
    audit_ = new AuditView(context_, history_box);
    audit_->setObjectName(QStringLiteral("characterisationAudit"));
    history_layout->addWidget(audit_, 1);
    left_layout->addWidget(history_box, 3);
    status_ = new QLabel(left);
    status_->setObjectName(QStringLiteral("planesStatus"));
    left_layout->addWidget(status_);

    auto* right = new QWidget(library);
    auto* right_layout = new QVBoxLayout(right);
    right_layout->addWidget(new QLabel(tr("Show the current characterisation of:"), right));
    overlay_ = new QListWidget(right);
    overlay_->setObjectName(QStringLiteral("planeOverlayList"));
    overlay_->setFlow(QListView::LeftToRight);
    overlay_->setWrapping(true);
    overlay_->setMaximumHeight(64);
    right_layout->addWidget(overlay_);
    plots_ = new PlanePlots(QStringLiteral("planeLibraryPlots"), right);
    right_layout->addWidget(plots_, 1);
    library->addWidget(left);
    library->addWidget(right);
    library->setStretchFactor(0, 2);
    library->setStretchFactor(1, 3);
    tabs_->insertTab(LibraryTab, library, tr("&Library"));

    wizard_ = new CharacterisationWizard(context_, tabs_);
    tabs_->insertTab(CharacteriseTab, wizard_, tr("&Characterise"));

    connect(planes_table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this] {
                if (!reloading_) {
                    plane_changed();
                }
            });
    connect(history_table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this] {
                if (!reloading_) {
                    characterisation_changed();
                }
            });
    connect(overlay_, &QListWidget::itemChanged, this, [this] {
        if (!reloading_) {
            update_overlay();
        }
    });
    connect(withdraw_, &QPushButton::clicked, this, &PlanesPage::withdraw);
    connect(withdraw_reason_, &QLineEdit::returnPressed, this, &PlanesPage::withdraw);
    connect(characterise, &QPushButton::clicked, this, &PlanesPage::characterise_selected);
    connect(wizard_, &CharacterisationWizard::characterised, this, [this](std::int64_t id) {
        auto stored = store::get_plane_characterisation(context_.db(), id);
        reload();
        if (stored) {
            set_plane_overlaid(stored->plane_id, true);
            select_plane(stored->plane_id);
        }
    });
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int tab) {
        if (tab == CharacteriseTab) {
            wizard_->refresh();
        }
    });
    connect(&context_, &AppContext::databaseChanged, this, &PlanesPage::reload);
    connect(&context_, &AppContext::userChanged, this, &PlanesPage::reload);
    reload();
}

void PlanesPage::refresh() {
    reload();
    wizard_->refresh();
}

void PlanesPage::show_tab(Tab tab) {
    tabs_->setCurrentIndex(tab);
}

bool PlanesPage::can_withdraw() const {
    const auto& user = context_.user();
    return user && user->active &&
           (user->role == store::Role::metrologist || user->role == store::Role::administrator);
}

std::optional<std::int64_t> PlanesPage::selected_plane_id() const {
    const QModelIndex index = planes_table_->currentIndex();
    if (!index.isValid()) {
        return std::nullopt;
    }
    return planes_model_->item(index.row(), 0)->data(id_role).toLongLong();
}

void PlanesPage::select_plane(std::int64_t plane_id) {
    for (int r = 0; r < planes_model_->rowCount(); ++r) {
        if (planes_model_->item(r, 0)->data(id_role).toLongLong() == plane_id) {
            planes_table_->setCurrentIndex(planes_model_->index(r, 0));
            return;
        }
    }
}

std::optional<std::int64_t> PlanesPage::selected_characterisation_id() const {
    const QModelIndex index = history_table_->currentIndex();
    if (!index.isValid() || index.row() >= static_cast<int>(history_.size())) {
        return std::nullopt;
    }
    return history_[static_cast<std::size_t>(index.row())].id;
}

void PlanesPage::select_characterisation(std::int64_t characterisation_id) {
    for (std::size_t r = 0; r < history_.size(); ++r) {
        if (history_[r].id == characterisation_id) {
            history_table_->setCurrentIndex(history_model_->index(static_cast<int>(r), 0));
            return;
        }
    }
}

bool PlanesPage::set_plane_overlaid(std::int64_t plane_id, bool overlaid) {
    for (int r = 0; r < overlay_->count(); ++r) {
        QListWidgetItem* i = overlay_->item(r);
        if (i->data(id_role).toLongLong() == plane_id) {
            i->setCheckState(overlaid ? Qt::Checked : Qt::Unchecked); // itemChanged: the plots
            return true;
        }
    }
    return false;
}

void PlanesPage::reload() {
    const auto keep_plane = selected_plane_id();
    std::map<std::int64_t, bool> checked;
    for (int r = 0; r < overlay_->count(); ++r) {
        checked[overlay_->item(r)->data(id_role).toLongLong()] =
            overlay_->item(r)->checkState() == Qt::Checked;
    }
    reloading_ = true;
    store::Database& db = context_.db();
    planes_.clear();
    current_.clear();
    QString problem;
    if (auto status = store::list_plane_status(db)) {
        planes_ = std::move(*status);
    } else {
        problem = sentence(status.error());
    }
    // The library in the bench's order (by tilt), not the status list's oldest-first order.
    std::stable_sort(planes_.begin(), planes_.end(), [](const auto& a, const auto& b) {
        return a.plane.tilt_deg < b.plane.tilt_deg;
    });
    planes_model_->removeRows(0, planes_model_->rowCount());
    overlay_->clear();
    for (const auto& s : planes_) {
        const store::Plane& p = s.plane;
        auto current = store::current_plane_characterisation(db, p.id);
        if (current && *current) {
            current_[p.id] = **current;
        }
        const auto* c = current_.count(p.id) ? &current_.at(p.id) : nullptr;
        QList<QStandardItem*> row{
            item(q(p.code)),
            item(tr("%1°").arg(p.tilt_deg)),
            item(c ? measured_text(c->measured_at) : tr("Never characterised")),
            item(c ? age_text(c->measured_at, db.today()) : QString()),
            item(c ? frequencies_text(c->characterisation) : QString()),
            item(q(p.description))};
        row[0]->setData(QVariant::fromValue(qint64{p.id}), id_role);
        planes_model_->appendRow(row);
        if (c) {
            auto* entry = new QListWidgetItem(tr("%1 (%2°)").arg(q(p.code)).arg(p.tilt_deg), overlay_);
            entry->setData(id_role, QVariant::fromValue(qint64{p.id}));
            entry->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
            const auto was = checked.find(p.id);
            entry->setCheckState(was != checked.end() && was->second ? Qt::Checked
                                                                     : Qt::Unchecked);
        }
    }
    // The first time there is something to show, the first characterised plane rather than
    // empty plots (later, what the user ticked is kept, even nothing).
    if (checked.empty() && overlay_->count() > 0) {
        overlay_->item(0)->setCheckState(Qt::Checked);
    }
    planes_table_->resizeColumnsToContents();
    empty_->setVisible(planes_.empty());
    withdraw_access_->setVisible(!can_withdraw());
    if (!problem.isEmpty()) {
        status_->setText(problem);
    }
    reloading_ = false;
    if (keep_plane) {
        select_plane(*keep_plane);
    }
    if (!planes_table_->currentIndex().isValid() && planes_model_->rowCount() > 0) {
        planes_table_->setCurrentIndex(planes_model_->index(0, 0));
    }
    plane_changed();
    update_overlay();
}

void PlanesPage::plane_changed() {
    const auto keep = selected_characterisation_id();
    const auto plane = selected_plane_id();
    reloading_ = true;
    history_.clear();
    history_model_->removeRows(0, history_model_->rowCount());
    if (plane) {
        auto list = store::list_plane_characterisations(context_.db(), *plane);
        if (list) {
            history_ = std::move(*list);
        } else {
            status_->setText(sentence(list.error()));
        }
    }
    for (const auto& c : history_) {
        const bool withdrawn = c.status == store::RecordStatus::withdrawn;
        history_model_->appendRow({item(measured_text(c.measured_at)),
                                   item(frequencies_text(c.characterisation)),
                                   item(tr("%1 m/s²").arg(c.characterisation.a_ref_rms)),
                                   item(withdrawn ? tr("Withdrawn") : tr("Valid")),
                                   item(q(c.withdrawn_reason)), item(q(c.notes))});
    }
    history_table_->resizeColumnsToContents();
    reloading_ = false;
    if (keep) {
        select_characterisation(*keep);
    }
    if (!history_table_->currentIndex().isValid() && !history_.empty()) {
        history_table_->setCurrentIndex(history_model_->index(0, 0));
    }
    characterisation_changed();
}

void PlanesPage::characterisation_changed() {
    const auto id = selected_characterisation_id();
    const auto row = history_table_->currentIndex().row();
    const bool valid = id && history_[static_cast<std::size_t>(row)].status ==
                                 store::RecordStatus::valid;
    if (id) {
        audit_->show_record(QStringLiteral("plane_characterisations"), *id);
    } else {
        audit_->clear();
    }
    withdraw_->setEnabled(valid && can_withdraw());
    withdraw_reason_->setEnabled(valid && can_withdraw());
}

void PlanesPage::update_overlay() {
    std::vector<PlaneSeries> series;
    for (int r = 0; r < overlay_->count(); ++r) {
        QListWidgetItem* i = overlay_->item(r);
        const auto found = current_.find(i->data(id_role).toLongLong());
        if (i->checkState() == Qt::Checked && found != current_.end()) {
            series.push_back({q(found->second.characterisation.id), found->second.characterisation});
        }
    }
    plots_->set_planes(series);
}

void PlanesPage::withdraw() {
    const auto id = selected_characterisation_id();
    if (!id || !can_withdraw()) {
        return;
    }
    show_error(withdraw_error_, {});
    const QString reason = withdraw_reason_->text().trimmed();
    if (reason.isEmpty()) {
        show_error(withdraw_error_, tr("Enter the reason for the withdrawal; the history keeps "
                                       "it with the characterisation."));
        withdraw_reason_->setFocus();
        return;
    }
    auto withdrawn = store::withdraw_plane_characterisation(
        context_.db(), context_.actor(reason.toStdString()), *id);
    if (!withdrawn) {
        show_error(withdraw_error_, sentence(withdrawn.error()));
        return;
    }
    withdraw_reason_->clear();
    status_->setText(tr("Characterisation withdrawn."));
    emit context_.databaseChanged(); // reloads this page too
}

void PlanesPage::characterise_selected() {
    const QModelIndex index = planes_table_->currentIndex();
    if (index.isValid()) {
        wizard_->refresh();
        wizard_->select_plane(planes_model_->item(index.row(), 0)->text());
    }
    show_tab(CharacteriseTab);
}

} // namespace triaxcal::ui
