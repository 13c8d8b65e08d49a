// Evaluating a stored session (evaluation.hpp), through the path `analyze` takes: a run directory
// imported (run_import.hpp), evaluated per frequency, and exported again (run_export.hpp).
//  - A run recorded on the simulated rig (sim_run.hpp): S lies within U of the simulator's ground
//    truth at every frequency, and exporting the session and analysing the export again gives
//    the same numbers bit for bit.
//  - An analytic run (synthetic_run.hpp): S is found again to the noise level; the correction
//    model of the session is the one used; a frequency with too few positions is reported and
//    the others evaluated; progress, cancellation and the seeds behave.
#include "near.hpp"
#include "sim_run.hpp"
#include "synthetic_run.hpp"

#include <triaxcal/session/evaluation.hpp>
#include <triaxcal/session/run_export.hpp>
#include <triaxcal/session/run_import.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/raw_records.hpp>
#include <triaxcal/store/results.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/users.hpp>

#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <sstream>

using namespace triaxcal;
using namespace triaxcal::test;

namespace {

const store::Actor actor{std::nullopt, "tester", "evaluation test"};

store::Database open_db(const QString& path) {
    auto db = store::Database::open(path);
    if (!db) {
        qFatal("%s", db.error().message.c_str());
    }
    return std::move(*db);
}

rig::RunDirectory write_and_read(const QString& dir, const rig::RunDirectoryContents& c) {
    if (auto w = rig::write_run_directory(dir, c); !w) {
        qFatal("%s", w.error().message.c_str());
    }
    auto run = rig::read_run_directory(dir);
    if (!run) {
        qFatal("%s", run.error().message.c_str());
    }
    return std::move(*run);
}

std::int64_t import(store::Database& db, const rig::RunDirectory& run, std::uint64_t seed,
                    engine::CorrectionModel model = engine::CorrectionModel::rotation) {
    session::ImportOptions o;
    o.seed = seed;
    o.model = model;
    auto r = session::import_run(db, actor, run, o);
    if (!r) {
        qFatal("%s", r.error().message.c_str());
    }
    return r->session_id;
}

std::string table(const Eigen::Matrix3d& S, const Eigen::Matrix3d& truth, const Eigen::Matrix3d& U) {
    std::ostringstream os;
    os.precision(8);
    os << "\nS:\n" << S << "\ntruth:\n" << truth << "\n|S - truth|:\n"
       << (S - truth).cwiseAbs() << "\nbound:\n" << U;
    return os.str();
}

/// Keeps, at `frequency`, only the records of the first `keep` positions.
rig::RunDirectoryContents thinned(const rig::RunDirectoryContents& c, double frequency, int keep) {
    rig::RunDirectoryContents out = c;
    out.manifest.points.clear();
    out.points.clear();
    std::vector<std::pair<std::string, double>> seen;
    for (std::size_t i = 0; i < c.manifest.points.size(); ++i) {
        const rig::RunPoint& p = c.manifest.points[i];
        if (p.frequency_hz == frequency) {
            if (static_cast<int>(seen.size()) >= keep) {
                continue;
            }
            seen.emplace_back(p.plane, p.rotation_deg);
        }
        out.manifest.points.push_back(p);
        out.points.push_back(c.points[i]);
    }
    return out;
}

} // namespace

