// The command line's parsing as a unit (app/cli_options.h): the action each flag asks for, the
// scenario the flags make (against a scenario file read by the model and the presets built by
// the core), the refusals naming their flag, Qt's own options passed over, numbers read strictly.
#include "cli_options.h"

#include "scenario_file.h"

#include <zermelo/fields/wind_field.hpp>

#include <QFile>
#include <QTemporaryDir>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace zermelo;
using namespace zermelo::cli;

namespace {

/// The arguments as QCoreApplication::arguments() gives them: the program first.
QStringList args(const std::vector<const char*>& list)
{
    QStringList out{QStringLiteral("zermelo-navigator")};
    for (const char* a : list)
        out << QString::fromUtf8(a);
    return out;
}

/// The reason parseRequest gives for refusing `arguments`; empty when it accepts them.
std::string refusal(const QStringList& arguments)
{
    try {
        parseRequest(arguments);
    } catch (const BadInput& e) {
        return e.what();
    }
    return {};
}

} // namespace

TEST_CASE("CLI options: the action each combination of flags asks for", "[cli][options]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString batch = dir.filePath(QStringLiteral("starts.csv"));
    QFile f(batch);
    REQUIRE(f.open(QIODevice::WriteOnly));
    f.write("1,1\n");
    f.close();

    CHECK(parseRequest(args({"--help"})).action == Action::Help);
    CHECK(!parseRequest(args({"--help"})).helpText.isEmpty());
    CHECK(parseRequest(args({"--version"})).action == Action::Version);
    CHECK(parseRequest(args({"--solve", "--from", "1,1"})).action == Action::Solve);
    const Request b = parseRequest(QStringList{"zermelo-navigator", "--solve-batch", batch});
    CHECK(b.action == Action::Batch);
    CHECK(b.batchFile == batch);
    const Request e = parseRequest(args({"--scenario", "vortex", "--export-png", "v.png", "--export-csv", "v.csv"}));
    CHECK(e.action == Action::Export);
    CHECK(e.exports.png == QLatin1String("v.png"));
    CHECK(e.exports.csv == QLatin1String("v.csv"));
    CHECK(e.exports.images());
    CHECK(e.exports.size == kDefaultExportSize);
    const Request h = parseRequest(args({"--export-handout", "h.pdf"}));
    CHECK(h.action == Action::Export);
    CHECK(h.exports.handout == QLatin1String("h.pdf"));
    CHECK(h.exports.rendered());
    CHECK_FALSE(h.exports.images());
    CHECK_THROWS_AS(parseRequest(args({"--export-handout", "h.png"})), BadInput);
    const Request window = parseRequest(QStringList{"zermelo-navigator", batch});
    CHECK(window.action == Action::Window);
    CHECK(window.openFile == batch); // opened as given: the window reads and validates it
    CHECK(parseRequest(args({})).action == Action::Window);
    CHECK(parseRequest(args({})).openFile.isEmpty());
    CHECK(parseRequest(args({"--solve", "--from", "1,1", "--json"})).json);
}

TEST_CASE("CLI options: the flags make the scenario", "[cli][options]")
{
    SECTION("without a file: the defaults with the flags on top, the wind the core's preset")
    {
        const Request r = parseRequest(args({"--solve", "--field", "jet", "--param", "U=8", "--param", "L=1.5", "--speed", "12",
                                             "--from", "1.5,-1", "--to", "0.5,0.25"}));
        CHECK(r.state.fieldName == "jet");
        CHECK(r.state.parameters == ParameterMap{{"U", 8.0}, {"L", 1.5}});
        CHECK(r.state.airspeed == 12.0);
        CHECK(r.state.start == Vec2(1.5, -1.0));
        CHECK(r.state.target == Vec2(0.5, 0.25));
        CHECK(r.source.isEmpty());
        const WindFieldPtr built = buildField(r);
        const WindFieldPtr preset = makeField("jet", {{"U", 8.0}, {"L", 1.5}}, 12.0);
        for (const Vec2& p : {Vec2(0.0, 0.0), Vec2(1.0, 0.3), Vec2(-2.0, 1.1)})
            CHECK((built->velocity(p, kStationaryTime) - preset->velocity(p, kStationaryTime)).norm() <= 1e-15);
        // The Jacobian's scale: the size of the problem, |B| + |A − B|.
        REQUIRE(r.jacobianScale);
        CHECK(*r.jacobianScale == Approx(Vec2(0.5, 0.25).norm() + Vec2(1.0, -1.25).norm()));
    }
    SECTION("another field starts from its preset's defaults")
    {
        const Request r = parseRequest(args({"--solve", "--field", "vortex", "--from", "1,1"}));
        const FieldPreset* vortex = findPreset("vortex");
        REQUIRE(vortex);
        for (const ParameterSpec& p : vortex->parameters)
            CHECK(r.state.parameters.at(p.key) == p.defaultValue);
    }
    SECTION("a typed wind")
    {
        const Request r = parseRequest(args({"--solve", "--field", "expr", "--u", "-k*y", "--v", "0", "--param", "k=10",
                                             "--from", "1.5,1"}));
        CHECK(r.state.isExpression());
        CHECK(r.state.uExpression == "-k*y");
        CHECK(r.state.vExpression == "0");
        const WindFieldPtr built = buildField(r);
        CHECK((built->velocity({0.3, 0.7}, kStationaryTime) - Vec2(-7.0, 0.0)).norm() <= 1e-12);
    }
    SECTION("with a bundled scenario: the file as the model reads it, the flags on top")
    {
        const auto path = model::resolveScenario(QStringLiteral("vortex"));
        REQUIRE(path);
        const model::ScenarioFileResult file = model::readScenarioFile(*path);
        REQUIRE(file);
        const Request same = parseRequest(args({"--solve", "--scenario", "vortex"}));
        CHECK(same.state == *file.state);
        CHECK(!same.source.isEmpty());
        CHECK(!same.jacobianScale); // a file's wind takes the scale of its view
        const Request faster = parseRequest(args({"--solve", "--scenario", "vortex", "--speed", "12"}));
        model::ScenarioState expected = *file.state;
        expected.airspeed = 12.0;
        CHECK(faster.state == expected);
    }
}

