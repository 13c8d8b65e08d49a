// Crash safety: a writer (store_crash_writer) recording points is SIGKILLed at 20 random
// moments and restarted. After every kill the database passes check(), holds exactly a prefix
// of the planned sequence of attempts (no point twice, none skipped), every commit the writer
// reported is there, and no row refers to a missing raw file. Finally the writer completes.
#include "store_fixture.hpp"

#include <triaxcal/store/check.hpp>

#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <map>
#include <tuple>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

namespace {

using Attempt = std::tuple<int, int, int, PointStatus>; // position, frequency index, attempt

/// The writer's plan (crash_writer.cpp): 8 positions × 8 frequencies, in measuring order, with
/// the deterministic rejections of planned_rejection().
std::vector<Attempt> planned_sequence() {
    std::vector<Attempt> out;
    for (int pos = 0; pos < 8; ++pos) {
        for (int fi = 0; fi < 8; ++fi) {
            for (int attempt = 1;; ++attempt) {
                const bool rejected = planned_rejection(pos, fi, attempt);
                out.emplace_back(pos, fi, attempt,
                                 rejected ? PointStatus::rejected : PointStatus::accepted);
                if (!rejected) {
                    break;
                }
            }
        }
    }
    return out;
}

struct Observed {
    std::vector<Attempt> points; ///< in commit (id) order
    bool check_ok = false;
    std::string first_problem;
    bool completed = false;
};

/// Opens the database after a crash and reads what is in it.
Observed observe(const QString& path) {
    Observed o;
    auto db = Database::open(path);
    if (!db) {
        o.first_problem = db.error().message;
        return o;
    }
    auto report = check(*db);
    if (!report) {
        o.first_problem = report.error().message;
        return o;
    }
    o.check_ok = report->ok();
    for (const Finding& f : report->findings) {
        if (f.severity != Severity::info) {
            o.first_problem = f.message;
            break;
        }
    }
    auto session = find_session(*db, "crash");
    if (!session || !*session) {
        return o; // killed before the setup transaction committed: nothing yet
    }
    o.completed = (*session)->state == SessionState::completed;
    auto positions = list_positions(*db, (*session)->id);
    auto points = list_points(*db, (*session)->id);
    if (!positions || !points) {
        o.first_problem = "cannot read the session";
        return o;
    }
    std::map<std::int64_t, int> position_index;
    for (const Position& p : *positions) {
        position_index[p.id] = p.order_index;
    }
    const auto& f = (*session)->frequencies_hz;
    std::vector<std::pair<std::int64_t, Attempt>> by_id;
    for (const Point& p : *points) {
        const int fi = static_cast<int>(std::find(f.begin(), f.end(), p.frequency_hz) - f.begin());
        by_id.emplace_back(p.id, Attempt{position_index[p.position_id], fi, p.attempt, p.status});
        // Every referenced raw record is in place and intact (check() verified the hashes too).
        for (const auto& raw : {p.reference_raw, p.mems_raw}) {
            if (raw && db->raw().verify(raw->sha256, raw->size_bytes) != RawFileState::ok) {
                o.first_problem = "point " + std::to_string(p.id) + " refers to a bad raw file";
            }
        }
    }
    std::sort(by_id.begin(), by_id.end());
    for (const auto& [id, a] : by_id) {
        o.points.push_back(a);
    }
    return o;
}

} // namespace

class TestCrash : public QObject {
    Q_OBJECT
private slots:
    void survives_sigkill_at_random_moments() {
        const quint32 seed = qEnvironmentVariableIsSet("TRIAXCAL_CRASH_SEED")
                                 ? qEnvironmentVariableIntValue("TRIAXCAL_CRASH_SEED")
                                 : QRandomGenerator::global()->generate();
        qInfo("random seed %u (set TRIAXCAL_CRASH_SEED to repeat)", seed);
        QRandomGenerator random(seed);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("crash.db"));
        const std::vector<Attempt> plan = planned_sequence();
        std::vector<Attempt> reported; // every commit the writer printed, in order

