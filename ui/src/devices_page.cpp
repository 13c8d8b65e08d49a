// Devices under test and customers (devices_page.hpp).
#include "devices_page.hpp"

#include "audit_view.hpp"
#include "form_widgets.hpp"
#include "sign_in_page.hpp" // error labels, sentence()

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include <cmath>

namespace triaxcal::ui {

namespace {

const char* const device_added_reason = "device added";
const char* const customer_added_reason = "customer added";

QStandardItem* item(const QString& text) {
    auto* it = new QStandardItem(text);
    it->setEditable(false);
    return it;
}

QString number(double value) {
    return QLocale().toString(value, 'g', 10);
}

/// `text` as a number in the user's locale (or with a decimal point), if it is one > 0.
std::optional<double> positive_number(const QString& text) {
    bool ok = false;
    double value = QLocale().toDouble(text.trimmed(), &ok);
    if (!ok) {
        value = QLocale::c().toDouble(text.trimmed(), &ok);
    }
    return ok && std::isfinite(value) && value > 0.0 ? std::optional<double>(value) : std::nullopt;
}

/// A table, a form beside it and the history of the selected record below.
QWidget* record_tab(QWidget* parent, QTableView* table, QWidget* form, QWidget* audit,
                    const QString& audit_title) {
    auto* tab = new QWidget(parent);
    auto* top = new QWidget(tab);
    auto* top_layout = new QHBoxLayout(top);
    top_layout->setContentsMargins(0, 0, 0, 0);
    top_layout->addWidget(table, 3);
    top_layout->addWidget(form, 2);
    auto* audit_box = new QWidget(tab);
    auto* audit_layout = new QVBoxLayout(audit_box);
    audit_layout->setContentsMargins(0, 0, 0, 0);
    audit_layout->addWidget(new QLabel(audit_title, audit_box));
    audit_layout->addWidget(audit, 1);
    auto* splitter = new QSplitter(Qt::Vertical, tab);
    splitter->addWidget(top);
    splitter->addWidget(audit_box);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(tab);
    layout->addWidget(splitter);
    return tab;
}

} // namespace

DevicesPage::DevicesPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("devicesPage"));
    refusal_ = new QLabel(tr("Sign in to see and edit devices and customers."), this);
    refusal_->setObjectName(QStringLiteral("devicesRefusal"));
    refusal_->setWordWrap(true);
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("devicesTabs"));
    tabs_->addTab(build_devices_tab(), tr("&Devices"));
    tabs_->addTab(build_customers_tab(), tr("C&ustomers"));
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("devicesStatus"));
    status_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(refusal_);
    layout->addWidget(tabs_, 1);
    layout->addWidget(status_);

    connect(&context_, &AppContext::userChanged, this, &DevicesPage::update_access);
    connect(&context_, &AppContext::databaseChanged, this, &DevicesPage::reload);
    update_access();
}

