// Wind fields: analytic Jacobians against finite differences, the documented conventions of every
// preset, and the validation of makeField. Every expected value is computed here from the
// formulas of core/MATH.md § Wind fields, not from the code under test.
#include "zermelo/fields/wind_field.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

using namespace zermelo;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct FieldCase {
    const char* name;
    ParameterMap params;
    double airspeed;
    double length; ///< a length scale of the field (km): finite-difference steps scale with it
};

std::vector<FieldCase> fieldCases()
{
    return {
        {"calm", {}, 10.0, 1.0},
        {"uniform", {}, 10.0, 1.0},
        {"uniform", {{"u0", -3.5}, {"v0", 12.0}}, 10.0, 1.0},
        {"linear-shear", {}, 10.0, 1.0},
        {"linear-shear", {{"h", 0.1}}, 10.0, 0.1},
        {"linear-shear", {{"h", -10.0}}, 3.0, 10.0},
        {"rotation", {}, 10.0, 1.0},
        {"rotation", {{"omega", -2.5}, {"cx", 1.0}, {"cy", -3.0}}, 10.0, 1.0},
        {"vortex", {}, 10.0, 1.0},
        {"vortex", {{"k", -7.0}, {"r0", 0.3}, {"cx", -0.2}, {"cy", 0.4}}, 10.0, 0.3},
        {"vortex", {{"k", 50.0}, {"r0", 4.0}, {"cx", 2.0}, {"cy", 1.0}}, 10.0, 4.0},
        {"jet", {}, 10.0, 1.0},
        {"jet", {{"U", -12.0}, {"L", 0.25}}, 10.0, 0.25},
        {"jet", {{"U", 3.0}, {"L", -5.0}}, 10.0, 5.0},
    };
}

/// Central differences written out here (independent of numericJacobian).
Mat2 centralDifference(const WindField& f, const Vec2& p, double step)
{
    Mat2 j;
    const Vec2 ex(step, 0.0), ey(0.0, step);
    j.col(0) = (f.velocity(p + ex, kStationaryTime) - f.velocity(p - ex, kStationaryTime)) / (2.0 * step);
    j.col(1) = (f.velocity(p + ey, kStationaryTime) - f.velocity(p - ey, kStationaryTime)) / (2.0 * step);
    return j;
}

std::vector<Vec2> samplePoints(double length)
{
    std::vector<Vec2> pts;
    // A deterministic scatter over a few length scales, plus special points (axes, origin).
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
            pts.emplace_back(length * (0.7 * i + 0.13 * j), length * (0.55 * j - 0.21 * i + 0.05));
    pts.emplace_back(0.0, 0.0);
    pts.emplace_back(length, 0.0);
    pts.emplace_back(0.0, -length);
    return pts;
}

std::string thrownMessage(const std::function<void()>& fn)
{
    try {
        fn();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "<nothing thrown>";
}

} // namespace

TEST_CASE("Fields: analytic Jacobians match central differences", "[core][fields][jacobian]")
{
    const auto cases = fieldCases();
    const auto& c = cases[static_cast<std::size_t>(GENERATE(range(0, 14)))];
    INFO("field " << c.name << " with " << c.params.size() << " explicit parameters");
    const WindFieldPtr field = makeField(c.name, c.params, c.airspeed);
    REQUIRE(field);
    CHECK(field->name() == c.name);

    // Truncation error ~ step² · |w'''|, round-off ~ eps · |w| / step: a step of 1e-4 of the
    // length scale balances them at ~1e-8 of the Jacobian's scale.
    const double step = 1e-4 * c.length;
    for (const Vec2& p : samplePoints(c.length)) {
        INFO("at (" << p.x() << ", " << p.y() << ")");
        const Mat2 analytic = field->jacobian(p, kStationaryTime);
        const Mat2 fd = centralDifference(*field, p, step);
        const Mat2 library = numericJacobian(*field, p, kStationaryTime, step);
        const double scale = 1.0 + fd.cwiseAbs().maxCoeff();
        for (int r = 0; r < 2; ++r)
            for (int col = 0; col < 2; ++col) {
                INFO("entry (" << r << ", " << col << ")");
                CHECK_THAT(analytic(r, col), WithinAbs(fd(r, col), 1e-6 * scale));
                CHECK_THAT(library(r, col), WithinAbs(fd(r, col), 1e-12 * scale));
            }
        CHECK(std::isfinite(field->velocity(p, kStationaryTime).x()));
        CHECK(std::isfinite(field->velocity(p, kStationaryTime).y()));
        // The combined evaluation of the hot loop gives exactly the separate ones.
        Vec2 w;
        Mat2 j;
        field->velocityAndJacobian(p, kStationaryTime, w, j);
        CHECK_THAT(w.x(), WithinAbs(field->velocity(p, kStationaryTime).x(), 1e-14 * (1.0 + w.norm())));
        CHECK_THAT(w.y(), WithinAbs(field->velocity(p, kStationaryTime).y(), 1e-14 * (1.0 + w.norm())));
        CHECK((j - analytic).cwiseAbs().maxCoeff() <= 1e-14 * scale);
    }
}

