// The rays of the front search: extremals from the origin with their Jacobi fields, sampled at the
// search's common times (not part of the public API).
#pragma once

#include "search/front_cells.hpp"
#include "numerics/sampled_integration.hpp"
#include "numerics/steppers.hpp"

#include "zermelo/numerics/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace zermelo::detail {

/// What every stage of one front search shares: the two points, the airspeed, the wind bound, the
/// common times t_k = k·Δt at which every ray is sampled, and the current horizon H of iterative
/// deepening (the cells up to H are resolved before the rays go on). Built by the search from its
/// request (front_search.cpp); a test may fill one in by hand.
struct FrontFrame {
    Vec2 origin;                  ///< where the rays start: A, or B for a backward search (km)
    Vec2 goal;                    ///< the point they must reach: B, or A (km)
    double direction = 1.0;       ///< +1: forward in time from A; −1: backward from B (t = time-to-go)
    double clock = 0.0;           ///< the clock time at the origin (h): the departure (forward searches only for a wind that changes with time)
    double airspeed = 10.0;       ///< V (km/h)
    double goalDistance = 1.0;    ///< |goal − origin| (km), > 0
    double originWind = 0.0;      ///< |w(origin)| (km/h; 0 where not finite): the first step's scale
    double windBound = 0.0;       ///< W of the pruning radius (V + W)(H − t) (km/h)
    double horizon = 1.0;         ///< T: the longest flight looked at (h)
    int steps = 256;              ///< samples of the whole horizon: t_k = k·Δt for k ≤ steps, t_steps = T
    double dt = 0.0;              ///< Δt = T / steps (h)
    int currentHorizonSample = 0; ///< k of the current horizon: H = t_k
    double currentHorizon = 0.0;  ///< H (h), ≤ T
    double acceptMiss = 0.0;      ///< Newton accepts a root that misses the goal by at most this (km)
    double tightMiss = 0.0;       ///< and stops iterating below this (km)
    std::size_t maxSteps = 20000; ///< steps of one integration (a ray, a shot)
    double fineRelTol = 1e-12;    ///< relative tolerance of Newton's final shots
    FrontTuning tuning;

    /// Sets the current horizon to the time of sample k (at most the last: then exactly T).
    void setCurrentHorizon(int k)
    {
        currentHorizonSample = std::min(steps, k);
        currentHorizon = currentHorizonSample == steps ? horizon : currentHorizonSample * dt;
    }

    /// R(t) = (V + W)(H − t) + 0.01 |goal − origin|: a ray farther than R(t) from the goal at time t
    /// cannot reach it by the horizon H, at most V + W faster than the goal comes nearer.
    double pruningRadius(double t) const { return (airspeed + windBound) * (currentHorizon - t) + 0.01 * goalDistance; }
};

using RayStepper = DenseDopri5Of<JacobiState, JacobiErrorChecker>;

/// One ray of the front: the extremal from the origin with one initial heading, sampled at the
/// common times t_k = k·Δt, k = 0, 1, …, until the horizon, a failure, or until it is so far
/// from the goal that it cannot come back before the horizon. (Each on cache lines of its own:
/// neighbours in a search's rays are traced by different threads at once, and a ray writes its
/// vectors' ends at every sample.)
struct alignas(64) Ray {
    enum class End { Horizon, Far, Failed };
    double beta = 0.0;                 ///< the initial heading (rad)
    std::vector<FrontSample> samples;  ///< x and ∂x/∂β at t_0, t_1, …
    std::vector<double> timeCurvature; ///< second difference in time at each sample (the ends take their neighbour's)
    std::vector<double> reach, spread; ///< |x − origin| and |∂x/∂β| at each sample
    End end = End::Failed;
    std::unique_ptr<RayStepper> stepper; ///< to go on from where the ray stopped (a small Ray to move)
    std::size_t steps = 0;             ///< integration steps taken
    int home = 0; ///< the pool's thread that traces it and judges the cells from it (TaskPool::run)
};