QWidget* DevicesPage::build_devices_tab() {
    devices_model_ = new QStandardItemModel(0, 8, this);
    devices_model_->setHorizontalHeaderLabels({tr("Manufacturer"), tr("Model"), tr("Serial"),
                                               tr("Customer"), tr("LSB/g"), tr("Range (±g)"),
                                               tr("Data rate (Hz)"), tr("Notes")});
    devices_table_ = read_only_table(this, QStringLiteral("devicesTable"));
    devices_table_->setModel(devices_model_);
    connect(devices_table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &DevicesPage::device_changed);

    auto* form_widget = new QWidget(this);
    device_title_ = new QLabel(form_widget);
    device_title_->setObjectName(QStringLiteral("deviceTitle"));
    device_manufacturer_ = line_edit(form_widget, QStringLiteral("deviceManufacturer"));
    device_model_ = line_edit(form_widget, QStringLiteral("deviceModel"));
    device_serial_ = line_edit(form_widget, QStringLiteral("deviceSerial"));
    device_customer_ = new QComboBox(form_widget);
    device_customer_->setObjectName(QStringLiteral("deviceCustomer"));
    device_lsb_per_g_ = line_edit(form_widget, QStringLiteral("deviceLsbPerG"));
    device_range_g_ = line_edit(form_widget, QStringLiteral("deviceRangeG"));
    device_odr_hz_ = line_edit(form_widget, QStringLiteral("deviceOdrHz"));
    device_notes_ = line_edit(form_widget, QStringLiteral("deviceNotes"));
    device_reason_ = line_edit(form_widget, QStringLiteral("deviceReason"));
    create_device_ = new QPushButton(tr("&Add as new device"), form_widget);
    create_device_->setObjectName(QStringLiteral("createDeviceButton"));
    save_device_ = new QPushButton(tr("&Save changes to selected"), form_widget);
    save_device_->setObjectName(QStringLiteral("saveDeviceButton"));
    device_error_ = make_error_label(form_widget, QStringLiteral("deviceError"));
    auto* form = new QFormLayout(form_widget);
    form->addRow(device_title_);
    form->addRow(buddy_label(tr("Ma&nufacturer:"), device_manufacturer_, form_widget),
                 device_manufacturer_);
    form->addRow(buddy_label(tr("&Model:"), device_model_, form_widget), device_model_);
    form->addRow(buddy_label(tr("S&erial:"), device_serial_, form_widget), device_serial_);
    form->addRow(buddy_label(tr("Cus&tomer:"), device_customer_, form_widget), device_customer_);
    form->addRow(buddy_label(tr("Nominal scale (&LSB/g):"), device_lsb_per_g_, form_widget),
                 device_lsb_per_g_);
    form->addRow(buddy_label(tr("&Range (±g):"), device_range_g_, form_widget), device_range_g_);
    form->addRow(buddy_label(tr("Output data rate (&Hz):"), device_odr_hz_, form_widget),
                 device_odr_hz_);
    form->addRow(buddy_label(tr("N&otes:"), device_notes_, form_widget), device_notes_);
    form->addRow(buddy_label(tr("Reason for the c&hange:"), device_reason_, form_widget),
                 device_reason_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(create_device_);
    buttons->addWidget(save_device_);
    form->addRow(buttons);
    form->addRow(device_error_);
    connect(create_device_, &QPushButton::clicked, this, &DevicesPage::create_device);
    connect(save_device_, &QPushButton::clicked, this, &DevicesPage::save_device);

    device_audit_ = new AuditView(context_, this);
    device_audit_->setObjectName(QStringLiteral("deviceAudit"));
    return record_tab(this, devices_table_, form_widget, device_audit_,
                      tr("History of the selected device"));
}

QWidget* DevicesPage::build_customers_tab() {
    customers_model_ = new QStandardItemModel(0, 3, this);
    customers_model_->setHorizontalHeaderLabels({tr("Name"), tr("Address"), tr("Contact")});
    customers_table_ = read_only_table(this, QStringLiteral("customersTable"));
    customers_table_->setModel(customers_model_);
    connect(customers_table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &DevicesPage::customer_changed);

    auto* form_widget = new QWidget(this);
    customer_title_ = new QLabel(form_widget);
    customer_title_->setObjectName(QStringLiteral("customerTitle"));
    customer_name_ = line_edit(form_widget, QStringLiteral("customerName"));
    customer_address_ = new QPlainTextEdit(form_widget);
    customer_address_->setObjectName(QStringLiteral("customerAddress"));
    customer_address_->setTabChangesFocus(true);
    customer_contact_ = line_edit(form_widget, QStringLiteral("customerContact"));
    customer_reason_ = line_edit(form_widget, QStringLiteral("customerReason"));
    create_customer_ = new QPushButton(tr("&Add as new customer"), form_widget);
    create_customer_->setObjectName(QStringLiteral("createCustomerButton"));
    save_customer_ = new QPushButton(tr("&Save changes to selected"), form_widget);
    save_customer_->setObjectName(QStringLiteral("saveCustomerButton"));
    customer_error_ = make_error_label(form_widget, QStringLiteral("customerError"));
    auto* form = new QFormLayout(form_widget);
    form->addRow(customer_title_);
    form->addRow(buddy_label(tr("&Name:"), customer_name_, form_widget), customer_name_);
    form->addRow(buddy_label(tr("A&ddress:"), customer_address_, form_widget), customer_address_);
    form->addRow(buddy_label(tr("&Contact:"), customer_contact_, form_widget), customer_contact_);
    form->addRow(buddy_label(tr("Reason for the c&hange:"), customer_reason_, form_widget),
                 customer_reason_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(create_customer_);
    buttons->addWidget(save_customer_);
    form->addRow(buttons);
    form->addRow(customer_error_);
    connect(create_customer_, &QPushButton::clicked, this, &DevicesPage::create_customer);
    connect(save_customer_, &QPushButton::clicked, this, &DevicesPage::save_customer);

    customer_audit_ = new AuditView(context_, this);
    customer_audit_->setObjectName(QStringLiteral("customerAudit"));
    return record_tab(this, customers_table_, form_widget, customer_audit_,
                      tr("History of the selected customer"));
}

void DevicesPage::show_tab(Tab tab) {
    tabs_->setCurrentIndex(static_cast<int>(tab));
}

void DevicesPage::update_access() {
    const bool signed_in = context_.user().has_value();
    refusal_->setVisible(!signed_in);
    tabs_->setEnabled(signed_in);
    reload();
}

void DevicesPage::reload() {
    const auto keep_device = selected_device_id();
    const auto keep_customer = selected_customer_id();
    devices_.clear();
    customers_.clear();
    if (context_.user()) {
        // A laboratory's devices and customers number in the hundreds: read in well under 16 ms.
        auto customers = store::list_customers(context_.db());
        auto devices = store::list_devices(context_.db());
        if (!customers || !devices) {
            status_->setText(sentence(!customers ? customers.error() : devices.error()));
        } else {
            customers_ = std::move(*customers);
            devices_ = std::move(*devices);
        }
    }
    const auto customer_name = [this](const std::optional<std::int64_t>& id) {
        for (const auto& c : customers_) {
            if (id && c.id == *id) {
                return QString::fromStdString(c.name);
            }
        }
        return QString();
    };

    customers_model_->removeRows(0, customers_model_->rowCount());
    for (const auto& c : customers_) {
        customers_model_->appendRow({item(QString::fromStdString(c.name)),
                                     item(QString::fromStdString(c.address).simplified()),
                                     item(QString::fromStdString(c.contact))});
    }
    const QVariant chosen = device_customer_->currentData();
    device_customer_->clear();
    device_customer_->addItem(tr("No customer"), QVariant());
    for (const auto& c : customers_) {
        device_customer_->addItem(QString::fromStdString(c.name), QVariant::fromValue(c.id));
    }
    device_customer_->setCurrentIndex(std::max(0, device_customer_->findData(chosen)));

    devices_model_->removeRows(0, devices_model_->rowCount());
    for (const auto& d : devices_) {
        devices_model_->appendRow(
            {item(QString::fromStdString(d.manufacturer)), item(QString::fromStdString(d.model)),
             item(QString::fromStdString(d.serial)), item(customer_name(d.customer_id)),
             item(number(d.lsb_per_g)), item(number(d.range_g)), item(number(d.odr_hz)),
             item(QString::fromStdString(d.notes))});
    }
    devices_table_->resizeColumnsToContents();
    customers_table_->resizeColumnsToContents();
    if (keep_device) {
        select_device(*keep_device);
    }
    if (keep_customer) {
        select_customer(*keep_customer);
    }
    device_changed();
    customer_changed();
}

std::optional<std::int64_t> DevicesPage::selected_device_id() const {
    const int row = devices_table_->currentIndex().row();
    return row >= 0 && row < static_cast<int>(devices_.size())
               ? std::optional<std::int64_t>(devices_[static_cast<std::size_t>(row)].id)
               : std::nullopt;
}

void DevicesPage::select_device(std::int64_t id) {
    for (std::size_t i = 0; i < devices_.size(); ++i) {
        if (devices_[i].id == id) {
            devices_table_->selectRow(static_cast<int>(i));
            devices_table_->setCurrentIndex(devices_model_->index(static_cast<int>(i), 0));
        }
    }
}

std::optional<std::int64_t> DevicesPage::selected_customer_id() const {
    const int row = customers_table_->currentIndex().row();
    return row >= 0 && row < static_cast<int>(customers_.size())
               ? std::optional<std::int64_t>(customers_[static_cast<std::size_t>(row)].id)
               : std::nullopt;
}

void DevicesPage::select_customer(std::int64_t id) {
    for (std::size_t i = 0; i < customers_.size(); ++i) {
        if (customers_[i].id == id) {
            customers_table_->selectRow(static_cast<int>(i));
            customers_table_->setCurrentIndex(customers_model_->index(static_cast<int>(i), 0));
        }
    }
}

void DevicesPage::device_changed() {
    const auto id = selected_device_id();
    save_device_->setEnabled(id.has_value());
    show_error(device_error_, {});
    if (!id) {
        device_title_->setText(tr("Fill in a new device, or select one in the table to edit it."));
        device_audit_->clear();
        return;
    }
    const store::Device& d =
        devices_[static_cast<std::size_t>(devices_table_->currentIndex().row())];
    device_title_->setText(tr("Device %1 %2 %3")
                               .arg(QString::fromStdString(d.manufacturer),
                                    QString::fromStdString(d.model),
                                    QString::fromStdString(d.serial))
                               .simplified());
    device_manufacturer_->setText(QString::fromStdString(d.manufacturer));
    device_model_->setText(QString::fromStdString(d.model));
    device_serial_->setText(QString::fromStdString(d.serial));
    const int customer =
        d.customer_id ? device_customer_->findData(QVariant::fromValue(*d.customer_id)) : 0;
    device_customer_->setCurrentIndex(std::max(0, customer));
    device_lsb_per_g_->setText(number(d.lsb_per_g));
    device_range_g_->setText(number(d.range_g));
    device_odr_hz_->setText(number(d.odr_hz));
    device_notes_->setText(QString::fromStdString(d.notes));
    device_audit_->show_record(QStringLiteral("devices"), d.id);
}

void DevicesPage::customer_changed() {
    const auto id = selected_customer_id();
    save_customer_->setEnabled(id.has_value());
    show_error(customer_error_, {});
    if (!id) {
        customer_title_->setText(
            tr("Fill in a new customer, or select one in the table to edit it."));
        customer_audit_->clear();
        return;
    }
    const store::Customer& c =
        customers_[static_cast<std::size_t>(customers_table_->currentIndex().row())];
    customer_title_->setText(tr("Customer %1").arg(QString::fromStdString(c.name)));
    customer_name_->setText(QString::fromStdString(c.name));
    customer_address_->setPlainText(QString::fromStdString(c.address));
    customer_contact_->setText(QString::fromStdString(c.contact));
    customer_audit_->show_record(QStringLiteral("customers"), c.id);
}

void DevicesPage::done(const QString& status) {
    status_->setText(status);
    emit context_.databaseChanged(); // reloads this page too
}

std::optional<store::Device> DevicesPage::device_from_form() {
    show_error(device_error_, {});
    const auto refuse = [this](QLineEdit* field, const QString& message) {
        show_error(device_error_, message);
        field->setFocus();
        return std::nullopt;
    };
    store::Device d;
    d.manufacturer = device_manufacturer_->text().trimmed().toStdString();
    d.model = device_model_->text().trimmed().toStdString();
    d.serial = device_serial_->text().trimmed().toStdString();
    d.notes = device_notes_->text().trimmed().toStdString();
    if (const QVariant customer = device_customer_->currentData(); customer.isValid()) {
        d.customer_id = customer.toLongLong();
    }
    if (d.model.empty()) {
        return refuse(device_model_, tr("Model: enter the model of the device."));
    }
    if (d.serial.empty()) {
        return refuse(device_serial_, tr("Serial: enter the serial number of the device."));
    }
    const auto lsb = positive_number(device_lsb_per_g_->text());
    if (!lsb) {
        return refuse(device_lsb_per_g_,
                      tr("Nominal scale (LSB/g): enter a number greater than 0, e.g. 16384."));
    }
    const auto range = positive_number(device_range_g_->text());
    if (!range) {
        return refuse(device_range_g_,
                      tr("Range (±g): enter the full scale as a number greater than 0, e.g. 2."));
    }
    const auto odr = positive_number(device_odr_hz_->text());
    if (!odr) {
        return refuse(device_odr_hz_,
                      tr("Output data rate (Hz): enter a number greater than 0, e.g. 1600."));
    }
    d.lsb_per_g = *lsb;
    d.range_g = *range;
    d.odr_hz = *odr;
    return d;
}

void DevicesPage::create_device() {
    if (!context_.user()) {
        return;
    }
    auto d = device_from_form();
    if (!d) {
        return;
    }
    auto id = store::insert_device(context_.db(), context_.actor(device_added_reason), *d);
    if (!id) {
        show_error(device_error_, sentence(id.error()));
        return;
    }
    device_reason_->clear();
    done(tr("Device %1 %2 added.")
             .arg(QString::fromStdString(d->model), QString::fromStdString(d->serial)));
    select_device(*id);
}

void DevicesPage::save_device() {
    const auto id = selected_device_id();
    if (!id || !context_.user()) {
        return;
    }
    auto d = device_from_form();
    if (!d) {
        return;
    }
    const QString reason = device_reason_->text().trimmed();
    if (reason.isEmpty()) {
        show_error(device_error_, tr("Reason for the change: enter it; the history keeps it."));
        device_reason_->setFocus();
        return;
    }
    d->id = *id;
    auto saved = store::update_device(context_.db(), context_.actor(reason.toStdString()), *d);
    if (!saved) {
        show_error(device_error_, sentence(saved.error()));
        return;
    }
    device_reason_->clear();
    done(tr("Device %1 %2 saved.")
             .arg(QString::fromStdString(d->model), QString::fromStdString(d->serial)));
}

std::optional<store::Customer> DevicesPage::customer_from_form() {
    show_error(customer_error_, {});
    store::Customer c;
    c.name = customer_name_->text().trimmed().toStdString();
    c.address = customer_address_->toPlainText().trimmed().toStdString();
    c.contact = customer_contact_->text().trimmed().toStdString();
    if (c.name.empty()) {
        show_error(customer_error_, tr("Name: enter the name of the customer."));
        customer_name_->setFocus();
        return std::nullopt;
    }
    return c;
}

void DevicesPage::create_customer() {
    if (!context_.user()) {
        return;
    }
    auto c = customer_from_form();
    if (!c) {
        return;
    }
    auto id = store::insert_customer(context_.db(), context_.actor(customer_added_reason), *c);
    if (!id) {
        show_error(customer_error_, sentence(id.error()));
        return;
    }
    customer_reason_->clear();
    done(tr("Customer %1 added.").arg(QString::fromStdString(c->name)));
    select_customer(*id);
}

void DevicesPage::save_customer() {
    const auto id = selected_customer_id();
    if (!id || !context_.user()) {
        return;
    }
    auto c = customer_from_form();
    if (!c) {
        return;
    }
    const QString reason = customer_reason_->text().trimmed();
    if (reason.isEmpty()) {
        show_error(customer_error_, tr("Reason for the change: enter it; the history keeps it."));
        customer_reason_->setFocus();
        return;
    }
    c->id = *id;
    auto saved = store::update_customer(context_.db(), context_.actor(reason.toStdString()), *c);
    if (!saved) {
        show_error(customer_error_, sentence(saved.error()));
        return;
    }
    customer_reason_->clear();
    done(tr("Customer %1 saved.").arg(QString::fromStdString(c->name)));
}

} // namespace triaxcal::ui
