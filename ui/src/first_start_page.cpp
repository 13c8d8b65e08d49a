// The first start of a new database (first_start_page.hpp).
#include "first_start_page.hpp"

#include "form_widgets.hpp"
#include "sign_in_page.hpp" // run_in_background, error labels

#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/laboratory.hpp>

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

namespace triaxcal::ui {

FirstStartPage::FirstStartPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("firstStartPage"));

    auto* title = new QLabel(tr("Welcome to TriaxCal"), this);
    QFont title_font = title->font();
    title_font.setPointSizeF(title_font.pointSizeF() * 1.6);
    title->setFont(title_font);
    auto* intro = new QLabel(tr("This database is new. Enter your laboratory, as it will appear "
                                "on certificates, and its first administrator, who can then add "
                                "the other users."),
                             this);
    intro->setWordWrap(true);

    auto* lab_box = new QGroupBox(tr("Laboratory"), this);
    lab_name_ = line_edit(lab_box, QStringLiteral("laboratoryName"));
    lab_address_ = new QPlainTextEdit(lab_box);
    lab_address_->setObjectName(QStringLiteral("laboratoryAddress"));
    lab_address_->setTabChangesFocus(true);
    // About three lines high, in the font's own units.
    lab_address_->setMaximumHeight(lab_address_->fontMetrics().lineSpacing() * 4);
    lab_accreditation_ = line_edit(lab_box, QStringLiteral("laboratoryAccreditation"));
    lab_accreditation_->setPlaceholderText(tr("For example ACCREDIA LAT N° 123"));
    lab_contact_ = line_edit(lab_box, QStringLiteral("laboratoryContact"));
    auto* lab_form = new QFormLayout(lab_box);
    lab_form->addRow(buddy_label(tr("&Name:"), lab_name_, lab_box), lab_name_);
    lab_form->addRow(buddy_label(tr("A&ddress:"), lab_address_, lab_box), lab_address_);
    lab_form->addRow(buddy_label(tr("A&ccreditation:"), lab_accreditation_, lab_box),
                     lab_accreditation_);
    lab_form->addRow(buddy_label(tr("C&ontact:"), lab_contact_, lab_box), lab_contact_);

    auto* admin_box = new QGroupBox(tr("Administrator"), this);
    username_ = line_edit(admin_box, QStringLiteral("adminUsername"));
    full_name_ = line_edit(admin_box, QStringLiteral("adminFullName"));
    password_ = line_edit(admin_box, QStringLiteral("adminPassword"));
    password_->setEchoMode(QLineEdit::Password);
    repeat_ = line_edit(admin_box, QStringLiteral("adminPasswordRepeat"));
    repeat_->setEchoMode(QLineEdit::Password);
    policy_error_ = make_error_label(admin_box, QStringLiteral("passwordPolicyError"));
    repeat_error_ = make_error_label(admin_box, QStringLiteral("passwordRepeatError"));
    auto* policy_hint = new QLabel(
        tr("At least %1 characters, not the username.").arg(session::min_password_length),
        admin_box);
    policy_hint->setWordWrap(true);
    auto* admin_form = new QFormLayout(admin_box);
    admin_form->addRow(buddy_label(tr("&Username:"), username_, admin_box), username_);
    admin_form->addRow(buddy_label(tr("&Full name:"), full_name_, admin_box), full_name_);
    admin_form->addRow(buddy_label(tr("&Password:"), password_, admin_box), password_);
    admin_form->addRow(QString(), policy_hint);
    admin_form->addRow(QString(), policy_error_);
    admin_form->addRow(buddy_label(tr("&Repeat password:"), repeat_, admin_box), repeat_);
    admin_form->addRow(QString(), repeat_error_);

    create_ = new QPushButton(tr("Create &laboratory"), this);
    create_->setObjectName(QStringLiteral("createLaboratoryButton"));
    create_->setDefault(true);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("firstStartStatus"));
    error_ = make_error_label(this, QStringLiteral("firstStartError"));

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(status_, 1);
    buttons->addWidget(create_);

    auto* content = new QWidget(this);
    auto* column = new QVBoxLayout(content);
    column->addWidget(title);
    column->addWidget(intro);
    column->addWidget(lab_box);
    column->addWidget(admin_box);
    column->addLayout(buttons);
    column->addWidget(error_);
    column->addStretch(1);

    // Scrolls on a small screen instead of squeezing the fields.
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(content);
    auto* row = new QHBoxLayout(this);
    row->addStretch(1);
    row->addWidget(scroll, 3);
    row->addStretch(1);

    setTabOrder(lab_name_, lab_address_);
    setTabOrder(lab_address_, lab_accreditation_);
    setTabOrder(lab_accreditation_, lab_contact_);
    setTabOrder(lab_contact_, username_);
    setTabOrder(username_, full_name_);
    setTabOrder(full_name_, password_);
    setTabOrder(password_, repeat_);
    setTabOrder(repeat_, create_);
    setFocusProxy(lab_name_);

    connect(password_, &QLineEdit::textChanged, this, &FirstStartPage::check_password_live);
    connect(repeat_, &QLineEdit::textChanged, this, &FirstStartPage::check_password_live);
    connect(username_, &QLineEdit::textChanged, this, &FirstStartPage::check_password_live);
    connect(repeat_, &QLineEdit::returnPressed, this, &FirstStartPage::create);
    connect(create_, &QPushButton::clicked, this, &FirstStartPage::create);
}