TEST_CASE("Fields: second derivatives match central differences of the Jacobian", "[core][fields][curvature]")
{
    // The Jacobi fields of the front search need ∂²w; the presets give them by formula (the
    // vortex's derived in wind_field.hpp), the base class and the typed field by differences.
    const auto cases = fieldCases();
    const auto& c = cases[static_cast<std::size_t>(GENERATE(range(0, 14)))];
    INFO("field " << c.name << " with " << c.params.size() << " explicit parameters");
    const WindFieldPtr field = makeField(c.name, c.params, c.airspeed);
    const double step = 1e-4 * c.length;
    for (const Vec2& p : samplePoints(c.length)) {
        INFO("at (" << p.x() << ", " << p.y() << ")");
        Vec2 w;
        Mat2 j;
        WindCurvature k;
        field->velocityJacobianCurvature(p, kStationaryTime, w, j, k);
        // Differences of the velocity's own central differences, written out here.
        const Mat2 jx = (centralDifference(*field, p + Vec2(step, 0.0), step) - centralDifference(*field, p - Vec2(step, 0.0), step)) / (2.0 * step);
        const Mat2 jy = (centralDifference(*field, p + Vec2(0.0, step), step) - centralDifference(*field, p - Vec2(0.0, step), step)) / (2.0 * step);
        const double scale = 1.0 + jx.cwiseAbs().maxCoeff() + jy.cwiseAbs().maxCoeff();
        CHECK_THAT(k.uxx, WithinAbs(jx(0, 0), 1e-4 * scale));
        CHECK_THAT(k.uxy, WithinAbs(jy(0, 0), 1e-4 * scale));
        CHECK_THAT(k.uxy, WithinAbs(jx(0, 1), 1e-4 * scale));
        CHECK_THAT(k.uyy, WithinAbs(jy(0, 1), 1e-4 * scale));
        CHECK_THAT(k.vxx, WithinAbs(jx(1, 0), 1e-4 * scale));
        CHECK_THAT(k.vxy, WithinAbs(jy(1, 0), 1e-4 * scale));
        CHECK_THAT(k.vyy, WithinAbs(jy(1, 1), 1e-4 * scale));
        CHECK((w - field->velocity(p, kStationaryTime)).norm() <= 1e-14 * (1.0 + w.norm()));
        CHECK((j - field->jacobian(p, kStationaryTime)).cwiseAbs().maxCoeff() <= 1e-14 * scale);
        // The base class's differences agree with the formulas.
        Vec2 wb;
        Mat2 jb;
        WindCurvature kb;
        field->WindField::velocityJacobianCurvature(p, kStationaryTime, wb, jb, kb);
        CHECK_THAT(kb.uyy, WithinAbs(k.uyy, 1e-5 * scale));
        CHECK_THAT(kb.vxx, WithinAbs(k.vxx, 1e-5 * scale));
        CHECK_THAT(kb.uxy, WithinAbs(k.uxy, 1e-5 * scale));
    }
}

