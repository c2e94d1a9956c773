// Expression fields: the same wind, Jacobian and optimal time as the presets they spell out,
// structured parse errors with positions, NaN/inf detection, garbage input and concurrent use.
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/search/solver.hpp"
#include "zermelo/fields/wind_field.hpp"

#include "allocation_count.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace zermelo;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

std::shared_ptr<const ExpressionField> build(const std::string& u, const std::string& v, const ParameterMap& params = {})
{
    const ExpressionFieldResult r = ExpressionField::create(u, v, params);
    INFO("u = " << u << ", v = " << v << (r.error ? ": " + r.error->describe() : std::string()));
    REQUIRE(r);
    REQUIRE_FALSE(r.error);
    return r.field;
}

ExpressionError refuse(const std::string& u, const std::string& v, const ParameterMap& params = {})
{
    const ExpressionFieldResult r = ExpressionField::create(u, v, params);
    INFO("u = " << u << ", v = " << v);
    REQUIRE_FALSE(r);
    REQUIRE(r.field == nullptr);
    REQUIRE(r.error);
    return *r.error;
}

std::vector<Vec2> samplePoints()
{
    return {{0.0, 0.0}, {1.5, 1.0}, {-0.7, 0.3}, {0.25, -2.0}, {3.0, 4.0}, {-1e-3, 1e-3}, {0.5, 0.5}};
}

/// The vortex preset spelt out: w = k·(−(y − cy), x − cx)·exp(−r²/r0²).
const char* kVortexU = "-k*(y - cy)*exp(-((x - cx)^2 + (y - cy)^2)/r0^2)";
const char* kVortexV = "k*(x - cx)*exp(-((x - cx)^2 + (y - cy)^2)/r0^2)";

} // namespace

