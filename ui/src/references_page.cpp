// The reference accelerometers (references_page.hpp).
#include "references_page.hpp"

#include "audit_view.hpp"
#include "form_widgets.hpp"
#include "sign_in_page.hpp" // error labels, sentence()

#include <triaxcal/rig/reference_table.hpp>

#include <QCheckBox>
#include <QDate>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

namespace triaxcal::ui {

namespace {

const char* const sensor_added_reason = "reference sensor added";
const char* const calibration_imported_reason = "reference calibration imported";

QStandardItem* item(const QString& text) {
    auto* it = new QStandardItem(text);
    it->setEditable(false);
    return it;
}

QString number(double value) {
    return QLocale().toString(value, 'g', 10);
}

/// "12 days", "due today", "past due by 3 days": the state in words, not in colour only.
QString days_left_text(const std::optional<store::ReferenceCalibration>& current,
                       const QDate& today) {
    if (!current) {
        return ReferencesPage::tr("No valid calibration");
    }
    const QDate due = QDate::fromString(QString::fromStdString(current->due_on), Qt::ISODate);
    if (!due.isValid()) {
        return {};
    }
    const auto days = static_cast<int>(today.daysTo(due));
    if (days < 0) {
        return ReferencesPage::tr("Past due by %n day(s)", nullptr, -days);
    }
    if (days == 0) {
        return ReferencesPage::tr("Past due: due today");
    }
    return ReferencesPage::tr("%n day(s)", nullptr, days);
}

} // namespace

ReferencesPage::ReferencesPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("referencesPage"));
    read_only_ = new QLabel(this);
    read_only_->setObjectName(QStringLiteral("referencesReadOnly"));
    read_only_->setWordWrap(true);

    model_ = new QStandardItemModel(0, 8, this);
    model_->setHorizontalHeaderLabels({tr("Model"), tr("Serial"), tr("Manufacturer"), tr("Active"),
                                       tr("Certificate"), tr("Calibrated on"), tr("Due on"),
                                       tr("Days left")});
    table_ = read_only_table(this, QStringLiteral("referencesTable"));
    table_->setModel(model_);
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &ReferencesPage::sensor_changed);

    forms_ = new QTabWidget(this);
    forms_->setObjectName(QStringLiteral("referenceForms"));
    forms_->addTab(build_create_form(), tr("&New sensor"));
    forms_->addTab(build_edit_form(), tr("&Edit selected"));
    forms_->addTab(build_calibrations_form(), tr("&Calibrations"));

    calibrations_model_ = new QStandardItemModel(0, 5, this);
    calibrations_model_->setHorizontalHeaderLabels(
        {tr("Certificate"), tr("Calibrated on"), tr("Due on"), tr("Status"), tr("Reason")});
    calibrations_table_ = read_only_table(this, QStringLiteral("calibrationsTable"));
    calibrations_table_->setModel(calibrations_model_);
    connect(calibrations_table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &ReferencesPage::calibration_changed);

    points_model_ = new QStandardItemModel(0, 5, this);
    points_model_->setHorizontalHeaderLabels({tr("Frequency (Hz)"), tr("Sensitivity (V/(m/s²))"),
                                              tr("Phase (°)"), tr("U (%)"), tr("k")});
    points_table_ = read_only_table(this, QStringLiteral("calibrationPointsTable"));
    points_table_->setModel(points_model_);

    sensor_audit_ = new AuditView(context_, this);
    sensor_audit_->setObjectName(QStringLiteral("sensorAudit"));
    calibration_audit_ = new AuditView(context_, this);
    calibration_audit_->setObjectName(QStringLiteral("calibrationAudit"));
    audits_ = new QTabWidget(this);
    audits_->setObjectName(QStringLiteral("referenceAudits"));
    audits_->addTab(sensor_audit_, tr("History of the selected sensor"));
    audits_->addTab(calibration_audit_, tr("History of the selected calibration"));

    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("referencesStatus"));
    status_->setWordWrap(true);

    auto* top = new QWidget(this);
    auto* top_layout = new QHBoxLayout(top);
    top_layout->setContentsMargins(0, 0, 0, 0);
    top_layout->addWidget(table_, 3);
    top_layout->addWidget(forms_, 2);

    auto* middle = new QWidget(this);
    auto* middle_layout = new QHBoxLayout(middle);
    middle_layout->setContentsMargins(0, 0, 0, 0);
    middle_layout->addWidget(calibrations_table_, 1);
    middle_layout->addWidget(points_table_, 1);

    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(top);
    splitter->addWidget(middle);
    splitter->addWidget(audits_);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    splitter->setStretchFactor(2, 2);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(read_only_);
    layout->addWidget(splitter, 1);
    layout->addWidget(status_);

    connect(&context_, &AppContext::userChanged, this, &ReferencesPage::update_access);
    connect(&context_, &AppContext::databaseChanged, this, &ReferencesPage::reload);
    update_access();
}

