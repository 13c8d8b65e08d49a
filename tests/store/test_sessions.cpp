// Sessions and their plan, points (no duplicates, resume order), results in revisions,
// certificates (issued ones immutable, reissue supersedes) and signatures.
#include "store_fixture.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/certificates.hpp>
#include <triaxcal/store/check.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/store/results.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <tuple>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

namespace {

#define REQUIRE_OK(expr)                                                                           \
    do {                                                                                           \
        const auto& r_ = (expr);                                                                   \
        QVERIFY2(r_.ok(), r_ ? "" : r_.error().message.c_str());                                   \
    } while (false)

struct Fixture {
    QTemporaryDir dir;
    std::optional<Database> db;
    Seeded seeded;
    bool ok = false;
    Fixture(int planes, int rotations, std::vector<double> frequencies, int max_attempts = 3) {
        auto opened = Database::open(dir.filePath(QStringLiteral("lab.db")));
        if (!opened) {
            return;
        }
        db.emplace(std::move(*opened));
        auto s = seed(*db, "s1", planes, rotations, frequencies, max_attempts);
        if (!s) {
            qWarning("%s", s.error().message.c_str());
            return;
        }
        seeded = *s;
        ok = set_session_state(*db, tester("start"), seeded.session_id, SessionState::running).ok();
    }
    std::int64_t sid() const { return seeded.session_id; }
};

QString refused(QSqlDatabase& c, const QString& sql) {
    QSqlQuery q(c);
    return q.exec(sql) ? QString() : q.lastError().databaseText();
}

/// Measures (inserts) the next point; returns its id or an error.
Result<std::int64_t> measure_next(Database& db, std::int64_t session_id) {
    auto next = next_point(db, session_id);
    if (!next) {
        return next.error();
    }
    if (!*next) {
        return make_error("nothing left to measure");
    }
    auto p = make_point(db, session_id, **next);
    if (!p) {
        return p.error();
    }
    return insert_point(db, tester("measured"), *p);
}


} // namespace

class TestSessions : public QObject {
    Q_OBJECT
private slots:
    void session_round_trip() {
        Fixture f(2, 2, {80.0, 20.0, 160.0});
        QVERIFY(f.ok);
        auto s = get_session(*f.db, f.sid());
        REQUIRE_OK(s);
        QCOMPARE(QString::fromStdString(s->uuid), QStringLiteral("s1"));
        QCOMPARE(s->state, SessionState::running);
        QCOMPARE(s->seed, std::uint64_t(0xfedcba9876543210ull));
        QCOMPARE(s->model, engine::CorrectionModel::rotation);
        QCOMPARE(s->max_attempts, 3);
        QCOMPARE(s->frequencies_hz, (std::vector<double>{80.0, 20.0, 160.0})); // sweep order kept
        QCOMPARE(QString::fromStdString(s->plan_json),
                 QStringLiteral(R"({"levels_ms2":10,"note":"test plan"})"));
        QVERIFY(s->started_at && !s->finished_at);
        auto found = find_session(*f.db, "s1");
        REQUIRE_OK(found);
        QVERIFY(*found && (*found)->id == f.sid());
        auto positions = list_positions(*f.db, f.sid());
        REQUIRE_OK(positions);
        QCOMPARE(positions->size(), std::size_t(4));
        for (int i = 0; i < 4; ++i) {
            const Position& p = (*positions)[static_cast<std::size_t>(i)];
            QCOMPARE(p.order_index, i);
            QCOMPARE(p.rotation_deg, 45.0 * (i % 2));
            QCOMPARE(p.tilt_deg, i < 2 ? 0.0 : 35.0);
            QCOMPARE(QString::fromStdString(engine::format_axis_permutation(p.axes)),
                     i % 2 == 1 ? QStringLiteral("x,-y,-z") : QStringLiteral("x,y,z"));
            QCOMPARE(p.characterisation_id,
                     std::optional<std::int64_t>(
                         f.seeded.characterisation_ids[static_cast<std::size_t>(i / 2)]));
        }
        // The session's audit entry holds the whole plan.
        auto audit = list_audit(*f.db, AuditFilter{std::string("sessions"), f.sid(), {}, 0, false});
        REQUIRE_OK(audit);
        QCOMPARE(audit->size(), std::size_t(2)); // insert, then running
        QVERIFY(audit->front().new_value->find("\"positions\":[") != std::string::npos);
        QVERIFY(audit->front().new_value->find("\"frequencies_hz\":[80,20,160]") !=
                std::string::npos);
        QVERIFY(
            !refused(f.db->connection(), QStringLiteral("UPDATE positions SET rotation_deg = 1"))
                 .isEmpty());
        QVERIFY(!refused(f.db->connection(), QStringLiteral("DELETE FROM session_frequencies"))
                     .isEmpty());
        QVERIFY(!refused(f.db->connection(), QStringLiteral("DELETE FROM sessions")).isEmpty());
    }

