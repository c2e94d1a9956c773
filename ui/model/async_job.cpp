#include "async_job.h"

#include <QThread>

#include <algorithm>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace zermelo::model {

namespace {

Q_GLOBAL_STATIC(QThreadPool, s_backgroundPool)

} // namespace

QThreadPool* backgroundPool()
{
    QThreadPool* pool = s_backgroundPool();
    static const bool sized = [pool] {
        pool->setMaxThreadCount(std::max(2, QThread::idealThreadCount()));
        pool->setObjectName(QStringLiteral("zermelo-background"));
        return true;
    }();
    (void)sized;
    return pool;
}

void lowerThisThreadsPriority()
{
#ifdef __linux__
    // A thread's nice value is its own under Linux (setpriority on its thread id), and the threads
    // it starts inherit it. Qt's thread priorities other than idle do nothing under the default
    // scheduler, and idle would starve the overlays whenever anything else runs.
    thread_local const bool lowered = [] {
        const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
        return ::getpriority(PRIO_PROCESS, tid) < 10 && ::setpriority(PRIO_PROCESS, tid, 10) == 0;
    }();
    (void)lowered;
#endif
}

} // namespace zermelo::model
