// Changing one's own password (password_dialog.hpp).
#include "password_dialog.hpp"

#include "sign_in_page.hpp" // run_in_background, sentence, make_error_label, show_error

#include <triaxcal/session/auth.hpp>

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace triaxcal::ui {

PasswordDialog::PasswordDialog(AppContext& context, QWidget* parent)
    : QDialog(parent), context_(context) {
    setWindowTitle(tr("Change my password"));
    setObjectName(QStringLiteral("passwordDialog"));
    auto* layout = new QVBoxLayout(this);
    const QString who =
        context_.user() ? QString::fromStdString(context_.user()->username) : QString();
    auto* intro = new QLabel(
        tr("The new password of %1 is used from the next sign-in and for every electronic "
           "signature: at least %2 characters, not the username.")
            .arg(who)
            .arg(session::min_password_length),
        this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto* form = new QFormLayout;
    const auto password_field = [this](const char* name) {
        auto* field = new QLineEdit(this);
        field->setObjectName(QLatin1String(name));
        field->setEchoMode(QLineEdit::Password);
        return field;
    };
    current_ = password_field("currentPassword");
    new_password_ = password_field("newPassword");
    repeat_ = password_field("repeatPassword");
    form->addRow(tr("&Current password:"), current_);
    form->addRow(tr("&New password:"), new_password_);
    form->addRow(tr("&Repeat it:"), repeat_);
    layout->addLayout(form);
    error_ = make_error_label(this, QStringLiteral("passwordError"));
    layout->addWidget(error_);
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons_->button(QDialogButtonBox::Ok)->setText(tr("C&hange"));
    layout->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &PasswordDialog::change);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

PasswordDialog::~PasswordDialog() {
    if (worker_) {
        worker_->wait();
    }
}

void PasswordDialog::set_busy(bool busy) {
    for (QLineEdit* field : {current_, new_password_, repeat_}) {
        field->setEnabled(!busy);
    }
    buttons_->setEnabled(!busy);
}

void PasswordDialog::change() {
    if (busy() || !context_.user()) {
        return;
    }
    show_error(error_, {});
    if (repeat_->text() != new_password_->text()) {
        show_error(error_, tr("The two new passwords differ."));
        repeat_->setFocus();
        return;
    }
    const std::int64_t me = context_.user()->id;
    auto plan = session::plan_password_change(context_.db(), me, me);
    if (!plan) {
        show_error(error_, sentence(plan.error()));
        return;
    }
    set_busy(true);
    worker_ = change_password_in_background(
        this, context_.db(), *plan, current_->text().toStdString(),
        new_password_->text().toStdString(), [this](const Result<bool>& applied) {
            set_busy(false);
            if (!applied) {
                show_error(error_, sentence(applied.error()));
                current_->setFocus();
                return;
            }
            emit changed();
            accept();
        });
}

} // namespace triaxcal::ui
