// Scenario files in the window: save and load, refusals that leave the open scenario alone, recent
// files, drag-and-drop, and the bundled library.
#include "experiments.h"
#include "language.h"
#include "main_window.h"
#include "scenario_file.h"
#include "test_support.h"

#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStatusBar>
#include <QMenu>
#include <QMimeData>
#include <QUndoStack>
#include <QUrl>

#include <catch2/catch.hpp>

namespace Catch {
template <>
struct StringMaker<QString> {
    static std::string convert(const QString& s) { return '"' + s.toStdString() + '"'; }
};
} // namespace Catch

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;

namespace {

void writeText(const QString& path, const QByteArray& text)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
}

/// A scenario unlike the default one in every key.
ScenarioState sample()
{
    ScenarioState s;
    s.fieldName = "vortex";
    s.parameters = {{"k", 12.0}, {"r0", 0.8}, {"cx", 0.1}, {"cy", -0.2}};
    s.airspeed = 7.5;
    s.start = Vec2(1.25, -0.5);
    s.target = Vec2(0.25, 0.125);
    s.extraStarts = {{0.5, 0.5}, {-1.0, 2.0}};
    s.overlays.timeToGo = true;
    s.overlays.quiver = false;
    s.overlays.baselines = false;
    s.wavefrontTimes = {0.1, 0.2};
    s.view = Box{-3, 3, -2, 2};
    s.title = QStringLiteral("A vortex");
    s.description = QStringLiteral("One line about it");
    return s;
}

/// Everything but the view, which the plane view refits to its own aspect after a load.
bool sameButView(ScenarioState a, ScenarioState b)
{
    a.view = b.view;
    return a == b;
}

/// The physics of a state: its JSON without the texts, which follow the language.
QJsonObject physics(const ScenarioState& s)
{
    QJsonObject j = s.toJson();
    j.remove(QStringLiteral("title"));
    j.remove(QStringLiteral("description"));
    return j;
}

struct Window : ui::test::WindowFixture {
    Window() : WindowFixture(QSize(1100, 700)) { window.document()->undoStack()->clear(); }
};

} // namespace

TEST_CASE("Scenario files: a saved scenario loads back whole, as one undo step", "[ui][files]")
{
    Window w;
    const QString path = w.settings.path(QStringLiteral("vortex.json"));

    SECTION("file level: every key survives")
    {
        QString error;
        REQUIRE(writeScenarioFile(sample(), path, &error));
        const ScenarioFileResult r = readScenarioFile(path);
        INFO(r.error.toStdString());
        REQUIRE(r);
        CHECK(*r.state == sample());
    }
    SECTION("window: open, title, modified marker, undo, save")
    {
        REQUIRE(writeScenarioFile(sample(), path, nullptr));
        const ScenarioState before = w.doc().state();
        REQUIRE(w.window.openScenarioFile(path));
        CHECK(w.window.messageText().isEmpty());
        CHECK(sameButView(w.doc().state(), sample()));
        CHECK(w.window.currentFile() == path);
        CHECK(w.window.windowTitle().contains(QStringLiteral("vortex.json")));
        CHECK_FALSE(w.window.isWindowModified());
        CHECK(w.doc().undoStack()->count() == 1);

        w.doc().setStart(Vec2(1.5, -0.75));
        CHECK(w.window.isWindowModified());

        // Saving writes what is shown and clears the marker; the file reads back as saved.
        const QString copy = w.settings.path(QStringLiteral("copy.json"));
        REQUIRE(w.window.saveScenarioFile(copy));
        CHECK_FALSE(w.window.isWindowModified());
        CHECK(w.window.currentFile() == copy);
        const ScenarioFileResult saved = readScenarioFile(copy);
        REQUIRE(saved);
        CHECK(sameButView(*saved.state, w.doc().state()));
        CHECK(saved.state->start.x() == 1.5);

        // Two undos: the move, then the whole load.
        w.doc().undoStack()->undo();
        w.doc().undoStack()->undo();
        CHECK(sameButView(w.doc().state(), before));
    }
}