        for (int kill = 0; kill < 20; ++kill) {
            QProcess writer;
            writer.setProcessChannelMode(QProcess::ForwardedErrorChannel);
            int lines = 0;
            bool done = false;
            QByteArray pending;
            connect(&writer, &QProcess::readyReadStandardOutput, &writer, [&] {
                pending += writer.readAllStandardOutput();
                for (qsizetype nl = pending.indexOf('\n'); nl >= 0; nl = pending.indexOf('\n')) {
                    const QList<QByteArray> words = pending.left(nl).split(' ');
                    pending.remove(0, nl + 1);
                    if (words.front() == "committed" && words.size() == 4) {
                        const int pos = words[1].toInt();
                        const int fi = words[2].toInt();
                        const int attempt = words[3].toInt();
                        reported.emplace_back(pos, fi, attempt,
                                              planned_rejection(pos, fi, attempt)
                                                  ? PointStatus::rejected
                                                  : PointStatus::accepted);
                        ++lines;
                    } else if (words.front() == "done") {
                        done = true;
                    }
                }
            });
            writer.start(QStringLiteral(TRIAXCAL_CRASH_WRITER), {path});
            QVERIFY2(writer.waitForStarted(30000), qPrintable(writer.errorString()));
            // A random moment: after 0-3 commits, plus up to 8 ms (the writer is then anywhere
            // in opening, setting up, writing raw files or committing the next point).
            const int after_lines = random.bounded(4);
            const int jitter_ms = random.bounded(9);
            QTRY_VERIFY_WITH_TIMEOUT(lines >= after_lines || writer.state() == QProcess::NotRunning,
                                     60000);
            bool killed = false;
            QTimer::singleShot(jitter_ms, &writer, [&] {
                if (writer.state() != QProcess::NotRunning) {
                    writer.kill(); // SIGKILL
                    killed = true;
                }
            });
            QTRY_VERIFY_WITH_TIMEOUT(writer.state() == QProcess::NotRunning, 60000);
            writer.waitForFinished();
            writer.readAllStandardOutput();
            if (!killed) {
                QCOMPARE(writer.exitStatus(), QProcess::NormalExit);
                QCOMPARE(writer.exitCode(), 0);
            }

            const Observed o = observe(path);
            QVERIFY2(o.check_ok && o.first_problem.empty(),
                     ("after kill " + std::to_string(kill) + ": " + o.first_problem).c_str());
            QVERIFY2(o.points.size() <= plan.size(), "more points than planned");
            for (std::size_t i = 0; i < o.points.size(); ++i) {
                QVERIFY2(o.points[i] == plan[i],
                         ("after kill " + std::to_string(kill) + ": point " + std::to_string(i) +
                          " is not the planned one (a duplicate or a skip)")
                             .c_str());
            }
            // Everything reported as committed is there (durable), and it is the same prefix.
            QVERIFY2(reported.size() <= o.points.size(),
                     ("after kill " + std::to_string(kill) + ": " +
                      std::to_string(reported.size()) + " commits reported, " +
                      std::to_string(o.points.size()) + " in the database")
                         .c_str());
            for (std::size_t i = 0; i < reported.size(); ++i) {
                QVERIFY(reported[i] == o.points[i]);
            }
            // What the writer committed but was killed before reporting counts as reported from
            // here on (the restarted writer will not print it again).
            reported = o.points;
            (void)done;
        }

        // Let it finish: the whole plan, exactly once each.
        QProcess writer;
        writer.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        writer.start(QStringLiteral(TRIAXCAL_CRASH_WRITER), {path});
        QVERIFY(writer.waitForStarted(30000));
        QTRY_VERIFY_WITH_TIMEOUT(writer.state() == QProcess::NotRunning, 300000);
        QCOMPARE(writer.exitCode(), 0);
        const Observed o = observe(path);
        QVERIFY2(o.check_ok && o.first_problem.empty(), o.first_problem.c_str());
        QVERIFY(o.completed);
        QCOMPARE(o.points.size(), plan.size());
        QVERIFY(o.points == plan);
    }
};

QTEST_GUILESS_MAIN(TestCrash)
#include "test_crash.moc"