TEST_CASE("CLI options: a refusal names the flag and what it expected", "[cli][options]")
{
    struct Case {
        std::vector<const char*> arguments;
        const char* says;
    };
    const std::vector<Case> cases{
        {{"--nope"}, "unknown option '--nope'"},
        {{"--solve"}, "--from"},
        {{"--solve", "--from", "1"}, "--from: expected X,Y"},
        {{"--solve", "--from", "1,nan"}, "--from: expected X,Y"},
        {{"--solve", "--from", "1,1", "--speed", "abc"}, "--speed: 'abc' is not a finite number"},
        {{"--solve", "--from", "1,1", "--speed", "-1"}, "--speed: "},
        {{"--solve", "--from", "1,1", "--param", "h"}, "--param: expected KEY=VALUE"},
        {{"--solve", "--from", "1,1", "--param", "h=0"}, "--param h"},
        {{"--solve", "--from", "1,1", "--field", "nowhere"}, "--field: "},
        {{"--solve", "--from", "1,1", "--field", "expr", "--u", "x"}, "needs both --u EXPR and --v EXPR"},
        {{"--solve", "--from", "1,1", "--u", "x", "--v", "y", "--field", "jet"}, "--u and --v give the wind of --field expr"},
        {{"--solve", "--from", "1,1", "--size", "100x100"}, "--size needs --export-png"},
        {{"--scenario", "vortex", "--export-png", "a.png", "--size", "10x10"}, "--size: expected WxH"},
        {{"--scenario", "vortex", "--export-png", "a.jpg"}, "--export-png: the file name must end in .png"},
        {{"--export-map", "m.csv", "--map-size", "1"}, "--map-size: expected a whole number"},
        {{"--export-map", "m.csv", "--map-box", "1,0,0,1"}, "--map-box: expected X0,X1,Y0,Y1"},
        {{"--map-size", "10"}, "--map-box and --map-size need --export-map"},
        {{"--solve", "--solve-batch", "x.csv", "--from", "1,1"}, "exclude each other"},
        {{"--scenario", "nowhere-at-all"}, "--scenario: 'nowhere-at-all' is neither"},
        {{"--speed", "12"}, "--speed needs --solve"},
        {{"--solve", "--from", "1,1", "stray"}, "unexpected argument 'stray'"},
    };
    for (const Case& c : cases) {
        const QStringList a = args(c.arguments);
        INFO(a.join(QLatin1Char(' ')).toStdString());
        const std::string why = refusal(a);
        INFO(why);
        CHECK(why.find(c.says) != std::string::npos);
    }
    // The start at the target is the scenario's refusal, named by its flag.
    CHECK(refusal(args({"--solve", "--from", "0,0"})).find("--from") != std::string::npos);
}

TEST_CASE("CLI options: Qt's own options are passed over, with their values", "[cli][options]")
{
    bool value = false;
    CHECK(isQtOption(QStringLiteral("-platform"), &value));
    CHECK(value);
    CHECK(isQtOption(QStringLiteral("--style=fusion"), &value));
    CHECK(!value);
    CHECK(isQtOption(QStringLiteral("-reverse"), &value));
    CHECK(!value);
    CHECK(!isQtOption(QStringLiteral("--solve"), &value));
    CHECK(!isQtOption(QStringLiteral("-"), &value));
    CHECK(!isQtOption(QStringLiteral("-reverse=1"), &value)); // a flag takes no value
    const Request r = parseRequest(args({"-platform", "offscreen", "--solve", "-reverse", "--from", "1,1"}));
    CHECK(r.action == Action::Solve);
    CHECK(r.state.start == Vec2(1.0, 1.0));
}

