/// One kind of background computation: QtConcurrent::run + QFutureWatcher with a generation
/// counter. Starting a new run cancels the running one (through its std::atomic<bool> flag) and
/// queues the newest request only, so a burst of edits costs at most one stale run; results of
/// stale runs are dropped, never delivered.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

namespace zermelo::model {

/// The thread pool the background computations run on: their own, not Qt's global one, which
/// Qt's raster painting uses to draw large images in parallel. Were the fans and maps of a drag
/// queued on the global pool, each repaint of the window would wait for them (tens of
/// milliseconds per mouse move). As many threads as the machine's cores. (Their priority is left
/// alone: lowering it on the global pool changed nothing, and lowered they would starve whenever
/// another program runs.)
QThreadPool* backgroundPool();

template <class Result>
class AsyncJob {
public:
    /// The work runs on a pool thread and must not touch GUI objects; it should poll `cancel`.
    using Work = std::function<Result(const std::atomic<bool>& cancel)>;
    /// Runs on the GUI thread with the result of the latest request only.
    using Done = std::function<void(Result&&)>;

    AsyncJob(QObject* context, Done done)
        : m_done(std::move(done))
    {
        QObject::connect(&m_watcher, &QFutureWatcherBase::finished, context, [this] { onFinished(); });
    }

    ~AsyncJob() { cancelAndWait(); }
    AsyncJob(const AsyncJob&) = delete;
    AsyncJob& operator=(const AsyncJob&) = delete;

    /// Requests a run. Supersedes every earlier request.
    void start(Work work)
    {
        ++m_generation;
        if (m_running) {
            m_cancel->store(true);
            m_pending = std::move(work);
            return;
        }
        launch(std::move(work));
    }

    /// Drops every request; a running computation is cancelled and its result ignored.
    void cancel()
    {
        ++m_generation;
        m_pending.reset();
        if (m_cancel)
            m_cancel->store(true);
    }

    void cancelAndWait()
    {
        cancel();
        m_watcher.waitForFinished();
    }

    /// A computation is running or queued.
    bool busy() const { return m_running || m_pending.has_value(); }

private:
    void launch(Work work)
    {
        m_running = true;
        m_runningGeneration = m_generation;
        m_cancel = std::make_shared<std::atomic<bool>>(false);
        auto flag = m_cancel;
        m_watcher.setFuture(QtConcurrent::run(backgroundPool(), [work = std::move(work), flag] {
            return work(*flag);
        }));
    }

    void onFinished()
    {
        m_running = false;
        const bool current = m_runningGeneration == m_generation && !m_cancel->load();
        std::optional<Result> result;
        if (current)
            result.emplace(m_watcher.future().result());
        if (m_pending) {
            Work next = std::move(*m_pending);
            m_pending.reset();
            launch(std::move(next));
        }
        if (result)
            m_done(std::move(*result));
    }

    Done m_done;
    QFutureWatcher<Result> m_watcher;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::optional<Work> m_pending;
    quint64 m_generation = 0;
    quint64 m_runningGeneration = 0;
    bool m_running = false;
};

} // namespace zermelo::model
