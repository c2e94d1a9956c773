// A direct transcription of Zermelo's problem for the tests: the path from P to B as a polygon of
// N straight legs whose corners are free, each leg flown holding the heading that cancels the
// cross wind, its time ∫ dl / g by Gauss–Legendre quadrature, and the corners moved by BFGS to
// the least total time. It knows nothing of Zermelo's equation, of extremals, Jacobi fields or
// fans: what it returns is the time of a path that can really be flown (to the quadrature's
// accuracy), so an upper bound of the optimum that converges to it as the legs refine (O(1/N²)
// for a smooth optimal path). Stationary winds only.
#pragma once

#include "zermelo/fields/wind_field.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace zermelo::test {

class Transcription {
public:
    Transcription(const WindField& field, double airspeed) : m_field(field), m_v(airspeed) {}

    /// The time of one straight leg p → q, or +∞ where the wind leaves no way along it (the cross
    /// wind at least V, or the ground speed not positive, at a quadrature node).
    double legTime(const Vec2& p, const Vec2& q) const
    {
        // Five-point Gauss–Legendre on [0, 1]: exact for polynomials of degree 9.
        static constexpr double kNodes[5] = {0.046910077030668, 0.230765344947158, 0.5, 0.769234655052842, 0.953089922969332};
        static constexpr double kWeights[5] = {0.118463442528095, 0.239314335249683, 0.284444444444444, 0.239314335249683, 0.118463442528095};
        const Vec2 d = q - p;
        const double length = d.norm();
        if (length == 0.0)
            return 0.0;
        const Vec2 e = d / length;
        double sum = 0.0;
        for (int k = 0; k < 5; ++k) {
            const Vec2 w = m_field.velocity(p + kNodes[k] * d, 0.0);
            const double along = w.dot(e), across = w.x() * e.y() - w.y() * e.x();
            const double room = m_v * m_v - across * across;
            if (!(room > 0.0))
                return kInf;
            const double g = along + std::sqrt(room);
            if (!(g > 1e-9 * m_v))
                return kInf;
            sum += kWeights[k] / g;
        }
        return length * sum;
    }

    /// The time of the polygon (its first and last corners fixed).
    double pathTime(const std::vector<Vec2>& corners) const
    {
        double t = 0.0;
        for (std::size_t k = 1; k < corners.size(); ++k)
            t += legTime(corners[k - 1], corners[k]);
        return t;
    }

    /// The polygon `guess` resampled to `firstLegs` legs of equal length, then its inner corners
    /// moved to the least time, the legs doubled and moved again until they reach `legs`. Returns
    /// the corners (their time: pathTime). A guess that cannot be flown is returned as it is.
    std::vector<Vec2> optimise(const std::vector<Vec2>& guess, int legs, int firstLegs = 8) const
    {
        int n = std::min(legs, firstLegs);
        std::vector<Vec2> path = resample(guess, n);
        if (!std::isfinite(pathTime(path)))
            path = resample(guess, legs);
        for (;;) {
            if (!std::isfinite(pathTime(path)))
                return path;
            descend(path);
            if (n >= legs)
                return path;
            n = std::min(legs, 2 * n);
            path = resample(path, n);
        }
    }

    /// Points spaced equally in arc length along the polygon, `legs` + 1 of them.
    static std::vector<Vec2> resample(const std::vector<Vec2>& path, int legs)
    {
        std::vector<double> s(path.size(), 0.0);
        for (std::size_t k = 1; k < path.size(); ++k)
            s[k] = s[k - 1] + (path[k] - path[k - 1]).norm();
        std::vector<Vec2> out;
        out.reserve(static_cast<std::size_t>(legs) + 1);
        std::size_t seg = 1;
        for (int m = 0; m <= legs; ++m) {
            const double target = s.back() * m / legs;
            while (seg + 1 < path.size() && s[seg] < target)
                ++seg;
            const double span = s[seg] - s[seg - 1];
            const double f = span > 0.0 ? std::clamp((target - s[seg - 1]) / span, 0.0, 1.0) : 0.0;
            out.push_back(path[seg - 1] + f * (path[seg] - path[seg - 1]));
        }
        out.front() = path.front();
        out.back() = path.back();
        return out;
    }

private:
    static constexpr double kInf = std::numeric_limits<double>::infinity();

    // The objective BFGS minimises: the flight time plus a small penalty on uneven legs, which
    // pins the corners' slide along the path (the time alone hardly depends on it). The answer's
    // time is pathTime, without the penalty.
    // 1 + 1e-7·Σ (l/mean − 1)² over the leg lengths l, from their sum and sum of squares:
    // Σ (l/m − 1)² = Σl²/m² − 2 Σl/m + n with m = Σl/n.
    static double penalty(double sum, double sumSquares, double n)
    {
        const double mean = sum / n;
        return 1.0 + 1e-7 * std::max(0.0, sumSquares / (mean * mean) - 2.0 * sum / mean + n);
    }