TEST_CASE("CLI options: numbers are read strictly", "[cli][options]")
{
    CHECK(parseNumber(QStringLiteral("1e3")) == 1000.0);
    CHECK(parseNumber(QStringLiteral("-0.5")) == -0.5);
    CHECK(parseNumber(QStringLiteral("+2")) == 2.0);
    CHECK(parseNumber(QStringLiteral(" 3 ")) == 3.0);
    CHECK(parseNumber(QStringLiteral("0.1")) == 0.1); // correctly rounded
    for (const char* bad : {"", " ", "abc", "nan", "inf", "-inf", "1,5", "+-1", "1e999", "0x10"}) {
        INFO(bad);
        CHECK(!parseNumber(QString::fromUtf8(bad)));
    }
}

TEST_CASE("CLI options: --obstacle is repeatable, adds to a scenario file's zones and refuses bad specs", "[cli][options][obstacles]")
{
    // Repeatable, in order, as parseObstacle reads each spec.
    const Request r = parseRequest(args({"--solve", "--field", "calm", "--from", "-2,0", "--obstacle", "circle:0,1,0.5",
                                         "--obstacle", "polygon: 1,-1; 2,-1; 1.5,-0.5", "--obstacle=circle:-1,-1,0.25"}));
    REQUIRE(r.state.obstacles.size() == 3);
    CHECK(std::get<CircleZone>(r.state.obstacles.shapes[0]) == CircleZone{{0.0, 1.0}, 0.5});
    CHECK(std::get<PolygonZone>(r.state.obstacles.shapes[1]).vertices == std::vector<Vec2>{{1.0, -1.0}, {2.0, -1.0}, {1.5, -0.5}});
    CHECK(std::get<CircleZone>(r.state.obstacles.shapes[2]) == CircleZone{{-1.0, -1.0}, 0.25});
    CHECK(model::coreScenario(r.state, buildField(r), r.state.start).obstacles == r.state.obstacles);

    // On top of a file's zones: the file's first, then the flags'.
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    model::ScenarioState s = model::ScenarioState::defaults();
    s.obstacles.shapes = {CircleZone{{-1.0, 2.0}, 0.3}};
    const QString path = dir.filePath(QStringLiteral("zoned.json"));
    QString error;
    REQUIRE(model::writeScenarioFile(s, path, &error));
    const Request onTop = parseRequest(QStringList{"zermelo-navigator", "--solve", "--scenario", path, "--obstacle", "circle:1,2,0.2"});
    REQUIRE(onTop.state.obstacles.size() == 2);
    CHECK(onTop.state.obstacles.shapes[0] == s.obstacles.shapes[0]);
    CHECK(std::get<CircleZone>(onTop.state.obstacles.shapes[1]) == CircleZone{{1.0, 2.0}, 0.2});

    // Bad specs: the diagnostic's message, named by the flag.
    CHECK(refusal(args({"--solve", "--from", "1,1", "--obstacle", "square:1,1,1"}))
          == "--obstacle: 'square:1,1,1' is not a no-fly zone (write circle:CX,CY,R or polygon:X1,Y1;X2,Y2;X3,Y3…, in km)");
    CHECK(refusal(args({"--solve", "--from", "1,1", "--obstacle", "circle:1,2"})).rfind("--obstacle: 'circle:1,2' is not a no-fly zone", 0) == 0);
    CHECK(refusal(args({"--solve", "--from", "1,1", "--obstacle", "circle:3,3,1", "--obstacle", "circle:0,2,-1"}))
          == "--obstacle circle:0,2,-1: no-fly zone 2 (a circle) needs a radius of more than zero (it has -1 km)");
    CHECK(refusal(args({"--solve", "--from", "1,1", "--obstacle", "polygon:0,2;1,2;2,2"}))
          == "--obstacle polygon:0,2;1,2;2,2: no-fly zone 1 (a polygon) encloses no area (its corners lie on one line)");
    // A start or a target inside a zone, named by its flag.
    CHECK(refusal(args({"--solve", "--from", "1,1", "--obstacle", "circle:1,1.2,0.5"}))
          == "--from: the start A lies inside no-fly zone 1: the airship may not be there");
    CHECK(refusal(args({"--solve", "--from", "1,1", "--obstacle", "circle:4,4,1", "--obstacle", "circle:0,0,0.5"}))
          == "--to: the target B lies inside no-fly zone 2: the airship may not go there");
    // With a file, its name and the key.
    const std::string inFile = refusal(QStringList{"zermelo-navigator", "--solve", "--scenario", path, "--obstacle", "circle:-2,0.8,0.1"});
    CHECK(inFile.find("with the options given: key \"start\": the start A lies inside no-fly zone 2") != std::string::npos);
    // The window takes no zones from the command line.
    CHECK(refusal(args({"--obstacle", "circle:0,1,0.5"})).rfind("--obstacle needs --solve", 0) == 0);
    // A batch without a file checks B against the zones, not the starts it brings.
    const QString batch = dir.filePath(QStringLiteral("starts.csv"));
    CHECK(refusal(QStringList{"zermelo-navigator", "--solve-batch", batch, "--obstacle", "circle:0,0,1"}).rfind("--to: the target B lies inside", 0) == 0);
    CHECK(refusal(QStringList{"zermelo-navigator", "--solve-batch", batch, "--obstacle", "circle:-2,0.8,1"}).empty());
}