    void a_bad_plan_is_refused_whole() {
        Fixture f(1, 1, {80.0});
        QVERIFY(f.ok);
        const qint64 sessions = sql_count(f.db->connection(), "sessions");
        NewSession n;
        n.device_id = f.seeded.device_id;
        n.operator_id = f.seeded.operator_id;
        n.frequencies_hz = {80.0, 80.0};
        n.positions = {PositionPlan{f.seeded.plane_ids[0], 0.0, Eigen::Matrix3d::Identity(), {}}};
        QVERIFY(!create_session(*f.db, tester(), n).ok());
        n.frequencies_hz = {80.0};
        n.positions[0].axes(0, 0) = 0.5;
        QVERIFY(!create_session(*f.db, tester(), n).ok());
        n.positions[0].axes = Eigen::Matrix3d::Identity();
        n.positions.push_back(
            PositionPlan{999, 0.0, Eigen::Matrix3d::Identity(), {}}); // no plane 999
        auto dangling = create_session(*f.db, tester(), n);
        QVERIFY(!dangling.ok());
        n.positions.pop_back();
        n.plan_json = "{oops";
        QVERIFY(!create_session(*f.db, tester(), n).ok());
        QCOMPARE(sql_count(f.db->connection(), "sessions"), sessions);
        QCOMPARE(sql_count(f.db->connection(), "positions"), qint64(1));
    }

    void state_machine() {
        Fixture f(1, 1, {80.0});
        QVERIFY(f.ok);
        REQUIRE_OK(set_session_state(*f.db, tester("coffee"), f.sid(), SessionState::paused));
        auto s = get_session(*f.db, f.sid());
        REQUIRE_OK(s);
        QCOMPARE(QString::fromStdString(s->state_reason), QStringLiteral("coffee"));
        QVERIFY(!set_session_state(*f.db, tester(), f.sid(), SessionState::completed).ok());
        REQUIRE_OK(set_session_state(*f.db, tester(), f.sid(), SessionState::running));
        REQUIRE_OK(set_session_state(*f.db, tester("DAQ lost"), f.sid(), SessionState::failed));
        REQUIRE_OK(
            set_session_state(*f.db, tester("cable replaced"), f.sid(), SessionState::running));
        REQUIRE_OK(set_session_state(*f.db, tester("done"), f.sid(), SessionState::completed));
        s = get_session(*f.db, f.sid());
        REQUIRE_OK(s);
        QVERIFY(s->finished_at);
        QVERIFY(!set_session_state(*f.db, tester(), f.sid(), SessionState::running).ok());
        const auto audit_rows = sql_count(f.db->connection(), "audit");
        REQUIRE_OK(set_session_state(*f.db, tester(), f.sid(), SessionState::completed)); // no-op
        QCOMPARE(sql_count(f.db->connection(), "audit"), audit_rows);
        QVERIFY(is_allowed_transition(SessionState::planned, SessionState::running));
        QVERIFY(!is_allowed_transition(SessionState::aborted, SessionState::running));
        QVERIFY(!parse_session_state("sleeping").ok());
    }

