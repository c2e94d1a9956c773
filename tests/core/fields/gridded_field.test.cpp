// Winds on a grid (core/MATH.md § Winds from data): the tensor cubic spline reproduces cubic
// polynomials exactly, converges at its stated orders for a smooth analytic wind, is C², its
// derivatives are those of its values, time layers blend linearly, nothing is extrapolated, and
// the solver on a sampled wind finds the analytic wind's answer.
#include "zermelo/fields/gridded_field.hpp"
#include "zermelo/fields/time_fields.hpp"
#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/search/solver.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <algorithm>
#include <functional>
#include <random>

using namespace zermelo;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

using Wind = std::function<Vec2(const Vec2&, double)>;

/// `wind` sampled on nx × ny nodes over `box` at `times`.
WindGrid sample(const Wind& wind, const Box& box, int nx, int ny, std::vector<double> times = {0.0})
{
    WindGrid g;
    g.source = "sampled";
    g.origin = Vec2(box.xMin, box.yMin);
    g.spacing = Vec2(box.width() / (nx - 1), box.height() / (ny - 1));
    g.nx = nx;
    g.ny = ny;
    g.times = std::move(times);
    for (std::size_t k = 0; k < g.times.size(); ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Vec2 w = wind(g.origin + Vec2(i * g.spacing.x(), j * g.spacing.y()), g.times[k]);
                g.u.push_back(w.x());
                g.v.push_back(w.y());
            }
    return g;
}

/// A bicubic polynomial wind (every monomial x^a y^b with a, b ≤ 3) and its derivatives by hand.
struct Bicubic {
    double cu[4][4], cv[4][4];
    explicit Bicubic(unsigned seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> d(-1.0, 1.0);
        for (auto& row : cu)
            for (double& c : row)
                c = d(rng);
        for (auto& row : cv)
            for (double& c : row)
                c = d(rng);
    }
    /// Σ c_ab x^a y^b differentiated dx times in x and dy times in y.
    static double eval(const double (&c)[4][4], const Vec2& p, int dx, int dy)
    {
        double s = 0.0;
        for (int a = dx; a < 4; ++a)
            for (int b = dy; b < 4; ++b) {
                double f = c[a][b];
                for (int k = 0; k < dx; ++k)
                    f *= a - k;
                for (int k = 0; k < dy; ++k)
                    f *= b - k;
                s += f * std::pow(p.x(), a - dx) * std::pow(p.y(), b - dy);
            }
        return s;
    }
    Vec2 w(const Vec2& p) const { return {eval(cu, p, 0, 0), eval(cv, p, 0, 0)}; }
};

double maxAbs(const Mat2& m) { return m.cwiseAbs().maxCoeff(); }

double curvatureGap(const WindCurvature& a, const WindCurvature& b)
{
    return std::max({std::abs(a.uxx - b.uxx), std::abs(a.uxy - b.uxy), std::abs(a.uyy - b.uyy), std::abs(a.vxx - b.vxx),
                     std::abs(a.vxy - b.vxy), std::abs(a.vyy - b.vyy)});
}

} // namespace