TEST_CASE("Fields: documented formulas and conventions", "[core][fields][conventions]")
{
    SECTION("calm is zero everywhere")
    {
        const auto f = makeField("calm", {}, 10.0);
        for (const Vec2& p : samplePoints(3.0)) {
            CHECK(f->velocity(p, kStationaryTime).norm() == 0.0);
            CHECK(f->jacobian(p, kStationaryTime).norm() == 0.0);
        }
    }
    SECTION("uniform is (u0, v0) everywhere")
    {
        const auto f = makeField("uniform", {{"u0", 2.5}, {"v0", -4.0}}, 10.0);
        for (const Vec2& p : samplePoints(3.0)) {
            CHECK_THAT(f->velocity(p, kStationaryTime).x(), WithinAbs(2.5, 0.0));
            CHECK_THAT(f->velocity(p, kStationaryTime).y(), WithinAbs(-4.0, 0.0));
        }
    }
    SECTION("linear shear u = -(V/h)·y, v = 0, |u| = V at |y| = h")
    {
        const double V = GENERATE(0.5, 10.0, 37.0);
        const double h = GENERATE(0.1, 1.0, 10.0, -2.0);
        const auto f = makeField("linear-shear", {{"h", h}}, V);
        for (const Vec2& p : samplePoints(std::abs(h))) {
            CHECK_THAT(f->velocity(p, kStationaryTime).x(), WithinAbs(-(V / h) * p.y(), 1e-12 * (1.0 + V * std::abs(p.y() / h))));
            CHECK(f->velocity(p, kStationaryTime).y() == 0.0);
        }
        for (const double y : {h, -h}) {
            CHECK_THAT(f->velocity({0.37, y}, kStationaryTime).norm(), WithinRel(V, 1e-14));
        }
        // Zero-wind line y = 0; the wind exceeds V beyond |y| = |h|.
        CHECK(f->velocity({5.0, 0.0}, kStationaryTime).norm() == 0.0);
        CHECK(f->velocity({0.0, 1.01 * std::abs(h)}, kStationaryTime).norm() > V);
        CHECK(f->velocity({0.0, 0.99 * std::abs(h)}, kStationaryTime).norm() < V);
        // For h > 0 the wind blows towards −x above the axis (the paper's convention).
        if (h > 0.0)
            CHECK(f->velocity({0.0, 0.5 * h}, kStationaryTime).x() < 0.0);
        const auto* shear = dynamic_cast<const LinearShearField*>(f.get());
        REQUIRE(shear);
        CHECK_THAT(shear->rate(), WithinRel(V / h, 1e-15));
        CHECK(shear->airspeed() == V);
        CHECK(shear->parameters().at("h") == h);
    }
    SECTION("rotation is solid-body and counter-clockwise for omega > 0")
    {
        const double omega = GENERATE(0.5, 3.0, -2.0);
        const Vec2 c(GENERATE(0.0, 1.5), -0.7);
        const auto f = makeField("rotation", {{"omega", omega}, {"cx", c.x()}, {"cy", c.y()}}, 10.0);
        for (const Vec2& p : samplePoints(2.0)) {
            const Vec2 r = p - c;
            const Vec2 w = f->velocity(p, kStationaryTime);
            CHECK_THAT(w.x(), WithinAbs(-omega * r.y(), 1e-12));
            CHECK_THAT(w.y(), WithinAbs(omega * r.x(), 1e-12));
            // Solid body: |w| = |ω|·r, w ⊥ r, and r × w has the sign of ω (counter-clockwise > 0).
            CHECK_THAT(w.norm(), WithinAbs(std::abs(omega) * r.norm(), 1e-12));
            CHECK_THAT(w.dot(r), WithinAbs(0.0, 1e-12));
            if (r.norm() > 1e-6)
                CHECK((r.x() * w.y() - r.y() * w.x() > 0.0) == (omega > 0.0));
        }
        CHECK(f->velocity(c, kStationaryTime).norm() == 0.0);
        // East of the centre the wind blows north for ω > 0.
        const Vec2 east = f->velocity(c + Vec2(1.0, 0.0), kStationaryTime);
        CHECK((east.y() > 0.0) == (omega > 0.0));
        CHECK_THAT(east.x(), WithinAbs(0.0, 1e-15));
    }
    SECTION("vortex w = k·(-(y - cy), x - cx)·exp(-r²/r0²)")
    {
        const double k = GENERATE(20.0, -3.0);
        const double r0 = GENERATE(0.2, 1.0, 5.0);
        const Vec2 c(0.5, GENERATE(0.5, -1.0));
        const auto f = makeField("vortex", {{"k", k}, {"r0", r0}, {"cx", c.x()}, {"cy", c.y()}}, 10.0);
        for (const Vec2& p : samplePoints(r0)) {
            const double dx = p.x() - c.x(), dy = p.y() - c.y();
            const double g = k * std::exp(-(dx * dx + dy * dy) / (r0 * r0));
            const Vec2 w = f->velocity(p, kStationaryTime);
            CHECK_THAT(w.x(), WithinAbs(-g * dy, 1e-12 * (1.0 + std::abs(k) * r0)));
            CHECK_THAT(w.y(), WithinAbs(g * dx, 1e-12 * (1.0 + std::abs(k) * r0)));
        }
        // The speed peaks at r = r0/√2 with |k|·r0·e^{-1/2}/√2.
        const Vec2 atPeak = c + Vec2(r0 / std::sqrt(2.0), 0.0);
        CHECK_THAT(f->velocity(atPeak, kStationaryTime).norm(), WithinRel(std::abs(k) * r0 * std::exp(-0.5) / std::sqrt(2.0), 1e-13));
        CHECK(f->velocity(c, kStationaryTime).norm() == 0.0);
        CHECK(f->velocity(c + Vec2(0.0, 12.0 * r0), kStationaryTime).norm() < 1e-50);
    }
    SECTION("jet u = U·sin(π·y/L), v = 0")
    {
        const double U = GENERATE(8.0, -2.0);
        const double L = GENERATE(1.0, 0.3, -4.0);
        const auto f = makeField("jet", {{"U", U}, {"L", L}}, 10.0);
        for (const Vec2& p : samplePoints(std::abs(L))) {
            CHECK_THAT(f->velocity(p, kStationaryTime).x(), WithinAbs(U * std::sin(std::numbers::pi * p.y() / L), 1e-12 * std::abs(U)));
            CHECK(f->velocity(p, kStationaryTime).y() == 0.0);
        }
        CHECK_THAT(f->velocity({3.0, 0.5 * L}, kStationaryTime).x(), WithinRel(U, 1e-15));
        CHECK_THAT(f->velocity({-1.0, L}, kStationaryTime).x(), WithinAbs(0.0, 1e-14 * std::abs(U)));
    }
}

