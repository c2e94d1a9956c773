// Shared set-up of the model and GUI tests: settings in a throw-away INI file, never the user's.
#pragma once

#include "settings.h"

#include <QStandardPaths>
#include <QTemporaryDir>

#include <catch2/catch.hpp>

namespace zermelo::model::test {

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

} // namespace zermelo::model::test