class TestEvaluation : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    SimRun sim_;
    rig::RunDirectoryContents synthetic_;
    SyntheticRunPlan synthetic_plan_;

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        std::string failure;
        auto sim = record_sim_run(SimRunPlan{}, failure);
        QVERIFY2(sim, failure.c_str());
        sim_ = std::move(*sim);
        synthetic_plan_.record_seconds = 0.5;
        synthetic_ = make_synthetic_run(synthetic_plan_);
    }

    // (1) and (2) of the brief: the simulated rig's sensor found within U, and the export of the
    // session analysed again reproduces the result exactly.
    void simulated_run_within_U_and_reproduced_by_its_export() {
        auto db = open_db(tmp_.filePath("sim.db"));
        const rig::RunDirectory run = write_and_read(tmp_.filePath("sim_run"), sim_.contents);
        const std::int64_t id = import(db, run, 2024);
        const auto ev = session::evaluate_session(db, actor, id);
        QVERIFY2(ev, ev ? "" : ev.error().message.c_str());
        QCOMPARE(ev->frequencies.size(), std::size_t{3});
        QVERIFY(ev->not_evaluated.empty());
        QCOMPARE(ev->revision, std::optional<int>(1));
        for (const session::FrequencyEvaluation& fe : ev->frequencies) {
            const double f = fe.stored.frequency_hz;
            const Eigen::Matrix3d& truth = sim_.truth.at(f);
            QVERIFY2(((fe.stored.S - truth).cwiseAbs().array() <= fe.stored.U_S.array()).all(),
                     (std::to_string(f) + " Hz" + table(fe.stored.S, truth, fe.stored.U_S)).c_str());
            // A calibration's uncertainty, not a blanket: U below 1 % of the main sensitivities.
            QVERIFY2(fe.stored.U_S.maxCoeff() < 0.01 * truth.diagonal().minCoeff(),
                     table(fe.stored.S, truth, fe.stored.U_S).c_str());
            QCOMPARE(fe.stored.mc_trials, std::int64_t{100000});
            QVERIFY(fe.stored.mc_u_S.has_value());
            QCOMPARE(fe.stored.positions_used, 8);
        }

        const QString exported = tmp_.filePath("sim_export");
        const auto out = session::export_run(db, id, exported);
        QVERIFY2(out, out ? "" : out.error().message.c_str());
        QCOMPARE(out->points_written, 24);
        QVERIFY(out->skipped.empty());
        auto again = rig::read_run_directory(exported);
        QVERIFY2(again, again ? "" : again.error().message.c_str());
        // Into a fresh database, and into the same one (where every table is found again).
        auto fresh = open_db(tmp_.filePath("sim_again.db"));
        for (store::Database* target : {&fresh, &db}) {
            const int characterisations_before = [&] {
                QSqlQuery q(target->connection());
                q.exec("SELECT count(*) FROM plane_characterisations");
                return q.next() ? q.value(0).toInt() : -1;
            }();
            const std::int64_t id2 = import(*target, *again, 2024);
            const auto ev2 = session::evaluate_session(*target, actor, id2);
            QVERIFY2(ev2, ev2 ? "" : ev2.error().message.c_str());
            QCOMPARE(ev2->frequencies.size(), ev->frequencies.size());
            for (std::size_t i = 0; i < ev->frequencies.size(); ++i) {
                const store::FrequencyResult& a = ev->frequencies[i].stored;
                const store::FrequencyResult& b = ev2->frequencies[i].stored;
                QVERIFY2(a.S == b.S, table(b.S, a.S, a.U_S).c_str());
                QVERIFY(a.u_S == b.u_S && a.U_S == b.U_S && a.k == b.k);
                QVERIFY(*a.mc_u_S == *b.mc_u_S);
                QCOMPARE(b.budget_json, a.budget_json);
            }
            if (target == &db) {
                QSqlQuery q(db.connection());
                q.exec("SELECT count(*) FROM plane_characterisations");
                QVERIFY(q.next());
                QCOMPARE(q.value(0).toInt(), characterisations_before);
            }
        }
    }

    void an_analytic_run_is_found_again_with_its_model_data() {
        QTest::addColumn<int>("model");
        QTest::newRow("rotation") << static_cast<int>(engine::CorrectionModel::rotation);
        QTest::newRow("imeko2020") << static_cast<int>(engine::CorrectionModel::imeko2020);
    }
    void an_analytic_run_is_found_again_with_its_model() {
        QFETCH(int, model);
        const auto m = static_cast<engine::CorrectionModel>(model);
        auto db = open_db(tmp_.filePath(QStringLiteral("analytic%1.db").arg(model)));
        const rig::RunDirectory run =
            write_and_read(tmp_.filePath(QStringLiteral("analytic%1").arg(model)), synthetic_);
        const std::int64_t id = import(db, run, 3, m);
        session::EvaluationOptions options;
        options.run_mc = false;
        const auto ev = session::evaluate_session(db, actor, id, options);
        QVERIFY2(ev, ev ? "" : ev.error().message.c_str());
        QCOMPARE(ev->frequencies.size(), std::size_t{3});
        // The signals carry 0.3 LSB of noise and the quantisation: S to ~1e-6 of the main
        // sensitivity. The bound leaves a factor of 20.
        const double bound = 2e-5 * synthetic_plan_.S.diagonal().minCoeff();
        for (const session::FrequencyEvaluation& fe : ev->frequencies) {
            const double error = (fe.stored.S - synthetic_plan_.S).cwiseAbs().maxCoeff();
            if (m == engine::CorrectionModel::rotation) {
                QVERIFY2(error < bound, table(fe.stored.S, synthetic_plan_.S,
                                              Eigen::Matrix3d::Constant(bound)).c_str());
            } else {
                // The signals follow the signed projection; the paper's equations as printed
                // do not, and miss S by far more than the noise.
                QVERIFY2(error > 100.0 * bound, table(fe.stored.S, synthetic_plan_.S,
                                                      Eigen::Matrix3d::Constant(bound)).c_str());
            }
            QVERIFY(!fe.stored.mc_u_S && fe.stored.mc_trials == 0 && !fe.stored.gum_validated);
            QCOMPARE(fe.result.model, m);
        }
    }

    void a_frequency_with_too_few_positions_is_reported() {
        auto db = open_db(tmp_.filePath("few.db"));
        const rig::RunDirectory run = write_and_read(tmp_.filePath("few"), thinned(synthetic_, 160.0, 2));
        const std::int64_t id = import(db, run, 3);
        session::EvaluationOptions options;
        options.run_mc = false;
        const auto ev = session::evaluate_session(db, actor, id, options);
        QVERIFY2(ev, ev ? "" : ev.error().message.c_str());
        QCOMPARE(ev->frequencies.size(), std::size_t{2});
        QCOMPARE(ev->frequencies[0].stored.frequency_hz, 80.0);
        QCOMPARE(ev->frequencies[1].stored.frequency_hz, 315.0);
        QCOMPARE(ev->not_evaluated.size(), std::size_t{1});
        const session::NotEvaluated& ne = ev->not_evaluated[0];
        QCOMPARE(ne.frequency_hz, 160.0);
        QCOMPARE(ne.frequency_index, 1);
        QCOMPARE(ne.accepted_positions, 2);
        QVERIFY2(QString::fromStdString(ne.reason).contains(QStringLiteral("only 2 accepted positions")),
                 ne.reason.c_str());
        const auto saved = store::get_results(db, id);
        QVERIFY(saved);
        QCOMPARE(saved->size(), std::size_t{2});
        // The two points at 160 Hz are still listed (with A from their plane), not dropped.
        int at_160 = 0;
        for (const session::EvaluatedPoint& p : ev->points) {
            if (p.point.frequency_hz == 160.0) {
                ++at_160;
                QVERIFY(!p.used && p.A_relative.has_value());
            }
        }
        QCOMPARE(at_160, 2);
    }

    void no_frequency_evaluated_is_an_error() {
        auto db = open_db(tmp_.filePath("none.db"));
        rig::RunDirectoryContents c = synthetic_;
        for (double f : synthetic_plan_.frequencies_hz) {
            c = thinned(c, f, 2);
        }
        const std::int64_t id = import(db, write_and_read(tmp_.filePath("none"), c), 3);
        session::EvaluationOptions options;
        options.run_mc = false;
        const auto ev = session::evaluate_session(db, actor, id, options);
        QVERIFY(!ev);
        const QString m = QString::fromStdString(ev.error().message);
        for (const char* f : {"80 Hz", "160 Hz", "315 Hz"}) {
            QVERIFY2(m.contains(QLatin1String(f)), qPrintable(m));
        }
        QVERIFY2(m.contains(QStringLiteral("no frequency could be evaluated")), qPrintable(m));
        const auto revision = store::latest_result_revision(db, id);
        QVERIFY(revision && !*revision);
    }

    void a_position_without_characterisation_is_named() {
        auto db = open_db(tmp_.filePath("nochar.db"));
        store::User u;
        u.username = "op";
        const auto user = store::insert_user(db, actor, u);
        store::Device d;
        d.model = "M";
        d.serial = "S";
        d.lsb_per_g = 8192;
        d.range_g = 4;
        d.odr_hz = 6660;
        const auto device = store::insert_device(db, actor, d);
        store::Plane plane;
        plane.code = "P55";
        plane.tilt_deg = 55;
        const auto plane_id = store::insert_plane(db, actor, plane);
        QVERIFY(user && device && plane_id);
        store::NewSession ns;
        ns.device_id = *device;
        ns.operator_id = *user;
        ns.frequencies_hz = {80.0};
        ns.positions = {store::PositionPlan{*plane_id, 45.0, Eigen::Matrix3d::Identity(), std::nullopt}};
        const auto id = store::create_session(db, actor, ns);
        QVERIFY(id);
        QVERIFY(store::set_session_state(db, actor, *id, store::SessionState::running));
        const auto positions = store::list_positions(db, *id);
        const auto raw = store::store_raw_record(db, QByteArray("abcdef"), "int16le");
        QVERIFY(positions && raw);
        store::Point p;
        p.session_id = *id;
        p.position_id = (*positions)[0].id;
        p.frequency_hz = 80.0;
        p.measurement.outputs_rms = Vector3c::Constant(Complex(100.0, 0.0));
        p.reference_raw = *raw;
        p.mems_raw = *raw;
        QVERIFY(store::insert_point(db, actor, p));
        const auto ev = session::evaluate_session(db, actor, *id);
        QVERIFY(!ev);
        const QString m = QString::fromStdString(ev.error().message);
        QVERIFY2(m.contains(QStringLiteral("position 1 (P55 ω=45°)")) &&
                     m.contains(QStringLiteral("no plane characterisation")),
                 qPrintable(m));
    }

    void progress_is_reported_and_cancel_stops_before_saving() {
        auto db = open_db(tmp_.filePath("cancel.db"));
        const std::int64_t id = import(db, write_and_read(tmp_.filePath("cancel"), synthetic_), 3);
        std::vector<session::EvaluationProgress> seen;
        std::atomic<bool> cancel{false};
        int cancel_at = 1;
        session::EvaluationOptions options;
        options.trials = 20000;
        options.cancel = &cancel;
        options.progress = [&](const session::EvaluationProgress& p) {
            seen.push_back(p);
            if (p.frequency_index == cancel_at) {
                cancel = true; // as a GUI's button would, while 160 Hz is being evaluated
            }
        };
        const auto ev = session::evaluate_session(db, actor, id, options);
        QVERIFY(!ev);
        QVERIFY2(QString::fromStdString(ev.error().message).contains(QStringLiteral("cancelled")),
                 ev.error().message.c_str());
        QCOMPARE(seen.size(), std::size_t{2});
        QCOMPARE(seen[0].frequency_index, 0);
        QCOMPARE(seen[1].frequency_hz, 160.0);
        QCOMPARE(seen[1].frequency_count, 3);
        const auto revision = store::latest_result_revision(db, id);
        QVERIFY(revision && !*revision);

        cancel = false;
        cancel_at = -1;
        seen.clear();
        const auto done = session::evaluate_session(db, actor, id, options);
        QVERIFY2(done, done ? "" : done.error().message.c_str());
        QCOMPARE(seen.size(), std::size_t{3});
        QCOMPARE(seen[2].frequency_index, 2);
    }

    void the_monte_carlo_seeds_follow_the_session_seed() {
        QVERIFY(session::frequency_seed(1, 0) != session::frequency_seed(1, 1));
        QVERIFY(session::frequency_seed(1, 0) != session::frequency_seed(2, 0));
        QCOMPARE(session::frequency_seed(77, 3), session::frequency_seed(77, 3));

        auto db = open_db(tmp_.filePath("seeds.db"));
        const rig::RunDirectory run = write_and_read(tmp_.filePath("seeds"), synthetic_);
        session::EvaluationOptions options;
        options.trials = 20000;
        options.save = false;
        const std::int64_t a = import(db, run, 11);
        const std::int64_t b = import(db, run, 12);
        const auto ea = session::evaluate_session(db, actor, a, options);
        const auto ea2 = session::evaluate_session(db, actor, a, options);
        const auto eb = session::evaluate_session(db, actor, b, options);
        QVERIFY(ea && ea2 && eb);
        QVERIFY(!ea->revision); // not saved
        for (std::size_t i = 0; i < ea->frequencies.size(); ++i) {
            const auto& x = ea->frequencies[i];
            QCOMPARE(x.mc_seed, session::frequency_seed(11, static_cast<int>(i)));
            QVERIFY(*x.stored.mc_u_S == *ea2->frequencies[i].stored.mc_u_S);
            QVERIFY(x.stored.S == eb->frequencies[i].stored.S); // the seed only moves the MC
            QVERIFY(*x.stored.mc_u_S != *eb->frequencies[i].stored.mc_u_S);
        }
    }

    void the_reference_uncertainty_at_a_frequency_data() {
        QTest::addColumn<double>("f");
        QTest::addColumn<double>("U");
        QTest::addColumn<double>("k");
        QTest::addColumn<QString>("source");
        QTest::newRow("a certificate row") << 80.0 << 0.3 << 2.0 << "tabulated";
        QTest::newRow("between rows: the larger u") << 120.0 << 0.5 << 2.5 << "larger neighbour";
        QTest::newRow("between rows, other side") << 200.0 << 0.5 << 2.5 << "larger neighbour";
        QTest::newRow("below the table") << 10.0 << 0.0 << 0.0 << "";
        QTest::newRow("above the table") << 400.0 << 0.0 << 0.0 << "";
    }
    void the_reference_uncertainty_at_a_frequency() {
        QFETCH(double, f);
        QFETCH(double, U);
        QFETCH(double, k);
        QFETCH(QString, source);
        store::ReferenceCalibration c;
        c.id = 4;
        c.points = {{80.0, 0.010, 0.0, 0.3, 2.0}, {160.0, 0.011, 0.0, 0.5, 2.5}, {315.0, 0.012, 0.0, 0.4, 2.0}};
        const auto r = session::reference_uncertainty_at(c, f);
        if (source.isEmpty()) {
            QVERIFY(!r);
            const QString m = QString::fromStdString(r.error().message);
            QVERIFY2(m.contains(QStringLiteral("80 Hz to 315 Hz")) && m.contains(QStringLiteral("calibration 4")),
                     qPrintable(m));
            return;
        }
        QVERIFY(r);
        QCOMPARE(r->U_rel_percent, U);
        QCOMPARE(r->k, k);
        QCOMPARE(QString::fromStdString(r->source), source);
        QVERIFY(r->sensitivity_v_per_ms2 >= 0.010 && r->sensitivity_v_per_ms2 <= 0.012);
    }
};

QTEST_GUILESS_MAIN(TestEvaluation)
#include "test_evaluation.moc"
