/// The heading along a path as the time plot draws it: continuous, in the range the results print.
#pragma once

#include <zermelo/base/solution.hpp>

#include <vector>

namespace zermelo::model {

/// The heading β(t) of each sample of `path`, in degrees: unwrapped (no jump of 360° between
/// neighbours, so a turn through ±180° stays one curve), then shifted as a whole by the multiple
/// of 360° that keeps the most of its time within (−180°, 180°], the range in which the results
/// print β_A and β_B; of shifts that keep as much, the one nearest zero (the curve then starts at
/// β_A as the results print it). So a heading that turns from 170° to −151° is drawn from −190°
/// to −151° when it flies mostly past 180°, ending at the β_B the results show.
std::vector<double> headingCurveDegrees(const std::vector<PathSample>& path);

} // namespace zermelo::model