TEST_CASE("ExpressionField: spelling out a preset gives the preset", "[core][expr]")
{
    const double V = 10.0;
    SECTION("the linear shear u = -(V/h)·y, v = 0: velocity, Jacobian and the closed-form time")
    {
        const double h = GENERATE(1.0, 0.5, -2.0);
        const LinearShearField preset(V, h);
        const auto field = build("-(V/h)*y", "0", {{"V", V}, {"h", h}});
        CHECK(field->name() == "expr");
        CHECK(field->parameters() == ParameterMap{{"V", V}, {"h", h}});
        CHECK(field->uExpression() == "-(V/h)*y");
        CHECK(field->vExpression() == "0");
        for (const Vec2& p : samplePoints()) {
            CHECK_THAT(field->velocity(p, kStationaryTime).x(), WithinAbs(-(V / h) * p.y(), 1e-12 * (1.0 + std::abs(p.y()))));
            CHECK(field->velocity(p, kStationaryTime).y() == 0.0);
            CHECK_THAT((field->jacobian(p, kStationaryTime) - preset.jacobian(p, kStationaryTime)).norm(), WithinAbs(0.0, 1e-8 * std::abs(V / h)));
        }
        // Independent answer: the closed form for the preset.
        for (const Vec2& a : {Vec2(1.5, 1.0), Vec2(-0.5, 0.4), Vec2(0.3, -0.2)}) {
            INFO("h = " << h << ", A = (" << a.x() << ", " << a.y() << ")");
            Scenario s;
            s.start = a;
            s.airspeed = V;
            s.field = std::make_shared<LinearShearField>(V, h);
            const Solution exact = solveLinearShear(s);
            REQUIRE(exact);
            s.field = field;
            const Solution shot = solveShooting(s);
            REQUIRE(shot);
            CHECK_THAT(shot.travelTime, WithinRel(exact.travelTime, 1e-7));
            // The dispatcher has no closed form for an expression and shoots.
            const Solution viaSolve = solve(s);
            REQUIRE(viaSolve);
            CHECK(viaSolve.method == SolveMethod::Shooting);
            CHECK_THAT(viaSolve.travelTime, WithinRel(exact.travelTime, 1e-7));
        }
    }
    SECTION("the literal form -(10/1)*y of the shear with V = 10, h = 1")
    {
        const auto field = build("-(10/1)*y", "0");
        CHECK(field->parameters().empty());
        Scenario s;
        s.start = {1.5, 1.0};
        s.airspeed = V;
        s.field = std::make_shared<LinearShearField>(V, 1.0);
        const Solution exact = solveLinearShear(s);
        s.field = field;
        const Solution shot = solveShooting(s);
        REQUIRE(exact);
        REQUIRE(shot);
        CHECK_THAT(shot.travelTime, WithinRel(exact.travelTime, 1e-7));
    }
    SECTION("the vortex with parameters k, r0, cx, cy: velocity, Jacobian and the shooting time")
    {
        const ParameterMap params{{"k", 20.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}};
        const VortexField preset(20.0, 1.0, 0.5, 0.5);
        const auto field = build(kVortexU, kVortexV, params);
        for (const Vec2& p : samplePoints()) {
            INFO("p = (" << p.x() << ", " << p.y() << ")");
            const Vec2 w = preset.velocity(p, kStationaryTime);
            CHECK_THAT((field->velocity(p, kStationaryTime) - w).norm(), WithinAbs(0.0, 1e-12 * (1.0 + w.norm())));
            const Mat2 j = preset.jacobian(p, kStationaryTime);
            CHECK_THAT((field->jacobian(p, kStationaryTime) - j).norm(), WithinAbs(0.0, 1e-7 * (1.0 + j.norm())));
        }
        // Independent answer: the same solver on the preset's analytic field.
        for (const Vec2& a : {Vec2(1.0, 1.0), Vec2(-0.8, 0.6)}) {
            INFO("A = (" << a.x() << ", " << a.y() << ")");
            Scenario s;
            s.start = a;
            s.airspeed = V;
            s.field = std::make_shared<VortexField>(20.0, 1.0, 0.5, 0.5);
            const Solution reference = solveShooting(s);
            REQUIRE(reference);
            s.field = field;
            const Solution shot = solveShooting(s);
            REQUIRE(shot);
            CHECK_THAT(shot.travelTime, WithinRel(reference.travelTime, 1e-7));
        }
    }
    SECTION("the jet U·sin(π·y/L) with the constant pi, and calm air")
    {
        const auto jet = build("U*sin(pi*y/L)", "0", {{"U", 8.0}, {"L", 1.0}});
        const JetField preset(8.0, 1.0);
        for (const Vec2& p : samplePoints())
            CHECK_THAT((jet->velocity(p, kStationaryTime) - preset.velocity(p, kStationaryTime)).norm(), WithinAbs(0.0, 1e-12));
        const auto calm = build("0", " 0 ");
        CHECK(calm->velocity({3.0, -2.0}, kStationaryTime) == Vec2::Zero());
        CHECK(calm->jacobian({3.0, -2.0}, kStationaryTime) == Mat2::Zero());
    }
}

