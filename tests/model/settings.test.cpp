// The settings facade: every key round-trips, bad stored values fall back to the defaults, the
// recent files keep their order and limit, and the last scenario comes back whole.
#include "settings.h"

#include "test_support.h"

#include <QSettings>

#include <catch2/catch.hpp>

using namespace zermelo;
using namespace zermelo::model;

TEST_CASE("Settings: defaults, round trips and fallbacks", "[model][settings]")
{
    model::test::IsolatedSettings isolated;
    {
        Settings s;
        CHECK_FALSE(s.lastScenario());
        CHECK_FALSE(s.presentationMode());
        CHECK(s.exportSize() == QSize(1600, 1000));
        CHECK(s.animationSeconds() == 8.0);
        CHECK(s.language() == Language::System);
        CHECK(s.recentFiles().isEmpty());
        CHECK(s.exportDirectory().isEmpty());
        CHECK(s.scenarioDirectory().isEmpty());
        CHECK(s.windowGeometry().isEmpty());

        s.setPresentationMode(true);
        s.setExportSize(QSize(800, 600));
        s.setAnimationSeconds(20.0);
        s.setLanguage(Language::Czech);
        s.setExportDirectory(QStringLiteral("/tmp/exports"));
        s.setScenarioDirectory(QStringLiteral("/tmp/scenarios"));
        s.setWindowGeometry(QByteArray("geometry"));
        s.setWindowState(QByteArray("state"));
        s.sync();
    }
    {
        Settings s; // a new facade reads what the last one wrote
        CHECK(s.presentationMode());
        CHECK(s.exportSize() == QSize(800, 600));
        CHECK(s.animationSeconds() == 20.0);
        CHECK(s.language() == Language::Czech);
        CHECK(s.exportDirectory() == QStringLiteral("/tmp/exports"));
        CHECK(s.scenarioDirectory() == QStringLiteral("/tmp/scenarios"));
        CHECK(s.windowGeometry() == QByteArray("geometry"));
        CHECK(s.windowState() == QByteArray("state"));

        // Values out of their range fall back to the defaults.
        s.setExportSize(QSize(3, 3));
        CHECK(s.exportSize() == QSize(1600, 1000));
        s.setAnimationSeconds(0.1);
        CHECK(s.animationSeconds() == 8.0);
        s.setAnimationSeconds(1000.0);
        CHECK(s.animationSeconds() == 8.0);
        s.clear();
        CHECK_FALSE(s.presentationMode());
        CHECK(s.language() == Language::System);
    }
    // A stored language code nobody knows is the system's choice.
    QSettings(isolated.path(QStringLiteral("settings.ini")), QSettings::IniFormat).setValue("ui/language", "klingon");
    CHECK(Settings().language() == Language::System);
}

TEST_CASE("Settings: recent files and the last scenario", "[model][settings]")
{
    model::test::IsolatedSettings isolated;
    Settings s;
    for (int i = 0; i < Settings::kMaxRecentFiles + 3; ++i)
        s.addRecentFile(QStringLiteral("/f%1.json").arg(i));
    QStringList recent = s.recentFiles();
    REQUIRE(recent.size() == Settings::kMaxRecentFiles);
    CHECK(recent.front() == QStringLiteral("/f%1.json").arg(Settings::kMaxRecentFiles + 2));
    s.addRecentFile(QStringLiteral("/f5.json")); // moves to the front, no duplicate
    recent = s.recentFiles();
    CHECK(recent.front() == QStringLiteral("/f5.json"));
    CHECK(recent.count(QStringLiteral("/f5.json")) == 1);
    s.setRecentFiles({QStringLiteral("/a.json"), QString(), QStringLiteral("/a.json"), QStringLiteral("/b.json")});
    CHECK(s.recentFiles() == QStringList{QStringLiteral("/a.json"), QStringLiteral("/b.json")});

    ScenarioState state = ScenarioState::defaults();
    state.fieldName = "vortex";
    state.parameters = {{"k", 12.0}, {"r0", 0.5}, {"cx", 0.0}, {"cy", 0.5}};
    state.start = Vec2(1.25, -0.5);
    state.overlays.timeToGo = true;
    state.title = QStringLiteral("a title");
    s.setLastScenario(state);
    const auto back = Settings().lastScenario();
    REQUIRE(back);
    CHECK(*back == state);
    // A stored scenario that no longer validates is ignored, not half restored.
    QSettings(isolated.path(QStringLiteral("settings.ini")), QSettings::IniFormat).setValue("session/scenario", "{\"version\": 9}");
    CHECK_FALSE(Settings().lastScenario());
}
