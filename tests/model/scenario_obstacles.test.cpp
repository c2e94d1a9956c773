// No-fly zones in scenario files: the "obstacles" key written and read back, each fault named by
// its key with the core's reason, and A, B or an extra start inside a zone refused.
#include "scenario_state.h"

#include <QJsonDocument>

#include <catch2/catch.hpp>

using namespace zermelo;
using namespace zermelo::model;

namespace {

ScenarioState zonedState()
{
    ScenarioState s = ScenarioState::defaults(); // the shear, A = (−2, 0.8), B = (0, 0)
    s.extraStarts = {{1.5, 1.5}};
    s.obstacles.shapes = {CircleZone{{-1.0, 0.4}, 0.25}, PolygonZone{{{0.5, -1.0}, {1.25, -1.0}, {1.0, -0.375}, {0.75, -0.8}}}};
    return s;
}

/// The state's JSON with "obstacles" replaced by `zones` (parsed from text, as a teacher writes it).
QJsonObject withZones(const char* zones)
{
    QJsonObject j = zonedState().toJson();
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray("{\"z\": ") + zones + "}");
    REQUIRE(doc.isObject());
    j["obstacles"] = doc.object().value("z");
    return j;
}

QString refusal(const QJsonObject& j)
{
    QString error;
    const auto s = ScenarioState::fromJson(j, &error);
    CHECK_FALSE(s);
    return error;
}

} // namespace

TEST_CASE("Scenario files: no-fly zones round trip, written only when there are some", "[model][state][obstacles]")
{
    const ScenarioState s = zonedState();
    const QByteArray bytes = QJsonDocument(s.toJson()).toJson();
    QString error;
    const auto back = ScenarioState::fromJson(QJsonDocument::fromJson(bytes).object(), &error);
    INFO(error.toStdString());
    REQUIRE(back);
    CHECK(back->obstacles == s.obstacles);
    CHECK(*back == s);

    // The spelling of the file, as the README shows it.
    const QJsonArray zones = s.toJson().value("obstacles").toArray();
    REQUIRE(zones.size() == 2);
    const QJsonObject circle = zones[0].toObject().value("circle").toObject();
    CHECK(circle.value("center").toArray() == QJsonArray{-1.0, 0.4});
    CHECK(circle.value("radius").toDouble() == 0.25);
    CHECK(zones[1].toObject().value("polygon").toArray().size() == 4);
    CHECK(zones[1].toObject().value("polygon").toArray()[2].toArray() == QJsonArray{1.0, -0.375});

    // Without zones there is no key, and a file without it has none.
    ScenarioState plain = s;
    plain.obstacles = {};
    CHECK_FALSE(plain.toJson().contains("obstacles"));
    const auto read = ScenarioState::fromJson(plain.toJson(), &error);
    REQUIRE(read);
    CHECK(read->obstacles.empty());

    // A hand-written file with spaces and integers reads the same.
    QJsonObject j = withZones(R"([ {"circle": {"radius": 0.25, "center": [-1, 0.4]}} ])");
    const auto hand = ScenarioState::fromJson(j, &error);
    REQUIRE(hand);
    REQUIRE(hand->obstacles.size() == 1);
    CHECK(std::get<CircleZone>(hand->obstacles.shapes[0]) == CircleZone{{-1.0, 0.4}, 0.25});
}

