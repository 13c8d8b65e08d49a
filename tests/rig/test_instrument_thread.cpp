// InstrumentHost / InstrumentThread: each instrument lives, works and dies on its own thread;
// results come back as finished values; stop tokens end long jobs with what they had.
#include <triaxcal/rig/instrument_thread.hpp>

#include <QFutureWatcher>
#include <QSignalSpy>
#include <QTest>

#include <atomic>
#include <chrono>
#include <thread>

using namespace triaxcal;
using namespace triaxcal::rig;

namespace {

// A stand-in instrument that records which thread touched it.
struct Probe {
    explicit Probe(std::atomic<QThread*>* died_on) : died_on_(died_on) {
        born_on = QThread::currentThread();
    }
    ~Probe() { died_on_->store(QThread::currentThread()); }
    Probe(const Probe&) = delete;
    Probe& operator=(const Probe&) = delete;

    QThread* born_on = nullptr;
    std::vector<int> log;
    std::atomic<QThread*>* died_on_;
};

// A "record" that takes samples until it has `n` or is stopped; returns how many it took.
int record_until(std::stop_token stop, int n, std::atomic<bool>& started) {
    started = true;
    int taken = 0;
    while (taken < n && !stop.stop_requested()) {
        ++taken;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    return taken;
}

} // namespace

class TestInstrumentThread : public QObject {
    Q_OBJECT
private slots:
    void lives_and_dies_on_its_thread() {
        std::atomic<QThread*> died_on{nullptr};
        QThread* worker = nullptr;
        {
            InstrumentHost<Probe> host(QStringLiteral("probe"), [&died_on] {
                return Result<std::unique_ptr<Probe>>(std::make_unique<Probe>(&died_on));
            });
            QVERIFY(host.ok());
            const auto threads = host.call([](Probe& p, std::stop_token) {
                return std::make_pair(p.born_on, QThread::currentThread());
            });
            QCOMPARE(threads.first, threads.second);
            QVERIFY(threads.first != QThread::currentThread());
            QCOMPARE(threads.first->objectName(), QStringLiteral("probe"));
            worker = threads.first;
        }
        QCOMPARE(died_on.load(), worker);
    }

    void jobs_run_in_submission_order() {
        std::atomic<QThread*> died_on{nullptr};
        InstrumentHost<Probe> host(QStringLiteral("order"), [&died_on] {
            return Result<std::unique_ptr<Probe>>(std::make_unique<Probe>(&died_on));
        });
        std::vector<QFuture<void>> futures;
        for (int i = 0; i < 50; ++i) {
            futures.push_back(host.submit([i](Probe& p, std::stop_token) { p.log.push_back(i); })
                                  .future);
        }
        for (auto& f : futures) {
            f.waitForFinished();
        }
        const std::vector<int> log = host.call([](Probe& p, std::stop_token) { return p.log; });
        QCOMPARE(static_cast<int>(log.size()), 50);
        for (int i = 0; i < 50; ++i) {
            QCOMPARE(log[static_cast<std::size_t>(i)], i);
        }
    }

    void failing_make_is_reported() {
        InstrumentHost<Probe> host(QStringLiteral("broken"), [] {
            return Result<std::unique_ptr<Probe>>(make_error("no board on /dev/ttyACM0"));
        });
        QVERIFY(!host.ok());
        QCOMPARE(QString::fromStdString(host.error().message),
                 QStringLiteral("no board on /dev/ttyACM0"));
    }

    void finished_value_arrives_as_a_queued_signal() {
        std::atomic<QThread*> died_on{nullptr};
        InstrumentHost<Probe> host(QStringLiteral("signal"), [&died_on] {
            return Result<std::unique_ptr<Probe>>(std::make_unique<Probe>(&died_on));
        });
        auto job = host.submit([](Probe&, std::stop_token) { return 42; });
        QFutureWatcher<int> watcher;
        QSignalSpy finished(&watcher, &QFutureWatcher<int>::finished);
        watcher.setFuture(job.future);
        QTRY_COMPARE(finished.count(), 1);
        QCOMPARE(watcher.result(), 42);
    }

    void stop_ends_a_long_job_with_its_partial_result() {
        std::atomic<QThread*> died_on{nullptr};
        InstrumentHost<Probe> host(QStringLiteral("stop"), [&died_on] {
            return Result<std::unique_ptr<Probe>>(std::make_unique<Probe>(&died_on));
        });
        std::atomic<bool> started{false};
        auto job = host.submit([&started](Probe&, std::stop_token stop) {
            return record_until(stop, 100000000, started);
        });
        QTRY_VERIFY(started.load());
        job.request_stop();
        job.future.waitForFinished();
        const int taken = job.future.result();
        QVERIFY(taken > 0);
        QVERIFY(taken < 100000000);
    }

    void destroying_the_host_stops_running_and_cancels_queued_jobs() {
        std::atomic<QThread*> died_on{nullptr};
        std::atomic<bool> started{false};
        QFuture<int> running;
        QFuture<int> queued;
        {
            InstrumentHost<Probe> host(QStringLiteral("teardown"), [&died_on] {
                return Result<std::unique_ptr<Probe>>(std::make_unique<Probe>(&died_on));
            });
            running = host.submit([&started](Probe&, std::stop_token stop) {
                              return record_until(stop, 100000000, started);
                          }).future;
            queued = host.submit([](Probe&, std::stop_token stop) {
                             return stop.stop_requested() ? -1 : 1;
                         }).future;
            QTRY_VERIFY(started.load());
        }
        QVERIFY(running.isFinished());
        QVERIFY(running.resultCount() == 1);
        QVERIFY(running.result() < 100000000);
        // The queued job either never ran (cancelled) or ran with its token already stopped:
        // it never ran as if nothing had happened.
        QVERIFY(queued.isCanceled() || (queued.resultCount() == 1 && queued.result() == -1));
        QVERIFY(died_on.load() != nullptr);
    }
};

QTEST_GUILESS_MAIN(TestInstrumentThread)
#include "test_instrument_thread.moc"
