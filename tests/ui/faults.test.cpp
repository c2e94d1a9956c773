// Faults from outside: exports into a missing or read-only place, a corrupt or unreadable settings
// file, a read-only home, the scenario file deleted or changed while open. Each is a message in
// place; the open scenario and the settings stay as they were; nothing is left half written.
#include "test_support.h"

#include "scenario_file.h"
#include "settings.h"

#include <QDir>
#include <QFile>
#include <QThread>

#include <catch2/catch.hpp>

using namespace zermelo;
using namespace zermelo::ui;
using Catch::Matchers::Contains;

namespace {

QByteArray readFile(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    REQUIRE(f.write(bytes) == bytes.size());
}

/// Nothing but the named files in the folder (no temporary file left behind).
QStringList entries(const QString& dir) { return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot); }

} // namespace

TEST_CASE("Faults: an export into a missing folder or onto a folder says why and writes nothing", "[ui][faults]")
{
    test::WindowFixture w;
    REQUIRE(w.window.waitUntilIdle(60000));
    const model::ScenarioState before = w.doc().state();
    for (const char* ext : {"png", "svg", "pdf"}) {
        INFO(ext);
        QString error;
        const QString missing = w.settings.path(QStringLiteral("no/such/folder/view.%1").arg(QLatin1String(ext)));
        CHECK_FALSE(w.window.exportView(missing, QSize(200, 150), &error));
        CHECK_THAT(error.toStdString(), Contains("does not exist") && Contains("no/such/folder"));
        // A folder where the file should be: the atomic writer cannot replace it.
        const QString folder = w.settings.path(QStringLiteral("taken.%1").arg(QLatin1String(ext)));
        REQUIRE(QDir().mkpath(folder));
        error.clear();
        CHECK_FALSE(w.window.exportView(folder, QSize(200, 150), &error));
        CHECK_THAT(error.toStdString(), Contains("Could not write") && Contains("taken"));
        CHECK(QFileInfo(folder).isDir());
    }
    CHECK(w.doc().state() == before);
}

TEST_CASE("Faults: an export replaces the old file whole, and a failed one leaves it as it was", "[ui][faults]")
{
    test::WindowFixture w;
    REQUIRE(w.window.waitUntilIdle(60000));
    for (const char* ext : {"png", "svg", "pdf"}) {
        INFO(ext);
        const QString dir = w.settings.path(QLatin1String(ext));
        REQUIRE(QDir().mkpath(dir));
        const QString path = dir + QStringLiteral("/view.") + QLatin1String(ext);
        writeFile(path, "old contents");
        QString error;
        REQUIRE(w.window.exportView(path, QSize(200, 150), &error));
        const QByteArray written = readFile(path);
        CHECK(written.size() > 100);
        CHECK(written != "old contents");
        CHECK(entries(dir) == QStringList{QStringLiteral("view.") + QLatin1String(ext)});
        // Out of range: refused before anything is written; the file is untouched.
        CHECK_FALSE(w.window.exportView(path, QSize(8, 8), &error));
        CHECK(readFile(path) == written);
    }
}

TEST_CASE("Faults: a corrupt or unreadable settings file is reported and left as it is", "[ui][faults][settings]")
{
    test::IsolatedSettings isolated;
    const QString ini = isolated.path(QStringLiteral("corrupt.ini"));
    SECTION("corrupt")
    {
        // Not INI: a section that never closes, binary bytes.
        const QByteArray garbage("[window\n\x01\x02\xff\xfe=\n[[[", 14);
        writeFile(ini, garbage);
        model::Settings::useStorageFile(ini);
        {
            model::Settings s;
            CHECK_THAT(s.problem().toStdString(), Contains("corrupt") && Contains("corrupt.ini"));
            s.setPresentationMode(true);
            CHECK_FALSE(s.sync());
        }
        MainWindow window;
        window.show();
        CHECK_THAT(window.messageText().toStdString(), Contains("corrupt"));
        window.close(); // saves the session: not into the corrupt file
        CHECK(readFile(ini) == garbage);
    }
    SECTION("unreadable: a folder where the file should be")
    {
        REQUIRE(QDir().mkpath(ini));
        model::Settings::useStorageFile(ini);
        model::Settings s;
        CHECK_THAT(s.problem().toStdString(), Contains("cannot be read"));
        CHECK_FALSE(s.presentationMode());
        s.setPresentationMode(true);
        CHECK_FALSE(s.sync());
        CHECK(QFileInfo(ini).isDir());
    }
}

TEST_CASE("Faults: a read-only home: the window starts, says the settings cannot be saved, and works", "[ui][faults][settings]")
{
    test::IsolatedSettings isolated;
    // A home below a file cannot hold a settings folder, even for root (which ignores permissions).
    const QString blocker = isolated.path(QStringLiteral("home"));
    writeFile(blocker, "a file, not a folder");
    model::Settings::useStorageFile(blocker + QStringLiteral("/.config/zermelo/settings.ini"));
    MainWindow window;
    window.show();
    CHECK_THAT(window.messageText().toStdString(), Contains("cannot be saved"));
    window.resetToDefaultScenario();
    REQUIRE(window.waitUntilIdle(60000));
    CHECK(window.document()->solution());
    model::Settings s;
    s.setPresentationMode(true);
    CHECK_FALSE(s.sync());
    window.close();
    CHECK(readFile(blocker) == "a file, not a folder");
}

TEST_CASE("Faults: the scenario file deleted or changed on disk while open", "[ui][faults][files]")
{
    test::WindowFixture w;
    const QString path = w.settings.path(QStringLiteral("open.zermelo.json"));
    REQUIRE(w.window.saveScenarioFile(path));
    REQUIRE(w.window.openScenarioFile(path));
    w.doc().setAirspeed(12.0);
    const model::ScenarioState edited = w.doc().state();
    SECTION("deleted: Save writes it anew and says so")
    {
        REQUIRE(QFile::remove(path));
        REQUIRE(w.window.saveScenarioFile(path));
        const model::ScenarioFileResult back = model::readScenarioFile(path);
        REQUIRE(back);
        CHECK(back.state->airspeed == 12.0);
        CHECK(w.doc().state() == edited);
    }
    SECTION("changed by someone else: not overwritten; the message says so; the scenario stays")
    {
        QThread::msleep(20); // a modification time that differs from the save's
        QByteArray other = readFile(path);
        other.replace("\"airspeed\": 10", "\"airspeed\": 11");
        writeFile(path, other + "\n");
        CHECK_FALSE(w.window.saveScenarioFile(path));
        CHECK_THAT(w.window.messageText().toStdString(), Contains("changed on disk") && Contains("open.zermelo.json"));
        CHECK(readFile(path) == other + "\n");
        CHECK(w.doc().state() == edited);
    }
}