TEST_CASE("ExpressionField: the language", "[core][expr]")
{
    struct Case {
        const char* expression;
        double x, y;
        double expected;
    };
    const double e = std::exp(1.0);
    const std::vector<Case> cases = {
        {"x + 2*y", 1.0, 2.0, 5.0},
        {"x^2^3", 2.0, 0.0, 256.0},           // right associative
        {"-x^2", 3.0, 0.0, -9.0},             // ^ binds tighter than unary minus
        {"2^-1", 0.0, 0.0, 0.5},
        {"pi", 0.0, 0.0, M_PI},
        {"e", 0.0, 0.0, e},
        {"2*e*x", 1.0, 0.0, 2.0 * e},
        {"1.5e-3 * x", 2.0, 0.0, 3e-3},
        {"log(e^2)", 0.0, 0.0, 2.0},          // natural
        {"ln(e)", 0.0, 0.0, 1.0},
        {"log10(1000)", 0.0, 0.0, 3.0},
        {"sqrt(abs(x))", -4.0, 0.0, 2.0},
        {"atan2(y, x)", -1.0, 0.0, M_PI},
        {"hypot(x, y)", 3.0, 4.0, 5.0},
        {"pow(x, y)", 2.0, 10.0, 1024.0},
        {"floor(x) + ceil(y)", 1.7, 1.2, 3.0},
        {"sign(x) * sinh(0) + cosh(0) + tanh(0)", -2.0, 0.0, 1.0},
        {"asinh(sinh(x)) + acos(1) + asin(0) + atan(0)", 0.3, 0.0, 0.3},
        {"min(x, y, 3) + max(x, y) + sum(1, 2, 3) + avg(2, 4)", 5.0, -1.0, -1.0 + 5.0 + 6.0 + 3.0},
        {"x > y ? x : y", 1.0, 2.0, 2.0},
        {"x < 0 ? -1 : x == 0 ? 0 : 1", 0.0, 0.0, 0.0},
        {"x >= 1 && y != 2 || 0", 1.0, 3.0, 1.0},
        {"x <= 1 ? 1/0 * 0 + 7 : 7", 2.0, 0.0, 7.0},  // the lazy ternary skips the branch
        {"  x\t+\n1 ", 1.0, 0.0, 2.0},
        {"rint(2.6) + exp(0) + tan(0) + cos(0) + sin(0)", 0.0, 0.0, 5.0},
    };
    for (const Case& c : cases) {
        INFO(c.expression);
        const auto field = build(c.expression, c.expression);
        const Vec2 w = field->velocity({c.x, c.y}, kStationaryTime);
        CHECK_THAT(w.x(), WithinAbs(c.expected, 1e-12 * (1.0 + std::abs(c.expected))));
        CHECK_THAT(w.y(), WithinAbs(c.expected, 1e-12 * (1.0 + std::abs(c.expected))));
    }
}

TEST_CASE("ExpressionField: refused expressions name the expression and the position", "[core][expr]")
{
    struct Case {
        const char* u;
        const char* v;
        const char* which;
        int position;
        const char* says;
    };
    const std::vector<Case> cases = {
        {"1+foo", "0", "u", 2, "unknown name 'foo'"},
        {"0", "x*bar + baz", "v", 2, "unknown names 'bar', 'baz'"},
        {"0", "blah(x)", "v", 0, "unknown function 'blah'"},
        {"sin(x", "0", "u", 3, "never closed"},
        {"0", "x)", "v", 1, "has no matching"},
        {"x +* y", "0", "u", 3, "unexpected operator"},
        {"0", "x = 3", "v", 2, "assigns"},
        {"1, 2", "0", "u", 1, "outside the arguments"},
        {"x # y", "0", "u", 2, "the character '#' does not belong here"},
        {"0", "x·y", "v", 1, "ASCII"},  // a middle dot: position counted in characters, not bytes
        {"\"abc\"", "0", "u", 0, "does not belong here"},
        {"sin(1, 2)", "0", "u", -2, "too many parameters"},
        {"min()", "0", "u", -2, "too few parameters"},
        {"0", "sin x", "v", -2, "parentheses"},
        {"2x", "0", "u", 1, "unexpected variable"},
        {"x +", "0", "u", -2, "unexpected end"},
        {"1 ? 2", "0", "u", 2, "else"},
        {"", "0", "u", -1, "empty"},
        {"0", "   ", "v", -1, "empty"},
        {"\x01", "0", "u", 0, "control character"},
        {"0", "\xC3", "v", 0, "UTF-8"},
    };
    for (const Case& c : cases) {
        INFO("u = " << c.u << ", v = " << c.v);
        const ExpressionError e = refuse(c.u, c.v);
        INFO(e.describe());
        CHECK(e.which == c.which);
        if (c.position != -2) // -2: any position inside or at the end of the text
            CHECK(e.position == c.position);
        else
            CHECK((e.position >= 0 && e.position <= static_cast<int>(std::string(c.which[0] == 'u' ? c.u : c.v).size())));
        CHECK_THAT(e.message, Contains(c.says, Catch::CaseSensitive::No));
        CHECK_THAT(e.describe(), Contains(e.message) && Contains(std::string(c.which)));
    }
    SECTION("the unknown-name message lists what is known")
    {
        const ExpressionError e = refuse("a*y", "0", {{"k", 1.0}, {"r0", 2.0}});
        CHECK_THAT(e.message, Contains("'a'") && Contains("x, y and t") && Contains("pi") && Contains("k, r0"));
        // Positions are shown as a person counts characters, from 1.
        CHECK(e.position == 0);
        CHECK(e.shownPosition() == 1);
        CHECK(e.describe() == "u, position 1: " + e.message);
    }
    SECTION("length limit")
    {
        std::string longest = "x";
        while (longest.size() + 2 <= ExpressionField::kMaxExpressionLength)
            longest += "+x";
        REQUIRE(longest.size() <= ExpressionField::kMaxExpressionLength);
        const auto field = build(longest, "0");
        CHECK_THAT(field->velocity({1.0, 0.0}, kStationaryTime).x(), WithinRel(double((longest.size() + 1) / 2), 1e-12));
        const ExpressionError e = refuse(longest + "+x", "0");
        CHECK(e.position == static_cast<int>(ExpressionField::kMaxExpressionLength));
        CHECK_THAT(e.message, Contains("1024"));
    }
}

