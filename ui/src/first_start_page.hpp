// The first start of a new database: the laboratory's details and its first administrator, who
// is then signed in. Shown instead of the sign-in while the database has no users, so TriaxCal
// never needs a default password.
#pragma once

#include <triaxcal/ui/app_context.hpp>

#include <QPointer>
#include <QThread>
#include <QWidget>

#include <string>

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace triaxcal::ui {

class FirstStartPage : public QWidget {
    Q_OBJECT

public:
    explicit FirstStartPage(AppContext& context, QWidget* parent = nullptr);
    ~FirstStartPage() override;

    /// Whether the password is being hashed.
    bool busy() const { return !worker_.isNull(); }

signals:
    /// The laboratory and its administrator are saved and the administrator is signed in.
    void laboratoryCreated();

private:
    void check_password_live();
    void create();
    void finish_create(std::string password_hash);
    void set_busy(bool busy);

    AppContext& context_;
    QLineEdit* lab_name_ = nullptr;
    QPlainTextEdit* lab_address_ = nullptr;
    QLineEdit* lab_accreditation_ = nullptr;
    QLineEdit* lab_contact_ = nullptr;
    QLineEdit* username_ = nullptr;
    QLineEdit* full_name_ = nullptr;
    QLineEdit* password_ = nullptr;
    QLineEdit* repeat_ = nullptr;
    QLabel* policy_error_ = nullptr;
    QLabel* repeat_error_ = nullptr;
    QLabel* error_ = nullptr;
    QLabel* status_ = nullptr;
    QPushButton* create_ = nullptr;
    QPointer<QThread> worker_;
};

} // namespace triaxcal::ui
