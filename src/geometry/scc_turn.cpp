#include "scc_turn.hpp"

#include <algorithm>
#include <cmath>

#include "sinc.hpp"

namespace ccpilot::geometry::planning {

using detail::sinc;

Turn makeTurn(double deflection, const Vec& rotation, const TurnShape& shape) {
  Turn t{};
  const double magnitude = std::abs(deflection);
  if (magnitude <= kNegligibleDeflection) return t;
  const double sigma1 = shape.sigma1, sigma2 = shape.sigma2, kappa_max = shape.kappa_max;
  t.sign = deflection > 0.0 ? 1.0 : -1.0;
  t.sigma1 = sigma1;
  t.sigma2 = sigma2;
  // Peak curvature (eq. 6–7) and clothoid deflections k²/(2σ) (eq. 12).
  t.peak = turnPeak(magnitude, shape);
  t.length1 = t.peak * shape.inverse_sigma1;
  t.length2 = t.peak * shape.inverse_sigma2;
  const double turn1 = 0.5 * t.peak * t.length1;
  const double turn2 = 0.5 * t.peak * t.length2;
  double arc_turn = magnitude - turn1 - turn2;
  if (arc_turn < kRoundingSlack * magnitude) arc_turn = 0.0;
  t.arc_length = arc_turn > 0.0 ? arc_turn / t.peak : 0.0;
  if (t.peak == kappa_max) {
    // A right turn is a left one mirrored: D = mirror(centre + u(|δ|) w) = mirror(centre) + u(δ) mirror(w).
    const CappedTurn& capped = shape.capped();
    t.displacement = Vec(capped.centre.x(), t.sign * capped.centre.y()) +
                     rotate(Vec(capped.end_from_centre.x(), t.sign * capped.end_from_centre.y()), rotation);
    return t;
  }
  // Clothoid end points by Fresnel integrals (eq. 10–11); A2 is A1's mirror walked backwards.
  const FresnelCS f1 = fresnel(t.peak * shape.inverse_scale1);
  const FresnelCS f2 = sigma1 == sigma2 ? f1 : fresnel(t.peak * shape.inverse_scale2);
  const Vec first = shape.scale1 * Vec(f1.c, t.sign * f1.s);
  const Vec second = rotate(shape.scale2 * Vec(f2.c, -t.sign * f2.s), rotation);
  t.displacement = first + second;
  if (arc_turn > 0.0) t.displacement += t.arc_length * sinc(0.5 * arc_turn) * unit(t.sign * (turn1 + 0.5 * arc_turn));
  return t;
}

Turn makeTurn(double deflection, double sigma1, double sigma2, double kappa_max) {
  return makeTurn(deflection, unit(deflection), TurnShape(sigma1, sigma2, kappa_max));
}

void appendSegment(std::vector<Segment>& out, double length, double kappa, double sigma) {
  if (length > 0.0) out.push_back({length, kappa, sigma});
}

void appendTurn(std::vector<Segment>& out, const Turn& t) {
  appendSegment(out, t.length1, 0.0, t.sign * t.sigma1);
  appendSegment(out, t.arc_length, t.sign * t.peak, 0.0);
  appendSegment(out, t.length2, t.sign * t.peak, -t.sign * t.sigma2);
}

}  // namespace ccpilot::geometry::planning
