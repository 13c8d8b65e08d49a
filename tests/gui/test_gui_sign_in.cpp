// The account screens driven offscreen by keys and clicks: the first start creates the
// laboratory and its administrator (and refuses a weak password inline), the sign-in page signs
// in by Enter and shows the reason a sign-in failed, and the users page lets an administrator
// create an operator whose creation then shows in the audit trail, while refusing an operator.
#include "audit_view.hpp"
#include "first_start_page.hpp"
#include "password_dialog.hpp"
#include "sign_in_page.hpp"
#include "users_page.hpp"

#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/ui/app_context.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <optional>

using namespace triaxcal;
using namespace triaxcal::ui;

namespace {

constexpr int hash_timeout_ms = 20000; // Argon2id on a busy CI machine, with margin
const char* const admin_password = "correct horse battery";

template <class T> T* child(QWidget& parent, const char* name) {
    return parent.findChild<T*>(QString::fromLatin1(name));
}

/// The lines of an AuditView's model, one QStringList per line, for searching.
QList<QStringList> audit_lines(const AuditView& view) {
    QList<QStringList> out;
    const QStandardItemModel& m = view.model();
    for (int r = 0; r < m.rowCount(); ++r) {
        QStringList line;
        for (int c = 0; c < m.columnCount(); ++c) {
            line << m.index(r, c).data().toString();
        }
        out << line;
    }
    return out;
}

} // namespace

class TestGuiSignIn : public QObject {
    Q_OBJECT

    std::optional<QTemporaryDir> dir_;
    std::optional<store::Database> db_;
    std::unique_ptr<AppContext> context_;

    store::Database& db() { return *db_; }

    void with_administrator() {
        store::Laboratory lab;
        lab.name = "Vibration Lab";
        auto admin = session::create_first_administrator(db(), lab, "admin", "Ada Administrator",
                                                         admin_password);
        QVERIFY2(admin.ok(), admin ? "" : admin.error().message.c_str());
    }

private slots:
    void init() {
        dir_.emplace();
        const QString path = dir_->filePath(QStringLiteral("lab.db"));
        auto opened = store::Database::open(path);
        QVERIFY2(opened.ok(), opened ? "" : opened.error().message.c_str());
        db_.emplace(std::move(*opened));
        context_ = std::make_unique<AppContext>(*db_, path, rig::RigConfig{});
    }
    void cleanup() {
        context_.reset();
        db_.reset();
        dir_.reset();
    }