    void points_round_trip() {
        Fixture f(1, 2, {80.0, 160.0});
        QVERIFY(f.ok);
        auto next = next_point(*f.db, f.sid());
        REQUIRE_OK(next);
        QVERIFY(*next);
        auto p = make_point(*f.db, f.sid(), **next);
        REQUIRE_OK(p);
        auto id = insert_point(*f.db, tester(), *p);
        REQUIRE_OK(id);
        auto back = get_point(*f.db, *id);
        REQUIRE_OK(back);
        QCOMPARE(back->status, PointStatus::accepted);
        QCOMPARE(back->attempt, 1);
        QCOMPARE(back->frequency_hz, 80.0);
        const auto& a = p->measurement;
        const auto& b = back->measurement;
        QCOMPARE(b.a_ref_rms, a.a_ref_rms);
        QCOMPARE(b.u_a_ref_fit_rel, a.u_a_ref_fit_rel);
        QVERIFY(std::isinf(b.dof_fit)); // first frequency: infinite dof survives
        QVERIFY(b.outputs_rms == a.outputs_rms);
        QVERIFY(b.u_outputs_fit == a.u_outputs_fit && b.u_phase_fit_rad == a.u_phase_fit_rad);
        QVERIFY(b.u_quantisation == a.u_quantisation &&
                b.thd_outputs_percent == a.thd_outputs_percent);
        QCOMPARE(b.u_mounting_rel, a.u_mounting_rel);
        QCOMPARE(b.mounting_dof, a.mounting_dof);
        QCOMPARE(QString::fromStdString(b.plane_id), QStringLiteral("P0-s1-0"));
        QCOMPARE(b.rotation_deg, 0.0);
        QCOMPARE(back->odr_hz_measured, p->odr_hz_measured);
        QVERIFY(std::isinf(back->quality.reference.snr_db));
        QVERIFY(back->quality.mems[2].clipped);
        QCOMPARE(back->quality.mems[2].clipped_samples, std::size_t(3));
        QCOMPARE(back->quality.mems[1].gaps, std::size_t(7));
        QCOMPARE(back->quality.mems[0].amplitude_variation_percent, 0.25);
        QCOMPARE(back->reference_raw->sha256, p->reference_raw->sha256);
        QCOMPARE(QString::fromStdString(back->mems_raw->format), QStringLiteral("int16le"));
        QCOMPARE(QString::fromStdString(back->mems_raw->meta_json),
                 QStringLiteral(R"({"odr_hz":6660})"));
        QCOMPARE(QString::fromStdString(back->extra_json), QStringLiteral(R"({"drive_v":0.125})"));
        auto bytes = read_raw_record(*f.db, back->mems_raw->sha256);
        REQUIRE_OK(bytes);
        QCOMPARE(bytes->size(), 4096);
        // The second position is upside down: the engine gets its axes from the position.
        // (Its first attempt at 80 Hz is a planned rejection, hence three more points.)
        for (int i = 0; i < 3; ++i) {
            REQUIRE_OK(measure_next(*f.db, f.sid()));
        }
        auto at80 = accepted_measurements(*f.db, f.sid(), 80.0);
        REQUIRE_OK(at80);
        QCOMPARE(at80->size(), std::size_t(2));
        QCOMPARE(QString::fromStdString(engine::format_axis_permutation((*at80)[1].axes)),
                 QStringLiteral("x,-y,-z"));
        QCOMPARE((*at80)[1].rotation_deg, 45.0);
    }