QWidget* ReferencesPage::build_create_form() {
    create_box_ = new QWidget(this);
    new_model_ = line_edit(create_box_, QStringLiteral("newSensorModel"));
    new_serial_ = line_edit(create_box_, QStringLiteral("newSensorSerial"));
    new_manufacturer_ = line_edit(create_box_, QStringLiteral("newSensorManufacturer"));
    create_ = new QPushButton(tr("&Add sensor"), create_box_);
    create_->setObjectName(QStringLiteral("createSensorButton"));
    create_error_ = make_error_label(create_box_, QStringLiteral("createSensorError"));
    auto* form = new QFormLayout(create_box_);
    form->addRow(buddy_label(tr("&Model:"), new_model_, create_box_), new_model_);
    form->addRow(buddy_label(tr("&Serial:"), new_serial_, create_box_), new_serial_);
    form->addRow(buddy_label(tr("Man&ufacturer:"), new_manufacturer_, create_box_),
                 new_manufacturer_);
    form->addRow(QString(), create_);
    form->addRow(QString(), create_error_);
    connect(create_, &QPushButton::clicked, this, &ReferencesPage::create_sensor);
    connect(new_manufacturer_, &QLineEdit::returnPressed, this, &ReferencesPage::create_sensor);
    return create_box_;
}

QWidget* ReferencesPage::build_edit_form() {
    edit_box_ = new QWidget(this);
    edit_title_ = new QLabel(edit_box_);
    edit_title_->setObjectName(QStringLiteral("editSensorTitle"));
    edit_model_ = line_edit(edit_box_, QStringLiteral("editSensorModel"));
    edit_serial_ = line_edit(edit_box_, QStringLiteral("editSensorSerial"));
    edit_manufacturer_ = line_edit(edit_box_, QStringLiteral("editSensorManufacturer"));
    edit_active_ = new QCheckBox(tr("A&ctive (may be used in calibrations)"), edit_box_);
    edit_active_->setObjectName(QStringLiteral("editSensorActive"));
    edit_reason_ = line_edit(edit_box_, QStringLiteral("editSensorReason"));
    save_ = new QPushButton(tr("&Save changes"), edit_box_);
    save_->setObjectName(QStringLiteral("saveSensorButton"));
    edit_error_ = make_error_label(edit_box_, QStringLiteral("editSensorError"));
    auto* form = new QFormLayout(edit_box_);
    form->addRow(edit_title_);
    form->addRow(buddy_label(tr("&Model:"), edit_model_, edit_box_), edit_model_);
    form->addRow(buddy_label(tr("&Serial:"), edit_serial_, edit_box_), edit_serial_);
    form->addRow(buddy_label(tr("Man&ufacturer:"), edit_manufacturer_, edit_box_),
                 edit_manufacturer_);
    form->addRow(QString(), edit_active_);
    form->addRow(buddy_label(tr("&Reason for the change:"), edit_reason_, edit_box_), edit_reason_);
    form->addRow(QString(), save_);
    form->addRow(QString(), edit_error_);
    connect(save_, &QPushButton::clicked, this, &ReferencesPage::save_sensor);
    connect(edit_reason_, &QLineEdit::returnPressed, this, &ReferencesPage::save_sensor);
    return edit_box_;
}

