// Each instrument on its own worker thread (STYLE.md "Instruments").
//
// An InstrumentHost<T> owns one instrument object and the thread it lives on. The instrument is
// created, used and destroyed on that thread only (a QSerialPort inside a MEMS board driver must
// stay on the thread that created it). Callers submit jobs; a job runs on the worker, may block
// for the length of a record, and its result comes back as a finished value through a QFuture
// (watch it with a QFutureWatcher to get a queued signal on the GUI thread). Jobs run one after
// another in submission order.
//
// Cancellation is cooperative through std::stop_token: each job gets its own token, stopped by
// InstrumentJob::request_stop(), by InstrumentHost::request_stop_all() or when the host is
// destroyed. A job that is stopped still returns its result (a record holding what was taken);
// a job still queued when the host is destroyed never runs and its future is cancelled.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QFuture>
#include <QObject>
#include <QPromise>
#include <QString>
#include <QThread>

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <type_traits>
#include <utility>
#include <vector>

namespace triaxcal::rig {

/// A submitted job: its future, and the means to stop it.
template <class R> struct InstrumentJob {
    QFuture<R> future;
    std::stop_source stop;
    void request_stop() { stop.request_stop(); }
};

/// A named worker thread running queued jobs. The building block of InstrumentHost.
class InstrumentThread {
public:
    explicit InstrumentThread(const QString& name);
    ~InstrumentThread(); ///< stops every job, lets the running one return, joins the thread
    InstrumentThread(const InstrumentThread&) = delete;
    InstrumentThread& operator=(const InstrumentThread&) = delete;

    /// Runs `job(stop_token)` on the worker thread.
    template <class F> auto submit(F job) -> InstrumentJob<std::invoke_result_t<F, std::stop_token>> {
        using R = std::invoke_result_t<F, std::stop_token>;
        auto promise = std::make_shared<QPromise<R>>();
        InstrumentJob<R> handle{promise->future(), std::stop_source()};
        remember(handle.stop);
        post([this, promise, stop = handle.stop, job = std::move(job)]() mutable {
            promise->start();
            if constexpr (std::is_void_v<R>) {
                job(stop.get_token());
            } else {
                promise->addResult(job(stop.get_token()));
            }
            forget(stop);
            promise->finish();
        });
        return handle;
    }

    /// Requests a stop of every job submitted so far (queued ones see a stopped token).
    void request_stop_all();
    /// The thread the jobs run on (e.g. to assert a caller is on it).
    QThread* thread() const { return thread_.get(); }

private:
    void post(std::function<void()> task);
    void remember(const std::stop_source& stop);
    void forget(const std::stop_source& stop);

    std::unique_ptr<QThread> thread_;
    std::unique_ptr<QObject> context_; ///< lives on thread_; queued tasks run in its event loop
    std::mutex mutex_;
    std::vector<std::stop_source> stops_; ///< of jobs not yet known to be finished
};

/// One instrument and its thread. T is an instrument interface (Exciter, Daq, ...).
template <class T> class InstrumentHost {
public:
    /// Creates the instrument on the worker thread with `make`, and waits for it. A failing
    /// `make` leaves the host without an instrument: ok() is false and error() says why.
    InstrumentHost(const QString& name, std::function<Result<std::unique_ptr<T>>()> make)
        : thread_(std::make_unique<InstrumentThread>(name)),
          instrument_(std::make_shared<std::unique_ptr<T>>()) {
        auto slot = instrument_;
        auto job = thread_->submit([slot, make = std::move(make)](std::stop_token) {
            Result<std::unique_ptr<T>> made = make();
            if (!made) {
                return std::optional<Error>(made.error());
            }
            *slot = std::move(made).value();
            return std::optional<Error>();
        });
        job.future.waitForFinished();
        error_ = job.future.result();
    }

    ~InstrumentHost() {
        if (thread_) {
            thread_->request_stop_all();
            // Destroy the instrument on its own thread, after every job it ran.
            auto slot = instrument_;
            thread_->submit([slot](std::stop_token) { slot->reset(); }).future.waitForFinished();
        }
    }
    InstrumentHost(InstrumentHost&&) noexcept = default;
    InstrumentHost& operator=(InstrumentHost&&) noexcept = delete;

    bool ok() const { return !error_.has_value(); }
    const Error& error() const { return *error_; }

    /// Runs `job(T&, stop_token)` on the instrument's thread.
    template <class F> auto submit(F job) {
        auto slot = instrument_;
        return thread_->submit(
            [slot, job = std::move(job)](std::stop_token stop) mutable { return job(**slot, stop); });
    }

    /// Convenience for short calls (settings, identity): runs on the worker and waits. Never
    /// use it from the GUI thread for anything that records.
    template <class F> auto call(F job) {
        using R = std::invoke_result_t<F, T&, std::stop_token>;
        auto handle = submit(std::move(job));
        handle.future.waitForFinished();
        if constexpr (!std::is_void_v<R>) {
            return handle.future.takeResult();
        }
    }

    void request_stop_all() { thread_->request_stop_all(); }

private:
    std::unique_ptr<InstrumentThread> thread_;
    std::shared_ptr<std::unique_ptr<T>> instrument_;
    std::optional<Error> error_;
};

} // namespace triaxcal::rig
