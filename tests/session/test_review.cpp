// The review workflow (review.hpp): performed → reviewed → approved as electronic signatures
// that re-ask the password, in order, by the right roles, with separation of duties; a locked
// account cannot sign; a changed body needs signing again; every signature is audited.
#include "certificate_lab.hpp"

#include "result_checks.hpp"

#include <triaxcal/session/certificate_issue.hpp>
#include <triaxcal/session/review.hpp>
#include <triaxcal/store/audit.hpp>

#include <QTemporaryDir>
#include <QTest>

using namespace triaxcal;
using namespace triaxcal::test;
using store::SignatureMeaning;

namespace {

QDateTime now() { return QDateTime::currentDateTimeUtc(); }

Result<store::Signature> sign_as(store::Database& db, std::int64_t session, SignatureMeaning m,
                                 const std::string& user, std::string_view password = lab_password) {
    return session::sign(db, {session, m, user, "test"}, password, now());
}

using triaxcal::test::contains;


} // namespace

class TestReview : public QObject {
    Q_OBJECT

    CertificateLabs labs_;

    CertificateLab lab(bool with_customer = true) { return labs_.make(with_customer); }

private slots:
    void initTestCase() {
        QVERIFY(labs_.init());
    }

    void the_steps_come_in_order_by_the_right_people() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        auto status = session::review_status(db, l.session_id);
        OK(status);
        QCOMPARE(status->stage, session::ReviewStage::not_ready);
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::performed, "olivia"),
                     "prepare the certificate draft");

        // An operator prepares only their own calibrations; this one is olivia's.
        OK(session::prepare_certificate_draft(db, l.operator_id, lab_draft_request(l.session_id)));
        status = session::review_status(db, l.session_id);
        QCOMPARE(status->stage, session::ReviewStage::awaiting_performed);
        QCOMPARE(status->draft->content_sha256.value_or(""), status->body_sha256);

        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::reviewed, "marco"),
                     "awaits the signature 'performed'");
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::performed, "marco"),
                     "only the operator who performed the calibration");
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::performed, "olivia", "wrong one!"),
                     "wrong username or password");
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::performed, "nobody"),
                     "wrong username or password");
        auto performed = sign_as(db, l.session_id, SignatureMeaning::performed, "olivia");
        OK(performed);
        QCOMPARE(performed->signer_name, std::string("Full olivia"));
        QCOMPARE(performed->signer_role, store::Role::operator_);
        QCOMPARE(performed->content_sha256, status->body_sha256);
        QVERIFY(!performed->signed_at.empty());
        // The failed attempt was counted, and the success cleared it.
        QCOMPARE(store::get_user(db, l.operator_id)->failed_attempts, 0);

        // An operator cannot review or approve: the core refuses, whatever a GUI shows.
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::reviewed, "olivia"),
                     "only a metrologist");
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::reviewed, "ada"),
                     "only a metrologist");
        OK(sign_as(db, l.session_id, SignatureMeaning::reviewed, "marco"));
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::reviewed, "giulia"),
                     "awaits the signature 'approved'");
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::approved, "olivia"),
                     "only a metrologist");
        OK(sign_as(db, l.session_id, SignatureMeaning::approved, "marco"));
        status = session::review_status(db, l.session_id);
        QCOMPARE(status->stage, session::ReviewStage::approved);
        QCOMPARE(status->signatures.size(), std::size_t{3});
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::approved, "giulia"),
                     "already approved");

        // Every signature is in the audit trail, by its signer, with its meaning.
        auto trail = store::list_audit(db, {});
        OK(trail);
        int signatures = 0;
        for (const store::AuditEntry& e : *trail) {
            if (e.table_name == "signatures") {
                ++signatures;
                QVERIFY(e.user_id.has_value());
                QVERIFY2(contains(e.reason, "electronic signature"), e.reason.c_str());
            }
        }
        QCOMPARE(signatures, 3);
        // So is the failed password at signing (the failure count written).
        bool failure_audited = false;
        for (const store::AuditEntry& e : *trail) {
            failure_audited = failure_audited ||
                              (e.table_name == "users" && e.row_id == l.operator_id &&
                               contains(e.reason, "electronic signature 'performed'"));
        }
        QVERIFY(failure_audited);
    }

    void a_locked_account_cannot_sign() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        OK(session::prepare_certificate_draft(db, l.metrologist_id, lab_draft_request(l.session_id)));
        for (int i = 0; i < session::max_failed_attempts; ++i) {
            REFUSED_WITH(
                sign_as(db, l.session_id, SignatureMeaning::performed, "olivia", "not it at all"),
                "wrong username or password");
        }
        // Locked now: the right password is refused too, with the time it unlocks.
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::performed, "olivia"), "locked");
        QVERIFY(store::get_user(db, l.operator_id)->locked_until.has_value());
        QCOMPARE(session::review_status(db, l.session_id)->signatures.size(), std::size_t{0});
        // The lockout is the sign-in's: signing in is refused as well.
        REFUSED_WITH(session::sign_in(db, "olivia", lab_password, now()), "locked");
    }

    void separation_of_duties_is_on_by_default() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        QVERIFY(session::get_review_policy(db)->separation_of_duties);
        OK(session::prepare_certificate_draft(db, l.operator_id, lab_draft_request(l.session_id)));
        OK(sign_as(db, l.session_id, SignatureMeaning::performed, "olivia"));
        // Olivia, who performed it, becomes a metrologist: still she cannot review her own work.
        auto olivia = store::get_user(db, l.operator_id);
        olivia->role = store::Role::metrologist;
        OK(store::update_user(db, lab_actor, *olivia));
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::reviewed, "olivia"),
                     "separation of duties");
        // Only an administrator turns it off (audited as a setting).
        REFUSED_WITH(session::set_review_policy(db, l.metrologist_id, {false}),
                     "only an active administrator");
        OK(session::set_review_policy(db, l.administrator_id, {false}));
        QVERIFY(!session::get_review_policy(db)->separation_of_duties);
        OK(sign_as(db, l.session_id, SignatureMeaning::reviewed, "olivia"));
        OK(sign_as(db, l.session_id, SignatureMeaning::approved, "olivia"));
        QCOMPARE(session::review_status(db, l.session_id)->stage, session::ReviewStage::approved);
    }

    void a_changed_body_needs_signing_again() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        OK(session::prepare_certificate_draft(db, l.operator_id, lab_draft_request(l.session_id)));
        OK(sign_as(db, l.session_id, SignatureMeaning::performed, "olivia"));
        OK(sign_as(db, l.session_id, SignatureMeaning::reviewed, "marco"));
        const std::string signed_body = session::review_status(db, l.session_id)->body_sha256;

        // The details corrected: a new body, the signatures of the old one do not count.
        session::DraftRequest corrected = lab_draft_request(l.session_id);
        corrected.details.item_condition = "scratch on the housing";
        auto draft = session::prepare_certificate_draft(db, l.metrologist_id, corrected);
        OK(draft);
        auto status = session::review_status(db, l.session_id);
        QVERIFY(status->body_sha256 != signed_body);
        QCOMPARE(status->stage, session::ReviewStage::awaiting_performed);
        QCOMPARE(status->signatures.size(), std::size_t{0});
        // The draft kept its number and states what was corrected.
        auto details = session::certificate_details(db, l.session_id);
        QCOMPARE(details->item_condition, std::string("scratch on the housing"));

        // Evaluated again: the draft is of an older revision and must be prepared again.
        evaluate(db, l.session_id);
        status = session::review_status(db, l.session_id);
        QCOMPARE(status->stage, session::ReviewStage::not_ready);
        QVERIFY(contains(status->reason, "prepare the draft again"));
        REFUSED_WITH(sign_as(db, l.session_id, SignatureMeaning::performed, "olivia"),
                     "prepare the draft again");
        auto again = session::prepare_certificate_draft(db, l.operator_id, corrected);
        OK(again);
        QCOMPARE(again->number, draft->number);
        QCOMPARE(session::review_status(db, l.session_id)->stage,
                 session::ReviewStage::awaiting_performed);
    }

    void an_operator_prepares_only_their_own_calibration() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        const std::int64_t someone = lab_user(db, "otto", store::Role::operator_);
        REFUSED_WITH(session::prepare_certificate_draft(db, someone, lab_draft_request(l.session_id)),
                     "only the calibrations they performed");
    }
};

QTEST_GUILESS_MAIN(TestReview)
#include "test_review.moc"
