// The records of what is calibrated for whom, in two tabs: the devices under test
// (manufacturer, model, serial, customer, nominal scale, range, data rate, notes) and the
// customers (name, address, contact). Each tab has its table, an inline form that adds a record
// or saves the selected one (with the reason for the change), errors naming the field to fix,
// and the history of the selected record. Anyone signed in may edit.
#pragma once

#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

#include <cstdint>
#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QStandardItemModel;
class QTableView;
class QTabWidget;

namespace triaxcal::ui {

class AuditView;

class DevicesPage : public QWidget {
    Q_OBJECT

public:
    enum Tab { DevicesTab, CustomersTab };

    explicit DevicesPage(AppContext& context, QWidget* parent = nullptr);

    /// Shows the devices or the customers tab.
    void show_tab(Tab tab);
    std::optional<std::int64_t> selected_device_id() const;
    void select_device(std::int64_t id);
    std::optional<std::int64_t> selected_customer_id() const;
    void select_customer(std::int64_t id);

private:
    QWidget* build_devices_tab();
    QWidget* build_customers_tab();
    void update_access();
    void reload();
    void device_changed();
    void customer_changed();
    /// The device in the form, or nothing after showing the error that names the field.
    std::optional<store::Device> device_from_form();
    void create_device();
    void save_device();
    std::optional<store::Customer> customer_from_form();
    void create_customer();
    void save_customer();
    void done(const QString& status);

    AppContext& context_;
    QLabel* refusal_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    QLabel* status_ = nullptr;

    std::vector<store::Device> devices_;
    QStandardItemModel* devices_model_ = nullptr;
    QTableView* devices_table_ = nullptr;
    QLabel* device_title_ = nullptr;
    QLineEdit* device_manufacturer_ = nullptr;
    QLineEdit* device_model_ = nullptr;
    QLineEdit* device_serial_ = nullptr;
    QComboBox* device_customer_ = nullptr;
    QLineEdit* device_lsb_per_g_ = nullptr;
    QLineEdit* device_range_g_ = nullptr;
    QLineEdit* device_odr_hz_ = nullptr;
    QLineEdit* device_notes_ = nullptr;
    QLineEdit* device_reason_ = nullptr;
    QPushButton* create_device_ = nullptr;
    QPushButton* save_device_ = nullptr;
    QLabel* device_error_ = nullptr;
    AuditView* device_audit_ = nullptr;

    std::vector<store::Customer> customers_;
    QStandardItemModel* customers_model_ = nullptr;
    QTableView* customers_table_ = nullptr;
    QLabel* customer_title_ = nullptr;
    QLineEdit* customer_name_ = nullptr;
    QPlainTextEdit* customer_address_ = nullptr;
    QLineEdit* customer_contact_ = nullptr;
    QLineEdit* customer_reason_ = nullptr;
    QPushButton* create_customer_ = nullptr;
    QPushButton* save_customer_ = nullptr;
    QLabel* customer_error_ = nullptr;
    AuditView* customer_audit_ = nullptr;
};

} // namespace triaxcal::ui