QWidget* ReferencesPage::build_calibrations_form() {
    auto* page = new QWidget(this);
    import_box_ = new QWidget(page);
    import_certificate_ = line_edit(import_box_, QStringLiteral("importCertificateNumber"));
    import_calibrated_by_ = line_edit(import_box_, QStringLiteral("importCalibratedBy"));
    import_ = new QPushButton(tr("&Import reference table…"), import_box_);
    import_->setObjectName(QStringLiteral("importCalibrationButton"));
    import_error_ = make_error_label(import_box_, QStringLiteral("importCalibrationError"));
    auto* import_form = new QFormLayout(import_box_);
    import_form->setContentsMargins(0, 0, 0, 0);
    import_form->addRow(new QLabel(tr("Add a calibration of the selected sensor from its "
                                      "certificate's table."),
                                   import_box_));
    import_form->addRow(buddy_label(tr("Cer&tificate number:"), import_certificate_, import_box_),
                        import_certificate_);
    import_form->addRow(buddy_label(tr("Calibrated &by:"), import_calibrated_by_, import_box_),
                        import_calibrated_by_);
    import_form->addRow(QString(), import_);
    import_form->addRow(QString(), import_error_);
    connect(import_, &QPushButton::clicked, this, &ReferencesPage::choose_calibration_file);

    withdraw_box_ = new QWidget(page);
    withdraw_reason_ = line_edit(withdraw_box_, QStringLiteral("withdrawReason"));
    withdraw_ = new QPushButton(tr("&Withdraw selected calibration"), withdraw_box_);
    withdraw_->setObjectName(QStringLiteral("withdrawCalibrationButton"));
    withdraw_error_ = make_error_label(withdraw_box_, QStringLiteral("withdrawCalibrationError"));
    auto* withdraw_form = new QFormLayout(withdraw_box_);
    withdraw_form->setContentsMargins(0, 0, 0, 0);
    withdraw_form->addRow(
        buddy_label(tr("Reas&on for withdrawal:"), withdraw_reason_, withdraw_box_),
        withdraw_reason_);
    withdraw_form->addRow(QString(), withdraw_);
    withdraw_form->addRow(QString(), withdraw_error_);
    connect(withdraw_, &QPushButton::clicked, this, &ReferencesPage::withdraw_calibration);

    auto* layout = new QVBoxLayout(page);
    layout->addWidget(import_box_);
    layout->addWidget(withdraw_box_);
    layout->addStretch(1);
    return page;
}

bool ReferencesPage::can_edit() const {
    const auto& user = context_.user();
    return user && user->active &&
           (user->role == store::Role::metrologist || user->role == store::Role::administrator);
}

void ReferencesPage::update_access() {
    const bool edit = can_edit();
    const auto& user = context_.user();
    read_only_->setText(
        user ? tr("Only a metrologist or an administrator can edit reference sensors; you are "
                  "signed in as %1, so this page is read-only.")
                   .arg(QString::fromStdString(user->username))
             : tr("Sign in as a metrologist or an administrator to edit reference sensors."));
    read_only_->setVisible(!edit);
    for (QWidget* box : {create_box_, edit_box_, import_box_, withdraw_box_}) {
        box->setEnabled(edit);
    }
    reload();
}

