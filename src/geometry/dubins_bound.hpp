#pragma once
// A lower bound on any path between two configurations whose curvature stays
// within ±kappa_max: the length of the shortest Dubins path (Dubins 1957;
// the six words of Shkel & Lumelsky 2001), which every DCC core bounded by
// κmax is at least as long as. Cheaper than a core's scan by far, it rules
// out end treatments whose core cannot beat a path already found.
#include "ccpilot/geometry/configuration.hpp"

namespace ccpilot::geometry::planning {

// Shortest Dubins path from `from` to `to` with turning radius 1/kappa_max
// (headings only; curvatures ignored), times (1 − 1e-9) against rounding.
double dubinsLength(const Configuration& from, const Configuration& to, double kappa_max);

}  // namespace ccpilot::geometry::planning
