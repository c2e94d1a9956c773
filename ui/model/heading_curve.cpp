#include "heading_curve.h"

#include <cmath>
#include <cstdlib>

namespace zermelo::model {

namespace {

/// The time the curve spends outside (−180°, 180°] when shifted by `shift` degrees: each piece
/// between samples counted by its midpoint.
double timeOutside(const std::vector<PathSample>& path, const std::vector<double>& degrees, double shift)
{
    double out = 0.0;
    for (std::size_t k = 0; k + 1 < degrees.size(); ++k) {
        const double mid = 0.5 * (degrees[k] + degrees[k + 1]) + shift;
        if (mid <= -180.0 || mid > 180.0)
            out += path[k + 1].t - path[k].t;
    }
    return out;
}

} // namespace

std::vector<double> headingCurveDegrees(const std::vector<PathSample>& path)
{
    std::vector<double> degrees;
    degrees.reserve(path.size());
    double prev = 0.0;
    for (std::size_t k = 0; k < path.size(); ++k) {
        double b = wrapAngleSigned(path[k].beta);
        if (k > 0)
            b += kTwoPi * std::round((prev - b) / kTwoPi); // the branch nearest the previous sample
        prev = b;
        degrees.push_back(b * 180.0 / kPi);
    }
    // The unwrapped curve starts in (−180°, 180°]; a turn of more than a few full circles is not
    // an airship's, so shifts up to two circles either way suffice.
    int best = 0;
    double bestOutside = timeOutside(path, degrees, 0.0);
    for (const int k : {-1, 1, -2, 2}) {
        const double outside = timeOutside(path, degrees, 360.0 * k);
        if (outside < bestOutside - 1e-12 * (path.empty() ? 1.0 : std::abs(path.back().t) + 1.0)) {
            best = k;
            bestOutside = outside;
        }
    }
    for (double& d : degrees)
        d += 360.0 * best;
    return degrees;
}

} // namespace zermelo::model
