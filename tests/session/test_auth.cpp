// Authentication (auth.hpp): Argon2id hashes, the password policy, sign-in with its messages and
// the lockout driven through `now_utc`, the first administrator, user administration and
// password changes, and what each writes to the audit trail.
#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/laboratory.hpp>

#include <QTemporaryDir>
#include <QTest>

#include <optional>

using namespace triaxcal;
using namespace triaxcal::session;

namespace {

#define REQUIRE_OK(expr)                                                                           \
    do {                                                                                           \
        const auto& r_ = (expr);                                                                   \
        QVERIFY2(r_.ok(), r_ ? "" : r_.error().message.c_str());                                   \
    } while (false)

QString message(const Error& e) {
    return QString::fromStdString(e.message);
}

const QDateTime t0 = QDateTime(QDate(2026, 12, 13), QTime(9, 41, 7, 123), Qt::UTC);
constexpr std::string_view admin_password = "correct horse battery";
constexpr std::string_view operator_password = "operator pass 42";

store::Laboratory sample_laboratory() {
    store::Laboratory lab;
    lab.name = "Vibration Lab";
    lab.address = "Via Roma 1, Torino";
    lab.accreditation = "ACCREDIA LAT N° 123";
    return lab;
}

std::int64_t audit_rows(store::Database& db) {
    auto all = store::list_audit(db);
    return all ? static_cast<std::int64_t>(all->size()) : -1;
}

std::optional<store::AuditEntry> last_audit(store::Database& db, std::int64_t user_id) {
    store::AuditFilter filter;
    filter.table_name = "users";
    filter.row_id = user_id;
    filter.newest_first = true;
    filter.limit = 1;
    auto rows = store::list_audit(db, filter);
    if (!rows || rows->empty()) {
        return std::nullopt;
    }
    return rows->front();
}

} // namespace

class TestAuth : public QObject {
    Q_OBJECT

    std::optional<QTemporaryDir> dir_;
    std::optional<store::Database> db_;
    store::User admin_;

    store::Database& db() { return *db_; }

    /// An administrator "admin" and an operator "olga".
    store::User add_operator() {
        auto hash = hash_password(operator_password);
        if (!hash) {
            return {};
        }
        store::User op;
        op.username = "olga";
        op.full_name = "Olga Operator";
        op.role = store::Role::operator_;
        auto added = add_user(db(), admin_.id, op, *hash);
        return added ? *added : store::User{};
    }

private slots:
    void init() {
        dir_.emplace();
        auto opened = store::Database::open(dir_->filePath(QStringLiteral("lab.db")));
        QVERIFY2(opened.ok(), opened ? "" : opened.error().message.c_str());
        db_.emplace(std::move(*opened));
        auto admin = create_first_administrator(db(), sample_laboratory(), "admin",
                                                "Ada Administrator", admin_password);
        REQUIRE_OK(admin);
        admin_ = *admin;
    }
    void cleanup() {
        db_.reset();
        dir_.reset();
    }

    // --- Passwords ---------------------------------------------------------------------------

    void hash_is_argon2id_and_verifies() {
        auto hash = hash_password("a long enough password");
        REQUIRE_OK(hash);
        QVERIFY2(hash->starts_with("$argon2id$v=19$m=65536,t=2,p=1$"), hash->c_str());
        QVERIFY(is_argon2id_hash(*hash));
        QVERIFY(verify_password(*hash, "a long enough password"));
        QVERIFY(!verify_password(*hash, "a long enough passwore"));
        QVERIFY(!verify_password(*hash, ""));
        // A fresh salt every time: the same password never gives the same string.
        auto again = hash_password("a long enough password");
        REQUIRE_OK(again);
        QVERIFY(*again != *hash);
        QVERIFY(verify_password(*again, "a long enough password"));
        // Anything but an Argon2 string is refused, including the password itself.
        QVERIFY(!verify_password("a long enough password", "a long enough password"));
        QVERIFY(!is_argon2id_hash("$argon2i$v=19$m=4096,t=3,p=1$abc$def"));
    }