    void first_start_creates_the_laboratory_and_administrator() {
        FirstStartPage page(*context_);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        auto* name = child<QLineEdit>(page, "laboratoryName");
        auto* address = child<QPlainTextEdit>(page, "laboratoryAddress");
        auto* accreditation = child<QLineEdit>(page, "laboratoryAccreditation");
        auto* username = child<QLineEdit>(page, "adminUsername");
        auto* full_name = child<QLineEdit>(page, "adminFullName");
        auto* password = child<QLineEdit>(page, "adminPassword");
        auto* repeat = child<QLineEdit>(page, "adminPasswordRepeat");
        auto* policy = child<QLabel>(page, "passwordPolicyError");
        auto* create = child<QPushButton>(page, "createLaboratoryButton");
        QVERIFY(name && address && accreditation && username && full_name && password && repeat &&
                policy && create);
        QCOMPARE(password->echoMode(), QLineEdit::Password);
        QSignalSpy created(&page, &FirstStartPage::laboratoryCreated);

        QTest::keyClicks(name, QStringLiteral("Vibration Lab"));
        QTest::keyClicks(address, QStringLiteral("Via Roma 1, Torino"));
        QTest::keyClicks(accreditation, QStringLiteral("LAT 123"));
        QTest::keyClicks(username, QStringLiteral("admin"));
        QTest::keyClicks(full_name, QStringLiteral("Ada Administrator"));

        // A short password: the policy error shows as it is typed, and nothing is created.
        QTest::keyClicks(password, QStringLiteral("short"));
        QTest::keyClicks(repeat, QStringLiteral("short"));
        QVERIFY(policy->isVisible());
        QVERIFY2(policy->text().contains(QStringLiteral("use at least 10")),
                 qPrintable(policy->text()));
        QTest::mouseClick(create, Qt::LeftButton);
        QVERIFY(!page.busy());
        QCOMPARE(created.count(), 0);
        QCOMPARE(*session::needs_first_administrator(db()), true);

        password->clear();
        repeat->clear();
        QVERIFY(!policy->isVisible());
        QTest::keyClicks(password, QString::fromLatin1(admin_password));
        QVERIFY(!policy->isVisible());
        QTest::keyClicks(repeat, QString::fromLatin1(admin_password));
        QTest::mouseClick(create, Qt::LeftButton);
        QVERIFY(page.busy()); // hashing off the GUI thread
        QVERIFY(!create->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(created.count(), 1, hash_timeout_ms);

        QVERIFY(context_->user());
        QCOMPARE(context_->user()->username, std::string("admin"));
        QCOMPARE(context_->user()->role, store::Role::administrator);
        const auto lab = store::get_laboratory(db());
        QVERIFY(lab && *lab);
        QCOMPARE((*lab)->name, std::string("Vibration Lab"));
        QCOMPARE((*lab)->address, std::string("Via Roma 1, Torino"));
        QCOMPARE((*lab)->accreditation, std::string("LAT 123"));
        QVERIFY(session::sign_in(db(), "admin", admin_password, QDateTime::currentDateTimeUtc()));
    }

    void sign_in_by_keys_and_enter() {
        with_administrator();
        SignInPage page(*context_);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        auto* username = child<QLineEdit>(page, "signInUsername");
        auto* password = child<QLineEdit>(page, "signInPassword");
        auto* button = child<QPushButton>(page, "signInButton");
        QVERIFY(username && password && button);
        QCOMPARE(password->echoMode(), QLineEdit::Password);
        QSignalSpy signed_in(&page, &SignInPage::signedIn);

        QTest::keyClicks(username, QStringLiteral("admin"));
        QTest::keyClick(username, Qt::Key_Tab);
        QTest::keyClicks(password, QString::fromLatin1(admin_password));
        QTest::keyClick(password, Qt::Key_Return);
        QVERIFY(page.busy());
        QVERIFY(!button->isEnabled()); // disabled while the password is checked
        QTRY_COMPARE_WITH_TIMEOUT(signed_in.count(), 1, hash_timeout_ms);
        QVERIFY(button->isEnabled());
        QVERIFY(context_->user());
        QCOMPARE(context_->user()->username, std::string("admin"));
        QVERIFY(context_->user()->last_login_at);
        QVERIFY(password->text().isEmpty());
    }

    void wrong_password_shows_the_message() {
        with_administrator();
        SignInPage page(*context_);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        auto* username = child<QLineEdit>(page, "signInUsername");
        auto* password = child<QLineEdit>(page, "signInPassword");
        auto* error = child<QLabel>(page, "signInError");
        QVERIFY(username && password && error);
        QSignalSpy signed_in(&page, &SignInPage::signedIn);

        QTest::keyClicks(username, QStringLiteral("admin"));
        QTest::keyClicks(password, QStringLiteral("not the password"));
        QTest::keyClick(password, Qt::Key_Enter);
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), hash_timeout_ms);
        QVERIFY(error->isVisible());
        QCOMPARE(error->text(), QStringLiteral("Wrong username or password."));
        QCOMPARE(signed_in.count(), 0);
        QVERIFY(!context_->user());
        QCOMPARE(store::find_user(db(), "admin")->value().failed_attempts, 1);

