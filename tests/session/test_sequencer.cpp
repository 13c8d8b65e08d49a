// The calibration sequencer on the simulated rig (core/session/sequencer.hpp, demo.hpp):
// resume after a pause records exactly what an uninterrupted session records, a lost MEMS board
// pauses without using up an attempt, abort and declined prompts, and the refusals before start.
// The serial board: a whole calibration through the TXB/1 driver (SerialMemsBoard) talking to the
// board emulator in virtual time, the simulated sensor as its signal; the board vanishes
// mid-sweep, the session pauses with a message, and after the board returns it completes with
// what an uninterrupted session records.
#include <triaxcal/rig/serial_mems_board.hpp>
#include <triaxcal/rig/sim/txb_board_emulator.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/sequencer.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

using namespace triaxcal;

namespace {

session::DemoOptions fast_demo() {
    session::DemoOptions o;
    o.seed = 7;
    o.fast = true;
    o.tag = "test";
    return o;
}

struct Db {
    QTemporaryDir dir;
    std::optional<store::Database> db;
    Db() {
        auto opened = store::Database::open(dir.filePath(QStringLiteral("lab.sqlite")));
        if (opened) {
            db.emplace(std::move(*opened));
        }
    }
};

/// Hooks that call `at(done)` with the calibration's progress.
session::SequencerHooks calibration_hooks(std::function<void(int)> at) {
    session::SequencerHooks h;
    h.progress = [at = std::move(at)](const session::Progress& p) {
        if (p.stage == "calibrating") {
            at(p.done);
        }
    };
    return h;
}

std::vector<store::Point> points_of(store::Database& db, std::int64_t session) {
    auto p = store::list_points(db, session);
    return p ? *p : std::vector<store::Point>{};
}

/// The demo's simulated bench with the MEMS board on the serial driver: SerialMemsBoard over
/// an EmulatedTransport to a TxbBoardEmulator whose samples are the simulated sensor's (the
/// world's stream), its RANGE and ODR passed to the simulated board.
struct SerialBench {
    std::unique_ptr<rig::Rig> rig;
    std::shared_ptr<rig::sim::TxbBoardEmulator> board;
};

std::optional<SerialBench> serial_bench(const store::Database& db) {
    rig::RigConfig config;
    config.simulation = rig::sim::to_json(session::demo_sim_config(7, db.today()));
    auto made = std::make_shared<std::shared_ptr<rig::sim::TxbBoardEmulator>>();
    rig::RigFactories factories;
    factories.mems_board = [made](std::shared_ptr<rig::sim::SimulatedRig> sim)
        -> Result<std::unique_ptr<rig::MemsBoard>> {
        std::shared_ptr<rig::MemsBoard> sensor = sim->make_mems_board();
        rig::sim::TxbEmulatorOptions options;
        options.set_range = [sensor](double g) {
            return sensor->set_range(g);
        };
        options.set_odr = [sensor](double hz) {
            return sensor->set_odr(hz);
        };
        *made = std::make_shared<rig::sim::TxbBoardEmulator>(sim->open_mems_stream(), options);
        return rig::make_serial_mems_board(std::make_unique<rig::sim::EmulatedTransport>(*made));
    };
    auto bench = rig::Rig::create(config, QStringLiteral("serial bench"), std::move(factories));
    if (!bench || !*made) {
        qWarning("%s", bench ? "no board" : bench.error().message.c_str());
        return std::nullopt;
    }
    return SerialBench{std::move(*bench), *made};
}

} // namespace

