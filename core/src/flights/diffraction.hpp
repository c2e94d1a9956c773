// The fans of a family that go round the no-fly zones its members graze, not part of the public
// API (core/MATH.md § Fronts round the zones).
#pragma once

#include "flights/family_member.hpp"
#include "zermelo/flights/families.hpp"

#include <atomic>

namespace zermelo::detail {

/// Fills family.diffracted from the members of a family already traced from `origin` (forward,
/// direction +1, or backward, −1) with the member request `req` (its clock the origin's): the
/// grazes between neighbouring members, found by bisection on the heading, the flights along the
/// circles from them and the fans of `rays` tangential departures, and the fans from the convex
/// corners grazed or reached along an edge from a corner fan, at most kMaxDiffractedFans fans.
/// Stops early, with the fans finished, when `cancel` is set.
void diffract(const Scenario& scenario, const Vec2& origin, double direction, const MemberRequest& req, int rays,
              const std::atomic<bool>* cancel, Family& family);

} // namespace zermelo::detail