    void a_point_is_never_measured_twice() {
        Fixture f(1, 1, {80.0});
        QVERIFY(f.ok);
        auto next = next_point(*f.db, f.sid());
        REQUIRE_OK(next);
        auto p = make_point(*f.db, f.sid(), **next);
        REQUIRE_OK(p);
        REQUIRE_OK(insert_point(*f.db, tester(), *p));
        const qint64 audit_rows = sql_count(f.db->connection(), "audit");
        auto again = insert_point(*f.db, tester(), *p);
        QVERIFY(!again.ok());
        QVERIFY2(again.error().message.find("never measured twice") != std::string::npos,
                 again.error().message.c_str());
        Point second = *p;
        second.attempt = 2;
        QVERIFY(!insert_point(*f.db, tester(), second).ok());
        QCOMPARE(sql_count(f.db->connection(), "points"), qint64(1));
        QCOMPARE(sql_count(f.db->connection(), "audit"), audit_rows);
        // The constraints hold even for a writer that bypasses the repository.
        const QString copy = QStringLiteral(
            "INSERT INTO points (session_id, position_id, frequency_hz, attempt, status, "
            "reject_reason, a_ref_rms, measurement_json, quality_json, extra_json, "
            "reference_sha256, mems_sha256, committed_at) SELECT session_id, position_id, "
            "frequency_hz, %1, '%2', '%3', a_ref_rms, measurement_json, quality_json, extra_json, "
            "reference_sha256, mems_sha256, committed_at FROM points WHERE id = 1");
        QSqlDatabase& c = f.db->connection();
        QVERIFY(refused(c, copy.arg(1).arg("accepted", "")).contains(QStringLiteral("UNIQUE")));
        QVERIFY(refused(c, copy.arg(2).arg("accepted", "")).contains(QStringLiteral("UNIQUE")));
        QVERIFY(
            refused(c, QStringLiteral("INSERT INTO points (session_id, position_id, frequency_hz, "
                                      "attempt, status, reject_reason, committed_at) VALUES "
                                      "(1, 1, 99.0, 1, 'rejected', 'x', 'now')"))
                .contains(QStringLiteral("FOREIGN KEY"))); // 99 Hz is not planned
        QVERIFY(!refused(c, QStringLiteral("UPDATE points SET a_ref_rms = 1")).isEmpty());
        QVERIFY(!refused(c, QStringLiteral("DELETE FROM points")).isEmpty());
        QCOMPARE(sql_count(c, "points"), qint64(1));
    }

    void points_only_while_running_and_in_sequence() {
        Fixture f(1, 1, {80.0, 160.0}, 2);
        QVERIFY(f.ok);
        auto next = next_point(*f.db, f.sid());
        REQUIRE_OK(next);
        auto p = make_point(*f.db, f.sid(), **next);
        REQUIRE_OK(p);
        p->attempt = 2;
        auto early = insert_point(*f.db, tester(), *p);
        QVERIFY(!early.ok());
        QVERIFY(early.error().message.find("out of sequence") != std::string::npos);
        p->attempt = 1;
        p->status = PointStatus::rejected;
        p->reject_reason.clear();
        QVERIFY(!insert_point(*f.db, tester(), *p).ok()); // a rejection needs its reason
        p->status = PointStatus::accepted;
        p->frequency_hz = 81.0;
        QVERIFY(!insert_point(*f.db, tester(), *p).ok());
        p->frequency_hz = 80.0;
        p->measurement.outputs_rms(1) = Complex(std::nan(""), 0.0);
        QVERIFY(!insert_point(*f.db, tester(), *p).ok());
        p->measurement.outputs_rms(1) = Complex(1.0, 0.0);
        REQUIRE_OK(set_session_state(*f.db, tester("lunch"), f.sid(), SessionState::paused));
        auto paused = insert_point(*f.db, tester(), *p);
        QVERIFY(!paused.ok());
        QVERIFY(paused.error().message.find("paused") != std::string::npos);
        REQUIRE_OK(set_session_state(*f.db, tester(), f.sid(), SessionState::running));
        REQUIRE_OK(insert_point(*f.db, tester(), *p));
        QCOMPARE(sql_count(f.db->connection(), "points"), qint64(1));
    }

