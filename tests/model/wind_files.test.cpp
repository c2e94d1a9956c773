// Winds from data files in the model: a scenario file refers to its wind file by a path relative
// to itself, the bundled sea breeze loads from the library, a changed file is read again and a
// missing one is refused naming the key and the file.
#include "scenario_document.h"
#include "scenario_file.h"
#include "scenario_state.h"
#include "test_support.h"
#include "wind_files.h"

#include <zermelo/fields/wind_field.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QThread>

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;
using Catch::Matchers::WithinAbs;

namespace {

/// A CSV grid of the uniform wind (u0, v0) km/h on 5 × 4 nodes over [−2, 2] × [−1.5, 1.5] km.
QByteArray uniformCsv(double u0, double v0)
{
    QByteArray out("x,y,u,v\n");
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i)
            out += QByteArray::number(-2.0 + i) + ',' + QByteArray::number(-1.5 + j) + ',' + QByteArray::number(u0) + ','
                + QByteArray::number(v0) + '\n';
    return out;
}

void write(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    REQUIRE(f.write(bytes) == bytes.size());
}

ScenarioState windFileState(const QString& path)
{
    ScenarioState s = ScenarioState::defaults();
    s.fieldName = kWindFileFieldName;
    s.parameters.clear();
    s.windFile = path;
    s.start = Vec2(-1.0, 0.5);
    s.target = Vec2(1.0, -0.5);
    return s;
}

} // namespace

TEST_CASE("Wind files: a scenario keeps its wind file relative to itself, and reads it back", "[model][windfile]")
{
    clearWindFieldCache();
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    REQUIRE(QDir(dir.path()).mkpath("winds"));
    REQUIRE(QDir(dir.path()).mkpath("lessons"));
    const QString wind = dir.filePath("winds/uniform.csv");
    write(wind, uniformCsv(3.0, -1.0));
    const ScenarioState s = windFileState(wind);
    REQUIRE_FALSE(validateState(s));
    const QString scenario = dir.filePath("lessons/lesson.json");
    QString error;
    REQUIRE(writeScenarioFile(s, scenario, &error));
    QFile saved(scenario);
    REQUIRE(saved.open(QIODevice::ReadOnly));
    const QJsonObject json = QJsonDocument::fromJson(saved.readAll()).object();
    CHECK(json["field"].toString() == "wind-file");
    CHECK(json["wind_file"].toString() == "../winds/uniform.csv");
    const ScenarioFileResult back = readScenarioFile(scenario);
    INFO(back.error.toStdString());
    REQUIRE(back);
    CHECK(back.state->windFile == QFileInfo(wind).absoluteFilePath());
    CHECK(*back.state == s);
    const WindFieldPtr field = buildField(*back.state);
    CHECK_THAT(field->velocity(Vec2(0.3, 0.2), 0.0).x(), WithinAbs(3.0, 1e-12));
    CHECK_THAT(field->velocity(Vec2(0.3, 0.2), 0.0).y(), WithinAbs(-1.0, 1e-12));

    // Copied together elsewhere, the two files still find each other.
    const QString other = dir.filePath("elsewhere");
    REQUIRE(QDir(dir.path()).mkpath("elsewhere/lessons"));
    REQUIRE(QDir(dir.path()).mkpath("elsewhere/winds"));
    REQUIRE(QFile::copy(wind, other + "/winds/uniform.csv"));
    REQUIRE(QFile::copy(scenario, other + "/lessons/lesson.json"));
    const ScenarioFileResult moved = readScenarioFile(other + "/lessons/lesson.json");
    REQUIRE(moved);
    CHECK(moved.state->windFile == QFileInfo(other + "/winds/uniform.csv").absoluteFilePath());
}

TEST_CASE("Wind files: a missing or broken wind file is refused naming the key and the file; a changed one is read again",
          "[model][windfile]")
{
    clearWindFieldCache();
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString wind = dir.filePath("w.csv");
    ScenarioState s = windFileState(wind);
    auto problem = validateState(s);
    REQUIRE(problem);
    CHECK(problem->key == "wind_file");
    CHECK(problem->reason.contains(wind));

    write(wind, "x,y,u,v\n0,0,1\n");
    problem = validateState(s);
    REQUIRE(problem);
    CHECK(problem->key == "wind_file");
    CHECK(problem->reason.contains("line 2"));

    write(wind, uniformCsv(1.0, 2.0));
    REQUIRE_FALSE(validateState(s));
    bool changed = true;
    CHECK_THAT(loadWindField(wind, &changed)->velocity(Vec2::Zero(), 0.0).x(), WithinAbs(1.0, 1e-12));
    CHECK_FALSE(changed);
    // Rewritten with other winds (and, to be sure the time stamp moves, another size).
    QThread::msleep(20);
    write(wind, uniformCsv(4.5, 2.0) + "# rewritten\n");
    CHECK_THAT(loadWindField(wind, &changed)->velocity(Vec2::Zero(), 0.0).x(), WithinAbs(4.5, 1e-12));
    CHECK(changed);

    // The scenario file's "wind_file" must be a path.
    QJsonObject json = s.toJson();
    json.remove("wind_file");
    QString error;
    CHECK_FALSE(ScenarioState::fromJson(json, &error));
    CHECK(error.contains("wind_file"));
}