    void password_policy_data() {
        QTest::addColumn<QString>("password");
        QTest::addColumn<QString>("username");
        QTest::addColumn<QString>("error"); // empty: accepted
        QTest::newRow("ten characters") << "abcdefghij"
                                        << "olga"
                                        << "";
        QTest::newRow("nine characters") << "abcdefghi"
                                         << "olga"
                                         << "the password has 9 characters: use at least 10";
        QTest::newRow("empty") << ""
                               << "olga"
                               << "the password has 0 characters: use at least 10";
        // Characters, not bytes: 9 accented letters are 18 bytes of UTF-8 and still too short.
        QTest::newRow("nine accented") << "ééééééééè"
                                       << "olga"
                                       << "the password has 9 characters: use at least 10";
        QTest::newRow("ten accented") << "àèìòùàèìòù"
                                      << "olga"
                                      << "";
        QTest::newRow("the username") << "administrator"
                                      << "administrator"
                                      << "the password is the username";
        QTest::newRow("the username in capitals") << "ADMINISTRATOR"
                                                  << "administrator"
                                                  << "the password is the username";
        QTest::newRow("contains the username") << "administrator1"
                                               << "administrator"
                                               << "";
        QTest::newRow("one character") << "aaaaaaaaaaaa"
                                       << "olga"
                                       << "the password repeats one character";
        QTest::newRow("two characters") << "aaaaaaaaaab"
                                        << "olga"
                                        << "";
        QTest::newRow("spaces only") << "            "
                                     << "olga"
                                     << "the password repeats one character";
    }
    void password_policy() {
        QFETCH(QString, password);
        QFETCH(QString, username);
        QFETCH(QString, error);
        const auto result = check_password_policy(password.toStdString(), username.toStdString());
        if (error.isEmpty()) {
            REQUIRE_OK(result);
        } else {
            QVERIFY(!result.ok());
            QVERIFY2(message(result.error()).startsWith(error),
                     qPrintable(message(result.error())));
        }
    }

    // --- Sign-in -----------------------------------------------------------------------------

    void sign_in_succeeds_and_is_audited() {
        auto user = sign_in(db(), "admin", admin_password, t0);
        REQUIRE_OK(user);
        QCOMPARE(user->id, admin_.id);
        QCOMPARE(user->role, store::Role::administrator);
        QCOMPARE(user->failed_attempts, 0);
        QCOMPARE(user->last_login_at.value_or(""), std::string("2026-12-13T09:41:07.123Z"));
        const auto entry = last_audit(db(), admin_.id);
        QVERIFY(entry);
        QCOMPARE(entry->action, std::string("update"));
        QCOMPARE(entry->user_id.value_or(0), admin_.id);
        QCOMPARE(entry->user_name, std::string("admin"));
        QCOMPARE(entry->reason, std::string("sign-in"));
        // The hash never reaches the audit trail.
        QVERIFY(entry->new_value->find("$argon2id$") == std::string::npos);
        // Usernames ignore case.
        REQUIRE_OK(sign_in(db(), "  ADMIN ", admin_password, t0));
    }

    void wrong_password_and_unknown_user_say_the_same() {
        auto wrong = sign_in(db(), "admin", "not the password", t0);
        QVERIFY(!wrong.ok());
        const std::int64_t rows = audit_rows(db());
        auto unknown = sign_in(db(), "nobody", "not the password", t0);
        QVERIFY(!unknown.ok());
        QCOMPARE(message(wrong.error()), QStringLiteral("wrong username or password"));
        QCOMPARE(message(unknown.error()), message(wrong.error()));
        // The wrong password counted against the account; the unknown user wrote nothing.
        QCOMPARE(store::get_user(db(), admin_.id)->failed_attempts, 1);
        QCOMPARE(audit_rows(db()), rows);
        QCOMPARE(last_audit(db(), admin_.id)->reason, std::string("sign-in"));
        auto empty = sign_in(db(), "  ", "whatever", t0);
        QVERIFY(!empty.ok());
        QCOMPARE(message(empty.error()), QStringLiteral("enter your username"));
    }

