// User administration, for administrators only (anyone else sees a sentence saying so): the
// users in a table, inline forms to create a user, edit the selected one (full name, role,
// active) and reset its password, and below, the selected user's audit trail.
#pragma once

#include <triaxcal/ui/app_context.hpp>

#include <QPointer>
#include <QThread>
#include <QWidget>

#include <cstdint>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QStackedWidget;
class QTableView;
class QTabWidget;

namespace triaxcal::ui {

class AuditView;
class UsersModel;

/// The role as the interface names it, translated ("Metrologist", "Metrologo").
QString role_name(store::Role role);

class UsersPage : public QWidget {
    Q_OBJECT

public:
    explicit UsersPage(AppContext& context, QWidget* parent = nullptr);
    ~UsersPage() override;

    /// Whether a password is being hashed.
    bool busy() const { return !worker_.isNull(); }
    /// The user selected in the table, if any.
    std::optional<std::int64_t> selected_user_id() const;
    /// Selects the user `id` in the table (and shows its history).
    void select_user(std::int64_t id);

private:
    QWidget* build_admin_view();
    QWidget* build_create_form();
    QWidget* build_edit_form();
    QWidget* build_reset_form();
    void update_access();
    void reload();
    void selection_changed();
    void create_user();
    void save_user();
    void reset_password();
    void set_busy(bool busy);
    void done(const QString& status);

    AppContext& context_;
    QStackedWidget* stack_ = nullptr;
    QLabel* refusal_ = nullptr;
    UsersModel* model_ = nullptr;
    QTableView* table_ = nullptr;
    QTabWidget* forms_ = nullptr;
    QLabel* status_ = nullptr;
    AuditView* audit_ = nullptr;

    QLineEdit* new_username_ = nullptr;
    QLineEdit* new_full_name_ = nullptr;
    QComboBox* new_role_ = nullptr;
    QLineEdit* new_password_ = nullptr;
    QLineEdit* new_repeat_ = nullptr;
    QPushButton* create_ = nullptr;
    QLabel* create_error_ = nullptr;

    QLabel* edit_title_ = nullptr;
    QLineEdit* edit_full_name_ = nullptr;
    QComboBox* edit_role_ = nullptr;
    QCheckBox* edit_active_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* edit_error_ = nullptr;

    QLabel* reset_title_ = nullptr;
    QLabel* reset_current_label_ = nullptr;
    QLineEdit* reset_current_ = nullptr;
    QLineEdit* reset_password_ = nullptr;
    QLineEdit* reset_repeat_ = nullptr;
    QPushButton* reset_ = nullptr;
    QLabel* reset_error_ = nullptr;

    QPointer<QThread> worker_;
};

} // namespace triaxcal::ui