TEST_CASE("ExpressionField: parameters", "[core][expr]")
{
    SECTION("usable in both expressions, unused ones allowed")
    {
        const auto field = build("a*x + b", "b*y", {{"a", 2.0}, {"b", -1.0}, {"unused_1", 7.0}});
        const Vec2 w = field->velocity({3.0, 4.0}, kStationaryTime);
        CHECK_THAT(w.x(), WithinAbs(5.0, 1e-15));
        CHECK_THAT(w.y(), WithinAbs(-4.0, 1e-15));
        CHECK(field->parameters().size() == 3);
    }
    SECTION("bad names and values are refused, naming the parameter")
    {
        const auto bad = GENERATE(as<std::string>{}, "x", "y", "pi", "e", "sin", "hypot", "2a", "a-b", "", "a b",
                                  std::string(65, 'a'));
        const ExpressionError err = refuse("0", "0", {{bad, 1.0}});
        CHECK(err.which == "parameter");
        CHECK(err.position == -1);
        CHECK_THAT(err.message, Contains("'" + bad + "'"));
    }
    SECTION("non-finite values")
    {
        for (double value : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
            const ExpressionError err = refuse("k", "0", {{"k", value}});
            CHECK(err.which == "parameter");
            CHECK_THAT(err.message, Contains("finite"));
        }
    }
    SECTION("the step of the Jacobian")
    {
        CHECK_THROWS_AS(ExpressionField::create("x", "y", {}, 0.0), std::invalid_argument);
        CHECK_THROWS_AS(ExpressionField::create("x", "y", {}, -1e-3), std::invalid_argument);
        CHECK_THROWS_AS(ExpressionField::create("x", "y", {}, std::nan("")), std::invalid_argument);
        CHECK(defaultJacobianStep() == 1e-5);
        CHECK(defaultJacobianStep(0.1) == 1e-5);
        CHECK(defaultJacobianStep(-200.0) == 2e-3);
        CHECK(defaultJacobianStep(INFINITY) == 1e-5);
        // x³: the central difference is 3x² + h², so the step shows up exactly.
        const auto coarse = ExpressionField::create("x^3", "0", {}, 0.1);
        REQUIRE(coarse);
        CHECK(coarse.field->jacobianStep() == 0.1);
        CHECK_THAT(coarse.field->jacobian({1.0, 0.0}, kStationaryTime)(0, 0), WithinRel(3.0 + 0.01, 1e-12));
    }
    SECTION("makeExpressionField throws the structured error")
    {
        const WindFieldPtr ok = makeExpressionField("x", "-y", {});
        REQUIRE(ok);
        CHECK(ok->name() == "expr");
        try {
            makeExpressionField("0", "1+foo");
            FAIL("no exception");
        } catch (const ExpressionFieldError& e) {
            CHECK(e.error().which == "v");
            CHECK(e.error().position == 2);
            CHECK(std::string(e.what()) == e.error().describe());
        }
        CHECK_THROWS_AS(makeExpressionField("", "0"), std::invalid_argument);
    }
}

