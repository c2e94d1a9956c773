// Helpers shared by the core tests: written once here, independent of the code under test.
#pragma once

#include "zermelo/base/scenario.hpp"
#include "zermelo/base/solution.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>

namespace zermelo::test {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

/// Difference of two angles reduced to (−π, π], computed without the library's helpers.
inline double angleDiff(double a, double b) { return std::atan2(std::sin(a - b), std::cos(a - b)); }

/// A scenario in `field` with B at `target` and A at B + (1, 0.5) km.
inline Scenario scenarioWith(WindFieldPtr field, Vec2 target = {0.0, 0.0}, double airspeed = 10.0)
{
    Scenario s;
    s.field = std::move(field);
    s.target = target;
    s.start = target + Vec2(1.0, 0.5);
    s.airspeed = airspeed;
    return s;
}

// Smallest positive root T of |d − w T| = V T, d = B − P (the straight flight in a uniform wind),
// or NaN: (|w|² − V²) T² − 2 (d·w) T + |d|² = 0.
inline double uniformTime(const Vec2& p, const Vec2& b, double v, const Vec2& w)
{
    const Vec2 d = b - p;
    const double qa = w.squaredNorm() - v * v, qb = -2.0 * d.dot(w), qc = d.squaredNorm();
    if (std::abs(qa) < 1e-14)
        return qb < 0.0 ? -qc / qb : kNaN;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0)
        return kNaN;
    const double r1 = (-qb - std::sqrt(disc)) / (2.0 * qa), r2 = (-qb + std::sqrt(disc)) / (2.0 * qa);
    const double lo = std::min(r1, r2), hi = std::max(r1, r2);
    return lo > 0.0 ? lo : (hi > 0.0 ? hi : kNaN);
}

/// The returned path is a time-optimal extremal from A to B: it starts at A, ends at B, its finite
/// differences satisfy x' = V e_β + w and Zermelo's equation (written out here), H = 1 + λ·f = 0
/// with λ = −e_β/(V + w·e_β) > 0-denominator, and for fields independent of x the conserved
/// momentum λ_x stays constant.
inline void checkExtremalPath(const WindField& field, double V, const Extremal& e, const Vec2& A, const Vec2& B,
                              bool xInvariant = false)
{
    const auto& path = e.path;
    REQUIRE(path.size() >= 3);
    const double d0 = (B - A).norm();
    CHECK(path.front().t == 0.0);
    CHECK_THAT(path.front().x, WithinAbs(A.x(), 1e-12 * (1.0 + A.norm())));
    CHECK_THAT(path.front().y, WithinAbs(A.y(), 1e-12 * (1.0 + A.norm())));
    CHECK_THAT((path.front().position() - A).norm(), WithinAbs(0.0, 1e-12 * (1.0 + A.norm())));
    CHECK_THAT(path.back().t, WithinRel(e.time, 1e-12));
    CHECK_THAT((path.back().position() - B).norm(), WithinAbs(0.0, 1e-6 * d0));
    CHECK(e.miss <= 1e-6 * d0);
    double lambdaX0 = 0.0;
    for (std::size_t k = 0; k < path.size(); ++k) {
        const PathSample& s = path[k];
        const Vec2 p = s.position();
        const Vec2 eb(std::cos(s.beta), std::sin(s.beta));
        const Vec2 w = field.velocity(p, kStationaryTime);
        const double denom = V + w.dot(eb);
        REQUIRE(denom > 0.0); // the minimum principle
        const Vec2 lambda = -eb / denom;
        const Vec2 f = V * eb + w;
        CHECK_THAT(1.0 + lambda.dot(f), WithinAbs(0.0, 1e-12));
        if (xInvariant) {
            if (k == 0)
                lambdaX0 = lambda.x();
            CHECK_THAT(lambda.x(), WithinAbs(lambdaX0, 1e-7 * std::abs(lambdaX0) + 1e-12));
        }
        if (k > 0) {
            CHECK(s.t > path[k - 1].t);
        }
        if (k > 0 && k + 1 < path.size()) {
            const PathSample& a = path[k - 1];
            const PathSample& b = path[k + 1];
            const double dt = b.t - a.t;
            const Mat2 J = field.jacobian(p, kStationaryTime);
            const double sn = eb.y(), cs = eb.x();
            const double rate = J(1, 0) * sn * sn + (J(0, 0) - J(1, 1)) * sn * cs - J(0, 1) * cs * cs;
            // Central differences over ±δ, δ = dt/2: error δ²/6 · (third derivative), bounded by
            // δ²·(V + |w|)·(1 + |J|)² for the position and δ²·(1 + |J|)³ for the heading.
            const double d2 = 0.25 * dt * dt, j1 = 1.0 + J.norm();
            const double tolX = 1e-3 * (V + w.norm()) + d2 * (V + w.norm()) * j1 * j1;
            CHECK_THAT((b.x - a.x) / dt, WithinAbs(f.x(), tolX));
            CHECK_THAT((b.y - a.y) / dt, WithinAbs(f.y(), tolX));
            CHECK_THAT(angleDiff(b.beta, a.beta) / dt, WithinAbs(rate, 1e-3 * j1 + d2 * j1 * j1 * j1));
        }
    }
}

/// A wind that counts its evaluations (every call of any of its methods) and raises a flag once
/// they reach a number: a cancellation at a point of the work rather than of the clock, the same
/// on every machine, and a measure of the work done after it.
class CountingField final : public WindField {
public:
    CountingField(WindFieldPtr inner, std::atomic<bool>* flag, std::int64_t raiseAt)
        : m_inner(std::move(inner)), m_flag(flag), m_raiseAt(raiseAt)
    {
    }
    Vec2 velocity(const Vec2& p, double t) const override
    {
        count();
        return m_inner->velocity(p, t);
    }
    Mat2 jacobian(const Vec2& p, double t) const override
    {
        count();
        return m_inner->jacobian(p, t);
    }
    void velocityAndJacobian(const Vec2& p, double t, Vec2& w, Mat2& j) const override
    {
        count();
        m_inner->velocityAndJacobian(p, t, w, j);
    }
    void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const override
    {
        count();
        m_inner->velocityJacobianCurvature(p, t, w, j, c);
    }
    Vec2 timeDerivative(const Vec2& p, double t) const override
    {
        count();
        return m_inner->timeDerivative(p, t);
    }
    bool stationary() const override { return m_inner->stationary(); }
    std::string name() const override { return m_inner->name(); }
    ParameterMap parameters() const override { return m_inner->parameters(); }
    /// The evaluations so far.
    std::int64_t evaluations() const { return m_count.load(); }

private:
    void count() const
    {
        if (m_count.fetch_add(1, std::memory_order_relaxed) + 1 == m_raiseAt)
            m_flag->store(true);
    }
    WindFieldPtr m_inner;
    std::atomic<bool>* m_flag;
    std::int64_t m_raiseAt;
    mutable std::atomic<std::int64_t> m_count{0};
};

} // namespace zermelo::test