TEST_CASE("Scenario files: a bad file is refused naming the file and the key; nothing changes", "[ui][files]")
{
    Window w;
    // Something open that is not the default, with a file of its own and one undo step.
    const QString good = w.settings.path(QStringLiteral("good.json"));
    REQUIRE(writeScenarioFile(sample(), good, nullptr));
    REQUIRE(w.window.openScenarioFile(good));
    const ScenarioState open = w.doc().state();
    const int steps = w.doc().undoStack()->count();
    const QString title = w.window.windowTitle();

    QJsonObject base = sample().toJson();
    const auto with = [&](const char* key, const QJsonValue& value) {
        QJsonObject j = base;
        j[QLatin1String(key)] = value;
        return QJsonDocument(j).toJson();
    };
    const auto without = [&](const char* key) {
        QJsonObject j = base;
        j.remove(QLatin1String(key));
        return QJsonDocument(j).toJson();
    };
    QJsonObject badParams = base["parameters"].toObject();
    badParams["r0"] = -1.0;
    QJsonObject unknownParam = base["parameters"].toObject();
    unknownParam["bogus"] = 2.0;
    QJsonObject textParam = base["parameters"].toObject();
    textParam["k"] = "strong";
    QJsonObject badOverlay = base["overlays"].toObject();
    badOverlay["quiver"] = "yes";

    struct Case {
        const char* what;
        QByteArray content;
        QString says; ///< the key (or the JSON error) the message must name
    };
    const std::vector<Case> cases = {
        {"malformed JSON", "{\"version\": 1, \"field\": \"calm\",\n  \"airspeed\": }", QStringLiteral("offset")},
        {"NaN is not JSON", "{\"version\": 1, \"field\": \"calm\", \"airspeed\": NaN}", QStringLiteral("line 1")},
        {"empty file", "", QStringLiteral("offset 0")},
        {"not an object", "[1, 2, 3]", QStringLiteral("JSON object")},
        {"wrong version", with("version", 2), QStringLiteral("\"version\"")},
        {"missing version", without("version"), QStringLiteral("\"version\"")},
        {"unknown field", with("field", "hurricane"), QStringLiteral("\"field\": unknown field \"hurricane\"")},
        {"field not a string", with("field", 3), QStringLiteral("\"field\"")},
        {"parameter out of range", with("parameters", badParams), QStringLiteral("\"parameters.r0\"")},
        {"unknown parameter", with("parameters", unknownParam), QStringLiteral("\"parameters.bogus\"")},
        {"parameter not a number", with("parameters", textParam), QStringLiteral("\"parameters.k\"")},
        {"missing airspeed", without("airspeed"), QStringLiteral("\"airspeed\": expected")},
        {"airspeed a string", with("airspeed", "fast"), QStringLiteral("\"airspeed\"")},
        {"airspeed zero", with("airspeed", 0.0), QStringLiteral("\"airspeed\": the airspeed V must be positive")},
        {"airspeed negative", with("airspeed", -4.0), QStringLiteral("\"airspeed\"")},
        {"airspeed null", with("airspeed", QJsonValue::Null), QStringLiteral("\"airspeed\"")},
        {"missing start", without("start"), QStringLiteral("\"start\"")},
        {"start not a point", with("start", QJsonArray{1.0}), QStringLiteral("\"start\"")},
        {"start at B", with("start", QJsonArray{0.25, 0.125}), QStringLiteral("\"start\": the start A is at the target B")},
        {"target absurd", with("target", QJsonArray{1e9, 0.0}), QStringLiteral("\"target\"")},
        {"extra start broken", with("extraStarts", QJsonArray{QJsonArray{0.0, 1.0}, "x"}), QStringLiteral("\"extraStarts[1]\"")},
        {"overlay not a bool", with("overlays", badOverlay), QStringLiteral("\"overlays.quiver\"")},
        {"view inverted", with("view", QJsonArray{1.0, -1.0, -1.0, 1.0}), QStringLiteral("\"view\"")},
        {"wavefront time negative", with("wavefrontTimes", QJsonArray{0.1, -0.2}), QStringLiteral("\"wavefrontTimes[1]\"")},
        {"title not a string", with("title", 5), QStringLiteral("\"title\"")},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        const QString path = w.settings.path(QStringLiteral("bad.json"));
        writeText(path, c.content);
        CHECK_FALSE(w.window.openScenarioFile(path));
        const QString message = w.window.messageText();
        INFO(message.toStdString());
        CHECK(message.contains(QDir::toNativeSeparators(path)));
        CHECK(message.contains(c.says));
        // The open scenario stays exactly as it was.
        CHECK(w.doc().state() == open);
        CHECK(w.doc().undoStack()->count() == steps);
        CHECK(w.window.currentFile() == good);
        CHECK(w.window.windowTitle() == title);
    }
    SECTION("a missing file says so")
    {
        CHECK_FALSE(w.window.openScenarioFile(w.settings.path(QStringLiteral("nowhere.json"))));
        CHECK(w.window.messageText().contains(QStringLiteral("nowhere.json")));
        CHECK(w.doc().state() == open);
    }
    SECTION("a good file afterwards clears the message")
    {
        CHECK_FALSE(w.window.openScenarioFile(w.settings.path(QStringLiteral("bad.json"))));
        REQUIRE(w.window.openScenarioFile(good));
        CHECK(w.window.messageText().isEmpty());
    }
}