TEST_CASE("ExpressionField: non-finite wind is found", "[core][expr]")
{
    const Box view{-1.0, 1.0, -1.0, 1.0};
    SECTION("1/x on a grid through x = 0")
    {
        const auto field = build("1/x", "0");
        CHECK(std::isinf(field->velocity({0.0, 0.3}, kStationaryTime).x()));
        const auto found = scanForNonFinite(*field, view, 21);
        REQUIRE(found);
        CHECK(found->code == DiagnosticCode::WindNotFiniteAt);
        CHECK(describe(*found) == "the wind has no value at (0, -1) (it is not finite there)");
        CHECK_FALSE(scanForNonFinite(*field, Box{0.5, 1.0, -1.0, 1.0}, 21));
    }
    SECTION("sqrt(-1) everywhere, log(y) below the x axis")
    {
        const auto nan = build("0", "sqrt(-1)");
        CHECK(std::isnan(nan->velocity({0.2, 0.2}, kStationaryTime).y()));
        CHECK(scanForNonFinite(*nan, view, 2) == std::optional<Diagnostic>(Diagnostic(DiagnosticCode::WindNotFiniteAt, {Vec2(-1.0, -1.0)})));
        CHECK(describe(*scanForNonFinite(*nan, view, 2)) == "the wind has no value at (-1, -1) (it is not finite there)");
        const auto logy = build("log(y)", "0");
        CHECK(std::isfinite(logy->velocity({0.0, 0.5}, kStationaryTime).x()));
        CHECK(scanForNonFinite(*logy, view, 10));
        CHECK_FALSE(scanForNonFinite(*logy, Box{-1.0, 1.0, 0.25, 2.0}, 50));
    }
    SECTION("finite fields pass; bad boxes throw; n is clamped")
    {
        CHECK_FALSE(scanForNonFinite(*build(kVortexU, kVortexV, {{"k", 1.0}, {"r0", 1.0}, {"cx", 0.0}, {"cy", 0.0}}),
                                     view, 64));
        CHECK_FALSE(scanForNonFinite(LinearShearField(10.0, 1.0), view, -5));
        CHECK_THROWS_AS(scanForNonFinite(LinearShearField(10.0, 1.0), Box{1.0, -1.0, 0.0, 1.0}, 5), std::invalid_argument);
        CHECK(scanForNonFinite(*build("1e308*x*10", "0"), view, 3)); // overflow to inf
    }
}