FirstStartPage::~FirstStartPage() {
    if (worker_) {
        worker_->wait();
    }
}

void FirstStartPage::check_password_live() {
    // The policy check is a few comparisons: cheap enough for every keystroke.
    const QString password = password_->text();
    if (password.isEmpty()) {
        show_error(policy_error_, {});
    } else {
        auto ok = session::check_password_policy(password.toStdString(),
                                                 username_->text().trimmed().toStdString());
        show_error(policy_error_, ok ? QString() : sentence(ok.error()));
    }
    const bool differ = !repeat_->text().isEmpty() && repeat_->text() != password;
    show_error(repeat_error_, differ ? tr("The two passwords differ.") : QString());
}

void FirstStartPage::set_busy(bool busy) {
    create_->setEnabled(!busy);
    // What is saved is read when the hash is ready: keep it as it was checked.
    for (QLineEdit* edit :
         {lab_name_, lab_accreditation_, lab_contact_, username_, full_name_, password_, repeat_}) {
        edit->setReadOnly(busy);
    }
    lab_address_->setReadOnly(busy);
    status_->setText(busy ? tr("Saving…") : QString());
}

void FirstStartPage::create() {
    if (busy()) {
        return;
    }
    show_error(error_, {});
    if (lab_name_->text().trimmed().isEmpty()) {
        show_error(error_, tr("Enter the laboratory's name."));
        lab_name_->setFocus();
        return;
    }
    if (username_->text().trimmed().isEmpty()) {
        show_error(error_, tr("Enter a username for the administrator."));
        username_->setFocus();
        return;
    }
    auto policy = session::check_password_policy(password_->text().toStdString(),
                                                 username_->text().trimmed().toStdString());
    if (!policy) {
        show_error(policy_error_, sentence(policy.error()));
        password_->setFocus();
        return;
    }
    if (repeat_->text() != password_->text()) {
        show_error(repeat_error_, tr("The two passwords differ."));
        repeat_->setFocus();
        return;
    }
    auto empty = session::needs_first_administrator(context_.db());
    if (!empty || !*empty) {
        show_error(error_, empty ? tr("This database already has users: sign in instead.")
                                 : sentence(empty.error()));
        return;
    }
    set_busy(true);
    worker_ = run_in_background(
        this,
        [password = password_->text().toStdString()] { return session::hash_password(password); },
        [this](Result<std::string> hash) {
            if (!hash) {
                set_busy(false);
                show_error(error_, sentence(hash.error()));
                return;
            }
            finish_create(std::move(*hash));
        });
}

void FirstStartPage::finish_create(std::string password_hash) {
    set_busy(false);
    store::Laboratory lab;
    lab.name = lab_name_->text().trimmed().toStdString();
    lab.address = lab_address_->toPlainText().trimmed().toStdString();
    lab.accreditation = lab_accreditation_->text().trimmed().toStdString();
    lab.contact = lab_contact_->text().trimmed().toStdString();
    auto admin =
        session::save_first_administrator(context_.db(), lab, username_->text().toStdString(),
                                          full_name_->text().toStdString(), password_hash);
    if (!admin) {
        show_error(error_, sentence(admin.error()));
        return;
    }
    password_->clear();
    repeat_->clear();
    context_.set_user(*admin);
    emit context_.databaseChanged();
    emit laboratoryCreated();
}

} // namespace triaxcal::ui
