#include "scenario_state.h"

#include <QJsonDocument>

#include <catch2/catch.hpp>

using namespace zermelo;
using namespace zermelo::model;

TEST_CASE("ScenarioState: JSON round trip and refusals", "[model][state]")
{
    ScenarioState s = ScenarioState::defaults();
    s.fieldName = "vortex";
    s.parameters = {{"k", 12.0}, {"r0", 0.8}, {"cx", 0.1}, {"cy", -0.2}};
    s.airspeed = 7.5;
    s.start = Vec2(1.25, -0.5);
    s.extraStarts = {{0.5, 0.5}, {-1.0, 2.0}};
    s.overlays.timeToGo = true;
    s.overlays.quiver = false;
    s.wavefrontTimes = {0.1, 0.2};
    s.view = Box{-3, 3, -2, 2};
    s.title = QStringLiteral("test");

    SECTION("round trip")
    {
        const QByteArray bytes = QJsonDocument(s.toJson()).toJson();
        QString error;
        const auto back = ScenarioState::fromJson(QJsonDocument::fromJson(bytes).object(), &error);
        REQUIRE(back);
        CHECK(error.isEmpty());
        CHECK(*back == s);
    }
    SECTION("unknown field names the key")
    {
        QJsonObject j = s.toJson();
        j["field"] = "hurricane";
        QString error;
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK(error.contains("field"));
    }
    SECTION("out-of-range parameter is refused")
    {
        QJsonObject j = s.toJson();
        QJsonObject p = j["parameters"].toObject();
        p["r0"] = -1.0;
        j["parameters"] = p;
        QString error;
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK(error.contains("r0"));
    }
    SECTION("wrong version and wrong types")
    {
        QJsonObject j = s.toJson();
        j["version"] = 99;
        CHECK_FALSE(ScenarioState::fromJson(j, nullptr));
        j = s.toJson();
        j["start"] = "here";
        QString error;
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK(error.contains("start"));
    }
    SECTION("the departure time: optional, saved when not 0, refused when not a finite number in range")
    {
        CHECK_FALSE(s.toJson().contains("depart")); // files without it read as before
        s.depart = -2.5;
        QJsonObject j = s.toJson();
        CHECK(j["depart"].toDouble() == -2.5);
        QString error;
        const auto back = ScenarioState::fromJson(j, &error);
        REQUIRE(back);
        CHECK(back->depart == -2.5);
        CHECK(coreScenario(*back, buildField(*back), back->start).depart == -2.5);
        j["depart"] = "noon";
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK(error.contains("depart"));
        j["depart"] = 2.0 * kMaxDepart;
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK(error.contains("depart"));
    }
}

TEST_CASE("ScenarioState: wavefront times parse", "[model][state]")
{
    const auto t = parseTimes(QStringLiteral(" 0.1, 0.25;0.5 1"));
    REQUIRE(t);
    CHECK(t->size() == 4);
    CHECK((*t)[1] == Approx(0.25));
    CHECK(parseTimes(QString())->empty());
    CHECK_FALSE(parseTimes(QStringLiteral("0.1, -2")));
    CHECK_FALSE(parseTimes(QStringLiteral("abc")));
    CHECK(*parseTimes(formatTimes(*t)) == *t);
}

TEST_CASE("ScenarioState: one validation for files and the command line", "[model][state]")
{
    ScenarioState s = ScenarioState::defaults();
    CHECK_FALSE(validateState(s));

    const auto keyOf = [](const ScenarioState& state, bool checkStarts = true) {
        const auto p = validateState(state, checkStarts);
        return p ? p->key : QString();
    };
    ScenarioState bad = s;
    bad.fieldName = "vortex";
    bad.parameters = {{"r0", -1.0}};
    CHECK(keyOf(bad) == QStringLiteral("parameters.r0"));
    CHECK(validateState(bad)->text().startsWith(QStringLiteral("key \"parameters.r0\": parameter 'r0' of field 'vortex'")));
    bad = s;
    bad.airspeed = 0.0;
    CHECK(keyOf(bad) == QStringLiteral("airspeed"));
    bad.airspeed = 2e6;
    CHECK(keyOf(bad) == QStringLiteral("airspeed"));
    bad = s;
    bad.extraStarts = {{0.5, 0.5}, {2e6, 0.0}};
    CHECK(keyOf(bad) == QStringLiteral("extraStarts[1]"));
    bad = s;
    bad.start = bad.target;
    CHECK(keyOf(bad) == QStringLiteral("start"));
    CHECK(validateState(bad)->reason.contains(QStringLiteral("the start A is at the target B")));
    CHECK(keyOf(bad, false).isEmpty()); // a batch brings its own starts
    bad = s;
    bad.fieldName = kExpressionFieldName;
    bad.uExpression = "1+foo";
    bad.vExpression = std::string("0");
    bad.parameters = {};
    const auto expr = validateState(bad);
    REQUIRE(expr);
    CHECK(expr->key == QStringLiteral("expressions.u"));
    REQUIRE(expr->expression);
    CHECK(expr->expression->diagnostic.code == DiagnosticCode::ExpressionUnknownName);
    CHECK(expr->reason.startsWith(QStringLiteral("position 3: unknown name 'foo'"))); // counted from 1
    bad.uExpression = std::string("x");
    bad.parameters = {{"sin", 2.0}};
    CHECK(keyOf(bad) == QStringLiteral("parameters"));
    // fromJson reports the same problem with the same words.
    bad = s;
    bad.start = bad.target;
    QString error;
    CHECK_FALSE(ScenarioState::fromJson(bad.toJson(), &error));
    CHECK(error == validateState(bad)->text());
}