TEST_CASE("Gridded wind: a bicubic polynomial is reproduced exactly, with its first and second derivatives",
          "[core][fields][gridded]")
{
    // The clamped cubic spline reproduces cubics, and the end slopes' fourth-order differences are
    // exact for them: the tensor spline is the polynomial itself, everywhere in the grid.
    const Bicubic poly(7);
    const Box box{-1.5, 2.0, -1.0, 1.25};
    const GriddedWindField field(sample([&](const Vec2& p, double) { return poly.w(p); }, box, 9, 7));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(box.xMin, box.xMax), uy(box.yMin, box.yMax);
    for (int n = 0; n < 200; ++n) {
        const Vec2 p(ux(rng), uy(rng));
        Vec2 w;
        Mat2 j;
        WindCurvature c;
        field.velocityJacobianCurvature(p, 0.0, w, j, c);
        CHECK_THAT(w.x(), WithinAbs(poly.w(p).x(), 1e-11));
        CHECK_THAT(w.y(), WithinAbs(poly.w(p).y(), 1e-11));
        CHECK_THAT(j(0, 0), WithinAbs(Bicubic::eval(poly.cu, p, 1, 0), 1e-10));
        CHECK_THAT(j(0, 1), WithinAbs(Bicubic::eval(poly.cu, p, 0, 1), 1e-10));
        CHECK_THAT(j(1, 0), WithinAbs(Bicubic::eval(poly.cv, p, 1, 0), 1e-10));
        CHECK_THAT(j(1, 1), WithinAbs(Bicubic::eval(poly.cv, p, 0, 1), 1e-10));
        CHECK_THAT(c.uxx, WithinAbs(Bicubic::eval(poly.cu, p, 2, 0), 1e-9));
        CHECK_THAT(c.uxy, WithinAbs(Bicubic::eval(poly.cu, p, 1, 1), 1e-9));
        CHECK_THAT(c.uyy, WithinAbs(Bicubic::eval(poly.cu, p, 0, 2), 1e-9));
        CHECK_THAT(c.vxx, WithinAbs(Bicubic::eval(poly.cv, p, 2, 0), 1e-9));
        CHECK_THAT(c.vxy, WithinAbs(Bicubic::eval(poly.cv, p, 1, 1), 1e-9));
        CHECK_THAT(c.vyy, WithinAbs(Bicubic::eval(poly.cv, p, 0, 2), 1e-9));
    }
}

TEST_CASE("Gridded wind: a smooth wind converges at the stated orders h⁴, h³, h² and the nodes are interpolated",
          "[core][fields][gridded]")
{
    const VortexField vortex(6.0, 1.3, 0.4, -0.2);
    const Box box{-3.0, 3.0, -2.5, 2.5};
    const Wind wind = [&](const Vec2& p, double) { return vortex.velocity(p, 0.0); };
    struct Errors {
        double value = 0.0, first = 0.0, second = 0.0;
    };
    const auto errors = [&](int n) {
        const GriddedWindField field(sample(wind, box, n, n));
        Errors e;
        // Away from the edges (the one-sided end slopes' constants are larger there, the order the same).
        for (int a = 0; a <= 60; ++a)
            for (int b = 0; b <= 60; ++b) {
                const Vec2 p(-2.0 + 4.0 * a / 60.0, -1.7 + 3.4 * b / 60.0);
                Vec2 w, w0;
                Mat2 j, j0;
                WindCurvature c, c0;
                field.velocityJacobianCurvature(p, 0.0, w, j, c);
                vortex.velocityJacobianCurvature(p, 0.0, w0, j0, c0);
                e.value = std::max(e.value, (w - w0).cwiseAbs().maxCoeff());
                e.first = std::max(e.first, maxAbs(j - j0));
                e.second = std::max(e.second, curvatureGap(c, c0));
            }
        return e;
    };
    const Errors coarse = errors(41), fine = errors(81);
    INFO("value " << coarse.value << " -> " << fine.value << ", Jacobian " << coarse.first << " -> " << fine.first
                  << ", second " << coarse.second << " -> " << fine.second);
    CHECK(coarse.value / fine.value > 11.0);  // h⁴: 16
    CHECK(coarse.first / fine.first > 6.0);   // h³: 8
    CHECK(coarse.second / fine.second > 3.0); // h²: 4
    CHECK(fine.value < 1e-4 * 6.0);

    const WindGrid g = sample(wind, box, 13, 11);
    const GriddedWindField field(g);
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const Vec2 p = g.origin + Vec2(i * g.spacing.x(), j * g.spacing.y());
            const Vec2 w = field.velocity(p, 0.0);
            CHECK_THAT(w.x(), WithinAbs(g.u[g.index(i, j, 0)], 1e-12));
            CHECK_THAT(w.y(), WithinAbs(g.v[g.index(i, j, 0)], 1e-12));
        }
}

