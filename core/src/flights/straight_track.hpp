// The time of the straight ground track, shared by the baseline and the solver's automatic time
// bound (not part of the public API).
#pragma once

#include "zermelo/base/diagnostic.hpp"
#include "zermelo/base/types.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <vector>

namespace zermelo::detail {

/// The straight ground track from a to b flown with the heading that cancels the cross wind
/// (trackGroundSpeed, dynamics.hpp): the times along it, T(ℓ) = ∫₀^ℓ dℓ' / s(ℓ') with
/// s = w∥ + √(V² − w⊥²), accumulated over `pieces` equal pieces by 10-point Gauss–Legendre each.
/// The piece ends and the Gauss nodes are also the scan for where the track cannot be flown: the
/// wind not finite there, |w⊥| > V, or s ≤ minSpeed (km/h).
///
/// In a wind that changes with time the track departs from a at the clock time `clock` and the
/// point at ℓ is reached at T(ℓ) with dT/dℓ = 1 / s(ℓ, clock + T): an ODE, integrated by
/// Dormand–Prince over the same pieces, whose evaluation points are then the scan. A stationary
/// wind ignores the clock (the quadrature above).
struct TrackTimes {
    std::vector<double> ell;   ///< arc lengths from a (km): 0, then each piece's end, up to the first piece that fails
    std::vector<double> time;  ///< the time of flight to each ell (h)
    Diagnostic failure;        ///< why and where the track cannot be flown; None when it reaches b
    bool arrived() const { return !failure; }
};

TrackTimes straightTrackTimes(const WindField& field, double airspeed, const Vec2& a, const Vec2& b, int pieces,
                              double minSpeed, double clock = kStationaryTime);

} // namespace zermelo::detail
