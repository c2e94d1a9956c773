#include "zermelo/contour.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;

TEST_CASE("Contour: isolines of a cone are circles", "[core][contour]")
{
    const int n = 81;
    const double x0 = -2.0, dx = 4.0 / (n - 1);
    std::vector<double> values(static_cast<std::size_t>(n) * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            values[static_cast<std::size_t>(j) * n + i] = std::hypot(x0 + i * dx, x0 + j * dx);
    const double level = GENERATE(0.5, 1.0, 1.7);
    const Isoline line = isoline(values, n, n, x0, x0, dx, dx, level);
    REQUIRE(line.segments.size() > 20);
    double length = 0.0;
    for (const auto& s : line.segments) {
        CHECK(s[0].norm() == Approx(level).margin(0.01));
        CHECK(s[1].norm() == Approx(level).margin(0.01));
        length += (s[1] - s[0]).norm();
    }
    CHECK(length == Approx(2.0 * kPi * level).epsilon(0.01));
}

TEST_CASE("Contour: NaN cells are skipped, nice levels are round", "[core][contour]")
{
    std::vector<double> values{0.0, 1.0, std::nan(""), 0.0, 1.0, 2.0, 0.0, 1.0, 2.0};
    const Isoline line = isoline(values, 3, 3, 0.0, 0.0, 1.0, 1.0, 0.5);
    for (const auto& s : line.segments) {
        CHECK(std::isfinite(s[0].x()));
        CHECK(std::isfinite(s[1].y()));
    }
    CHECK(line.segments.size() == 2); // the two complete cells of the left column; the NaN cell is skipped
    const auto levels = niceLevels(0.93, 8);
    REQUIRE(!levels.empty());
    CHECK(levels.size() >= 4);
    CHECK(levels.size() <= 8);
    CHECK(levels.front() == Approx(0.2)); // step 0.2: the round step nearest above 0.93 / 8
    CHECK(levels.back() == Approx(0.8));
    CHECK(niceLevels(std::nan(""), 5).empty());
}