    void success_resets_the_count() {
        for (int i = 0; i < 3; ++i) {
            QVERIFY(!sign_in(db(), "admin", "wrong", t0.addSecs(i)).ok());
        }
        QCOMPARE(store::get_user(db(), admin_.id)->failed_attempts, 3);
        auto user = sign_in(db(), "admin", admin_password, t0.addSecs(10));
        REQUIRE_OK(user);
        QCOMPARE(user->failed_attempts, 0);
        // So five more failures are needed to lock it, not two.
        for (int i = 0; i < 4; ++i) {
            QCOMPARE(message(sign_in(db(), "admin", "wrong", t0.addSecs(20 + i)).error()),
                     QStringLiteral("wrong username or password"));
        }
        REQUIRE_OK(sign_in(db(), "admin", admin_password, t0.addSecs(30)));
    }

    void inactive_user_is_refused() {
        store::User op = add_operator();
        QVERIFY(op.id != 0);
        REQUIRE_OK(sign_in(db(), "olga", operator_password, t0));
        op.active = false;
        REQUIRE_OK(edit_user(db(), admin_.id, op));
        auto refused = sign_in(db(), "olga", operator_password, t0);
        QVERIFY(!refused.ok());
        QCOMPARE(message(refused.error()),
                 QStringLiteral("the account 'olga' is deactivated: ask an administrator to "
                                "reactivate it"));
        // Without the right password, nothing about the account is revealed.
        auto wrong = sign_in(db(), "olga", "wrong password", t0);
        QCOMPARE(message(wrong.error()), QStringLiteral("wrong username or password"));
    }

    void five_failures_lock_for_fifteen_minutes() {
        for (int i = 1; i <= 4; ++i) {
            auto r = sign_in(db(), "admin", "wrong", t0.addSecs(i));
            QCOMPARE(message(r.error()), QStringLiteral("wrong username or password"));
            QCOMPARE(store::get_user(db(), admin_.id)->failed_attempts, i);
            QVERIFY(!store::get_user(db(), admin_.id)->locked_until);
        }
        const QDateTime fifth = t0.addSecs(5);
        const QDateTime until = fifth.addSecs(15 * 60);
        const QString hh_mm = until.toLocalTime().toString(QStringLiteral("HH:mm"));
        auto locking = sign_in(db(), "admin", "wrong", fifth);
        QVERIFY(!locking.ok());
        QVERIFY2(message(locking.error()).startsWith(QStringLiteral("wrong username or password")),
                 qPrintable(message(locking.error())));
        QVERIFY2(message(locking.error())
                     .contains(QStringLiteral("locked until ") + hh_mm +
                               QStringLiteral(" after 5 failed attempts")),
                 qPrintable(message(locking.error())));
        const auto stored = store::get_user(db(), admin_.id);
        QCOMPARE(stored->failed_attempts, 5);
        QCOMPARE(stored->locked_until.value_or(""),
                 until.toString(Qt::ISODateWithMs).toStdString());

        // Locked: even the right password is refused, a second before the end.
        auto early = sign_in(db(), "admin", admin_password, until.addSecs(-1));
        QVERIFY(!early.ok());
        QVERIFY2(message(early.error())
                     .startsWith(QStringLiteral("the account is locked until ") + hh_mm +
                                 QStringLiteral(" after 5 failed attempts")),
                 qPrintable(message(early.error())));
        QCOMPARE(store::get_user(db(), admin_.id)->failed_attempts, 5);

        // Fifteen minutes after: unlocked, the right password works and clears everything.
        auto later = sign_in(db(), "admin", admin_password, until);
        REQUIRE_OK(later);
        QCOMPARE(later->failed_attempts, 0);
        QVERIFY(!later->locked_until);
    }

    void a_failure_after_the_lockout_starts_a_new_count() {
        for (int i = 0; i < 5; ++i) {
            QVERIFY(!sign_in(db(), "admin", "wrong", t0).ok());
        }
        const QDateTime after = t0.addSecs(16 * 60);
        auto r = sign_in(db(), "admin", "wrong", after);
        QCOMPARE(message(r.error()), QStringLiteral("wrong username or password"));
        const auto stored = store::get_user(db(), admin_.id);
        QCOMPARE(stored->failed_attempts, 1);
        QVERIFY(!stored->locked_until);
    }