void ReferencesPage::reload() {
    const auto keep_sensor = selected_sensor_id();
    const auto keep_calibration = selected_calibration_id();
    rows_.clear();
    if (context_.user()) {
        // A laboratory has a handful of references: these reads stay well inside a frame.
        auto sensors = store::list_reference_sensors(context_.db());
        if (!sensors) {
            status_->setText(sentence(sensors.error()));
            return;
        }
        for (auto& sensor : *sensors) {
            auto current = store::current_reference_calibration(context_.db(), sensor.id);
            if (!current) {
                status_->setText(sentence(current.error()));
                return;
            }
            rows_.push_back({std::move(sensor), std::move(*current)});
        }
    }
    model_->removeRows(0, model_->rowCount());
    const QDate today = QDate::currentDate();
    for (const SensorRow& row : rows_) {
        const auto& s = row.sensor;
        const auto& c = row.current;
        const auto text = [](const std::string& value) {
            return item(QString::fromStdString(value));
        };
        model_->appendRow({text(s.model), text(s.serial), text(s.manufacturer),
                           item(s.active ? tr("Yes") : tr("No")),
                           text(c ? c->certificate_number : std::string()),
                           text(c ? c->calibrated_on : std::string()),
                           text(c ? c->due_on : std::string()), item(days_left_text(c, today))});
    }
    table_->resizeColumnsToContents();
    if (keep_sensor) {
        select_sensor(*keep_sensor);
    }
    sensor_changed();
    if (keep_calibration) {
        select_calibration(*keep_calibration);
    }
}

const ReferencesPage::SensorRow* ReferencesPage::selected_row() const {
    const int row = table_->currentIndex().row();
    return row >= 0 && row < static_cast<int>(rows_.size()) ? &rows_[static_cast<std::size_t>(row)]
                                                            : nullptr;
}

std::optional<std::int64_t> ReferencesPage::selected_sensor_id() const {
    const auto* row = selected_row();
    return row ? std::optional<std::int64_t>(row->sensor.id) : std::nullopt;
}

void ReferencesPage::select_sensor(std::int64_t id) {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        if (rows_[i].sensor.id == id) {
            table_->selectRow(static_cast<int>(i));
            table_->setCurrentIndex(model_->index(static_cast<int>(i), 0));
        }
    }
}

std::optional<std::int64_t> ReferencesPage::selected_calibration_id() const {
    const int row = calibrations_table_->currentIndex().row();
    return row >= 0 && row < static_cast<int>(calibrations_.size())
               ? std::optional<std::int64_t>(calibrations_[static_cast<std::size_t>(row)].id)
               : std::nullopt;
}

void ReferencesPage::select_calibration(std::int64_t id) {
    for (std::size_t i = 0; i < calibrations_.size(); ++i) {
        if (calibrations_[i].id == id) {
            const int row = static_cast<int>(i);
            calibrations_table_->selectRow(row);
            calibrations_table_->setCurrentIndex(calibrations_model_->index(row, 0));
        }
    }
}

void ReferencesPage::sensor_changed() {
    const auto* row = selected_row();
    const bool edit = can_edit();
    for (QWidget* w : std::initializer_list<QWidget*>{edit_model_, edit_serial_, edit_manufacturer_,
                                                      edit_active_, edit_reason_, save_, import_}) {
        w->setEnabled(row != nullptr && edit);
    }
    show_error(edit_error_, {});
    calibrations_.clear();
    calibrations_model_->removeRows(0, calibrations_model_->rowCount());
    if (!row) {
        edit_title_->setText(tr("Select a sensor in the table."));
        sensor_audit_->clear();
        calibration_changed();
        return;
    }
    const auto& s = row->sensor;
    edit_title_->setText(
        tr("Sensor %1 %2").arg(QString::fromStdString(s.model), QString::fromStdString(s.serial)));
    edit_model_->setText(QString::fromStdString(s.model));
    edit_serial_->setText(QString::fromStdString(s.serial));
    edit_manufacturer_->setText(QString::fromStdString(s.manufacturer));
    edit_active_->setChecked(s.active);
    sensor_audit_->show_record(QStringLiteral("reference_sensors"), s.id);

    auto calibrations = store::list_reference_calibrations(context_.db(), s.id);
    if (!calibrations) {
        status_->setText(sentence(calibrations.error()));
    } else {
        calibrations_ = std::move(*calibrations);
    }
    for (const auto& c : calibrations_) {
        const bool withdrawn = c.status == store::RecordStatus::withdrawn;
        calibrations_model_->appendRow({item(QString::fromStdString(c.certificate_number)),
                                        item(QString::fromStdString(c.calibrated_on)),
                                        item(QString::fromStdString(c.due_on)),
                                        item(withdrawn ? tr("Withdrawn") : tr("Valid")),
                                        item(QString::fromStdString(c.withdrawn_reason))});
    }
    calibrations_table_->resizeColumnsToContents();
    if (!calibrations_.empty()) {
        calibrations_table_->selectRow(0); // the newest
        calibrations_table_->setCurrentIndex(calibrations_model_->index(0, 0));
    }
    calibration_changed();
}

