// The sign-in screen (sign_in_page.hpp).
#include "sign_in_page.hpp"

#include <triaxcal/store/laboratory.hpp>

#include <QDateTime>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <string>

namespace triaxcal::ui {

SignInPage::SignInPage(AppContext& context, QWidget* parent) : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("signInPage"));

    auto* title = new QLabel(tr("Sign in to TriaxCal"), this);
    QFont title_font = title->font();
    title_font.setPointSizeF(title_font.pointSizeF() * 1.6);
    title->setFont(title_font);

    laboratory_ = new QLabel(this);
    laboratory_->setObjectName(QStringLiteral("signInLaboratory"));
    laboratory_->setWordWrap(true);

    username_ = new QLineEdit(this);
    username_->setObjectName(QStringLiteral("signInUsername"));
    password_ = new QLineEdit(this);
    password_->setObjectName(QStringLiteral("signInPassword"));
    password_->setEchoMode(QLineEdit::Password);

    auto* username_label = new QLabel(tr("&Username:"), this);
    username_label->setBuddy(username_);
    auto* password_label = new QLabel(tr("&Password:"), this);
    password_label->setBuddy(password_);

    sign_in_ = new QPushButton(tr("&Sign in"), this);
    sign_in_->setObjectName(QStringLiteral("signInButton"));
    sign_in_->setDefault(true);

    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("signInStatus"));
    error_ = make_error_label(this, QStringLiteral("signInError"));

    auto* form = new QFormLayout;
    form->addRow(username_label, username_);
    form->addRow(password_label, password_);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(sign_in_);

    auto* column = new QVBoxLayout;
    column->addWidget(title);
    column->addWidget(laboratory_);
    column->addLayout(form);
    column->addLayout(buttons);
    column->addWidget(status_);
    column->addWidget(error_);

    // Centred, growing with the window but not stretching the fields across a wide screen.
    auto* row = new QHBoxLayout;
    row->addStretch(1);
    row->addLayout(column, 2);
    row->addStretch(1);
    auto* outer = new QVBoxLayout(this);
    outer->addStretch(1);
    outer->addLayout(row);
    outer->addStretch(2);

    setTabOrder(username_, password_);
    setTabOrder(password_, sign_in_);
    setFocusProxy(username_);

    // A plain QWidget has no default button: Enter in either field signs in.
    connect(username_, &QLineEdit::returnPressed, this, [this] {
        if (password_->text().isEmpty()) {
            password_->setFocus();
        } else {
            start_sign_in();
        }
    });
    connect(password_, &QLineEdit::returnPressed, this, &SignInPage::start_sign_in);
    connect(sign_in_, &QPushButton::clicked, this, &SignInPage::start_sign_in);
    connect(username_, &QLineEdit::textEdited, this, [this] { show_error(error_, {}); });
    connect(password_, &QLineEdit::textEdited, this, [this] { show_error(error_, {}); });
    connect(&context_, &AppContext::databaseChanged, this, &SignInPage::update_laboratory);
    update_laboratory();
}

SignInPage::~SignInPage() {
    if (worker_) {
        worker_->wait(); // at most one verification (~100 ms); its result is then dropped
    }
}

void SignInPage::update_laboratory() {
    auto lab = store::get_laboratory(context_.db());
    laboratory_->setText(lab && *lab ? QString::fromStdString((*lab)->name) : QString());
    laboratory_->setVisible(!laboratory_->text().isEmpty());
}

void SignInPage::set_busy(bool busy) {
    sign_in_->setEnabled(!busy);
    username_->setReadOnly(busy);
    password_->setReadOnly(busy);
    status_->setText(busy ? tr("Checking the password…") : QString());
}

void SignInPage::start_sign_in() {
    if (busy()) {
        return;
    }
    if (username_->text().trimmed().isEmpty()) {
        show_error(error_, tr("Enter your username."));
        username_->setFocus();
        return;
    }
    // The user's hash is read here, on the database's thread; only the verification moves.
    auto credentials = session::read_sign_in(context_.db(), username_->text().toStdString());
    if (!credentials) {
        show_error(error_, sentence(credentials.error()));
        return;
    }
    show_error(error_, {});
    set_busy(true);
    worker_ = run_in_background(
        this,
        [credentials = *credentials, password = password_->text().toStdString()] {
            return session::verify_sign_in(credentials, password);
        },
        [this, credentials = *credentials](bool password_ok) {
            finish_sign_in(credentials, password_ok);
        });
}

void SignInPage::finish_sign_in(const session::SignInCredentials& credentials, bool password_ok) {
    set_busy(false);
    auto user = session::record_sign_in_attempt(context_.db(), credentials, password_ok,
                                                QDateTime::currentDateTimeUtc());
    password_->clear();
    if (!user) {
        const bool generic = user.error().message == session::wrong_credentials_message;
        show_error(error_, generic ? tr("Wrong username or password.") : sentence(user.error()));
        password_->setFocus();
        return;
    }
    show_error(error_, {});
    context_.set_user(*user);
    emit context_.databaseChanged(); // last_login_at changed
    emit signedIn();
}

} // namespace triaxcal::ui