    void split_steps_detect_a_password_changed_meanwhile() {
        auto credentials = read_sign_in(db(), "admin");
        REQUIRE_OK(credentials);
        QVERIFY(credentials->user);
        const bool ok = verify_sign_in(*credentials, admin_password);
        QVERIFY(ok);
        REQUIRE_OK(
            change_password(db(), admin_.id, admin_.id, admin_password, "a brand new password"));
        auto r = record_sign_in_attempt(db(), *credentials, ok, t0);
        QVERIFY(!r.ok());
        QVERIFY(message(r.error()).contains(QStringLiteral("changed meanwhile")));
        auto unknown = read_sign_in(db(), "nobody");
        REQUIRE_OK(unknown); // not an error before the password is checked
        QVERIFY(!unknown->user);
        QVERIFY(!verify_sign_in(*unknown, admin_password));
    }

    // --- First start -------------------------------------------------------------------------

    void first_administrator_only_once() {
        const auto lab = store::get_laboratory(db());
        REQUIRE_OK(lab);
        QVERIFY(*lab);
        QCOMPARE((*lab)->name, std::string("Vibration Lab"));
        QCOMPARE((*lab)->accreditation, std::string("ACCREDIA LAT N° 123"));
        QCOMPARE(admin_.role, store::Role::administrator);
        QVERIFY(admin_.active);
        QVERIFY(is_argon2id_hash(admin_.password_hash.value_or("")));
        QVERIFY(verify_password(*admin_.password_hash, admin_password));
        QCOMPARE(*needs_first_administrator(db()), false);
        auto second = create_first_administrator(db(), sample_laboratory(), "mallory", "Mallory",
                                                 "another long password");
        QVERIFY(!second.ok());
        QVERIFY2(message(second.error()).contains(QStringLiteral("already has users")),
                 qPrintable(message(second.error())));
        QVERIFY(!*store::find_user(db(), "mallory"));
    }

    void first_administrator_is_all_or_nothing() {
        QTemporaryDir dir;
        auto opened = store::Database::open(dir.filePath(QStringLiteral("fresh.db")));
        REQUIRE_OK(opened);
        store::Database& fresh = *opened;
        QCOMPARE(*needs_first_administrator(fresh), true);
        auto weak = create_first_administrator(fresh, sample_laboratory(), "admin", "", "short");
        QVERIFY(!weak.ok());
        QVERIFY(message(weak.error()).contains(QStringLiteral("use at least 10")));
        store::Laboratory nameless = sample_laboratory();
        nameless.name = " ";
        auto no_lab = create_first_administrator(fresh, nameless, "admin", "", admin_password);
        QVERIFY(!no_lab.ok());
        QCOMPARE(message(no_lab.error()), QStringLiteral("enter the laboratory's name"));
        auto plain = save_first_administrator(fresh, sample_laboratory(), "admin", "",
                                              admin_password); // a password, not a hash
        QVERIFY(!plain.ok());
        QCOMPARE(*needs_first_administrator(fresh), true);
        QVERIFY(!*store::get_laboratory(fresh));
        REQUIRE_OK(
            create_first_administrator(fresh, sample_laboratory(), "admin", "", admin_password));
        QCOMPARE(*needs_first_administrator(fresh), false);
        QVERIFY(*store::get_laboratory(fresh));
    }

    // --- Administration ----------------------------------------------------------------------