class TestSequencer : public QObject {
    Q_OBJECT

private slots:
    void paused_and_resumed_records_what_an_uninterrupted_run_records() {
        Db a;
        QVERIFY(a.db);
        session::SequencerControl control;
        auto whole = session::run_demo(*a.db, fast_demo(), {}, control);
        QVERIFY2(whole, whole ? "" : whole.error().message.c_str());
        QCOMPARE(whole->report.outcome, session::RunOutcome::completed);
        QCOMPARE(whole->planes_characterised, 6);

        Db b;
        QVERIFY(b.db);
        std::optional<std::int64_t> session;
        int runs = 0;
        for (int pause_at : {7, 23, -1}) {
            session::SequencerControl c;
            auto hooks = calibration_hooks([&c, pause_at](int done) {
                if (done == pause_at) {
                    c.pause_requested = true;
                }
            });
            auto run = session::run_demo(*b.db, fast_demo(), hooks, c);
            QVERIFY2(run, run ? "" : run.error().message.c_str());
            ++runs;
            QCOMPARE(run->resumed, runs > 1);
            if (session) {
                QCOMPARE(run->session_id, *session);
            }
            session = run->session_id;
            QCOMPARE(run->report.outcome,
                     pause_at < 0 ? session::RunOutcome::completed : session::RunOutcome::paused);
            auto state = store::get_session(*b.db, *session);
            QVERIFY(state);
            QCOMPARE(state->state,
                     pause_at < 0 ? store::SessionState::completed : store::SessionState::paused);
        }

        const auto pa = points_of(*a.db, whole->session_id);
        const auto pb = points_of(*b.db, *session);
        QCOMPARE(pb.size(), pa.size());
        QVERIFY(pa.size() >= 40); // 10 positions × 4 frequencies, plus any re-measured
        for (std::size_t i = 0; i < pa.size(); ++i) {
            QCOMPARE(pb[i].frequency_hz, pa[i].frequency_hz);
            QCOMPARE(pb[i].attempt, pa[i].attempt);
            QCOMPARE(pb[i].status, pa[i].status);
            // The raw records are the same bytes: nothing differs after a resume.
            QVERIFY(pa[i].reference_raw && pb[i].reference_raw);
            QCOMPARE(pb[i].reference_raw->sha256, pa[i].reference_raw->sha256);
            QCOMPARE(pb[i].mems_raw->sha256, pa[i].mems_raw->sha256);
            QCOMPARE(pb[i].measurement.outputs_rms, pa[i].measurement.outputs_rms);
        }
        // Nothing measured twice: one accepted point per planned (position, frequency) at most.
        auto progress = store::session_progress(*b.db, *session);
        QVERIFY(progress);
        QCOMPARE(progress->accepted + progress->given_up, progress->planned);
        QCOMPARE(progress->attempts, static_cast<int>(pb.size()));
    }

    void lost_mems_board_pauses_without_using_an_attempt() {
        Db d;
        QVERIFY(d.db);
        rig::RigConfig config;
        config.simulation = rig::sim::to_json(session::demo_sim_config(7, d.db->today()));
        auto bench = rig::Rig::create(config);
        QVERIFY(bench);
        auto sim = (*bench)->simulation();
        session::SequencerControl control;
        std::vector<std::string> messages;
        auto hooks = calibration_hooks([&](int done) {
            if (done == 5) {
                rig::sim::SimFaults f = sim->faults();
                f.disconnect_at_s = sim->now();
                sim->set_faults(f);
            }
        });
        hooks.message = [&](const std::string& m) {
            messages.push_back(m);
        };
        auto run = session::run_demo(*d.db, fast_demo(), hooks, control, bench->get());
        QVERIFY2(run, run ? "" : run.error().message.c_str());
        QCOMPARE(run->report.outcome, session::RunOutcome::paused);
        QVERIFY2(run->report.reason.find("MEMS board") != std::string::npos,
                 run->report.reason.c_str());
        QVERIFY(run->report.reason.find("reconnect") != std::string::npos);
        auto s = store::get_session(*d.db, run->session_id);
        QVERIFY(s);
        QCOMPARE(s->state, store::SessionState::paused);
        QCOMPARE(s->state_reason, run->report.reason);
        auto progress = store::session_progress(*d.db, run->session_id);
        QVERIFY(progress);
        QCOMPARE(progress->attempts, 5); // the interrupted point used no attempt

        // The board is back: the session resumes and completes.
        sim->set_faults({});
        auto again = session::run_demo(*d.db, fast_demo(), {}, control, bench->get());
        QVERIFY2(again, again ? "" : again.error().message.c_str());
        QVERIFY(again->resumed);
        QCOMPARE(again->report.outcome, session::RunOutcome::completed);
        progress = store::session_progress(*d.db, run->session_id);
        QVERIFY(progress);
        QCOMPARE(progress->accepted, progress->planned);
    }

