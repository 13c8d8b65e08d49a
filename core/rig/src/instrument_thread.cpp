// The worker thread of one instrument.
#include <triaxcal/rig/instrument_thread.hpp>

#include <QMetaObject>

#include <algorithm>

namespace triaxcal::rig {

InstrumentThread::InstrumentThread(const QString& name)
    : thread_(std::make_unique<QThread>()), context_(std::make_unique<QObject>()) {
    thread_->setObjectName(name);
    context_->moveToThread(thread_.get());
    thread_->start();
}

InstrumentThread::~InstrumentThread() {
    request_stop_all();
    thread_->quit();
    thread_->wait();
    // Tasks still queued are discarded with context_; their promises are destroyed unfinished,
    // which cancels their futures.
    context_.reset();
}

void InstrumentThread::post(std::function<void()> task) {
    QMetaObject::invokeMethod(context_.get(), std::move(task), Qt::QueuedConnection);
}

void InstrumentThread::remember(const std::stop_source& stop) {
    const std::lock_guard lock(mutex_);
    stops_.push_back(stop);
}

void InstrumentThread::forget(const std::stop_source& stop) {
    const std::lock_guard lock(mutex_);
    std::erase(stops_, stop);
}

void InstrumentThread::request_stop_all() {
    const std::lock_guard lock(mutex_);
    for (std::stop_source& s : stops_) {
        s.request_stop();
    }
}

} // namespace triaxcal::rig
