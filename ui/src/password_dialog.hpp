// "Change my password" (Session menu): any signed-in user changes their own password, with the
// old one, under the laboratory's password policy (auth.hpp). The slow hashing runs off the GUI
// thread; the change is audited by the core.
#pragma once

#include <triaxcal/ui/app_context.hpp>

#include <QDialog>
#include <QPointer>
#include <QThread>

class QDialogButtonBox;
class QLabel;
class QLineEdit;

namespace triaxcal::ui {

class PasswordDialog : public QDialog {
    Q_OBJECT

public:
    explicit PasswordDialog(AppContext& context, QWidget* parent = nullptr);
    ~PasswordDialog() override;

    /// Whether the new password is being checked and hashed.
    bool busy() const { return !worker_.isNull(); }

signals:
    /// The password was changed (the dialog then closes).
    void changed();

private:
    void change();
    void set_busy(bool busy);

    AppContext& context_;
    QLineEdit* current_;
    QLineEdit* new_password_;
    QLineEdit* repeat_;
    QLabel* error_;
    QDialogButtonBox* buttons_;
    QPointer<QThread> worker_;
};

} // namespace triaxcal::ui