TEST_CASE("Fields: parameters round-trip and defaults", "[core][fields][factory]")
{
    SECTION("every preset is listed, in menu order, and can be built with its defaults")
    {
        const std::vector<std::string> expected{"calm",   "uniform", "linear-shear",  "rotation",   "vortex",
                                                "jet",    "tidal",   "moving-vortex", "double-gyre"};
        REQUIRE(fieldPresets().size() == expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            CHECK(fieldPresets()[i].name == expected[i]);
            REQUIRE(findPreset(expected[i]) == &fieldPresets()[i]);
            const auto f = makeField(expected[i], {}, 10.0);
            CHECK(f->name() == expected[i]);
            // Missing parameters take the documented defaults.
            const ParameterMap got = f->parameters();
            REQUIRE(got.size() == fieldPresets()[i].parameters.size());
            for (const auto& spec : fieldPresets()[i].parameters) {
                INFO(expected[i] << "." << spec.key);
                REQUIRE(got.count(spec.key) == 1);
                CHECK(got.at(spec.key) == spec.defaultValue);
                CHECK(spec.defaultValue >= spec.minValue);
                CHECK(spec.defaultValue <= spec.maxValue);
                CHECK_FALSE(spec.description.empty());
                if (spec.nonZero)
                    CHECK(spec.defaultValue != 0.0);
            }
        }
        CHECK(findPreset("tornado") == nullptr);
    }
    SECTION("a partial parameter set keeps the given values and defaults the rest")
    {
        const auto f = makeField("vortex", {{"k", -4.0}}, 10.0);
        const ParameterMap p = f->parameters();
        CHECK(p.at("k") == -4.0);
        CHECK(p.at("r0") == findPreset("vortex")->parameters[1].defaultValue);
        // The velocity uses exactly those values.
        const double r0 = p.at("r0"), cx = p.at("cx"), cy = p.at("cy");
        const Vec2 q(1.3, -0.2);
        const double g = -4.0 * std::exp(-((q.x() - cx) * (q.x() - cx) + (q.y() - cy) * (q.y() - cy)) / (r0 * r0));
        CHECK_THAT(f->velocity(q, kStationaryTime).x(), WithinAbs(-g * (q.y() - cy), 1e-14));
        const auto shear = makeField("linear-shear", {}, 4.0);
        CHECK_THAT(shear->velocity({0.0, 1.0}, kStationaryTime).x(), WithinRel(-4.0 / shear->parameters().at("h"), 1e-15));
    }
    SECTION("parameters() rebuilds the same field")
    {
        const auto cases = fieldCases();
        for (const auto& c : cases) {
            const auto f = makeField(c.name, c.params, c.airspeed);
            const auto g = makeField(f->name(), f->parameters(), c.airspeed);
            for (const auto& [key, value] : c.params)
                CHECK(f->parameters().at(key) == value);
            for (const Vec2& p : samplePoints(c.length))
                CHECK((f->velocity(p, kStationaryTime) - g->velocity(p, kStationaryTime)).norm() == 0.0);
        }
    }
}

