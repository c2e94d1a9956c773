/// Isolines of a gridded scalar field by marching squares, and "nice" contour levels.
#pragma once

#include "zermelo/types.hpp"

#include <array>
#include <vector>

namespace zermelo {

/// The pieces of one isoline: straight segments between points on cell edges (km).
struct Isoline {
    double level = 0.0;
    std::vector<std::array<Vec2, 2>> segments;
};

/// Marching squares over values[j * nx + i] sampled at points (x0 + i·dx, y0 + j·dy).
/// Cells with a NaN corner are skipped; saddles are resolved by the cell-centre average.
Isoline isoline(const std::vector<double>& values, int nx, int ny, double x0, double y0, double dx, double dy,
                double level);

/// About `count` round levels (1, 2, 2.5, 5 × 10^k steps) in (0, maxValue).
std::vector<double> niceLevels(double maxValue, int count);

} // namespace zermelo
