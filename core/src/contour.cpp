#include "zermelo/contour.hpp"

#include <cmath>

namespace zermelo {

Isoline isoline(const std::vector<double>& values, int nx, int ny, double x0, double y0, double dx, double dy,
                double level)
{
    Isoline out;
    out.level = level;
    const auto at = [&](int i, int j) { return values[static_cast<std::size_t>(j) * nx + i]; };
    // Corners in counter-clockwise order: 0 = (i, j), 1 = (i+1, j), 2 = (i+1, j+1), 3 = (i, j+1).
    for (int j = 0; j + 1 < ny; ++j) {
        for (int i = 0; i + 1 < nx; ++i) {
            const double v[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
            if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) || !std::isfinite(v[3]))
                continue;
            const Vec2 p[4] = {{x0 + i * dx, y0 + j * dy},
                               {x0 + (i + 1) * dx, y0 + j * dy},
                               {x0 + (i + 1) * dx, y0 + (j + 1) * dy},
                               {x0 + i * dx, y0 + (j + 1) * dy}};
            int code = 0;
            for (int k = 0; k < 4; ++k)
                if (v[k] >= level)
                    code |= 1 << k;
            if (code == 0 || code == 15)
                continue;
            // Crossing on edge k (between corner k and k+1), linearly interpolated.
            const auto cross = [&](int k) {
                const int a = k, b = (k + 1) % 4;
                const double s = (level - v[a]) / (v[b] - v[a]);
                return Vec2(p[a] + s * (p[b] - p[a]));
            };
            const auto seg = [&](int e1, int e2) { out.segments.push_back({cross(e1), cross(e2)}); };
            const bool centreHigh = (v[0] + v[1] + v[2] + v[3]) / 4.0 >= level;
            switch (code) {
            case 1: case 14: seg(3, 0); break;
            case 2: case 13: seg(0, 1); break;
            case 3: case 12: seg(3, 1); break;
            case 4: case 11: seg(1, 2); break;
            case 6: case 9: seg(0, 2); break;
            case 7: case 8: seg(2, 3); break;
            case 5:
                if (centreHigh) { seg(0, 1); seg(2, 3); } else { seg(3, 0); seg(1, 2); }
                break;
            case 10:
                if (centreHigh) { seg(3, 0); seg(1, 2); } else { seg(0, 1); seg(2, 3); }
                break;
            default: break;
            }
        }
    }
    return out;
}

std::vector<double> niceLevels(double maxValue, int count)
{
    std::vector<double> out;
    if (!(maxValue > 0.0) || !std::isfinite(maxValue) || count < 1)
        return out;
    const double raw = maxValue / count;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = 10.0 * mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    for (double l = step; l < maxValue && out.size() < 64; l += step)
        out.push_back(l);
    return out;
}

} // namespace zermelo
