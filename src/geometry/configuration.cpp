#include "ccpilot/geometry/configuration.hpp"

#include <cmath>

namespace ccpilot::geometry {

double detail::wrapAngleByRemainder(double angle) {
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace ccpilot::geometry