    double objective(const std::vector<Vec2>& c) const
    {
        const double t = pathTime(c);
        if (!std::isfinite(t))
            return kInf;
        double sum = 0.0, sumSquares = 0.0;
        for (std::size_t k = 1; k < c.size(); ++k) {
            const double l = (c[k] - c[k - 1]).norm();
            sum += l;
            sumSquares += l * l;
        }
        return t * penalty(sum, sumSquares, static_cast<double>(c.size() - 1));
    }

    // By central differences, each corner moving only its two legs' times and lengths.
    Eigen::VectorXd gradient(std::vector<Vec2>& c, double step) const
    {
        const std::size_t inner = c.size() - 2;
        const double n = static_cast<double>(c.size() - 1);
        std::vector<double> legs(c.size() - 1), lengths(c.size() - 1);
        double total = 0.0, sum = 0.0, sumSquares = 0.0;
        for (std::size_t k = 1; k < c.size(); ++k) {
            total += legs[k - 1] = legTime(c[k - 1], c[k]);
            sum += lengths[k - 1] = (c[k] - c[k - 1]).norm();
            sumSquares += lengths[k - 1] * lengths[k - 1];
        }
        const auto moved = [&](std::size_t k) {
            const double a = (c[k] - c[k - 1]).norm(), b = (c[k + 1] - c[k]).norm();
            const double s = sum - lengths[k - 1] - lengths[k] + a + b;
            const double s2 = sumSquares - lengths[k - 1] * lengths[k - 1] - lengths[k] * lengths[k] + a * a + b * b;
            return (total - legs[k - 1] - legs[k] + legTime(c[k - 1], c[k]) + legTime(c[k], c[k + 1])) * penalty(s, s2, n);
        };
        Eigen::VectorXd g(2 * static_cast<Eigen::Index>(inner));
        for (std::size_t k = 1; k <= inner; ++k)
            for (int a = 0; a < 2; ++a) {
                const double keep = c[k][a];
                c[k][a] = keep + step;
                const double plus = moved(k);
                c[k][a] = keep - step;
                const double minus = moved(k);
                c[k][a] = keep;
                g[2 * static_cast<Eigen::Index>(k - 1) + a] =
                    std::isfinite(plus) && std::isfinite(minus) ? (plus - minus) / (2.0 * step) : 0.0;
            }
        return g;
    }

    static void apply(std::vector<Vec2>& c, const std::vector<Vec2>& from, const Eigen::VectorXd& x)
    {
        for (std::size_t k = 1; k + 1 < c.size(); ++k)
            c[k] = from[k] + Vec2(x[2 * static_cast<Eigen::Index>(k - 1)], x[2 * static_cast<Eigen::Index>(k - 1) + 1]);
    }

    // BFGS on the inner corners with a backtracking (Armijo) line search, bounded by iterations.
    void descend(std::vector<Vec2>& c) const
    {
        if (c.size() < 3)
            return;
        const double scale = (c.back() - c.front()).norm() + 1e-12;
        const double step = 1e-6 * scale;
        const Eigen::Index n = 2 * static_cast<Eigen::Index>(c.size() - 2);
        Eigen::MatrixXd h = Eigen::MatrixXd::Identity(n, n) * (scale * scale * 1e-2);
        double f = objective(c);
        Eigen::VectorXd g = gradient(c, step);
        for (int it = 0; it < 400 && g.norm() * scale > 1e-9 * f; ++it) {
            Eigen::VectorXd dir = -h * g;
            if (dir.dot(g) >= 0.0) { // lost its way: start the curvature again
                h = Eigen::MatrixXd::Identity(n, n) * (scale * scale * 1e-2);
                dir = -h * g;
            }
            const std::vector<Vec2> from = c;
            double a = 1.0, fa = kInf;
            for (int back = 0; back < 40; ++back, a *= 0.5) {
                apply(c, from, a * dir);
                fa = objective(c);
                if (fa <= f + 1e-4 * a * dir.dot(g))
                    break;
            }
            if (!(fa < f)) { // no descent found: keep the last corners
                c = from;
                return;
            }
            const Eigen::VectorXd sStep = a * dir;
            const Eigen::VectorXd g1 = gradient(c, step);
            const Eigen::VectorXd y = g1 - g;
            const double sy = sStep.dot(y);
            if (sy > 1e-300) {
                const Eigen::VectorXd hy = h * y;
                const double yhy = y.dot(hy);
                h += ((sy + yhy) / (sy * sy)) * (sStep * sStep.transpose()) - (hy * sStep.transpose() + sStep * hy.transpose()) / sy;
            }
            const bool stalled = f - fa <= 1e-12 * f;
            f = fa;
            g = g1;
            if (stalled)
                return;
        }
    }

    const WindField& m_field;
    double m_v;
};

} // namespace zermelo::test
