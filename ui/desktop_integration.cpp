#include "desktop_integration.h"

#include <QApplication>
#include <QGuiApplication>

namespace zermelo::ui {

QString applicationId() { return QStringLiteral(ZERMELO_APP_ID); }

QIcon applicationIcon() { return QIcon(QStringLiteral(":/icons/zermelo-navigator.svg")); }

void applyDesktopIdentity()
{
    QGuiApplication::setDesktopFileName(applicationId());
    QApplication::setWindowIcon(applicationIcon());
}

} // namespace zermelo::ui
