#include "async_job.h"

#include <QThread>

#include <algorithm>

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

} // namespace zermelo::model
