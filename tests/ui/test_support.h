// Shared set-up of the GUI tests: settings in a throw-away INI file, never the user's, and a
// main window on the default scenario.
#pragma once

#include "control_panel.h"
#include "main_window.h"
#include "plane_view.h"
#include "settings.h"

#include <QSize>

#include <QStandardPaths>
#include <QTemporaryDir>

#include <catch2/catch.hpp>

namespace zermelo::ui::test {

/// Redirects Settings to a fresh INI file for the lifetime of the object.
class IsolatedSettings {
public:
    IsolatedSettings()
    {
        QStandardPaths::setTestModeEnabled(true);
        REQUIRE(m_dir.isValid());
        Settings::useStorageFile(m_dir.filePath(QStringLiteral("settings.ini")));
    }
    ~IsolatedSettings() { Settings::useStorageFile(QString()); }
    QString path(const QString& name) const { return m_dir.filePath(name); }

private:
    QTemporaryDir m_dir;
};

/// The main window, shown at `size` with settings of its own on the default scenario and laid
/// out, so that pixel positions are current.
struct WindowFixture {
    IsolatedSettings settings;
    MainWindow window;
    explicit WindowFixture(const QSize& size = QSize(1280, 800))
    {
        window.resize(size);
        window.show();
        window.resetToDefaultScenario();
        window.planeView()->replot();
    }
    ScenarioDocument& doc() { return *window.document(); }
    PlaneView& view() { return *window.planeView(); }
    ControlPanel& panel() { return *window.controlPanel(); }
};

} // namespace zermelo::ui::test
