// The grid in a wind that changes with time: one straight segment flown from a clock time (not
// part of the public API; core/MATH.md § The grid in time).
#pragma once

#include "zermelo/fields/wind_field.hpp"

#include <cstdint>

namespace zermelo::detail {

/// The time (h) the airship takes along the straight segment p0 → p1 when it leaves p0 at the
/// clock time `clock` and holds the heading that cancels the cross wind, the clock advancing along
/// the way: τ(L) of dτ/ds = 1/g(p0 + s·e, clock + τ), τ(0) = 0, with g = w·e + √(V² − (w·n)²), by
/// the classical Runge–Kutta method in s with `substeps` (≥ 1) equal steps, each halved (down to
/// L/64) where the wind changes fast against it (h·|∂(1/g)/∂t| > 1/4 at its start, or, where the
/// clock changes its stages, its two halves differing by more than 1e-4 of its time). Infinity where the wind leaves no way along e at one of the evaluations (|w·n| ≥ V,
/// g ≤ 1e-9·V, or w not finite); 0 for p0 = p1. In a stationary wind each step is Simpson's rule
/// on its ends and midpoint. The arrival clock + τ does not decrease with the departure clock
/// (core/MATH.md § The grid in time).
double segmentDuration(const WindField& field, double airspeed, const Vec2& p0, const Vec2& p1, double clock, int substeps);

/// The same along a segment whose unit direction e, left normal n and length L are known (a
/// stencil's direction: the same e and n as the stationary grid's, so that a stationary wind gives
/// its feasibility to the bit).
/// Its Runge–Kutta steps are added to *steps when given (the grid's work bound).
double segmentDurationAlong(const WindField& field, double airspeed, const Vec2& p0, const Vec2& p1, const Vec2& e, const Vec2& n,
                            double L, double clock, int substeps, std::int64_t* steps = nullptr);

} // namespace zermelo::detail
