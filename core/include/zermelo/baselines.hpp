/// The two naive strategies of MATH.md, flown in the same field, to show what optimality buys.
#pragma once

#include "zermelo/scenario.hpp"
#include "zermelo/solution.hpp"

#include <string>
#include <vector>

namespace zermelo {

enum class BaselineKind {
    Pursuit,      ///< always point at B: β = direction of B − x
    StraightTrack ///< choose β so that the ground velocity points at B, when the wind allows
};

/// Outcome of flying a baseline strategy from A.
struct BaselineResult {
    BaselineKind kind = BaselineKind::Pursuit;
    bool arrived = false;
    double time = kNaN;            ///< flight time when arrived (h)
    std::string message;           ///< why it never arrives, when it does not
    std::vector<PathSample> path;  ///< the flown path (up to the failure, when it fails)
};

struct BaselineOptions {
    double maxTime = 0.0;          ///< h; 0 → automaticMaxTime(scenario)
    int samples = 400;
};

BaselineResult flyPursuit(const Scenario& scenario, const BaselineOptions& options = {});
BaselineResult flyStraightTrack(const Scenario& scenario, const BaselineOptions& options = {});

} // namespace zermelo