    void resume_walks_the_plan_in_order_with_retries() {
        // 2 planes × 2 rotations × 3 frequencies; planned_rejection() rejects some first attempts.
        Fixture f(2, 2, {20.0, 80.0, 160.0});
        QVERIFY(f.ok);
        auto positions = list_positions(*f.db, f.sid());
        REQUIRE_OK(positions);
        const std::vector<double> sweep{20.0, 80.0, 160.0};
        std::vector<std::tuple<int, int, int>> expected; // position, frequency index, attempt
        for (int pos = 0; pos < 4; ++pos) {
            for (int fi = 0; fi < 3; ++fi) {
                for (int attempt = 1;; ++attempt) {
                    expected.emplace_back(pos, fi, attempt);
                    if (!planned_rejection(pos, fi, attempt)) {
                        break;
                    }
                }
            }
        }
        int rejected = 0;
        for (const auto& [pos, fi, attempt] : expected) {
            auto next = next_point(*f.db, f.sid());
            REQUIRE_OK(next);
            QVERIFY(*next);
            QCOMPARE((*next)->position_index, pos);
            QCOMPARE((*next)->position_id, (*positions)[static_cast<std::size_t>(pos)].id);
            QCOMPARE((*next)->frequency_index, fi);
            QCOMPARE((*next)->frequency_hz, sweep[static_cast<std::size_t>(fi)]);
            QCOMPARE((*next)->attempt, attempt);
            auto p = make_point(*f.db, f.sid(), **next);
            REQUIRE_OK(p);
            rejected += p->status == PointStatus::rejected ? 1 : 0;
            REQUIRE_OK(insert_point(*f.db, tester(), *p));
        }
        QVERIFY(rejected > 0);
        auto done = next_point(*f.db, f.sid());
        REQUIRE_OK(done);
        QVERIFY(!*done);
        auto progress = session_progress(*f.db, f.sid());
        REQUIRE_OK(progress);
        QCOMPARE(progress->planned, 12);
        QCOMPARE(progress->accepted, 12);
        QCOMPARE(progress->given_up, 0);
        QCOMPARE(progress->attempts, 12 + rejected);
        QCOMPARE(progress->remaining(), 0);
        auto all = list_points(*f.db, f.sid());
        REQUIRE_OK(all);
        QCOMPARE(all->size(), expected.size());
        auto only_rejected = list_points(*f.db, f.sid(), PointSelection::rejected);
        REQUIRE_OK(only_rejected);
        QCOMPARE(static_cast<int>(only_rejected->size()), rejected);

        // Rejecting an accepted point at review puts it back into the plan as the next attempt.
        auto accepted = list_points(*f.db, f.sid(), PointSelection::accepted);
        REQUIRE_OK(accepted);
        const Point& victim = (*accepted)[5];
        REQUIRE_OK(reject_point(*f.db, tester("outlier at review"), victim.id));
        auto redo = next_point(*f.db, f.sid());
        REQUIRE_OK(redo);
        QVERIFY(*redo);
        QCOMPARE((*redo)->position_id, victim.position_id);
        QCOMPARE((*redo)->frequency_hz, victim.frequency_hz);
        QCOMPARE((*redo)->attempt, victim.attempt + 1);
        auto rejected_point = get_point(*f.db, victim.id);
        REQUIRE_OK(rejected_point);
        QCOMPARE(QString::fromStdString(rejected_point->reject_reason),
                 QStringLiteral("outlier at review"));
        QVERIFY(!reject_point(*f.db, tester(), victim.id).ok()); // already rejected
        auto report = check(*f.db);
        REQUIRE_OK(report);
        QVERIFY2(report->ok(),
                 report->findings.empty() ? "" : report->findings.front().message.c_str());
    }

    void a_point_rejected_max_attempts_times_is_given_up() {
        Fixture f(1, 1, {20.0, 80.0}, 2);
        QVERIFY(f.ok);
        for (int attempt = 1; attempt <= 2; ++attempt) {
            auto next = next_point(*f.db, f.sid());
            REQUIRE_OK(next);
            QCOMPARE((*next)->frequency_hz, 20.0);
            auto p = make_point(*f.db, f.sid(), **next);
            REQUIRE_OK(p);
            p->status = PointStatus::rejected;
            p->reject_reason = "SNR 12 dB below the 30 dB limit";
            REQUIRE_OK(insert_point(*f.db, tester(), *p));
        }
        auto next = next_point(*f.db, f.sid());
        REQUIRE_OK(next);
        QCOMPARE((*next)->frequency_hz, 80.0);
        QCOMPARE((*next)->attempt, 1);
        auto progress = session_progress(*f.db, f.sid());
        REQUIRE_OK(progress);
        QCOMPARE(progress->given_up, 1);
        QCOMPARE(progress->remaining(), 1);
        auto summaries =
            list_sessions(*f.db, SessionFilter{{SessionState::running, SessionState::paused}, 0});
        REQUIRE_OK(summaries);
        QCOMPARE(summaries->size(), std::size_t(1));
        QCOMPARE(summaries->front().progress.planned, 2);
        QCOMPARE(QString::fromStdString(summaries->front().device_label),
                 QStringLiteral("ST LSM6DSO SN-s1"));
        auto completed = list_sessions(*f.db, SessionFilter{{SessionState::completed}, 0});
        REQUIRE_OK(completed);
        QVERIFY(completed->empty());
    }

