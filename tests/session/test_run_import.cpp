// Importing a recorded run directory as a session (run_import.hpp): what is found or created, how
// repeated records become attempts, and errors that name run.json's field. The runs are analytic
// (synthetic_run.hpp): cheap, and every record passes the quality gates unless a test spoils it.
#include "synthetic_run.hpp"

#include <triaxcal/session/run_import.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QDir>
#include <QFile>
#include <QSqlQuery>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

using namespace triaxcal;
using namespace triaxcal::test;

namespace {

const store::Actor actor{std::nullopt, "tester", "import test"};

/// Writes `contents` to a fresh sub-directory of `root` and reads it back.
rig::RunDirectory written(const QTemporaryDir& root, const rig::RunDirectoryContents& contents) {
    static int n = 0;
    const QString dir = root.filePath(QStringLiteral("run%1").arg(++n));
    const auto w = rig::write_run_directory(dir, contents);
    if (!w) {
        qFatal("%s", w.error().message.c_str());
    }
    auto run = rig::read_run_directory(dir);
    if (!run) {
        qFatal("%s", run.error().message.c_str());
    }
    return std::move(*run);
}

store::Database open_db(const QTemporaryDir& root, const QString& name) {
    auto db = store::Database::open(root.filePath(name));
    if (!db) {
        qFatal("%s", db.error().message.c_str());
    }
    return std::move(*db);
}

/// A copy of point i's record with some MEMS x samples at full scale: clipped, so rejected.
rig::RunPointContents clipped(const rig::RunPointContents& p) {
    rig::RunPointContents c = p;
    for (std::size_t k = 0; k < 30; ++k) {
        c.mems_samples[3 * (100 + k)] = 32767;
    }
    return c;
}

/// Inserts a copy of manifest point `from` (with `data`) before point `before`, its own files.
void insert_record(rig::RunDirectoryContents& c, std::size_t from, std::size_t before,
                   rig::RunPointContents data, const std::string& tag) {
    rig::RunPoint p = c.manifest.points[from];
    p.reference.file = "data/" + tag + ".wav";
    p.mems.file = "data/" + tag + ".bin";
    c.manifest.points.insert(c.manifest.points.begin() + static_cast<std::ptrdiff_t>(before), p);
    c.points.insert(c.points.begin() + static_cast<std::ptrdiff_t>(before), std::move(data));
}

int count_rows(store::Database& db, const QString& table) {
    QSqlQuery q(db.connection());
    q.exec(QStringLiteral("SELECT count(*) FROM ") + table);
    return q.next() ? q.value(0).toInt() : -1;
}

} // namespace