    void serial_board_lost_mid_sweep_pauses_then_completes() {
        // Uninterrupted, through the serial driver.
        Db a;
        QVERIFY(a.db);
        auto bench_a = serial_bench(*a.db);
        QVERIFY(bench_a);
        session::SequencerControl control;
        auto whole = session::run_demo(*a.db, fast_demo(), {}, control, bench_a->rig.get());
        QVERIFY2(whole, whole ? "" : whole.error().message.c_str());
        QCOMPARE(whole->report.outcome, session::RunOutcome::completed);
        QVERIFY(bench_a->board->log().starts >= 40); // every record went over TXB/1
        QCOMPARE(bench_a->board->log().frames_corrupted, std::uint64_t{0});

        // The board vanishes 0.4 s into the record after the 9th point.
        Db b;
        QVERIFY(b.db);
        auto bench_b = serial_bench(*b.db);
        QVERIFY(bench_b);
        std::vector<std::string> messages;
        auto hooks = calibration_hooks([&](int done) {
            if (done == 9) { // between points: the board's thread is idle
                rig::sim::TxbFaults faults;
                faults.disconnect_at_s = 0.4;
                bench_b->board->set_faults(faults);
            }
        });
        hooks.message = [&](const std::string& m) {
            messages.push_back(m);
        };
        auto run = session::run_demo(*b.db, fast_demo(), hooks, control, bench_b->rig.get());
        QVERIFY2(run, run ? "" : run.error().message.c_str());
        QCOMPARE(run->report.outcome, session::RunOutcome::paused);
        const std::string& why = run->report.reason;
        QVERIFY2(why.find("MEMS board") != std::string::npos &&
                     why.find("disappeared") != std::string::npos &&
                     why.find("reconnect the MEMS board and resume") != std::string::npos,
                 why.c_str());
        QVERIFY(bench_b->board->disconnected());
        QVERIFY(std::find(messages.begin(), messages.end(), "paused: " + why) != messages.end());
        auto progress = store::session_progress(*b.db, run->session_id);
        QVERIFY(progress);
        QCOMPARE(progress->attempts, 9); // the interrupted record is no attempt

        // The board is back (plugged in again when the driver reopens its port).
        bench_b->board->set_faults({});
        auto again = session::run_demo(*b.db, fast_demo(), {}, control, bench_b->rig.get());
        QVERIFY2(again, again ? "" : again.error().message.c_str());
        QVERIFY(again->resumed);
        QCOMPARE(again->report.outcome, session::RunOutcome::completed);

        // Nothing lost, nothing measured twice, and the same records as uninterrupted: bit for
        // bit, except the point the loss interrupted, measured again a few seconds of world
        // time later than in the uninterrupted run (the same noise, the clock's rounding aside).
        const auto pa = points_of(*a.db, whole->session_id);
        const auto pb = points_of(*b.db, run->session_id);
        QCOMPARE(pb.size(), pa.size());
        int differing = 0;
        for (std::size_t i = 0; i < pa.size(); ++i) {
            QCOMPARE(pb[i].frequency_hz, pa[i].frequency_hz);
            QCOMPARE(pb[i].attempt, pa[i].attempt);
            QCOMPARE(pb[i].status, pa[i].status);
            QVERIFY(pa[i].mems_raw && pb[i].mems_raw);
            if (pb[i].mems_raw->sha256 != pa[i].mems_raw->sha256) {
                ++differing;
                QCOMPARE(i, std::size_t{9});
                const auto d =
                    (pb[i].measurement.outputs_rms - pa[i].measurement.outputs_rms).eval();
                QVERIFY2(d.cwiseAbs().maxCoeff() <=
                             1e-6 * pa[i].measurement.outputs_rms.cwiseAbs().maxCoeff(),
                         "the re-measured point differs by more than the clock's rounding");
            } else {
                QCOMPARE(pb[i].reference_raw->sha256, pa[i].reference_raw->sha256);
            }
        }
        QVERIFY(differing <= 1);
        progress = store::session_progress(*b.db, run->session_id);
        QCOMPARE(progress->accepted + progress->given_up, progress->planned);
        QCOMPARE(progress->attempts, static_cast<int>(pa.size()));
    }

    void abort_stops_the_session_for_good() {
        Db d;
        QVERIFY(d.db);
        session::SequencerControl control;
        auto hooks = calibration_hooks([&](int done) {
            if (done == 3) {
                control.abort.request_stop();
            }
        });
        std::vector<session::RecordedPoint> shown; // what a live plot would get
        hooks.point_recorded = [&](const session::RecordedPoint& p) { shown.push_back(p); };
        auto run = session::run_demo(*d.db, fast_demo(), hooks, control);
        QVERIFY2(run, run ? "" : run.error().message.c_str());
        QCOMPARE(run->report.outcome, session::RunOutcome::aborted);
        auto s = store::get_session(*d.db, run->session_id);
        QVERIFY(s);
        QCOMPARE(s->state, store::SessionState::aborted);
        auto progress = store::session_progress(*d.db, run->session_id);
        QCOMPARE(progress->attempts, 3);
        // Every committed point reached the live-plot hook, with its records and figures.
        const auto stored = points_of(*d.db, run->session_id);
        QCOMPARE(shown.size(), stored.size());
        for (std::size_t k = 0; k < shown.size(); ++k) {
            QCOMPARE(shown[k].frequency_hz, stored[k].frequency_hz);
            QCOMPARE(shown[k].a_ref_rms, stored[k].measurement.a_ref_rms);
            QVERIFY(shown[k].reference_volts.size() > 1000);
            QCOMPARE(shown[k].mems_samples.size() % 3, std::size_t{0});
            QVERIFY(shown[k].outputs_rms_lsb.maxCoeff() > 0.0);
        }
    }

