// Winds from data files in the model: a scenario file refers to its wind file by a path relative
// to itself, the bundled sea breeze loads from the library, a changed file is read again and a
// missing one is refused naming the key and the file.
#include "scenario_file.h"
#include "scenario_state.h"
#include "wind_files.h"

#include <zermelo/fields/wind_field.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QThread>

#include <catch2/catch.hpp>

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