TEST_CASE("ExpressionField: garbage never crashes", "[core][expr][fuzz]")
{
    std::mt19937 rng(20240605);
    // Mostly the characters of the language, so that the parser goes deep, plus any byte.
    const std::string alphabet = "xyepi0123456789.+-*/^(),?:<>=!&|_ sincoatqrlgmhbvdu\"#$\t";
    const std::vector<std::string> words = {"sin(", "atan2(", "min(", "sum(", "avg(", "max(", "hypot(", "?", ":", ",",
                                            "(", ")", "x", "y", "pi", "e", "k", "1e308", "-", "^", "==", "&&"};
    std::uniform_int_distribution<int> length(0, 120), kind(0, 9), byte(0, 255);
    int accepted = 0;
    for (int trial = 0; trial < 6000; ++trial) {
        std::string s;
        const int n = length(rng);
        for (int i = 0; i < n; ++i) {
            const int k = kind(rng);
            if (k < 5)
                s += alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
            else if (k < 9)
                s += words[std::uniform_int_distribution<std::size_t>(0, words.size() - 1)(rng)];
            else
                s += static_cast<char>(byte(rng));
        }
        const ExpressionFieldResult r = ExpressionField::create(s, trial % 2 ? "x" : s, {{"k", 1.5}});
        REQUIRE(static_cast<bool>(r.field) != r.error.has_value());
        if (r) {
            ++accepted;
            (void)r.field->velocity({0.3, -0.7}, kStationaryTime);
            (void)r.field->jacobian({1e-3, 2.0}, kStationaryTime);
        } else {
            CHECK_FALSE(r.error->message.empty());
            CHECK(r.error->position >= -1);
            CHECK(r.error->position <= static_cast<int>(s.size()));
        }
    }
    CHECK(accepted > 0);
    SECTION("pathological but well formed: deep nesting, long chains, huge numbers")
    {
        const std::string deep = std::string(500, '(') + "x" + std::string(500, ')');
        CHECK(build(deep, "0")->velocity({2.0, 0.0}, kStationaryTime).x() == 2.0);
        std::string minus;
        for (int i = 0; i < 300; ++i)
            minus += "-(";
        minus += 'x';
        minus.append(300, ')');
        CHECK(build(minus, "0")->velocity({2.0, 0.0}, kStationaryTime).x() == 2.0);
        std::string ternary = "x";
        for (int i = 0; i < 60; ++i)
            ternary = "(x > " + std::to_string(i % 7) + " ? " + ternary + " : 0)";
        REQUIRE(ternary.size() <= ExpressionField::kMaxExpressionLength);
        CHECK(build(ternary, "0")->velocity({7.5, 0.0}, kStationaryTime).x() == 7.5);
        std::string power = "x";
        for (int i = 0; i < 500; ++i)
            power += "^x";
        (void)build(power, "0")->velocity({1.0001, 0.0}, kStationaryTime);
        CHECK(std::isinf(build("1e308*10", "0")->velocity({0.0, 0.0}, kStationaryTime).x()));
        const ExpressionFieldResult unclosed = ExpressionField::create(std::string(4000, '('), "0");
        CHECK_FALSE(unclosed);
    }
}

TEST_CASE("ExpressionField: one field evaluated from several threads", "[core][expr][threads]")
{
    const ParameterMap params{{"k", 3.0}, {"r0", 0.8}, {"cx", 0.1}, {"cy", -0.2}};
    const auto shared = build(kVortexU, kVortexV, params);
    const VortexField preset(3.0, 0.8, 0.1, -0.2);
    // A few more fields than a thread's cache holds, interleaved, so entries are evicted and rebuilt.
    std::vector<std::shared_ptr<const ExpressionField>> others;
    for (int i = 0; i < 12; ++i)
        others.push_back(build("x*" + std::to_string(i), "y+" + std::to_string(i)));
    std::atomic<long> wrong{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 6; ++t)
        threads.emplace_back([&, t] {
            std::mt19937 rng(static_cast<unsigned>(t));
            std::uniform_real_distribution<double> coord(-2.0, 2.0);
            for (int i = 0; i < 20000; ++i) {
                const Vec2 p(coord(rng), coord(rng));
                const Vec2 w = shared->velocity(p, kStationaryTime);
                if (!((w - preset.velocity(p, kStationaryTime)).norm() <= 1e-12))
                    ++wrong;
                if (i % 97 == 0) {
                    const int k = (i / 97 + t) % 12;
                    const Vec2 o = others[static_cast<std::size_t>(k)]->velocity(p, kStationaryTime);
                    if (o.x() != p.x() * k || o.y() != p.y() + k)
                        ++wrong;
                }
            }
        });
    for (auto& th : threads)
        th.join();
    CHECK(wrong == 0);
}