    void a_declined_prompt_pauses() {
        Db d;
        QVERIFY(d.db);
        session::SequencerControl control;
        session::SequencerHooks hooks;
        std::vector<session::Prompt> prompts;
        hooks.confirm = [&](const session::Prompt& p) {
            prompts.push_back(p);
            // Aim prompts (characterisation) are confirmed; the first mounting is declined.
            return p.kind == session::Prompt::Kind::aim_laser;
        };
        auto run = session::run_demo(*d.db, fast_demo(), hooks, control);
        QVERIFY2(run, run ? "" : run.error().message.c_str());
        QCOMPARE(run->report.outcome, session::RunOutcome::paused);
        QCOMPARE(prompts.size(), std::size_t{6 * 3 + 1}); // three aims per plane, one mounting
        QCOMPARE(prompts.back().kind, session::Prompt::Kind::mount_position);
        QCOMPARE(prompts.back().plane_id, std::string("P00"));
        QVERIFY(prompts.back().text.find("Mount plane P00") != std::string::npos);
        QCOMPARE(prompts[1].aim, rig::TableAxis::y);
    }

    void refuses_to_start_and_says_what_to_do() {
        Db d;
        QVERIFY(d.db);
        session::SequencerControl control;
        auto run = session::run_demo(*d.db, fast_demo(), {}, control);
        QVERIFY(run);
        // The reference is past due on a later day.
        auto due = session::check_session_can_run(*d.db, run->session_id, "2099-01-01");
        QVERIFY(!due);
        QVERIFY2(due.error().message.find("due for calibration") != std::string::npos,
                 due.error().message.c_str());
        QVERIFY(due.error().message.find("recalibrate") != std::string::npos);
        QVERIFY(session::check_session_can_run(*d.db, run->session_id, d.db->today()));

        // A frequency the plane characterisations do not cover.
        auto s = store::get_session(*d.db, run->session_id);
        auto positions = store::list_positions(*d.db, run->session_id);
        QVERIFY(s && positions);
        store::NewSession n;
        n.device_id = s->device_id;
        n.reference_calibration_id = s->reference_calibration_id;
        n.operator_id = s->operator_id;
        n.plan_json = s->plan_json;
        n.frequencies_hz = {80.0, 3150.0};
        for (const auto& p : *positions) {
            n.positions.push_back({p.plane_id, p.rotation_deg, p.axes, p.characterisation_id});
        }
        const store::Actor actor{std::nullopt, "test", "refusals"};
        auto wide = store::create_session(*d.db, actor, n);
        QVERIFY(wide);
        auto uncovered = session::check_session_can_run(*d.db, *wide, d.db->today());
        QVERIFY(!uncovered);
        QVERIFY2(uncovered.error().message.find("does not cover 3150 Hz") != std::string::npos,
                 uncovered.error().message.c_str());

        // A plan that cannot determine the matrix: only the bare table.
        session::CalibrationPlan flat = session::demo_plan(fast_demo());
        flat.positions = {flat.positions.front()};
        n.frequencies_hz = {80.0};
        n.positions = {n.positions.front()};
        n.plan_json = QJsonDocument(session::to_json(flat)).toJson().toStdString();
        auto table_only = store::create_session(*d.db, actor, n);
        QVERIFY(table_only);
        auto undetermined = session::check_session_can_run(*d.db, *table_only, d.db->today());
        QVERIFY(!undetermined);
        // And run_calibration refuses it before touching the rig.
        auto bench = rig::Rig::create({});
        QVERIFY(bench);
        auto refused = session::run_calibration(**bench, *d.db, actor, *table_only, {}, control);
        QVERIFY(!refused);
        auto state = store::get_session(*d.db, *table_only);
        QCOMPARE(state->state, store::SessionState::planned);
    }
};

QTEST_GUILESS_MAIN(TestSequencer)
#include "test_sequencer.moc"