        // An unknown user reads exactly the same.
        username->clear();
        QTest::keyClicks(username, QStringLiteral("nobody"));
        QTest::keyClicks(password, QStringLiteral("not the password"));
        QTest::keyClick(password, Qt::Key_Return);
        QVERIFY(!error->isVisible()); // cleared while checking
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), hash_timeout_ms);
        QCOMPARE(error->text(), QStringLiteral("Wrong username or password."));
        QCOMPARE(signed_in.count(), 0);
    }

    void administrator_creates_an_operator_and_sees_its_audit() {
        with_administrator();
        context_->set_user(store::find_user(db(), "admin")->value());
        UsersPage page(*context_);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        auto* refusal = child<QLabel>(page, "usersRefusal");
        auto* table = child<QTableView>(page, "usersTable");
        auto* username = child<QLineEdit>(page, "newUsername");
        auto* full_name = child<QLineEdit>(page, "newFullName");
        auto* role = child<QComboBox>(page, "newRole");
        auto* password = child<QLineEdit>(page, "newPassword");
        auto* repeat = child<QLineEdit>(page, "newPasswordRepeat");
        auto* create = child<QPushButton>(page, "createUserButton");
        auto* audit = child<AuditView>(page, "userAudit");
        QVERIFY(refusal && table && username && full_name && role && password && repeat && create &&
                audit);
        QVERIFY(!refusal->isVisible());
        QVERIFY(table->isVisible());
        QCOMPARE(table->model()->rowCount(), 1);

        QTest::keyClicks(username, QStringLiteral("olga"));
        QTest::keyClicks(full_name, QStringLiteral("Olga Operator"));
        QCOMPARE(role->currentText(), QStringLiteral("Operator"));
        QTest::keyClicks(password, QStringLiteral("operator pass 42"));
        QTest::keyClicks(repeat, QStringLiteral("operator pass 42"));
        QTest::mouseClick(create, Qt::LeftButton);
        QVERIFY(page.busy());
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), hash_timeout_ms);

        const auto olga = store::find_user(db(), "olga");
        QVERIFY(olga && *olga);
        QCOMPARE((*olga)->role, store::Role::operator_);
        QCOMPARE((*olga)->full_name, std::string("Olga Operator"));
        QCOMPARE(table->model()->rowCount(), 2);
        QCOMPARE(page.selected_user_id().value_or(0), (*olga)->id);
        QVERIFY(username->text().isEmpty());

        // The audit view shows the insert of olga, by admin, with the reason.
        const QList<QStringList> lines = audit_lines(*audit);
        QVERIFY(!lines.isEmpty());
        bool found_username = false;
        for (const QStringList& line : lines) {
            QCOMPARE(line[AuditView::What], QStringLiteral("Insert"));
            QCOMPARE(line[AuditView::Who], QStringLiteral("admin"));
            QCOMPARE(line[AuditView::Reason], QStringLiteral("user created by an administrator"));
            QVERIFY2(!line[AuditView::NewValue].contains(QStringLiteral("$argon2id$")),
                     "the password hash must not be shown");
            if (line[AuditView::Field] == QLatin1String("username")) {
                found_username = line[AuditView::NewValue] == QLatin1String("olga") &&
                                 line[AuditView::OldValue].isEmpty();
            }
        }
        QVERIFY(found_username);

        // The new operator signs in with the password given.
        QVERIFY(
            session::sign_in(db(), "olga", "operator pass 42", QDateTime::currentDateTimeUtc()));
    }

    // Users → Reset password: an administrator sets another user's password (no old one asked);
    // a weak one is refused in the form, a good one signs in and the old one no longer does.
    void administrator_resets_an_operators_password() {
        with_administrator();
        auto hash = session::hash_password("operator pass 42");
        QVERIFY(hash);
        store::User op;
        op.username = "olga";
        auto added =
            session::add_user(db(), store::find_user(db(), "admin")->value().id, op, *hash);
        QVERIFY(added);
        context_->set_user(store::find_user(db(), "admin")->value());
        UsersPage page(*context_);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        page.select_user(added->id);
        QCOMPARE(page.selected_user_id().value_or(0), added->id);
        auto* fresh = child<QLineEdit>(page, "resetPassword");
        auto* repeat = child<QLineEdit>(page, "resetPasswordRepeat");
        auto* reset = child<QPushButton>(page, "resetPasswordButton");
        auto* error = child<QLabel>(page, "resetPasswordError");
        QVERIFY(fresh && repeat && reset && error);

        fresh->setText(QStringLiteral("short"));
        repeat->setText(QStringLiteral("short"));
        reset->click();
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), hash_timeout_ms);
        QVERIFY2(error->text().contains(QStringLiteral("at least 10")), qPrintable(error->text()));

        fresh->setText(QStringLiteral("a reset pass phrase"));
        repeat->setText(QStringLiteral("a reset pass phrase"));
        reset->click();
        QVERIFY(page.busy());
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), hash_timeout_ms);
        QVERIFY2(error->text().isEmpty() || !error->isVisible(), qPrintable(error->text()));
        QVERIFY(fresh->text().isEmpty());
        QVERIFY(
            session::sign_in(db(), "olga", "a reset pass phrase", QDateTime::currentDateTimeUtc()));
        QVERIFY(
            !session::sign_in(db(), "olga", "operator pass 42", QDateTime::currentDateTimeUtc()));
    }

    void operator_is_refused() {
        with_administrator();
        auto hash = session::hash_password("operator pass 42");
        QVERIFY(hash);
        store::User op;
        op.username = "olga";
        auto added =
            session::add_user(db(), store::find_user(db(), "admin")->value().id, op, *hash);
        QVERIFY(added);
        context_->set_user(*added);
        UsersPage page(*context_);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        auto* refusal = child<QLabel>(page, "usersRefusal");
        auto* table = child<QTableView>(page, "usersTable");
        QVERIFY(refusal && table);
        QVERIFY(refusal->isVisible());
        QVERIFY2(
            refusal->text().startsWith(QStringLiteral("Only an administrator can manage users")),
            qPrintable(refusal->text()));
        QVERIFY(refusal->text().contains(QStringLiteral("olga")));
        QVERIFY(!table->isVisible());
        QCOMPARE(table->model()->rowCount(), 0); // nothing listed behind the refusal

        // Signing in as the administrator opens the page.
        context_->set_user(store::find_user(db(), "admin")->value());
        QVERIFY(!refusal->isVisible());
        QVERIFY(table->isVisible());
        QCOMPARE(table->model()->rowCount(), 2);
    }

    // Session → Change my password: an operator (who cannot open Users) changes their own,
    // with the old one; a wrong old password, two different new ones and a weak one are refused
    // in the dialog, which stays open; the new one then signs in and the old one no longer does.
    void an_operator_changes_their_own_password() {
        with_administrator();
        auto hash = session::hash_password("operator pass 42");
        QVERIFY(hash);
        store::User op;
        op.username = "olga";
        op.full_name = "Olga Operator";
        auto added =
            session::add_user(db(), store::find_user(db(), "admin")->value().id, op, *hash);
        QVERIFY(added);
        context_->set_user(*added);

        MainWindow window(*context_);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* action = window.findChild<QAction*>(QStringLiteral("changePasswordAction"));
        QVERIFY(action);
        action->trigger();
        auto* dialog = window.findChild<PasswordDialog*>();
        QVERIFY(dialog);
        QTRY_VERIFY(dialog->isVisible());
        auto* current = child<QLineEdit>(*dialog, "currentPassword");
        auto* fresh = child<QLineEdit>(*dialog, "newPassword");
        auto* repeat = child<QLineEdit>(*dialog, "repeatPassword");
        auto* error = child<QLabel>(*dialog, "passwordError");
        auto* buttons = dialog->findChild<QDialogButtonBox*>();
        QVERIFY(current && fresh && repeat && error && buttons);
        QCOMPARE(fresh->echoMode(), QLineEdit::Password);
        const auto submit = [&](const char* old_password, const char* new_password,
                                const char* repeated) {
            for (QLineEdit* field : {current, fresh, repeat}) {
                field->clear();
            }
            QTest::keyClicks(current, QLatin1String(old_password));
            QTest::keyClicks(fresh, QLatin1String(new_password));
            QTest::keyClicks(repeat, QLatin1String(repeated));
            QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
        };

        submit("operator pass 42", "a new pass phrase", "a new pass phrasf");
        QVERIFY(error->isVisible());
        QVERIFY2(error->text().contains(QStringLiteral("differ")), qPrintable(error->text()));
        submit("operator pass 42", "short", "short");
        QTRY_VERIFY_WITH_TIMEOUT(!dialog->busy(), hash_timeout_ms);
        QVERIFY2(error->text().contains(QStringLiteral("at least 10")), qPrintable(error->text()));
        submit("not my password", "a new pass phrase", "a new pass phrase");
        QTRY_VERIFY_WITH_TIMEOUT(!dialog->busy(), hash_timeout_ms);
        QVERIFY(dialog->isVisible());
        QVERIFY(error->isVisible());
        QVERIFY(session::sign_in(db(), "olga", "operator pass 42",
                                 QDateTime::currentDateTimeUtc())); // nothing changed yet

        QPointer<PasswordDialog> open = dialog;
        submit("operator pass 42", "a new pass phrase", "a new pass phrase");
        QTRY_VERIFY_WITH_TIMEOUT(open.isNull(), hash_timeout_ms); // accepted and deleted
        QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("changed")),
                 qPrintable(window.statusBar()->currentMessage()));
        QVERIFY(
            session::sign_in(db(), "olga", "a new pass phrase", QDateTime::currentDateTimeUtc()));
        QVERIFY(
            !session::sign_in(db(), "olga", "operator pass 42", QDateTime::currentDateTimeUtc()));
    }
};

QTEST_MAIN(TestGuiSignIn)
#include "test_gui_sign_in.moc"
