#include "ccpilot/geometry/configuration.hpp"

#include <cmath>

namespace ccpilot::geometry {

double wrapAngle(double angle) {
  if (angle > -kPi && angle <= kPi) return angle;  // as std::remainder would, without its cost
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace ccpilot::geometry
