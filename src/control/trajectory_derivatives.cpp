#include "ccpilot/control/trajectory_derivatives.hpp"

#include <algorithm>
#include <array>
#include <numbers>

namespace ccpilot::control {
namespace {

using Nodes = std::array<double, kMaxStencilWidth>;

/// Weight of each node (offsets from the evaluation point, in steps) in the
/// `order`-th derivative of the interpolating polynomial at 0 (Fornberg 1988,
/// "Generation of finite difference formulas on arbitrarily spaced grids").
Nodes stencilWeights(const Nodes& nodes, int width, int order) {
  // c[node][k]: weight of the node in the k-th derivative.
  std::array<std::array<double, kMaxStencilWidth>, kMaxStencilWidth> c{};
  c[0][0] = 1.0;
  double previous_product = 1.0;
  for (int i = 1; i < width; ++i) {
    const int top = std::min(i, order);
    double product = 1.0;
    for (int j = 0; j < i; ++j) {
      const double gap = nodes[i] - nodes[j];
      product *= gap;
      if (j == i - 1) {
        for (int k = top; k >= 1; --k)
          c[i][k] = previous_product * (k * c[i - 1][k - 1] - nodes[i - 1] * c[i - 1][k]) / product;
        c[i][0] = -previous_product * nodes[i - 1] * c[i - 1][0] / product;
      }
      for (int k = top; k >= 1; --k) c[j][k] = (nodes[i] * c[j][k] - k * c[j][k - 1]) / gap;
      c[j][0] = nodes[i] * c[j][0] / gap;
    }
    previous_product = product;
  }
  Nodes weights{};
  for (int i = 0; i < width; ++i) weights[i] = c[i][order];
  return weights;
}

/// Every stencil the rules can ask for, computed once: [order][width][index - first].
struct StencilTable {
  std::array<std::array<std::array<Nodes, kMaxStencilWidth>, kMaxStencilWidth + 1>, 4> weights{};
  StencilTable() {
    for (int order = 1; order <= 3; ++order)
      for (int width = order + 1; width <= kMaxStencilWidth; ++width)
        for (int at = 0; at < width; ++at) {
          Nodes nodes{};
          for (int k = 0; k < width; ++k) nodes[k] = k - at;
          weights[order][width][at] = stencilWeights(nodes, width, order);
        }
  }
};

}  // namespace

Stencil derivativeStencil(int count, int index, int order) {
  static const StencilTable table;
  const int centred_half_width = order == 3 ? 2 : 1;
  const bool centred = index >= centred_half_width && index + centred_half_width < count;
  const int width = centred ? 2 * centred_half_width + 1 : std::min(order + 2, count);
  const int first = centred ? index - centred_half_width : std::clamp(index - width / 2, 0, count - width);
  return {first, width, table.weights[order][width][index - first].data()};
}

double unwrappedHeadingAfter(double previous_unwrapped, double previous_raw, double raw) {
  return previous_unwrapped + std::remainder(raw - previous_raw, 2.0 * std::numbers::pi);
}

VehicleFrameKinematics vehicleFrameKinematics(const PlanarDerivatives& d, double heading, double yaw_rate,
                                              double min_speed_mps) {
  VehicleFrameKinematics k;
  k.speed = std::hypot(d.vx, d.vy);
  k.moving = k.speed > min_speed_mps;
  // Frame along the direction of travel: unit tangent (ex, ey), left normal (−ey, ex).
  const double ex = k.moving ? d.vx / k.speed : std::cos(heading);
  const double ey = k.moving ? d.vy / k.speed : std::sin(heading);
  k.longitudinal_acceleration = ex * d.ax + ey * d.ay;
  k.lateral_acceleration = ex * d.ay - ey * d.ax;
  // The frame turns at a_lat / v (velocity frame) or at the yaw rate (heading
  // frame); differentiating a_long = ê·a and a_lat = ê×a adds those rotation terms.
  const double frame_rate = k.moving ? k.lateral_acceleration / k.speed : yaw_rate;
  k.longitudinal_jerk = ex * d.jx + ey * d.jy + frame_rate * k.lateral_acceleration;
  k.lateral_jerk = ex * d.jy - ey * d.jx - frame_rate * k.longitudinal_acceleration;
  return k;
}

}  // namespace ccpilot::control
