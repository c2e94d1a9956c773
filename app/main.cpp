// zermelo-navigator: the command line or the headless exports when asked for them, the window otherwise. Wiring only.
#include "cli.h"
#include "language.h"
#include "main_window.h"
#include "settings.h"
#include "zermelo/allocator.hpp"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>

#include <cstdio>
#include <cstdlib>

namespace {

/// No X11 or Wayland display and no platform chosen: the window cannot be shown.
bool noDisplay()
{
#if defined(Q_OS_LINUX)
    return qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")
        && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
#else
    return false;
#endif
}

void setIdentity()
{
    QCoreApplication::setOrganizationName(QStringLiteral("ZermeloNavigator"));
    QCoreApplication::setApplicationName(QStringLiteral("zermelo-navigator"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ZERMELO_VERSION));
}

} // namespace

int main(int argc, char* argv[])
{
    zermelo::retainFreedMemory(); // the views rebuild megabytes of extremals on every drag
    switch (zermelo::cli::modeFor(argc, argv)) {
    case zermelo::cli::Mode::Console: {
        QCoreApplication app(argc, argv);
        setIdentity();
        return zermelo::cli::run(QCoreApplication::arguments(), stdout, stderr);
    }
    case zermelo::cli::Mode::Render: {
        // The exports draw with the window's code but never show it: no display is needed.
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        QApplication app(argc, argv);
        setIdentity();
        return zermelo::cli::run(QCoreApplication::arguments(), stdout, stderr);
    }
    case zermelo::cli::Mode::Window: break;
    }

    const bool headless = noDisplay();
    if (headless)
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    setIdentity();
    zermelo::model::applyLanguage(zermelo::model::Settings().language()); // the window only: the command line stays English

    zermelo::ui::MainWindow window;
    if (headless) {
        // Render the default view with the window's own drawing code and say where it went.
        const QSize size(1600, 1000);
        window.setRenderSize(size);
        window.resetToDefaultScenario();
        if (!window.waitUntilIdle(60000))
            std::fputs("zermelo-navigator: the background computations did not finish within 60 s; the view may "
                       "lack some overlays\n",
                       stderr);
        const QString path = QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("default-view.png"));
        std::fputs("zermelo-navigator: no display found (DISPLAY and WAYLAND_DISPLAY are unset), so the window "
                   "cannot open; rendering the default view to a PNG instead.\n",
                   stdout);
        QString error;
        if (!window.exportView(path, size, &error)) {
            std::fprintf(stderr, "zermelo-navigator: could not write %s: %s\n", qPrintable(path), qPrintable(error));
            return 1;
        }
        std::fprintf(stdout, "View written to %s\n\n%s\n", qPrintable(QDir::toNativeSeparators(path)),
                     qPrintable(window.solutionSummary()));
        return 0;
    }
    window.show();
    return app.exec();
}
