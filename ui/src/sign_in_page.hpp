// The sign-in screen: username and password, checked off the GUI thread (Argon2id takes about
// 100 ms on purpose), with the reason a sign-in failed shown under the form.
//
// Also the small helpers the account screens (sign-in, first start, users, change my password)
// share: running the slow password work on a thread of its own, a password change, and an error
// label.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/session/auth.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QColor>
#include <QLabel>
#include <QPalette>
#include <QPointer>
#include <QThread>
#include <QWidget>

#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

class QLineEdit;
class QPushButton;

namespace triaxcal::ui {

/// Runs `work()` on a new thread, then `done(result)` on `receiver`'s thread through a queued
/// connection (dropped if `receiver` is gone by then). `work` must not touch the database or
/// widgets. Returns the thread, which deletes itself when finished; keep it in a QPointer to know
/// whether it still runs, and wait() for it in the receiver's destructor.
template <class Work, class Done>
QThread* run_in_background(QObject* receiver, Work work, Done done) {
    using R = std::invoke_result_t<Work&>;
    auto result = std::make_shared<std::optional<R>>();
    QThread* thread =
        QThread::create([result, work = std::move(work)]() mutable { result->emplace(work()); });
    QObject::connect(thread, &QThread::finished, receiver,
                     [result, done = std::move(done)]() mutable {
                         if (*result) {
                             done(std::move(**result));
                         }
                     });
    QObject::connect(thread, &QThread::finished, thread, &QObject::deleteLater);
    thread->start();
    return thread;
}

/// A password change as session::plan_password_change authorised it: the slow part (the old
/// password checked, the policy, the hash) on a thread of its own, then the new hash stored on
/// `receiver`'s thread and `done(Result<bool>)` called with the outcome. The Users screen (an
/// administrator's reset) and Change my password share it.
template <class Done>
QThread* change_password_in_background(QObject* receiver, store::Database& db,
                                       const session::PasswordChangePlan& plan,
                                       std::optional<std::string> old_password,
                                       std::string new_password, Done done) {
    return run_in_background(
        receiver,
        [plan, old = std::move(old_password), fresh = std::move(new_password)] {
            return session::prepare_password_change(
                plan, old ? std::optional<std::string_view>(*old) : std::nullopt, fresh);
        },
        [&db, plan, done = std::move(done)](Result<std::string> hash) mutable {
            done(hash ? session::apply_password_change(db, plan, *hash)
                      : Result<bool>(hash.error()));
        });
}

/// A core error message ("the password has 6 characters: use at least 10") as a sentence.
inline QString sentence(const Error& error) {
    QString text = QString::fromStdString(error.message);
    if (!text.isEmpty()) {
        text[0] = text[0].toUpper();
        if (!text.endsWith(QLatin1Char('.'))) {
            text += QLatin1Char('.');
        }
    }
    return text;
}

/// A word-wrapped label for errors, hidden while empty. Its red is a semantic choice, picked to be
/// readable on the system palette whether that is light or dark.
inline QLabel* make_error_label(QWidget* parent, const QString& object_name) {
    auto* label = new QLabel(parent);
    label->setObjectName(object_name);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QPalette palette = label->palette();
    const bool dark = palette.color(QPalette::Window).lightness() < 128;
    palette.setColor(QPalette::WindowText, dark ? QColor(255, 128, 128) : QColor(176, 0, 32));
    label->setPalette(palette);
    label->hide();
    return label;
}

/// Shows `text` in an error label made by make_error_label, or hides it when empty.
inline void show_error(QLabel* label, const QString& text) {
    label->setText(text);
    label->setVisible(!text.isEmpty());
}

class SignInPage : public QWidget {
    Q_OBJECT

public:
    explicit SignInPage(AppContext& context, QWidget* parent = nullptr);
    ~SignInPage() override;

    /// Whether a password is being checked.
    bool busy() const { return !worker_.isNull(); }

signals:
    /// The user is signed in: context.user() is set.
    void signedIn();

private:
    void start_sign_in();
    void finish_sign_in(const session::SignInCredentials& credentials, bool password_ok);
    void set_busy(bool busy);
    void update_laboratory();

    AppContext& context_;
    QLabel* laboratory_ = nullptr;
    QLineEdit* username_ = nullptr;
    QLineEdit* password_ = nullptr;
    QPushButton* sign_in_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* error_ = nullptr;
    QPointer<QThread> worker_;
};

} // namespace triaxcal::ui