TEST_CASE("ExpressionField: evaluation reuses the compiled bytecode and allocates nothing", "[core][expr]")
{
    // What keeps velocity() fast (bench/fields.bench.cpp has its figure): each thread compiles a
    // field's expressions once, into its own cache, and evaluates the bytecode after that without
    // allocating. A field compiled again per call, or a parser that allocated per evaluation,
    // would show here as allocations.
    using zermelo::test::allocationsOnThisThread;
    const auto field = build(kVortexU, kVortexV, {{"k", 20.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}});
    const int n = 10000;
    std::vector<Vec2> here(n);
    const std::size_t before = allocationsOnThisThread();
    for (int i = 0; i < n; ++i)
        here[static_cast<std::size_t>(i)] = field->velocity({1e-5 * i, 0.3}, kStationaryTime);
    const std::size_t after = allocationsOnThisThread(); // (before a CHECK: Catch allocates)
    CHECK(after == before); // the creating thread keeps the compiled copy
    std::size_t first = 0, rest = 0;
    int differ = 0;
    std::thread([&] {
        const std::size_t start = allocationsOnThisThread();
        const Vec2 w0 = field->velocity({0.0, 0.3}, kStationaryTime);
        first = allocationsOnThisThread() - start; // a new thread compiles, once
        differ += w0 != here.front();
        const std::size_t compiled = allocationsOnThisThread();
        for (int i = 1; i < n; ++i)
            differ += field->velocity({1e-5 * i, 0.3}, kStationaryTime) != here[static_cast<std::size_t>(i)];
        rest = allocationsOnThisThread() - compiled;
    }).join();
    CHECK(first > 0);
    CHECK(rest == 0);
    CHECK(differ == 0); // the same bytecode: the same doubles
}

TEST_CASE("ExpressionField: a singularity in view is found and named", "[core][expr]")
{
    SECTION("a pole between the samples: 5/(x+1) where no sample lands on x = -1")
    {
        const auto field = build("5/(x+1)", "0");
        const Box view{-2.5, 2.55, -2.5, 2.5}; // x = -1 is no sample of 97 over it
        const auto s = findSingularity(*field, view, 97);
        REQUIRE(s);
        CHECK(s->component == 0);
        CHECK_FALSE(s->sampled);
        CHECK_THAT(s->point.x(), WithinAbs(-1.0, 1e-9));
        const auto d = scanExpressionField(*field, view, 97);
        REQUIRE(d);
        CHECK(d->code == DiagnosticCode::ExpressionSingularNear);
        CHECK_THAT(describe(*d), StartsWith("u = 5/(x+1) is not finite near x = -1 km, y = -2.5 km")
                                      && EndsWith(": the wind has a singularity in view"));
        // The same on a grid that lands on it: a sample that is not finite, with a hint.
        const auto on = scanExpressionField(*field, Box{-2.5, 2.5, -2.5, 2.5}, 11);
        REQUIRE(on);
        CHECK(on->code == DiagnosticCode::ExpressionNotFiniteAt);
        CHECK(describe(*on) == "u = 5/(x+1) is not finite at x = -1 km, y = -2.5 km (division by zero?)");
    }
    SECTION("x/0 is named with its expression and the coordinates in km")
    {
        const auto d = scanExpressionField(*build("x/0", "0"), Box{-2.5, 2.5, -2.5, 2.5}, 97);
        REQUIRE(d);
        CHECK(describe(*d) == "u = x/0 is not finite at x = -2.5 km, y = -2.5 km (division by zero?)");
        const auto v = scanExpressionField(*build("0", "log(y)"), Box{-1.0, 1.0, -1.0, 1.0}, 9);
        REQUIRE(v);
        CHECK(describe(*v) == "v = log(y) is not finite at x = -1 km, y = -1 km (logarithm of zero or of a negative number?)");
    }
    SECTION("poles of tan and along y are caught, smooth winds and finite jumps are not")
    {
        const Box view{-4.0, 4.0, -2.5, 2.5};
        const auto tanx = findSingularity(*build("tan(x)", "0"), view, 97);
        REQUIRE(tanx);
        CHECK_THAT(std::abs(std::cos(tanx->point.x())), WithinAbs(0.0, 1e-6));
        const auto overY = findSingularity(*build("0", "1/(y-0.3)"), view, 97);
        REQUIRE(overY);
        CHECK(overY->component == 1);
        CHECK_THAT(overY->point.y(), WithinAbs(0.3, 1e-9));
        for (const char* smooth : {"-10*y", "8*sin(pi*y)", "x*y - 3", "sign(x)", "x < 0.01 ? -1 : 1", "5/(x^2+1)"}) {
            INFO(smooth);
            CHECK_FALSE(findSingularity(*build(smooth, "0.5*x"), view, 97));
        }
        CHECK_FALSE(scanExpressionField(*build(kVortexU, kVortexV, {{"k", 20.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}}), view, 97));
    }
}