TEST_CASE("Gridded wind: C² across the cells, the derivatives are those of the values, and nothing is extrapolated",
          "[core][fields][gridded]")
{
    const JetField jet(5.0, 1.1);
    const Box box{-2.0, 2.0, -2.0, 2.0};
    const GriddedWindField field(sample([&](const Vec2& p, double) -> Vec2 { return jet.velocity(p, 0.0) + Vec2(0.3 * p.x() * p.y(), std::sin(p.x())); }, box, 12, 10));
    const double hx = box.width() / 11, hy = box.height() / 9;
    // Across a line between cells, the second derivatives jump by no more than their slope allows.
    for (int i = 1; i < 11; ++i) {
        const Vec2 node(box.xMin + i * hx, box.yMin + 3.4 * hy);
        const std::array<Vec2, 2> steps{Vec2(1e-7, 0.0), Vec2(0.0, 1e-7)};
        for (const Vec2& across : steps) {
            Vec2 w1, w2;
            Mat2 j1, j2;
            WindCurvature c1, c2;
            field.velocityJacobianCurvature(node - across, 0.0, w1, j1, c1);
            field.velocityJacobianCurvature(node + across, 0.0, w2, j2, c2);
            CHECK(curvatureGap(c1, c2) < 1e-4);
        }
    }
    // Central differences of the values and of the Jacobian.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> d(-1.8, 1.8);
    for (int n = 0; n < 50; ++n) {
        const Vec2 p(d(rng), d(rng));
        constexpr double e = 1e-5;
        Vec2 w;
        Mat2 j;
        WindCurvature c;
        field.velocityJacobianCurvature(p, 0.0, w, j, c);
        const Vec2 dx = (field.velocity(p + Vec2(e, 0), 0.0) - field.velocity(p - Vec2(e, 0), 0.0)) / (2 * e);
        const Vec2 dy = (field.velocity(p + Vec2(0, e), 0.0) - field.velocity(p - Vec2(0, e), 0.0)) / (2 * e);
        CHECK_THAT(j(0, 0), WithinAbs(dx.x(), 1e-6));
        CHECK_THAT(j(1, 0), WithinAbs(dx.y(), 1e-6));
        CHECK_THAT(j(0, 1), WithinAbs(dy.x(), 1e-6));
        CHECK_THAT(j(1, 1), WithinAbs(dy.y(), 1e-6));
        const Mat2 jx = (field.jacobian(p + Vec2(e, 0), 0.0) - field.jacobian(p - Vec2(e, 0), 0.0)) / (2 * e);
        const Mat2 jy = (field.jacobian(p + Vec2(0, e), 0.0) - field.jacobian(p - Vec2(0, e), 0.0)) / (2 * e);
        CHECK_THAT(c.uxx, WithinAbs(jx(0, 0), 1e-5));
        CHECK_THAT(c.uxy, WithinAbs(jy(0, 0), 1e-5));
        CHECK_THAT(c.uyy, WithinAbs(jy(0, 1), 1e-5));
        CHECK_THAT(c.vxx, WithinAbs(jx(1, 0), 1e-5));
        CHECK_THAT(c.vxy, WithinAbs(jy(1, 0), 1e-5));
        CHECK_THAT(c.vyy, WithinAbs(jy(1, 1), 1e-5));
    }
    CHECK(field.stationary());
    CHECK(field.covers(Vec2(2.0, -2.0), 123.0)); // a corner, at any time
    const std::array<Vec2, 4> outside{Vec2(2.001, 0.0), Vec2(-2.001, 0.0), Vec2(0.0, 2.001), Vec2(0.0, -2.001)};
    for (const Vec2& out : outside) {
        CHECK_FALSE(field.covers(out, 0.0));
        CHECK(std::isnan(field.velocity(out, 0.0).x()));
        CHECK(std::isnan(field.jacobian(out, 0.0)(0, 0)));
    }
}

