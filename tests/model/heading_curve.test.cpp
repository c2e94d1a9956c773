// The time plot's heading (ui/model/heading_curve.h): continuous through ±180°, in the range the
// results print β_A and β_B in, as far as continuity allows.
#include "heading_curve.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;

namespace {

/// A path whose heading turns linearly from `fromDeg` to `toDeg` (degrees, unwrapped) over 1 h.
std::vector<PathSample> turning(double fromDeg, double toDeg, int n = 101)
{
    std::vector<PathSample> path;
    for (int k = 0; k < n; ++k) {
        const double f = static_cast<double>(k) / (n - 1);
        const double deg = fromDeg + f * (toDeg - fromDeg);
        path.push_back({f, 0.0, 0.0, wrapAngleSigned(deg * kPi / 180.0)});
    }
    return path;
}

double wrappedDegrees(double rad) { return wrapAngleSigned(rad) * 180.0 / kPi; }

} // namespace

TEST_CASE("Heading curve: continuous, and in the results' range as far as continuity allows", "[model][heading]")
{
    SECTION("a turn that stays inside (-180°, 180°] is drawn as it is")
    {
        const auto d = headingCurveDegrees(turning(-40.0, 120.0));
        CHECK(d.front() == Approx(-40.0));
        CHECK(d.back() == Approx(120.0));
    }
    SECTION("a turn through 180° that flies mostly beyond it ends at β_B as the results print it")
    {
        const auto path = turning(170.0, 209.0);
        const auto d = headingCurveDegrees(path);
        for (std::size_t k = 1; k < d.size(); ++k)
            CHECK(std::abs(d[k] - d[k - 1]) < 1.0); // no jump
        CHECK(d.back() == Approx(wrappedDegrees(path.back().beta)));
        CHECK(d.back() == Approx(-151.0));
        CHECK(d.front() == Approx(-190.0));
    }
    SECTION("one that flies mostly before 180° keeps β_A as printed")
    {
        const auto path = turning(150.0, 190.0);
        const auto d = headingCurveDegrees(path);
        CHECK(d.front() == Approx(wrappedDegrees(path.front().beta)));
        CHECK(d.back() == Approx(190.0));
    }
    SECTION("the same downwards through -180°")
    {
        const auto path = turning(-170.0, -215.0);
        const auto d = headingCurveDegrees(path);
        CHECK(d.back() == Approx(wrappedDegrees(path.back().beta)));
        CHECK(d.back() == Approx(145.0));
    }
    SECTION("no samples, one sample")
    {
        CHECK(headingCurveDegrees({}).empty());
        const auto one = headingCurveDegrees({{0.0, 1.0, 1.0, 3.0}});
        REQUIRE(one.size() == 1);
        CHECK(one.front() == Approx(3.0 * 180.0 / kPi));
    }
}