TEST_CASE("Wind files: the bundled sea breeze loads from the library with its projection and its day", "[model][windfile]")
{
    const std::shared_ptr<const GriddedWindField> f = loadWindField(QStringLiteral(":/winds/sea-breeze.csv"));
    CHECK(f->layers() == 9);
    CHECK_THAT(f->lastTime(), WithinAbs(24.0, 1e-12));
    CHECK(f->projection().find("54.2") != std::string::npos);
    // Onshore (towards +x, the land) at the coast in the afternoon, offshore before dawn.
    CHECK(f->velocity(Vec2::Zero(), 15.0).x() > 15.0);
    CHECK(f->velocity(Vec2::Zero(), 3.0).x() < 0.0);
}

namespace {

/// A CSV grid of the uniform wind (u0, v0) km/h on 5 × 4 nodes over [10, 14] × [−1.5, 1.5] km, away
/// from the default scenario's A and B.
QByteArray shiftedUniformCsv(double u0, double v0)
{
    QByteArray out("x,y,u,v\n");
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i)
            out += QByteArray::number(10.0 + i) + ',' + QByteArray::number(-1.5 + j) + ',' + QByteArray::number(u0) + ','
                + QByteArray::number(v0) + '\n';
    return out;
}

} // namespace

TEST_CASE("Wind files: opening one in the document is one undo step that frames the data and moves A and B inside",
          "[model][windfile][document]")
{
    test::IsolatedSettings settings;
    clearWindFieldCache();
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString wind = dir.filePath("uniform.csv");
    write(wind, shiftedUniformCsv(3.0, -1.0));
    ScenarioDocument doc;
    REQUIRE(doc.waitForIdle());
    const ScenarioState before = doc.state();
    const int steps = doc.undoStack()->count();

    const WindFileOpened opened = doc.openWindFile(wind);
    INFO(opened.error.toStdString());
    REQUIRE(opened.ok);
    CHECK(opened.movedPoints);
    CHECK_FALSE(opened.movedDepart); // a steady wind has no time span
    CHECK(doc.undoStack()->count() == steps + 1);
    CHECK(doc.state().isWindFile());
    CHECK(doc.state().windFile == QFileInfo(wind).absoluteFilePath());
    // A and B a quarter and three quarters across the middle line of [10, 14] × [−1.5, 1.5].
    CHECK_THAT(doc.state().start.x(), WithinAbs(11.0, 1e-12));
    CHECK_THAT(doc.state().target.x(), WithinAbs(13.0, 1e-12));
    CHECK_THAT(doc.state().start.y(), WithinAbs(0.0, 1e-12));
    CHECK_THAT(doc.state().target.y(), WithinAbs(0.0, 1e-12));
    // The view frames the data: it holds the extent, and not much more.
    const Box v = doc.state().view;
    CHECK((v.xMin <= 10.0 && v.xMax >= 14.0 && v.yMin <= -1.5 && v.yMax >= 1.5));
    CHECK(v.width() < 1.3 * 4.0);
    REQUIRE(doc.field());
    CHECK_THAT(doc.field()->velocity(Vec2(12.3, 0.4), 0.0).x(), WithinAbs(3.0, 1e-12));
    CHECK_FALSE(isFinite(doc.field()->velocity(Vec2(0.0, 0.0), 0.0))); // no wind outside the data

    // In a uniform wind w the time T solves |d − w·T| = V·T: with d = (2, 0), w = (3, −1),
    // V = 10, 90 T² + 12 T − 4 = 0.
    REQUIRE(doc.waitForIdle(60000));
    REQUIRE(doc.solution());
    const double closedForm = (-12.0 + std::sqrt(144.0 + 16.0 * 90.0)) / 180.0;
    CHECK_THAT(doc.solution().travelTime, WithinAbs(closedForm, 1e-6 * closedForm + 1e-9));
    CHECK_FALSE(std::isfinite(doc.solution().check.leavesDataAt.x()));

    doc.undoStack()->undo();
    CHECK(doc.state() == before);
    CHECK(doc.state().fieldName == "linear-shear");
    REQUIRE(doc.field());
    CHECK(isFinite(doc.field()->velocity(Vec2(0.0, 0.0), 0.0)));
    doc.undoStack()->redo();
    CHECK(doc.state().isWindFile());

    SECTION("a preset chosen leaves the file's wind, undoably")
    {
        doc.setFieldName("uniform");
        CHECK(doc.state().fieldName == "uniform");
        doc.undoStack()->undo();
        CHECK(doc.state().isWindFile());
        CHECK_THAT(doc.field()->velocity(Vec2(12.3, 0.4), 0.0).x(), WithinAbs(3.0, 1e-12));
    }
    SECTION("a file that changed on disk is read again when the field is next rebuilt, and the document says so")
    {
        int reread = 0;
        QObject::connect(&doc, &ScenarioDocument::windFileWasReread, [&reread] { ++reread; });
        QThread::msleep(20);
        write(wind, shiftedUniformCsv(5.0, -1.0) + "# rewritten\n");
        doc.setAirspeed(12.0);
        CHECK(reread == 1);
        CHECK(doc.windFileReread());
        CHECK_THAT(doc.field()->velocity(Vec2(12.3, 0.4), 0.0).x(), WithinAbs(5.0, 1e-12));
        doc.setAirspeed(13.0);
        CHECK(reread == 1);
        CHECK_FALSE(doc.windFileReread());
    }
}

