// The signature panel of the review screen (review_signatures.hpp).
#include "review_signatures.hpp"

#include "sign_in_page.hpp"
#include "users_page.hpp"

#include <QDateTime>
#include <QFormLayout>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <string>

namespace triaxcal::ui {

namespace {

constexpr std::array meanings{store::SignatureMeaning::performed, store::SignatureMeaning::reviewed,
                              store::SignatureMeaning::approved};

QString step_name(store::SignatureMeaning meaning) {
    switch (meaning) {
    case store::SignatureMeaning::performed:
        return ReviewSignaturesPanel::tr("Performed");
    case store::SignatureMeaning::reviewed:
        return ReviewSignaturesPanel::tr("Reviewed");
    case store::SignatureMeaning::approved:
        return ReviewSignaturesPanel::tr("Approved");
    }
    return {};
}

/// A label shown only while it says something.
void show_text(QLabel* label, const QString& text) {
    label->setText(text);
    label->setVisible(!text.isEmpty());
}

QString printed_name(const store::User& user) {
    return QString::fromStdString(user.full_name.empty() ? user.username : user.full_name);
}

} // namespace

QString signature_statement(store::SignatureMeaning meaning) {
    switch (meaning) {
    case store::SignatureMeaning::performed:
        return ReviewSignaturesPanel::tr("I performed this calibration.");
    case store::SignatureMeaning::reviewed:
        return ReviewSignaturesPanel::tr("I reviewed this calibration and its certificate draft.");
    case store::SignatureMeaning::approved:
        return ReviewSignaturesPanel::tr("I approve this certificate.");
    }
    return {};
}

QString shown_utc(const std::string& iso) {
    const QDateTime t = QDateTime::fromString(QString::fromStdString(iso), Qt::ISODateWithMs);
    return t.isValid() ? ReviewSignaturesPanel::tr("%1 UTC").arg(
                             t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")))
                       : QString::fromStdString(iso);
}

ReviewSignaturesPanel::ReviewSignaturesPanel(AppContext& context, QWidget* parent)
    : QGroupBox(tr("Electronic signatures"), parent), context_(context) {
    setObjectName(QStringLiteral("reviewSignatures"));
    auto* steps = new QGridLayout;
    steps->setColumnStretch(1, 1);
    for (std::size_t i = 0; i < meanings.size(); ++i) {
        auto* name = new QLabel(QStringLiteral("<b>%1</b>").arg(step_name(meanings[i])), this);
        states_[i] = new QLabel(this);
        const std::string_view meaning = store::to_string(meanings[i]);
        states_[i]->setObjectName(
            QStringLiteral("signatureState_%1")
                .arg(QString::fromLatin1(meaning.data(), static_cast<qsizetype>(meaning.size()))));
        states_[i]->setWordWrap(true);
        states_[i]->setTextFormat(Qt::RichText);
        states_[i]->setTextInteractionFlags(Qt::TextSelectableByMouse);
        steps->addWidget(name, static_cast<int>(i), 0, Qt::AlignTop);
        steps->addWidget(states_[i], static_cast<int>(i), 1);
    }

    auto* line = new QFrame(this);
    line->setFrameShape(QFrame::HLine);
    line->setFrameShadow(QFrame::Sunken);

    statement_ = new QLabel(this);
    statement_->setObjectName(QStringLiteral("signatureStatement"));
    statement_->setWordWrap(true);
    statement_->setTextFormat(Qt::RichText);
    signer_ = new QLabel(this);
    signer_->setObjectName(QStringLiteral("signatureSigner"));
    signer_->setWordWrap(true);
    signer_->setTextFormat(Qt::RichText);
    password_ = new QLineEdit(this);
    password_->setObjectName(QStringLiteral("signaturePassword"));
    password_->setEchoMode(QLineEdit::Password);
    comment_ = new QLineEdit(this);
    comment_->setObjectName(QStringLiteral("signatureComment"));
    comment_->setPlaceholderText(tr("Optional"));
    sign_ = new QPushButton(tr("&Sign"), this);
    sign_->setObjectName(QStringLiteral("signButton"));
    hint_ = new QLabel(this);
    hint_->setObjectName(QStringLiteral("signatureHint"));
    hint_->setWordWrap(true);
    hint_->setTextFormat(Qt::RichText);
    progress_ = new QLabel(this);
    progress_->setObjectName(QStringLiteral("signatureProgress"));
    notice_ = new QLabel(this);
    notice_->setObjectName(QStringLiteral("signatureNotice"));
    notice_->setWordWrap(true);
    notice_->setTextFormat(Qt::RichText);
    notice_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    error_ = make_error_label(this, QStringLiteral("signatureError"));

    auto* form = new QFormLayout;
    form->addRow(tr("Pass&word:"), password_);
    form->addRow(tr("C&omment:"), comment_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(progress_, 1);
    buttons->addWidget(sign_);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(steps);
    layout->addWidget(line);
    layout->addWidget(statement_);
    layout->addWidget(signer_);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(hint_);
    layout->addWidget(notice_);
    layout->addWidget(error_);

    connect(sign_, &QPushButton::clicked, this, &ReviewSignaturesPanel::start_signing);
    connect(password_, &QLineEdit::returnPressed, this, &ReviewSignaturesPanel::start_signing);
    connect(password_, &QLineEdit::textEdited, this, [this] { show_error(error_, {}); });
    clear();
}

ReviewSignaturesPanel::~ReviewSignaturesPanel() {
    if (worker_) {
        worker_->wait(); // one verification (~100 ms); its answer is then dropped
    }
}

void ReviewSignaturesPanel::clear() {
    session_id_ = 0;
    status_.reset();
    for (QLabel* state : states_) {
        state->setText(tr("Not signed"));
    }
    show_text(notice_, {});
    show_error(error_, {});
    update_controls();
}

void ReviewSignaturesPanel::show_status(std::int64_t session_id,
                                        const session::ReviewStatus& status) {
    if (session_id != session_id_) {
        show_text(notice_, {});
        show_error(error_, {});
        password_->clear();
        comment_->clear();
    }
    session_id_ = session_id;
    status_ = status;
    for (std::size_t i = 0; i < meanings.size(); ++i) {
        QString text = status.stage == session::ReviewStage::issued ? tr("Signed before the issue")
                       : status.next == meanings[i]                 ? tr("Awaiting this signature")
                                                                    : tr("Not signed");
        for (const store::Signature& s : status.signatures) {
            if (s.meaning != meanings[i]) {
                continue;
            }
            text = tr("Signed by %1 (%2), %3")
                       .arg(QString::fromStdString(s.signer_name).toHtmlEscaped(),
                            role_name(s.signer_role).toLower(), shown_utc(s.signed_at));
            if (!s.comment.empty()) {
                text += tr(": “%1”").arg(QString::fromStdString(s.comment).toHtmlEscaped());
            }
        }
        states_[i]->setText(text);
    }
    update_controls();
}

void ReviewSignaturesPanel::update_controls() {
    const auto& user = context_.user();
    const bool asked = status_ && status_->next && !busy();
    for (QWidget* w : std::initializer_list<QWidget*>{statement_, signer_, password_, comment_}) {
        w->setVisible(status_ && status_->next);
    }
    sign_->setVisible(status_ && status_->next);
    QString hint;
    bool may = false;
    if (!status_) {
        hint = tr("Choose a calibration to see its signatures.");
    } else if (!status_->next) {
        hint = status_->stage == session::ReviewStage::not_ready
                   ? tr("No signature can be given yet: %1")
                         .arg(QString::fromStdString(status_->reason).toHtmlEscaped())
               : status_->stage == session::ReviewStage::issued
                   ? tr("The certificate is issued. A correction is a reissue: prepare it above.")
                   : tr("All three signatures are recorded: a metrologist can issue the "
                        "certificate.");
    } else {
        statement_->setText(tr("<b>%1</b>").arg(signature_statement(*status_->next)));
        if (!user) {
            signer_->setText(tr("Sign in to sign."));
        } else {
            signer_->setText(
                tr("Signing as %1 (%2). Your password confirms this electronic "
                   "signature; your name, role and the date and time are recorded "
                   "with it.")
                    .arg(printed_name(*user).toHtmlEscaped(), role_name(user->role).toLower()));
            // Only a hint where the signature can succeed: the core decides (review.hpp).
            if (*status_->next == store::SignatureMeaning::performed) {
                may = user->id == status_->operator_id;
                if (!may) {
                    hint = tr("Only the operator who performed this calibration signs that it "
                              "was performed.");
                }
            } else {
                may = user->role == store::Role::metrologist;
                if (!may) {
                    hint = tr("Only a metrologist reviews and approves a calibration.");
                }
            }
        }
    }
    sign_->setEnabled(asked && may);
    password_->setEnabled(asked && may);
    comment_->setEnabled(asked && may);
    hint_->setText(hint);
    hint_->setVisible(!hint.isEmpty());
}

void ReviewSignaturesPanel::start_signing() {
    if (busy() || !status_ || !status_->next || !context_.user() || !sign_->isEnabled()) {
        return;
    }
    if (password_->text().isEmpty()) {
        show_error(error_, tr("Type your password to sign."));
        password_->setFocus();
        return;
    }
    const session::SignatureRequest request{session_id_, *status_->next, context_.user()->username,
                                            comment_->text().trimmed().toStdString()};
    // The database steps on this (its) thread; only the verification moves.
    auto plan = session::plan_signature(context_.db(), request);
    if (!plan) {
        show_error(error_, sentence(plan.error()));
        return;
    }
    show_error(error_, {});
    show_text(notice_, {});
    progress_->setText(tr("Checking the password…"));
    worker_ = run_in_background(
        this,
        [credentials = plan->credentials, password = password_->text().toStdString()] {
            return session::verify_sign_in(credentials, password);
        },
        [this, plan = *plan](bool password_ok) { finish_signing(plan, password_ok); });
    password_->clear();
    update_controls();
}

void ReviewSignaturesPanel::finish_signing(const session::SignaturePlan& plan, bool password_ok) {
    worker_.clear(); // finished: the thread deletes itself
    progress_->clear();
    auto signature = session::record_signature(context_.db(), plan, password_ok,
                                               QDateTime::currentDateTimeUtc());
    if (!signature) {
        const std::string& message = signature.error().message;
        const bool wrong = message.size() >= session::wrong_credentials_message.size() &&
                           message.ends_with(session::wrong_credentials_message);
        show_error(error_, wrong ? tr("Wrong password: the signature was not recorded.")
                                 : sentence(signature.error()));
        update_controls();
        password_->setFocus();
        emit context_.databaseChanged(); // a failed attempt counts towards the lockout
        return;
    }
    show_text(notice_,
              tr("Signature recorded: %1 (%2), %3, “%4”")
                  .arg(QString::fromStdString(signature->signer_name).toHtmlEscaped(),
                       role_name(signature->signer_role).toLower(), shown_utc(signature->signed_at),
                       signature_statement(signature->meaning)));
    comment_->clear();
    emit context_.databaseChanged();
    emit signatureRecorded();
}

} // namespace triaxcal::ui