void ReferencesPage::calibration_changed() {
    points_model_->removeRows(0, points_model_->rowCount());
    show_error(withdraw_error_, {});
    const auto id = selected_calibration_id();
    const store::ReferenceCalibration* c = nullptr;
    for (const auto& candidate : calibrations_) {
        if (id && candidate.id == *id) {
            c = &candidate;
        }
    }
    const bool valid = c && c->status == store::RecordStatus::valid;
    withdraw_->setEnabled(valid && can_edit());
    withdraw_reason_->setEnabled(valid && can_edit());
    if (!c) {
        calibration_audit_->clear();
        return;
    }
    for (const auto& p : c->points) {
        points_model_->appendRow({item(number(p.frequency_hz)),
                                  item(number(p.sensitivity_v_per_ms2)), item(number(p.phase_deg)),
                                  item(number(p.U_rel_percent)), item(number(p.k))});
    }
    points_table_->resizeColumnsToContents();
    calibration_audit_->show_record(QStringLiteral("reference_calibrations"), c->id);
}

void ReferencesPage::done(const QString& status) {
    status_->setText(status);
    emit context_.databaseChanged(); // reloads this page too
}

void ReferencesPage::create_sensor() {
    if (!can_edit()) {
        return;
    }
    show_error(create_error_, {});
    store::ReferenceSensor sensor;
    sensor.model = new_model_->text().trimmed().toStdString();
    sensor.serial = new_serial_->text().trimmed().toStdString();
    sensor.manufacturer = new_manufacturer_->text().trimmed().toStdString();
    if (sensor.model.empty()) {
        show_error(create_error_, tr("Enter the model of the sensor."));
        new_model_->setFocus();
        return;
    }
    if (sensor.serial.empty()) {
        show_error(create_error_, tr("Enter the serial number of the sensor."));
        new_serial_->setFocus();
        return;
    }
    auto id =
        store::insert_reference_sensor(context_.db(), context_.actor(sensor_added_reason), sensor);
    if (!id) {
        show_error(create_error_, sentence(id.error()));
        return;
    }
    new_model_->clear();
    new_serial_->clear();
    new_manufacturer_->clear();
    done(tr("Reference sensor %1 %2 added.")
             .arg(QString::fromStdString(sensor.model), QString::fromStdString(sensor.serial)));
    select_sensor(*id);
}

void ReferencesPage::save_sensor() {
    const auto* row = selected_row();
    if (!row || !can_edit()) {
        return;
    }
    show_error(edit_error_, {});
    store::ReferenceSensor sensor = row->sensor;
    sensor.model = edit_model_->text().trimmed().toStdString();
    sensor.serial = edit_serial_->text().trimmed().toStdString();
    sensor.manufacturer = edit_manufacturer_->text().trimmed().toStdString();
    sensor.active = edit_active_->isChecked();
    const QString reason = edit_reason_->text().trimmed();
    if (reason.isEmpty()) {
        show_error(edit_error_, tr("Enter the reason for the change; the history keeps it."));
        edit_reason_->setFocus();
        return;
    }
    auto saved =
        store::update_reference_sensor(context_.db(), context_.actor(reason.toStdString()), sensor);
    if (!saved) {
        show_error(edit_error_, sentence(saved.error()));
        return;
    }
    edit_reason_->clear();
    done(tr("Reference sensor %1 %2 saved.")
             .arg(QString::fromStdString(sensor.model), QString::fromStdString(sensor.serial)));
}