    void only_administrators_manage_users() {
        store::User op = add_operator();
        QVERIFY(op.id != 0);
        const auto entry = last_audit(db(), op.id);
        QVERIFY(entry);
        QCOMPARE(entry->action, std::string("insert"));
        QCOMPARE(entry->user_name, std::string("admin"));
        QCOMPARE(entry->reason, std::string("user created by an administrator"));

        auto hash = hash_password("yet another password");
        REQUIRE_OK(hash);
        store::User other;
        other.username = "oscar";
        auto by_operator = add_user(db(), op.id, other, *hash);
        QVERIFY(!by_operator.ok());
        QVERIFY(
            message(by_operator.error()).contains(QStringLiteral("only an active administrator")));
        store::User dup;
        dup.username = "OLGA";
        auto taken = add_user(db(), admin_.id, dup, *hash);
        QVERIFY(!taken.ok());
        QVERIFY(message(taken.error()).contains(QStringLiteral("is taken")));
        store::User promoted = op;
        promoted.role = store::Role::administrator;
        QVERIFY(!edit_user(db(), op.id, promoted).ok());
    }

    void last_administrator_stays() {
        store::User demoted = admin_;
        demoted.role = store::Role::metrologist;
        auto r = edit_user(db(), admin_.id, demoted);
        QVERIFY(!r.ok());
        QVERIFY(message(r.error()).contains(QStringLiteral("last active administrator")));
        store::User off = admin_;
        off.active = false;
        QVERIFY(!edit_user(db(), admin_.id, off).ok());
        // With a second administrator the first may step down.
        store::User op = add_operator();
        op.role = store::Role::administrator;
        REQUIRE_OK(edit_user(db(), admin_.id, op));
        auto stepped = edit_user(db(), admin_.id, demoted);
        REQUIRE_OK(stepped);
        QCOMPARE(stepped->role, store::Role::metrologist);
        QCOMPARE(last_audit(db(), admin_.id)->reason,
                 std::string("user edited by an administrator"));
    }

    void change_own_password() {
        store::User op = add_operator();
        auto missing = change_password(db(), op.id, op.id, std::nullopt, "a new password 1");
        QVERIFY(!missing.ok());
        QVERIFY(message(missing.error()).contains(QStringLiteral("enter the current password")));
        auto wrong = change_password(db(), op.id, op.id, "not it at all", "a new password 1");
        QVERIFY(!wrong.ok());
        QVERIFY(message(wrong.error()).contains(QStringLiteral("current password is wrong")));
        auto weak = change_password(db(), op.id, op.id, operator_password, "short");
        QVERIFY(!weak.ok());
        QVERIFY(message(weak.error()).contains(QStringLiteral("use at least 10")));
        REQUIRE_OK(change_password(db(), op.id, op.id, operator_password, "a new password 1"));
        QCOMPARE(last_audit(db(), op.id)->reason, std::string("password changed by its user"));
        QVERIFY(!sign_in(db(), "olga", operator_password, t0).ok());
        REQUIRE_OK(sign_in(db(), "olga", "a new password 1", t0));
    }

    void administrator_resets_a_password() {
        store::User op = add_operator();
        // Locked out first: the reset also unlocks.
        for (int i = 0; i < 5; ++i) {
            QVERIFY(!sign_in(db(), "olga", "wrong", t0).ok());
        }
        QVERIFY(store::get_user(db(), op.id)->locked_until);
        auto plan = plan_password_change(db(), admin_.id, op.id);
        REQUIRE_OK(plan);
        QVERIFY(!plan->needs_old_password);
        REQUIRE_OK(change_password(db(), admin_.id, op.id, std::nullopt, "reset by admin 7"));
        QCOMPARE(last_audit(db(), op.id)->reason,
                 std::string("password reset by an administrator"));
        QCOMPARE(last_audit(db(), op.id)->user_name, std::string("admin"));
        auto user = sign_in(db(), "olga", "reset by admin 7", t0.addSecs(1));
        REQUIRE_OK(user);
        // An operator cannot reset anyone else's.
        auto refused = change_password(db(), op.id, admin_.id, std::nullopt, "taken over 1234");
        QVERIFY(!refused.ok());
        QVERIFY(message(refused.error()).contains(QStringLiteral("only an administrator")));
        REQUIRE_OK(sign_in(db(), "admin", admin_password, t0.addSecs(2)));
    }
};

QTEST_GUILESS_MAIN(TestAuth)
#include "test_auth.moc"
