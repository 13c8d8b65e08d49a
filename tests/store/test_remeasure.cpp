// Re-measuring the points a session gave up (sessions.hpp, remeasure_given_up_points): a
// completed session with a given-up point is paused again with one more attempt per point,
// the given-up point (and only it) is measured next as attempt max + 1, the change is in the
// audit trail with its reason, and it is refused for a session with nothing given up, for an
// aborted one and for one whose certificate was issued.
#include "store_fixture.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/certificates.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/store/raw_store.hpp>
#include <triaxcal/store/results.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QTemporaryDir>
#include <QTest>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

#define REQUIRE_OK(expr)                                                                           \
    do {                                                                                           \
        const auto& r_ = (expr);                                                                   \
        QVERIFY2(r_.ok(), r_ ? "" : r_.error().message.c_str());                                   \
    } while (false)

class TestRemeasure : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    std::optional<Database> db_;
    std::int64_t sid_ = 0;
    int n_ = 0;

    /// A session of one position at 20 and 80 Hz, two attempts per point, whose 20 Hz point
    /// is rejected twice (given up) and whose 80 Hz point is accepted: then completed.
    void completed_with_a_given_up_point() {
        db_.reset();
        auto opened = Database::open(dir_.filePath(QStringLiteral("lab-%1.db").arg(++n_)));
        QVERIFY(opened.ok());
        db_.emplace(std::move(*opened));
        auto s = seed(*db_, "r1", 1, 1, {20.0, 80.0}, 2);
        REQUIRE_OK(s);
        sid_ = s->session_id;
        REQUIRE_OK(set_session_state(*db_, tester("start"), sid_, SessionState::running));
        for (bool accept : {false, false, true}) {
            auto next = next_point(*db_, sid_);
            REQUIRE_OK(next);
            QVERIFY(next->has_value());
            auto p = make_point(*db_, sid_, **next);
            REQUIRE_OK(p);
            p->status = accept ? PointStatus::accepted : PointStatus::rejected;
            p->reject_reason = accept ? "" : "SNR 12 dB below the 30 dB limit";
            REQUIRE_OK(insert_point(*db_, tester(), *p));
        }
        auto none = next_point(*db_, sid_);
        REQUIRE_OK(none);
        QVERIFY(!none->has_value());
        REQUIRE_OK(set_session_state(*db_, tester("done"), sid_, SessionState::completed));
    }

private slots:
    void given_up_points_are_measured_again() {
        completed_with_a_given_up_point();
        auto reopened =
            remeasure_given_up_points(*db_, tester("the cable was loose; measured again"), sid_);
        REQUIRE_OK(reopened);
        QCOMPARE(*reopened, 1);
        auto s = get_session(*db_, sid_);
        REQUIRE_OK(s);
        QCOMPARE(s->state, SessionState::paused);
        QCOMPARE(s->max_attempts, 3);
        QCOMPARE(s->state_reason, std::string("the cable was loose; measured again"));
        QVERIFY(!s->finished_at);
        auto progress = session_progress(*db_, sid_);
        REQUIRE_OK(progress);
        QCOMPARE(progress->given_up, 0);
        QCOMPARE(progress->remaining(), 1);

        // Resumed, the sequencer is offered the given-up point only, as its third attempt.
        REQUIRE_OK(set_session_state(*db_, tester("resumed"), sid_, SessionState::running));
        auto next = next_point(*db_, sid_);
        REQUIRE_OK(next);
        QVERIFY(next->has_value());
        QCOMPARE((*next)->frequency_hz, 20.0);
        QCOMPARE((*next)->attempt, 3);
        auto p = make_point(*db_, sid_, **next);
        REQUIRE_OK(p);
        p->status = PointStatus::accepted;
        REQUIRE_OK(insert_point(*db_, tester(), *p));
        auto done = next_point(*db_, sid_);
        REQUIRE_OK(done);
        QVERIFY(!done->has_value());
        REQUIRE_OK(set_session_state(*db_, tester("done again"), sid_, SessionState::completed));
        QCOMPARE(session_progress(*db_, sid_)->accepted, 2);

        // The rejected attempts stay, with their reasons.
        auto points = list_points(*db_, sid_);
        REQUIRE_OK(points);
        QCOMPARE(points->size(), std::size_t(4));
        AuditFilter filter;
        filter.table_name = "sessions";
        filter.row_id = sid_;
        auto audit = list_audit(*db_, filter);
        REQUIRE_OK(audit);
        bool found = false;
        for (const auto& a : *audit) {
            found = found || (a.reason == "the cable was loose; measured again" &&
                              a.new_value->find("\"max_attempts\":3") != std::string::npos);
        }
        QVERIFY(found);
        // Nothing is given up any more: refused, saying so.
        auto again = remeasure_given_up_points(*db_, tester(), sid_);
        QVERIFY(!again.ok());
        QVERIFY2(again.error().message.find("no point was given up") != std::string::npos,
                 again.error().message.c_str());
    }

    void refused_after_an_issued_certificate_or_an_abort() {
        completed_with_a_given_up_point();
        REQUIRE_OK(save_results(*db_, tester("evaluated"), sid_, {sample_result(80.0, 1.0)}));
        Certificate draft;
        draft.number = "TXC-2026-0042";
        draft.session_id = sid_;
        draft.result_revision = 1;
        auto cid = create_certificate(*db_, tester(), draft);
        REQUIRE_OK(cid);
        // A draft does not freeze the points.
        REQUIRE_OK(remeasure_given_up_points(*db_, tester("before issuing"), sid_));
        REQUIRE_OK(set_session_state(*db_, tester("aborted"), sid_, SessionState::aborted));
        auto aborted = remeasure_given_up_points(*db_, tester(), sid_);
        QVERIFY(!aborted.ok());
        QVERIFY(aborted.error().message.find("aborted") != std::string::npos);

        completed_with_a_given_up_point();
        REQUIRE_OK(save_results(*db_, tester("evaluated"), sid_, {sample_result(80.0, 1.0)}));
        draft.session_id = sid_;
        cid = create_certificate(*db_, tester(), draft);
        REQUIRE_OK(cid);
        REQUIRE_OK(set_certificate_files(*db_, tester(), *cid, RawStore::sha256_hex("pdf"),
                                         RawStore::sha256_hex("xml")));
        auto s = get_session(*db_, sid_);
        REQUIRE_OK(issue_certificate(*db_, tester("approved"), *cid, s->operator_id, sample_issue("C-" + std::to_string(*cid))));
        auto certified = remeasure_given_up_points(*db_, tester(), sid_);
        QVERIFY(!certified.ok());
        QVERIFY2(certified.error().message.find("certificate") != std::string::npos,
                 certified.error().message.c_str());
        QCOMPARE(get_session(*db_, sid_)->state, SessionState::completed);
        QCOMPARE(get_session(*db_, sid_)->max_attempts, 2);
        QVERIFY(!remeasure_given_up_points(*db_, tester(), sid_, 0).ok());
    }
};

QTEST_GUILESS_MAIN(TestRemeasure)
#include "test_remeasure.moc"