void ReferencesPage::choose_calibration_file() {
    if (!can_edit() || !selected_sensor_id()) {
        return;
    }
    // Non-modal (STYLE.md: no exec()): the chosen file arrives through fileSelected.
    auto* dialog = new QFileDialog(this, tr("Import a reference table"), QString(),
                                   tr("Reference tables (*.csv *.txt);;All files (*)"));
    dialog->setObjectName(QStringLiteral("importCalibrationDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setFileMode(QFileDialog::ExistingFile);
    dialog->setAcceptMode(QFileDialog::AcceptOpen);
    connect(dialog, &QFileDialog::fileSelected, this,
            [this](const QString& path) { import_calibration_file(path); });
    dialog->open();
}

Result<bool> ReferencesPage::import_calibration_file(const QString& path) {
    show_error(import_error_, {});
    const auto fail = [this](const QString& message) -> Result<bool> {
        show_error(import_error_, message);
        return make_error(message.toStdString());
    };
    if (!can_edit()) {
        return fail(tr("Only a metrologist or an administrator can add a calibration."));
    }
    const auto* row = selected_row();
    if (!row) {
        return fail(tr("Select the sensor the table belongs to, then import it."));
    }
    // A certificate table is a few dozen lines: reading it here stays well inside a frame.
    auto table = rig::read_reference_table(path);
    if (!table) {
        return fail(sentence(table.error()));
    }
    const auto& sensor = row->sensor;
    if (table->model != sensor.model || table->serial != sensor.serial) {
        return fail(
            tr("The file is the table of %1 %2, but the selected sensor is %3 %4: select "
               "that sensor or choose the file of this one.")
                .arg(QString::fromStdString(table->model), QString::fromStdString(table->serial),
                     QString::fromStdString(sensor.model), QString::fromStdString(sensor.serial)));
    }
    const auto key = [&](const char* name) {
        const auto it = table->other_keys.find(name);
        return it == table->other_keys.end() ? QString() : QString::fromStdString(it->second);
    };
    QString certificate = import_certificate_->text().trimmed();
    if (certificate.isEmpty()) {
        certificate = key("certificate");
    }
    if (certificate.isEmpty()) {
        return fail(tr("Enter the certificate number (or give the file a certificate= key), then "
                       "import again."));
    }
    QString calibrated_by = import_calibrated_by_->text().trimmed();
    if (calibrated_by.isEmpty()) {
        calibrated_by = key("lab");
    }
    store::ReferenceCalibration calibration;
    calibration.sensor_id = sensor.id;
    calibration.certificate_number = certificate.toStdString();
    calibration.calibrated_by = calibrated_by.toStdString();
    calibration.calibrated_on = table->calibrated.toString(Qt::ISODate).toStdString();
    calibration.due_on = table->due.toString(Qt::ISODate).toStdString();
    for (const auto& p : table->points) {
        calibration.points.push_back(
            {p.frequency_hz, p.sensitivity_v_per_ms2, p.phase_deg, p.U_rel_percent, p.k});
    }
    auto id = store::add_reference_calibration(
        context_.db(), context_.actor(calibration_imported_reason), calibration);
    if (!id) {
        return fail(sentence(id.error()));
    }
    import_certificate_->clear();
    import_calibrated_by_->clear();
    const std::int64_t sensor_id = sensor.id;
    done(tr("Calibration %1 added, due on %2.")
             .arg(certificate, QString::fromStdString(calibration.due_on)));
    select_sensor(sensor_id);
    select_calibration(*id);
    return true;
}

void ReferencesPage::withdraw_calibration() {
    const auto id = selected_calibration_id();
    if (!id || !can_edit()) {
        return;
    }
    show_error(withdraw_error_, {});
    const QString reason = withdraw_reason_->text().trimmed();
    if (reason.isEmpty()) {
        show_error(withdraw_error_, tr("Enter the reason for the withdrawal; the history keeps "
                                       "it."));
        withdraw_reason_->setFocus();
        return;
    }
    auto withdrawn = store::withdraw_reference_calibration(
        context_.db(), context_.actor(reason.toStdString()), *id);
    if (!withdrawn) {
        show_error(withdraw_error_, sentence(withdrawn.error()));
        return;
    }
    withdraw_reason_->clear();
    done(tr("Calibration withdrawn."));
}

} // namespace triaxcal::ui