TEST_CASE("Fields: makeField refuses bad input with a message naming the key", "[core][fields][validation]")
{
    struct Bad {
        const char* name;
        ParameterMap params;
        double airspeed;
        const char* mustMention;
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<Bad> bad{
        {"tornado", {}, 10.0, "tornado"},
        {"", {}, 10.0, "there is no wind field called"},
        {"Linear-Shear", {}, 10.0, "Linear-Shear"},
        {"calm", {{"u0", 1.0}}, 10.0, "u0"},
        {"uniform", {{"w0", 1.0}}, 10.0, "w0"},
        {"linear-shear", {{"H", 1.0}}, 10.0, "H"},
        {"rotation", {{"omega", 1.0}, {"spin", 2.0}}, 10.0, "spin"},
        {"jet", {{"u", 1.0}}, 10.0, "'u'"},
        {"uniform", {{"u0", nan}}, 10.0, "u0"},
        {"uniform", {{"v0", kInf}}, 10.0, "v0"},
        {"rotation", {{"cx", -kInf}}, 10.0, "cx"},
        {"vortex", {{"k", nan}}, 10.0, "'k'"},
        {"jet", {{"U", kInf}}, 10.0, "'U'"},
        {"linear-shear", {{"h", nan}}, 10.0, "'h'"},
        {"uniform", {{"u0", 1e9}}, 10.0, "u0"},
        {"rotation", {{"omega", -1e7}}, 10.0, "omega"},
        {"vortex", {{"cy", 2e6}}, 10.0, "cy"},
        {"jet", {{"L", 1e8}}, 10.0, "'L'"},
        {"linear-shear", {{"h", 0.0}}, 10.0, "'h'"},
        {"linear-shear", {{"h", -0.0}}, 10.0, "'h'"},
        {"jet", {{"L", 0.0}}, 10.0, "'L'"},
        {"vortex", {{"r0", 0.0}}, 10.0, "r0"},
        {"vortex", {{"r0", -1.0}}, 10.0, "r0"},
        {"linear-shear", {}, 0.0, "V"},
        {"linear-shear", {}, -10.0, "V"},
        {"linear-shear", {{"h", 2.0}}, nan, "V"},
        {"linear-shear", {}, kInf, "V"},
    };
    for (const auto& b : bad) {
        INFO("makeField(\"" << b.name << "\", …, V = " << b.airspeed << ")");
        const std::string msg = thrownMessage([&] { (void)makeField(b.name, b.params, b.airspeed); });
        CHECK(msg != "<nothing thrown>");
        CHECK_THAT(msg, Contains(b.mustMention));
    }

    SECTION("the airspeed matters only to the linear shear")
    {
        CHECK_NOTHROW(makeField("calm", {}, 0.0));
        CHECK_NOTHROW(makeField("jet", {}, -1.0));
        CHECK_NOTHROW(makeField("rotation", {}, nan));
    }
    SECTION("the constructors validate too")
    {
        CHECK_THROWS_AS(LinearShearField(10.0, 0.0), std::invalid_argument);
        CHECK_THROWS_AS(LinearShearField(0.0, 1.0), std::invalid_argument);
        CHECK_THROWS_AS(VortexField(1.0, 0.0, 0.0, 0.0), std::invalid_argument);
        CHECK_THROWS_AS(VortexField(1.0, -2.0, 0.0, 0.0), std::invalid_argument);
        CHECK_THROWS_AS(JetField(1.0, 0.0), std::invalid_argument);
        CHECK_THROWS_AS(UniformField(nan, 0.0), std::invalid_argument);
        CHECK_THROWS_AS(RotationField(1.0, kInf, 0.0), std::invalid_argument);
    }
    SECTION("boundary values inside the documented ranges are accepted")
    {
        for (const auto& preset : fieldPresets())
            for (const auto& spec : preset.parameters) {
                INFO(preset.name << "." << spec.key);
                CHECK_NOTHROW(makeField(preset.name, {{spec.key, spec.minValue}}, 10.0));
                CHECK_NOTHROW(makeField(preset.name, {{spec.key, spec.maxValue}}, 10.0));
                CHECK_THROWS_AS(makeField(preset.name, {{spec.key, std::nextafter(spec.maxValue, kInf)}}, 10.0),
                                std::invalid_argument);
            }
    }
}

TEST_CASE("Fields: checkParameter is the check makeField makes, one preset registry", "[core][fields][validation]")
{
    CHECK(checkParameter("tornado", "x", 1.0)->code == DiagnosticCode::UnknownField);
    CHECK(checkParameter("calm", "u0", 1.0)->code == DiagnosticCode::UnknownParameterNone);
    CHECK(checkParameter("jet", "u", 1.0)->code == DiagnosticCode::UnknownParameter);
    CHECK(checkParameter("jet", "L", 0.0)->code == DiagnosticCode::ParameterZero);
    CHECK(checkParameter("jet", "U", kInf)->code == DiagnosticCode::ParameterNotFinite);
    CHECK(checkParameters("vortex", {{"k", 1.0}, {"r0", -1.0}})->code == DiagnosticCode::ParameterOutOfRange);
    CHECK_FALSE(checkParameters("vortex", {{"k", 1.0}, {"r0", 2.0}}));
    CHECK(checkParameters("nowhere", {})->code == DiagnosticCode::UnknownField);
    for (const auto& preset : fieldPresets()) {
        INFO(preset.name);
        // Every preset builds a field that answers to its name.
        CHECK(makeField(preset.name, {}, 10.0)->name() == preset.name);
        for (const auto& spec : preset.parameters) {
            CHECK_FALSE(checkParameter(preset.name, spec.key, spec.defaultValue));
            const double above = std::nextafter(spec.maxValue, kInf);
            const auto refused = checkParameter(preset.name, spec.key, above);
            REQUIRE(refused);
            CHECK(refused->code == DiagnosticCode::ParameterOutOfRange);
            try {
                makeField(preset.name, {{spec.key, above}}, 10.0);
                FAIL("no exception");
            } catch (const DiagnosticError& e) {
                CHECK(e.diagnostic() == *refused);
            }
        }
    }
}