    void results_in_revisions_frozen_by_issued_certificates() {
        Fixture f(1, 1, {80.0, 160.0});
        QVERIFY(f.ok);
        auto none = latest_result_revision(*f.db, f.sid());
        REQUIRE_OK(none);
        QVERIFY(!*none);
        auto r1 = save_results(*f.db, tester("evaluated"), f.sid(),
                               {sample_result(160.0, 1.0), sample_result(80.0, 1.0)});
        REQUIRE_OK(r1);
        QCOMPARE(*r1, 1);
        auto back = get_results(*f.db, f.sid());
        REQUIRE_OK(back);
        QCOMPARE(back->size(), std::size_t(2));
        QCOMPARE(back->front().frequency_hz, 80.0); // sweep order
        const FrequencyResult expected = sample_result(80.0, 1.0);
        QVERIFY(back->front().S == expected.S && back->front().u_S == expected.u_S &&
                back->front().U_S == expected.U_S && *back->front().mc_u_S == *expected.mc_u_S);
        QCOMPARE(back->front().mc_trials, std::int64_t(100000));
        QVERIFY(back->front().gum_validated);
        QCOMPARE(QString::fromStdString(back->front().detail_json),
                 QString::fromStdString(expected.detail_json));
        // Re-evaluating before any certificate replaces revision 1.
        auto again =
            save_results(*f.db, tester("budget edited"), f.sid(), {sample_result(80.0, 1.001)});
        REQUIRE_OK(again);
        QCOMPARE(*again, 1);
        back = get_results(*f.db, f.sid());
        REQUIRE_OK(back);
        QCOMPARE(back->size(), std::size_t(1));
        QCOMPARE(back->front().S(0, 0), 1670.1 * 1.001);
        QVERIFY(!save_results(*f.db, tester(), f.sid(), {sample_result(99.0, 1.0)})
                     .ok()); // not planned

        Certificate draft;
        draft.number = "TXC-2026-0001";
        draft.session_id = f.sid();
        draft.result_revision = 1;
        auto cid = create_certificate(*f.db, tester(), draft);
        REQUIRE_OK(cid);
        const std::string pdf = RawStore::sha256_hex("pdf bytes");
        REQUIRE_OK(set_certificate_files(*f.db, tester(), *cid, pdf, RawStore::sha256_hex("xml")));
        const IssuedCertificate files = sample_issue(draft.number);
        REQUIRE_OK(issue_certificate(*f.db, tester("approved"), *cid, f.seeded.operator_id, files));
        auto issued = get_certificate(*f.db, *cid);
        REQUIRE_OK(issued);
        QCOMPARE(issued->status, CertificateStatus::issued);
        QVERIFY(issued->issued_at);
        // The issued files replace what the draft named, and are raw records.
        QCOMPARE(issued->pdf_sha256, std::optional(RawStore::sha256_hex(files.pdf)));
        QCOMPARE(issued->content_sha256, std::optional(files.content_sha256));
        QCOMPARE(read_raw_record(*f.db, *issued->xml_sha256).value(), files.xml);
        QVERIFY(!find_certificate_by_file(*f.db, pdf).value());
        auto by_file = find_certificate_by_file(*f.db, RawStore::sha256_hex(files.pdf));
        REQUIRE_OK(by_file);
        QVERIFY(*by_file && (*by_file)->id == *cid);

        QSqlDatabase& c = f.db->connection();
        QVERIFY(refused(c, QStringLiteral("UPDATE results SET k = 3"))
                    .contains(QStringLiteral("issued certificate")));
        QVERIFY(!refused(c, QStringLiteral("DELETE FROM results")).isEmpty());
        QVERIFY(refused(c, QStringLiteral("UPDATE certificates SET pdf_sha256 = NULL"))
                    .contains(QStringLiteral("supersedes")));
        QVERIFY(
            !refused(c, QStringLiteral("UPDATE certificates SET status = 'superseded'")).isEmpty());
        QVERIFY(!refused(c, QStringLiteral("DELETE FROM certificates")).isEmpty());
        QVERIFY(!set_certificate_files(*f.db, tester(), *cid, std::nullopt, std::nullopt).ok());
        QVERIFY(!issue_certificate(*f.db, tester(), *cid, f.seeded.operator_id, sample_issue("C-" + std::to_string(*cid))).ok());

        // A correction: a new revision, a certificate that supersedes the first.
        auto r2 = save_results(*f.db, tester("corrected reference sensitivity"), f.sid(),
                               {sample_result(80.0, 0.999), sample_result(160.0, 0.999)});
        REQUIRE_OK(r2);
        QCOMPARE(*r2, 2);
        auto first = get_results(*f.db, f.sid(), 1);
        REQUIRE_OK(first);
        QCOMPARE(first->front().S(0, 0), 1670.1 * 1.001); // unchanged
        Certificate reissue;
        reissue.number = "TXC-2026-0001-R1";
        reissue.session_id = f.sid();
        reissue.result_revision = 2;
        reissue.supersedes_id = *cid;
        QVERIFY(!create_certificate(*f.db, tester(), reissue).ok()); // needs its reason
        reissue.reissue_reason = "reference sensitivity at 160 Hz was mistyped";
        auto rid = create_certificate(*f.db, tester(), reissue);
        REQUIRE_OK(rid);
        QCOMPARE(get_certificate(*f.db, *cid)->status, CertificateStatus::issued); // until issued
        REQUIRE_OK(issue_certificate(*f.db, tester("approved"), *rid, f.seeded.operator_id, sample_issue("C-" + std::to_string(*rid))));
        QCOMPARE(get_certificate(*f.db, *cid)->status, CertificateStatus::superseded);
        QCOMPARE(get_certificate(*f.db, *rid)->status, CertificateStatus::issued);
        QVERIFY(
            !refused(c, QStringLiteral("UPDATE certificates SET status = 'issued' WHERE id = %1")
                            .arg(*cid))
                 .isEmpty());
        auto list = list_certificates(*f.db, f.sid());
        REQUIRE_OK(list);
        QCOMPARE(list->size(), std::size_t(2));
        Certificate third = reissue;
        third.number = "TXC-2026-0001-R2";
        auto of_superseded =
            create_certificate(*f.db, tester(), third); // supersedes a superseded one
        QVERIFY(!of_superseded.ok());

        Certificate scrap;
        scrap.number = "TXC-2026-0002";
        scrap.session_id = f.sid();
        scrap.result_revision = 2;
        auto sid = create_certificate(*f.db, tester(), scrap);
        REQUIRE_OK(sid);
        REQUIRE_OK(delete_draft_certificate(*f.db, tester("made by mistake"), *sid));
        QVERIFY(!get_certificate(*f.db, *sid).ok());
        auto report = check(*f.db);
        REQUIRE_OK(report);
        QVERIFY2(report->ok(),
                 report->findings.empty() ? "" : report->findings.front().message.c_str());
    }