TEST_CASE("Scenario files: recent files, most recent first, missing ones pruned", "[ui][files]")
{
    Window w;
    QStringList paths;
    for (int i = 0; i < 10; ++i) {
        paths << QFileInfo(w.settings.path(QStringLiteral("s%1.json").arg(i))).absoluteFilePath();
        ScenarioState s = sample();
        s.start = Vec2(1.0 + 0.1 * i, -0.5);
        REQUIRE(writeScenarioFile(s, paths.back(), nullptr));
    }
    REQUIRE(w.window.openScenarioFile(paths[0]));
    REQUIRE(w.window.openScenarioFile(paths[1]));
    CHECK(w.window.recentFiles() == QStringList{paths[1], paths[0]});
    REQUIRE(w.window.openScenarioFile(paths[0]));
    CHECK(w.window.recentFiles() == QStringList{paths[0], paths[1]});

    // The menu lists them and opens them.
    auto* menu = w.window.findChild<QMenu*>(QStringLiteral("recentMenu"));
    REQUIRE(menu);
    auto* second = w.window.findChild<QAction*>(QStringLiteral("recentFile_1"));
    REQUIRE(second);
    CHECK(second->toolTip() == QDir::toNativeSeparators(paths[1]));
    second->trigger();
    CHECK(w.window.currentFile() == paths[1]);
    CHECK(w.doc().state().start.x() == Approx(1.1));

    // A saved file counts too; the list keeps the newest eight.
    for (int i = 2; i < 10; ++i)
        REQUIRE(w.window.openScenarioFile(paths[i]));
    const QStringList recent = w.window.recentFiles();
    REQUIRE(recent.size() == Settings::kMaxRecentFiles);
    CHECK(recent.front() == paths[9]);
    CHECK_FALSE(recent.contains(paths[0]));

    // A file removed from the disk drops out of the list.
    REQUIRE(QFile::remove(paths[9]));
    CHECK(w.window.recentFiles().front() == paths[8]);
    CHECK(Settings().recentFiles().size() == Settings::kMaxRecentFiles - 1);
    CHECK(menu->actions().size() >= Settings::kMaxRecentFiles - 1);
}

TEST_CASE("Scenario files: a .json file dropped onto the window opens", "[ui][files][drop]")
{
    Window w;
    const QString path = w.settings.path(QStringLiteral("dropped.json"));
    REQUIRE(writeScenarioFile(sample(), path, nullptr));
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    const QPoint at(w.window.width() / 2, w.window.height() / 2);

    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&w.window, &enter);
    CHECK(enter.isAccepted());
    QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&w.window, &drop);
    CHECK(w.window.currentFile() == path);
    CHECK(sameButView(w.doc().state(), sample()));

    SECTION("other files are not taken")
    {
        const QString text = w.settings.path(QStringLiteral("notes.txt"));
        writeText(text, "hello");
        QMimeData other;
        other.setUrls({QUrl::fromLocalFile(text)});
        QDragEnterEvent refused(at, Qt::CopyAction, &other, Qt::LeftButton, Qt::NoModifier);
        refused.setAccepted(false);
        QCoreApplication::sendEvent(&w.window, &refused);
        CHECK_FALSE(refused.isAccepted());
    }
}