TEST_CASE("Wind files: a file that cannot be read changes nothing in the document and says why", "[model][windfile][document]")
{
    test::IsolatedSettings settings;
    clearWindFieldCache();
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    ScenarioDocument doc;
    const ScenarioState before = doc.state();
    const int steps = doc.undoStack()->count();
    const QString broken = dir.filePath("broken.csv");
    write(broken, "x,y,u,v\n0,0,1\n");
    WindFileOpened opened = doc.openWindFile(broken);
    CHECK_FALSE(opened.ok);
    CHECK(opened.error.contains(QStringLiteral("broken.csv")));
    CHECK(opened.error.contains(QStringLiteral("line 2")));
    CHECK(doc.state() == before);
    CHECK(doc.undoStack()->count() == steps);

    opened = doc.openWindFile(dir.filePath("missing.nc"));
    CHECK_FALSE(opened.ok);
    CHECK(opened.error.contains(QStringLiteral("missing.nc")));
    CHECK(doc.state() == before);
    CHECK(doc.undoStack()->count() == steps);
}

TEST_CASE("Wind files: the sea breeze of the library solves within its data in the afternoon", "[model][windfile][library]")
{
    test::IsolatedSettings settings;
    const ScenarioFileResult r = readScenarioFile(QStringLiteral(":/scenarios/sea-breeze.json"));
    INFO(r.error.toStdString());
    REQUIRE(r);
    CHECK(r.state->windFile == QStringLiteral(":/winds/sea-breeze.csv"));
    const std::shared_ptr<const GriddedWindField> wind = loadWindField(r.state->windFile);
    const Box extent = wind->extent();
    CHECK(extent.contains(r.state->start));
    CHECK(extent.contains(r.state->target));
    // A on the land, B at sea, the departure in the afternoon, while the breeze blows onshore.
    CHECK(r.state->start.x() > 0.0);
    CHECK(r.state->target.x() < 0.0);
    CHECK(r.state->depart >= 12.0);
    CHECK(r.state->depart <= 18.0);
    CHECK(wind->velocity(Vec2(0.0, 0.0), r.state->depart).x() > 15.0);
    ScenarioDocument doc;
    doc.loadState(*r.state, QStringLiteral("sea breeze"));
    REQUIRE(doc.waitForIdle(120000));
    INFO(doc.solution().message);
    REQUIRE(doc.solution().status == SolveStatus::Converged);
    const Extremal* best = doc.solution().best();
    REQUIRE(best);
    for (const PathSample& p : best->path)
        CHECK(extent.contains(p.position()));
    // Against the breeze: much slower than the straight flight through calm air (the description says
    // almost twice as long).
    const double calm = (r.state->target - r.state->start).norm() / r.state->airspeed;
    CHECK(doc.solution().travelTime > 1.6 * calm);
    CHECK(doc.solution().travelTime < 2.0 * calm);
}
