/// Families of extremals into B and from A, sampled for drawing (their wavefronts: wavefronts.hpp;
/// the time-to-go map: time_to_go_map.hpp).
#pragma once

#include "zermelo/base/scenario.hpp"
#include "zermelo/base/solution.hpp"
#include "zermelo/numerics/tolerances.hpp"

#include <atomic>
#include <optional>
#include <vector>

namespace zermelo {

/// One member of a family: its defining heading and its sampled path.
/// For the backward family into B: heading = β_B, path[k].t = time-to-go (0 at B) and path[0] is B.
/// For the forward fan from A: heading = β_A, path[k].t = time since A and path[0] is A.
/// In a wind that changes with time path[k] is where the member is at the clock time
/// depart + t (from A) or arrival − t (into B).
/// With no-fly zones a member is a free extremal cut where it first enters a zone: its path ends
/// at the entry (its last sample there, at the time interpolated along the chord of the samples
/// that straddle it; the remaining samples dropped) and stoppedByZone names the zone.
struct FamilyMember {
    double heading = 0.0;
    std::vector<PathSample> path;
    /// The no-fly zone (numbered from 1) whose boundary the path stops at; 0 when it enters none.
    int stoppedByZone = 0;
    /// A diffracted member (Family::diffracted): the no-fly zone (from 1) whose boundary it
    /// leaves, its heading the one it leaves with and path[0] the point it leaves from, at the
    /// family's time path[0].t. 0 for the family's own members, which leave the origin.
    int diffractedAt = 0;
};

/// Where a member of the family grazes a no-fly zone, the fan of extremals that go on round it
/// (core/MATH.md § Fronts round the zones). Round a circle: the flight along the boundary from
/// the graze in the sense of the grazing member's motion (`boundary`, in the family's time, with
/// the heading that holds the track on the boundary) and the free extremals that leave it
/// tangentially, one per departure time uniform along it. At a polygon's convex corner: the
/// extremals that leave the corner, one per direction of motion from the grazing member's,
/// turning towards the zone, to the next edge's (`boundary` then runs along that edge to the
/// next corner, which is the next fan's origin when it is convex). Every member stops at the
/// zones as the family's do.
struct DiffractedFan {
    int zone = 0;         ///< the zone, from 1
    bool corner = false;  ///< from a polygon's corner (otherwise along a circle)
    double time = 0.0;    ///< the family's time at the origin (h)
    Vec2 origin{0.0, 0.0};
    std::vector<PathSample> boundary;
    std::vector<FamilyMember> members; ///< in the order of their departures
};

/// A family of extremals ordered by heading over [0, 2π), so neighbours are adjacent members.
struct Family {
    double duration = 0.0; ///< time span of the members (h)
    std::vector<FamilyMember> members;
    /// The scenario's no-fly zones, at which the members stop, and the depth (km) that counts as
    /// entering one (obstacleTolerance): wavefronts() joins no two members across a zone.
    Obstacles obstacles;
    double obstacleTolerance = 0.0;
    /// The fans round the zones (FamilyOptions::diffractedRays), in the order they were found:
    /// their members are not among `members`, whose order is by heading.
    std::vector<DiffractedFan> diffracted;
};

/// Options of backwardFamily / forwardFan. count in [1, 100000], samples in [2, 100000] and
/// count × samples ≤ 5e7, diffractedRays in [0, 1000] and diffractedRays × samples ≤ 1e6;
/// otherwise std::invalid_argument.
struct FamilyOptions {
    int count = 360;         ///< members, uniformly spaced headings
    int samples = 200;       ///< samples per member, uniform in time over [0, duration]
    double duration = 1.0;   ///< h, > 0
    std::optional<Box> bounds; ///< members stop where they leave this box (the first sample outside is kept)
    Tolerances tolerances{1e-8, 1e-10, 100000}; ///< of the integrated members (absTol in km)
    const std::atomic<bool>* cancel = nullptr; ///< when set and true, returns what is done so far
    /// Threads the members are computed on, the caller's included (0: the hardware's count); the
    /// result is the same for every count.
    int threads = 0;
    /// The family into B only: the clock time (h) of the arrival at B, from which its members are
    /// traced backward (at arrival − t; core/MATH.md § Winds that change with time). A wind that
    /// changes with time needs it (without it backwardFamily refuses with FamilyArrival); for a
    /// stationary wind it is irrelevant. When given it must be finite and within ±kMaxDepart.
    /// The fan from A departs at scenario.depart and ignores it.
    std::optional<double> arrival;
    /// Round no-fly zones: the members of each fan round a zone (DiffractedFan), 0 for none. At
    /// most kMaxDiffractedFans fans are traced, each bisection of a graze at most 60 members.
    int diffractedRays = 48;
};

/// The most fans round the zones (DiffractedFan) one family traces.
inline constexpr int kMaxDiffractedFans = 32;

/// The backward family of extremals into the target (the optimal synthesis), one per β_B,
/// arriving at B at options.arrival. Calm and uniform wind use straight lines and the linear shear
/// its closed form (core/MATH.md § A start off the zero-wind line); other fields are integrated,
/// with the clock. Throws DiagnosticError (an std::invalid_argument) for an invalid scenario
/// (validateScenario), options, or a wind that changes with time without options.arrival
/// (FamilyArrival). When cancelled, returns the members finished so far in heading order (a prefix).
/// With no-fly zones each member stops where it first enters one (FamilyMember::stoppedByZone),
/// and the fans that go round the zones the members graze are traced too (Family::diffracted).
Family backwardFamily(const Scenario& scenario, const FamilyOptions& options);

/// The forward fan of extremals from the start, one per β_A, departing at scenario.depart: its
/// wavefronts (wavefronts.hpp) are the isochrones, where the airship can be at depart + τ, in a
/// wind that changes with time too. Throws as backwardFamily (arrival aside).
Family forwardFan(const Scenario& scenario, const FamilyOptions& options);

} // namespace zermelo