TEST_CASE("Gridded wind: time layers blend linearly, ∂w/∂t is their slope, and times beyond the layers have no wind",
          "[core][fields][gridded][time]")
{
    const Box box{0.0, 4.0, 0.0, 3.0};
    const Wind wind = [](const Vec2& p, double t) { return Vec2(1.0 + 0.5 * t + 0.1 * p.x(), -0.2 * t * t + 0.05 * p.y()); };
    const GriddedWindField field(sample(wind, box, 6, 5, {1.0, 2.0, 4.0}));
    CHECK_FALSE(field.stationary());
    const Vec2 p(1.3, 2.2);
    for (const double t : {1.0, 1.25, 2.0, 3.0, 4.0}) {
        // The layers around t and the blend of their (exactly reproduced, linear in space) values.
        const double t0 = t <= 2.0 ? 1.0 : 2.0, t1 = t <= 2.0 ? 2.0 : 4.0, th = (t - t0) / (t1 - t0);
        const Vec2 expected = (1.0 - th) * wind(p, t0) + th * wind(p, t1);
        CHECK_THAT(field.velocity(p, t).x(), WithinAbs(expected.x(), 1e-12));
        CHECK_THAT(field.velocity(p, t).y(), WithinAbs(expected.y(), 1e-12));
    }
    const Vec2 slope = field.timeDerivative(p, 3.0);
    CHECK_THAT(slope.x(), WithinAbs(0.5, 1e-12));
    CHECK_THAT(slope.y(), WithinAbs(-0.2 * (16.0 - 4.0) / 2.0, 1e-12));
    CHECK(std::isnan(field.velocity(p, 0.999).x()));
    CHECK(std::isnan(field.velocity(p, 4.001).x()));
    CHECK_THAT(field.firstTime(), WithinAbs(1.0, 0.0));
    CHECK_THAT(field.lastTime(), WithinAbs(4.0, 0.0));
}

TEST_CASE("Gridded wind: a grid that is not one is refused, naming its source", "[core][fields][gridded]")
{
    const Wind calm = [](const Vec2&, double) { return Vec2::Zero(); };
    const auto refused = [](WindGrid g, DiagnosticCode code) {
        g.source = "the-file.csv";
        const std::optional<Diagnostic> problem = validateWindGrid(g);
        REQUIRE(problem);
        CHECK(problem->code == code);
        CHECK(describe(*problem).find("the-file.csv") != std::string::npos);
        CHECK_THROWS_AS(GriddedWindField(g), DiagnosticError);
    };
    const Box box{0.0, 1.0, 0.0, 1.0};
    refused(sample(calm, box, 3, 5), DiagnosticCode::WindGridTooFewNodes);
    WindGrid g = sample(calm, box, 5, 5);
    g.u[7] = kNaN;
    refused(g, DiagnosticCode::WindGridHole);
    g = sample(calm, box, 5, 5);
    g.v[12] = -1.5 * kMaxWindGridSpeed;
    refused(g, DiagnosticCode::WindGridTooStrong);
    g = sample(calm, box, 5, 5, {0.0, 1.0});
    g.times = {1.0, 1.0};
    refused(g, DiagnosticCode::WindGridTimes);
    g = sample(calm, box, 5, 5);
    g.v.pop_back();
    refused(g, DiagnosticCode::WindGridSizes);
    g = sample(calm, box, 5, 5);
    g.spacing.x() = 0.0;
    refused(g, DiagnosticCode::WindGridSpacing);
    g = sample(calm, box, 5, 5);
    g.times.clear();
    refused(g, DiagnosticCode::WindGridNoLayer);
}