/// Fills in what the cells need of the samples added since the last call: reach and spread, and
/// the second differences in time (the previous last sample's too, which had no right neighbour).
inline void measureRay(Ray& ray, const Vec2& origin)
{
    const auto& s = ray.samples;
    const std::size_t n = s.size(), from = ray.reach.size();
    ray.timeCurvature.resize(n, 0.0);
    ray.reach.resize(n);
    ray.spread.resize(n);
    for (std::size_t k = from; k < n; ++k) {
        ray.reach[k] = (s[k].x - origin).norm();
        ray.spread[k] = s[k].dx.norm();
    }
    for (std::size_t k = from > 1 ? from - 1 : 1; k + 1 < n; ++k)
        ray.timeCurvature[k] = secondDifference(s[k - 1].x, s[k].x, s[k + 1].x);
    if (n >= 3) {
        ray.timeCurvature[0] = ray.timeCurvature[1];
        ray.timeCurvature[n - 1] = ray.timeCurvature[n - 2];
    }
}

/// The rays stage: traces a ray, the extremal with its Jacobi field (JacobiRhs) by Dormand–Prince
/// 5(4) with dense output at the frame's common times (integrateSampled), up to the current
/// horizon; and goes on with a ray that stopped there (or ended far) when the horizon grows. A ray
/// whose integration fails (a singular wind) ends Failed. Field is WindField or one of its
/// final classes.
template <class Field>
class RayTracer {
public:
    RayTracer(const Field& field, const FrontFrame& frame) : m_field(field), m_frame(frame) {}

    /// Traces the ray (a new one: only beta set) or goes on tracing it up to the current horizon.
    /// With allowFar, a ray that gets farther from the goal than the pruning radius stops there
    /// (End::Far) and may go on later; without, it is traced to the horizon whatever its distance.
    void trace(Ray& ray, bool allowFar) const
    {
        const FrontFrame& f = m_frame;
        const JacobiRhs<Field> rhs{&m_field, f.airspeed, f.direction, f.clock};
        if (!ray.stepper) {
            ray.stepper = std::make_unique<RayStepper>(denseDopri5<JacobiState, JacobiErrorChecker>(
                f.tuning.rayRelTol * 0.01 * std::max(f.goalDistance, 1e-3), f.tuning.rayRelTol));
            const JacobiState s0{f.origin.x(), f.origin.y(), std::cos(ray.beta), std::sin(ray.beta), 0.0, 0.0, 1.0};
            ray.stepper->initialize(s0, 0.0, std::min(f.dt, 0.05 * f.goalDistance / (f.airspeed + f.originWind)));
            // Room for the whole horizon at once: a ray that goes on does not reallocate (nor
            // take the allocator's lock while other threads trace theirs).
            for (auto* v : {&ray.timeCurvature, &ray.reach, &ray.spread})
                v->reserve(static_cast<std::size_t>(f.steps) + 1);
            ray.samples.reserve(static_cast<std::size_t>(f.steps) + 1);
            ray.samples.push_back({f.origin, Vec2::Zero()});
        }
        follow(ray, rhs, allowFar);
        measureRay(ray, f.origin);
    }

private:
    void follow(Ray& ray, const JacobiRhs<Field>& rhs, bool allowFar) const
    {
        const FrontFrame& f = m_frame;
        int next = static_cast<int>(ray.samples.size());
        const auto sampleTime = [&](int k) { return k == f.steps ? f.horizon : k * f.dt; };
        const auto sample = [&](int k, double, const JacobiState& s) {
            ray.samples.push_back({{s[0], s[1]}, {s[4], s[5]}});
            return allowFar && (Vec2(s[0], s[1]) - f.goal).norm() > f.pruningRadius(k * f.dt) && k < f.currentHorizonSample;
        };
        switch (integrateSampled(*ray.stepper, rhs, next, f.currentHorizonSample, sampleTime, ray.steps, f.maxSteps, sample,
                                 [](double, const JacobiState&) {})) {
        case SampledEnd::Done:
            ray.end = Ray::End::Horizon;
            if (f.currentHorizonSample == f.steps)
                ray.stepper.reset(); // the last horizon: nothing to go on to
            break;
        case SampledEnd::Stopped:
            ray.end = Ray::End::Far;
            break;
        case SampledEnd::Failed:
            ray.end = Ray::End::Failed;
            ray.stepper.reset();
            break;
        }
    }

    const Field& m_field;
    const FrontFrame& m_frame;
};

} // namespace zermelo::detail