    void signatures_are_append_only() {
        Fixture f(1, 1, {80.0});
        QVERIFY(f.ok);
        Signature s;
        s.session_id = f.sid();
        s.signer_id = f.seeded.operator_id;
        s.meaning = SignatureMeaning::performed;
        s.content_sha256 = RawStore::sha256_hex("result revision 1");
        s.comment = "all points within limits";
        auto id = add_signature(*f.db, tester("signed"), s);
        REQUIRE_OK(id);
        auto list = list_signatures(*f.db, f.sid());
        REQUIRE_OK(list);
        QCOMPARE(list->size(), std::size_t(1));
        const Signature& back = list->front();
        QCOMPARE(QString::fromStdString(back.signer_name), QStringLiteral("Olga Operator"));
        QCOMPARE(back.signer_role, Role::operator_);
        QCOMPARE(back.meaning, SignatureMeaning::performed);
        QVERIFY(!back.signed_at.empty());
        QCOMPARE(back.content_sha256, s.content_sha256);
        QSqlDatabase& c = f.db->connection();
        QVERIFY(
            !refused(c, QStringLiteral("UPDATE signatures SET meaning = 'approved'")).isEmpty());
        QVERIFY(!refused(c, QStringLiteral("DELETE FROM signatures")).isEmpty());
        s.signer_id = 999;
        QVERIFY(!add_signature(*f.db, tester(), s).ok());
        QVERIFY(!parse_signature_meaning("witnessed").ok());
    }
};

QTEST_GUILESS_MAIN(TestSessions)
#include "test_sessions.moc"