TEST_CASE("Scenario library: every bundled scenario loads and solves", "[ui][files][library]")
{
    Window w;
    const std::vector<LibraryEntry> library = libraryScenarios();
    const std::vector<Experiment> all = experiments();
    REQUIRE(library.size() == all.size());
    for (const LibraryEntry& entry : library) {
        INFO(entry.path.toStdString());
        CHECK(!entry.description.isEmpty());
        CHECK(!entry.description.contains(QLatin1Char('\n')));
        REQUIRE(w.window.openScenarioFile(entry.path));
        CHECK(w.window.messageText().isEmpty());
        CHECK(w.window.currentFile().isEmpty()); // bundled files are not overwritten by Save
        REQUIRE(w.doc().waitForIdle(60000));
        INFO(w.doc().solution().message);
        CHECK(w.doc().solution().status == SolveStatus::Converged);
        // The library menu offers it, with its description.
        auto* action = w.window.findChild<QAction*>(QStringLiteral("library_%1").arg(entry.name));
        REQUIRE(action);
        CHECK(!action->toolTip().isEmpty());
    }
    SECTION("the unreachable cone: extra starts downwind cannot reach B")
    {
        REQUIRE(w.window.openScenarioFile(QStringLiteral(":/scenarios/uniform-unreachable.json")));
        REQUIRE(w.doc().waitForIdle(60000));
        int unreachable = 0;
        for (const StartSolution& s : w.doc().extraSolutions())
            unreachable += s.solution.status == SolveStatus::Unreachable;
        CHECK(unreachable >= 2);
    }
    SECTION("bundled names resolve")
    {
        CHECK(resolveScenario(QStringLiteral("seed-h1-x-axis")) == QStringLiteral(":/scenarios/seed-h1-x-axis.json"));
        CHECK(resolveScenario(QStringLiteral("jet.json")) == QStringLiteral(":/scenarios/jet.json"));
        CHECK_FALSE(resolveScenario(QStringLiteral("no-such-scenario")));
        CHECK_FALSE(resolveScenario(QStringLiteral("../etc/passwd")));
    }
}

TEST_CASE("Scenario library: the bundled files are the experiments", "[ui][files][library]")
{
    // One source of truth: ui/experiments.cpp. After changing it, regenerate the files with
    //   ui_tests "[.write-library]"
    for (const Experiment& e : experiments()) {
        INFO(e.name.toStdString() << ": regenerate resources/scenarios with ui_tests \"[.write-library]\"");
        const ScenarioFileResult r = readScenarioFile(QStringLiteral(":/scenarios/%1.json").arg(e.name));
        INFO(r.error.toStdString());
        REQUIRE(r);
        CHECK(physics(*r.state) == physics(e.state));
        CHECK(!e.description.isEmpty());
    }
}

TEST_CASE("Scenario library: write resources/scenarios from the experiments", "[.write-library]")
{
    const QDir dir(QStringLiteral(ZERMELO_SOURCE_DIR "/resources/scenarios"));
    for (const Experiment& e : experiments()) {
        QString error;
        REQUIRE(writeScenarioFile(e.state, dir.filePath(e.name + QStringLiteral(".json")), &error));
    }
}

TEST_CASE("Scenario library: in Czech the menu and the status line describe a bundled file in Czech", "[ui][files][library][translation]")
{
    ui::test::IsolatedSettings settings;
    REQUIRE(applyLanguage(Language::Czech));
    {
        MainWindow w;
        w.show();
        const std::vector<Experiment> czech = experiments();
        for (const Experiment& e : czech) {
            const QString path = QStringLiteral(":/scenarios/%1.json").arg(e.name);
            INFO(path.toStdString());
            // The file's own words, read here from its JSON: English.
            QFile file(path);
            REQUIRE(file.open(QIODevice::ReadOnly));
            const QString english = QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("description")).toString();
            REQUIRE_FALSE(english.isEmpty());
            REQUIRE(e.description != english); // translated, so the check below can tell them apart
            auto* action = w.findChild<QAction*>(QStringLiteral("library_%1").arg(e.name));
            REQUIRE(action);
            CHECK(action->statusTip() == e.description);
            CHECK(action->toolTip() == e.description);
            action->trigger();
            const QString status = w.statusBar()->currentMessage();
            INFO(status.toStdString());
            CHECK(status.contains(e.description));
            CHECK_FALSE(status.contains(english));
        }
    }
    REQUIRE(applyLanguage(Language::English));
}