TEST_CASE("Gridded wind: the solver on a sampled jet and vortex finds the analytic wind's answer", "[core][fields][gridded][solver]")
{
    struct Case {
        WindFieldPtr analytic;
        Vec2 a, b;
    };
    const std::vector<Case> cases{
        {std::make_shared<JetField>(6.0, 1.5), Vec2(-3.0, -1.0), Vec2(3.0, 0.5)},
        {std::make_shared<VortexField>(8.0, 1.2, 0.0, 0.3), Vec2(-2.5, 0.0), Vec2(2.5, 0.2)},
    };
    for (const Case& c : cases) {
        Scenario sc;
        sc.airspeed = 10.0;
        sc.start = c.a;
        sc.target = c.b;
        sc.field = c.analytic;
        const Solution exact = solve(sc);
        REQUIRE(exact);
        sc.field = std::make_shared<GriddedWindField>(
            sample([&](const Vec2& p, double t) { return c.analytic->velocity(p, t); }, Box{-6.0, 6.0, -5.0, 5.0}, 121, 101));
        const Solution gridded = solve(sc);
        REQUIRE(gridded);
        INFO(c.analytic->name() << ": " << exact.travelTime << " h analytic, " << gridded.travelTime << " h gridded; certified up to "
                                 << gridded.check.certifiedUpTo << ", grid " << gridded.check.gridTime << ", rays " << gridded.check.rays
                                 << ", cut " << gridded.check.searchCut);
        CHECK_THAT(gridded.travelTime, WithinRel(exact.travelTime, 1e-5));
        CHECK_THAT(gridded.headingAtStart, WithinAbs(exact.headingAtStart, 1e-3));
        CHECK(gridded.check.certified);
        CHECK(std::isnan(gridded.check.leavesDataAt.x()));
    }
}

TEST_CASE("Gridded wind: a route that leaves the data is set aside and the answer says where, uncertified",
          "[core][fields][gridded][solver]")
{
    // A jet whose fast lane lies beyond the data: the analytic optimum detours into it, so the data
    // (a narrow strip around A and B) cannot vouch for it.
    const auto jet = std::make_shared<JetField>(9.0, 1.0);
    Scenario sc;
    sc.airspeed = 10.0;
    sc.start = Vec2(-3.0, -0.2);
    sc.target = Vec2(3.0, 0.2);
    sc.field = jet;
    const Solution exact = solve(sc);
    REQUIRE(exact);
    const Box strip{-3.5, 3.5, -0.35, 0.35};
    REQUIRE(std::any_of(exact.best()->path.begin(), exact.best()->path.end(), [&](const PathSample& p) { return !strip.contains(p.position()); }));
    const auto data = std::make_shared<GriddedWindField>(sample([&](const Vec2& p, double t) { return jet->velocity(p, t); }, strip, 71, 15));
    sc.field = data;
    const Solution s = solve(sc);
    INFO(describe(s.diagnostic) << "; leaves at " << s.check.leavesDataAt.transpose());
    CHECK_FALSE(s.check.certified);
    REQUIRE(isFinite(s.check.leavesDataAt));
    // Where it leaves is on the strip's edge (to a path sample's spacing) and outside it.
    CHECK_FALSE(data->covers(s.check.leavesDataAt, s.check.leavesDataTime));
    CHECK(std::abs(std::abs(s.check.leavesDataAt.y()) - 0.35) < 0.05);
    // Either a slower route within the strip, with the continued wind's lower bound below it, or
    // none, saying why.
    if (s) {
        CHECK(s.check.lowerBound <= s.travelTime * (1 + 1e-9));
        for (const Extremal& e : s.candidates)
            for (const PathSample& p : e.path)
                CHECK(data->covers(p.position(), p.t));
        CHECK(s.travelTime >= exact.travelTime * (1 - 1e-6)); // confined routes are no faster than the free optimum
    } else {
        CHECK(s.diagnostic.code == DiagnosticCode::WindRouteLeavesData);
        CHECK(describe(s.diagnostic).find("leaves the wind data") != std::string::npos);
    }
}
