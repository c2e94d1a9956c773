// The window's icon and desktop file name, which tie it to the installed .desktop entry.
#include "desktop_integration.h"

#include <QApplication>
#include <QGuiApplication>
#include <QImage>
#include <QPixmap>
#include <QWidget>

#include <catch2/catch.hpp>

using namespace zermelo::ui;

TEST_CASE("Desktop identity: the icon and the desktop file name of every window", "[ui][desktop]")
{
    // A reverse-DNS id: at least three dot-separated parts, no hyphen (AppStream's advice).
    const QString id = applicationId();
    CHECK(id.split(QLatin1Char('.')).size() >= 3);
    CHECK_FALSE(id.contains(QLatin1Char('-')));
    CHECK_FALSE(id.endsWith(QLatin1String(".desktop")));

    const QIcon icon = applicationIcon();
    REQUIRE_FALSE(icon.isNull());
    for (int size : {16, 48, 256}) {
        // Drawn from the SVG: opaque in the middle, transparent in the rounded corner.
        const QImage image = icon.pixmap(size, size).toImage();
        INFO(size);
        REQUIRE(image.size() == QSize(size, size));
        CHECK(qAlpha(image.pixel(size / 2, size / 2)) == 255);
        CHECK(qAlpha(image.pixel(0, 0)) == 0);
    }

    applyDesktopIdentity();
    CHECK(QGuiApplication::desktopFileName() == id);
    QWidget window;
    CHECK(window.windowIcon().cacheKey() == QApplication::windowIcon().cacheKey());
    CHECK_FALSE(window.windowIcon().isNull());
    QGuiApplication::setDesktopFileName(QString());
    QApplication::setWindowIcon(QIcon());
}