TEST_CASE("Scenario files: a bad no-fly zone is refused with its key and the reason", "[model][state][obstacles]")
{
    // Structure: each fault names the key that holds it.
    CHECK(refusal(withZones(R"("a mountain")")).startsWith(R"(key "obstacles": expected a list)"));
    CHECK(refusal(withZones(R"([{"circle": {"center": [0, 3], "radius": 0.1}}, {"square": 1}])")).startsWith(R"(key "obstacles[1]": expected)"));
    CHECK(refusal(withZones(R"([{"circle": {"center": [0, 3], "radius": 0.1}, "polygon": []}])")).startsWith(R"(key "obstacles[0]": expected)"));
    CHECK(refusal(withZones(R"([{"circle": [0, 3, 0.1]}])")).startsWith(R"(key "obstacles[0].circle": expected)"));
    CHECK(refusal(withZones(R"([{"circle": {"center": [0], "radius": 0.1}}])")).startsWith(R"(key "obstacles[0].circle.center": expected [x, y])"));
    CHECK(refusal(withZones(R"([{"circle": {"center": [0, 3], "radius": "big"}}])"))
              == R"(key "obstacles[0].circle.radius": expected the radius r in km, got the string "big")");
    CHECK(refusal(withZones(R"([{"polygon": [[0, 2], [1, 2], [1, "3"]]}])")).startsWith(R"(key "obstacles[0].polygon[2]": expected [x, y])"));
    CHECK(refusal(withZones(R"([{"polygon": {"x": 1}}])")).startsWith(R"(key "obstacles[0].polygon": expected a list of at least 3 corners)"));

    // The shapes: validateObstacle's reason, the zone's number counted from 1.
    const QString radius = refusal(withZones(R"([{"circle": {"center": [0, 3], "radius": 0.1}}, {"circle": {"center": [0, 4], "radius": -0.5}}])"));
    CHECK(radius.startsWith(R"(key "obstacles[1].circle.radius": no-fly zone 2 (a circle) needs a radius of more than zero)"));
    const QString line = refusal(withZones(R"([{"polygon": [[0, 2], [1, 2], [2, 2]]}])"));
    CHECK(line == R"(key "obstacles[0]": no-fly zone 1 (a polygon) encloses no area (its corners lie on one line))");
    CHECK(refusal(withZones(R"([{"polygon": [[0, 2], [1, 2]]}])")).contains(R"(key "obstacles[0]": no-fly zone 1 (a polygon) needs at least 3 corners)"));
    CHECK(refusal(withZones(R"([{"polygon": [[0, 2], [1, 3], [1, 2], [0, 3]]}])")).contains("no-fly zone 1 (a polygon)"));
    CHECK(refusal(withZones(R"([{"circle": {"center": [0, 2e7], "radius": 1}}])")).contains(R"(key "obstacles[0]": no-fly zone 1 is too far out)"));

    QString many = QStringLiteral("[");
    for (int i = 0; i <= kMaxObstacles; ++i)
        many += QStringLiteral("%1{\"circle\": {\"center\": [%2, 3], \"radius\": 0.1}}").arg(i ? "," : "").arg(i);
    many += QLatin1Char(']');
    CHECK(refusal(withZones(many.toUtf8().constData())).startsWith(R"(key "obstacles": there are too many no-fly zones)"));
}

TEST_CASE("Scenario state: A, B or an extra start inside a zone is refused", "[model][state][obstacles]")
{
    ScenarioState s = zonedState();
    REQUIRE_FALSE(validateState(s));

    s.obstacles.shapes.push_back(CircleZone{s.start + Vec2(0.1, 0.0), 0.3});
    auto p = validateState(s);
    REQUIRE(p);
    CHECK(p->key == "start");
    CHECK(p->reason.contains("inside no-fly zone 3"));
    CHECK_FALSE(validateState(s, false)); // a batch brings its own starts

    s = zonedState();
    s.obstacles.shapes.push_back(PolygonZone{{{-0.5, -0.5}, {0.5, -0.5}, {0.0, 0.5}}});
    p = validateState(s);
    REQUIRE(p);
    CHECK(p->key == "target");
    CHECK(p->reason.contains("inside no-fly zone 3"));
    REQUIRE(validateState(s, false)); // B is checked whatever the starts

    s = zonedState();
    s.obstacles.shapes.push_back(CircleZone{s.extraStarts[0], 0.1});
    p = validateState(s);
    REQUIRE(p);
    CHECK(p->key == "extraStarts[0]");
    CHECK(p->reason.contains("inside no-fly zone 3"));

    // On the boundary is not inside: a path may start there.
    s = zonedState();
    s.obstacles.shapes.push_back(CircleZone{s.start + Vec2(0.0, 0.5), 0.5});
    CHECK_FALSE(validateState(s));

    // And the file says the same, naming the key.
    s = zonedState();
    QJsonObject j = s.toJson();
    j["start"] = QJsonArray{-1.0, 0.45};
    CHECK(refusal(j).startsWith(R"(key "start": the start A lies inside no-fly zone 1)"));
}