class TestRunImport : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    SyntheticRunPlan plan_;
    rig::RunDirectoryContents base_;

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        plan_.record_seconds = 0.5;
        base_ = make_synthetic_run(plan_);
    }

    void imports_the_plan_in_manifest_order() {
        auto db = open_db(tmp_, QStringLiteral("plan.db"));
        const rig::RunDirectory run = written(tmp_, base_);
        session::ImportOptions options;
        options.model = engine::CorrectionModel::imeko2020;
        options.seed = 0xFEDCBA9876543210ULL;
        options.limits.min_snr_db = 31.5;
        const auto r = session::import_run(db, actor, run, options);
        QVERIFY2(r, r ? "" : r.error().message.c_str());
        QCOMPARE(r->points_accepted, 24);
        QCOMPARE(r->points_rejected, 0);
        QVERIFY(r->device_created && r->reference_calibration_created);
        QCOMPARE(r->planes_created, 4);
        QCOMPARE(r->characterisations_created, 4);

        const auto s = store::get_session(db, r->session_id);
        QVERIFY(s);
        QCOMPARE(s->state, store::SessionState::completed);
        QCOMPARE(s->model, engine::CorrectionModel::imeko2020);
        QCOMPARE(s->seed, options.seed);
        QCOMPARE(s->frequencies_hz, plan_.frequencies_hz);
        QVERIFY(s->reference_calibration_id.has_value());
        const QJsonObject planned = QJsonDocument::fromJson(QByteArray::fromStdString(s->plan_json)).object();
        QCOMPARE(planned.value("rules").toObject().value("min_snr_db").toDouble(), 31.5);
        const auto positions = store::list_positions(db, r->session_id);
        QVERIFY(positions);
        QCOMPARE(positions->size(), plan_.positions.size());
        for (std::size_t i = 0; i < positions->size(); ++i) {
            const store::Position& p = (*positions)[i];
            QCOMPARE(p.plane_code, plan_.positions[i].plane);
            QCOMPARE(p.rotation_deg, plan_.positions[i].rotation_deg);
            QCOMPARE(p.tilt_deg, plan_.positions[i].tilt_deg);
            QVERIFY(p.characterisation_id.has_value());
            QVERIFY(p.axes.isIdentity());
        }
        const auto device = store::get_device(db, s->device_id);
        QVERIFY(device);
        QCOMPARE(device->serial, std::string("SYN-0001"));
        QCOMPARE(device->lsb_per_g, 8192.0);
        // The stored characterisation is the table's, exactly.
        const auto c = store::get_plane_characterisation(db, *(*positions)[1].characterisation_id);
        QVERIFY(c);
        QCOMPARE(c->measured_at, std::string("2026-11-02"));
        QCOMPARE(c->characterisation.points.size(), run.planes[1].plane.points.size());
        QVERIFY(c->characterisation.points[0].phasors.x == run.planes[1].plane.points[0].phasors.x);
        // Every record is kept with its point, in raw form.
        const auto points = store::list_points(db, r->session_id);
        QVERIFY(points);
        QCOMPARE(points->size(), std::size_t{24});
        QVERIFY((*points)[0].mems_raw && (*points)[0].mems_raw->size_bytes ==
                                             static_cast<std::int64_t>(2 * base_.points[0].mems_samples.size()));
    }

    void a_second_import_reuses_what_is_identical() {
        auto db = open_db(tmp_, QStringLiteral("reuse.db"));
        const rig::RunDirectory run = written(tmp_, base_);
        const auto first = session::import_run(db, actor, run);
        QVERIFY2(first, first ? "" : first.error().message.c_str());
        const auto again = session::import_run(db, actor, run);
        QVERIFY2(again, again ? "" : again.error().message.c_str());
        QVERIFY(again->session_id != first->session_id);
        QVERIFY(!again->device_created && !again->reference_calibration_created);
        QCOMPARE(again->planes_created, 0);
        QCOMPARE(again->characterisations_created, 0);
        QCOMPARE(count_rows(db, "plane_characterisations"), 4);
        QCOMPARE(count_rows(db, "reference_calibrations"), 1);

        // One plane measured anew: only its characterisation is added; the reference table
        // changed in one digit: a new calibration.
        rig::RunDirectoryContents changed = base_;
        changed.planes[2].plane.points[1].phasors.y *= 1.01;
        changed.reference.points[3].U_rel_percent = 0.31;
        const auto third = session::import_run(db, actor, written(tmp_, changed));
        QVERIFY2(third, third ? "" : third.error().message.c_str());
        QCOMPARE(third->characterisations_created, 1);
        QVERIFY(third->reference_calibration_created);
        QCOMPARE(count_rows(db, "plane_characterisations"), 5);
        QCOMPARE(count_rows(db, "reference_sensors"), 1);
    }

    void records_after_a_rejected_one_are_further_attempts() {
        auto db = open_db(tmp_, QStringLiteral("attempts.db"));
        rig::RunDirectoryContents c = base_;
        // Point 4 (P35 ω=0° at 160 Hz): three clipped records before the good one.
        for (int k = 0; k < 3; ++k) {
            insert_record(c, 4, 4, clipped(c.points[4 + static_cast<std::size_t>(k)]),
                          "clipped" + std::to_string(k));
        }
        const auto r = session::import_run(db, actor, written(tmp_, c));
        QVERIFY2(r, r ? "" : r.error().message.c_str());
        QCOMPARE(r->points_accepted, 24);
        QCOMPARE(r->points_rejected, 3);
        const auto s = store::get_session(db, r->session_id);
        QCOMPARE(s->max_attempts, 4); // the session allows what the run holds
        const auto points = store::list_points(db, r->session_id);
        QVERIFY(points);
        std::vector<const store::Point*> slot;
        for (const store::Point& p : *points) {
            if (p.frequency_hz == 160.0 && p.measurement.plane_id == "P35" &&
                p.measurement.rotation_deg == 0.0) {
                slot.push_back(&p);
            }
        }
        QCOMPARE(slot.size(), std::size_t{4});
        for (int k = 0; k < 4; ++k) {
            QCOMPARE(slot[static_cast<std::size_t>(k)]->attempt, k + 1);
        }
        QCOMPARE(slot[3]->status, store::PointStatus::accepted);
        for (int k = 0; k < 3; ++k) {
            QCOMPARE(slot[static_cast<std::size_t>(k)]->status, store::PointStatus::rejected);
            QVERIFY2(QString::fromStdString(slot[static_cast<std::size_t>(k)]->reject_reason)
                         .contains(QStringLiteral("clip")),
                     slot[static_cast<std::size_t>(k)]->reject_reason.c_str());
        }
    }

    void a_record_after_an_accepted_one_is_refused_and_nothing_is_kept() {
        auto db = open_db(tmp_, QStringLiteral("duplicate.db"));
        rig::RunDirectoryContents c = base_;
        insert_record(c, 0, c.points.size(), c.points[0], "again");
        const auto r = session::import_run(db, actor, written(tmp_, c));
        QVERIFY(!r);
        const QString m = QString::fromStdString(r.error().message);
        QVERIFY2(m.contains(QStringLiteral("run.json: points[24]")) &&
                     m.contains(QStringLiteral("points[0]")) && m.contains(QStringLiteral("P00")),
                 qPrintable(m));
        for (const char* table : {"sessions", "points", "devices", "planes", "plane_characterisations",
                                  "reference_calibrations"}) {
            QVERIFY2(count_rows(db, table) == 0, table);
        }
    }

    void bad_input_names_the_field_data() {
        QTest::addColumn<QString>("problem");
        QTest::addColumn<QStringList>("expected");
        QTest::newRow("MEMS file of the wrong size")
            << "truncated" << QStringList{"run.json: points[3].mems.file", "not a whole number"};
        QTest::newRow("a tilt that disagrees with the database")
            << "tilt" << QStringList{"run.json: planes[1].tilt_deg", "36", "35", "P35"};
        QTest::newRow("a frequency the reference table does not cover")
            << "reference" << QStringList{"run.json: points[2].frequency_hz", "315"};
    }
    void bad_input_names_the_field() {
        QFETCH(QString, problem);
        QFETCH(QStringList, expected);
        auto db = open_db(tmp_, QStringLiteral("bad_%1.db").arg(problem));
        rig::RunDirectoryContents c = base_;
        if (problem == QLatin1String("tilt")) {
            QVERIFY(session::import_run(db, actor, written(tmp_, base_))); // P35 at 35° known
            c.manifest.planes[1].tilt_deg = 36.0;
            c.planes[1].plane.tilt_deg = 36.0;
        } else if (problem == QLatin1String("reference")) {
            c.reference.points.resize(4); // up to 160 Hz
        }
        const int sessions_before = count_rows(db, "sessions");
        rig::RunDirectory run = written(tmp_, c);
        if (problem == QLatin1String("truncated")) {
            QFile f(run.path_of(c.manifest.points[3].mems.file));
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.resize(f.size() - 2));
        }
        const auto r = session::import_run(db, actor, run);
        QVERIFY(!r);
        const QString m = QString::fromStdString(r.error().message);
        for (const QString& e : expected) {
            QVERIFY2(m.contains(e), qPrintable(QStringLiteral("'%1' not in: %2").arg(e, m)));
        }
        QCOMPARE(count_rows(db, "sessions"), sessions_before);
    }
};

QTEST_GUILESS_MAIN(TestRunImport)
#include "test_run_import.moc"
