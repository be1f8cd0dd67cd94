#pragma once
// The line-free DCC (planSmoothDcc): four clothoids of one sharpness and no
// lines, solved for that sharpness and θC.
#include "planning_basics.hpp"

namespace ccpilot::geometry::planning {

// For a start at the origin (see planFromOrigin in planner.cpp).
Draft smoothDccFromOrigin(const Configuration& start, const Configuration& goal,
                          const CurvatureBounds& bounds, double sigma_hint);

}  // namespace ccpilot::geometry::planning
