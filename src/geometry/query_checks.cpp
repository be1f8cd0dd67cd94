#include "query_checks.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <utility>

namespace ccpilot::geometry::detail {

std::string describeBadConfiguration(const Configuration& q, const char* name, double kappa_max) {
  std::ostringstream msg;
  const std::array<std::pair<const char*, double>, 4> fields{
      {{"x", q.x}, {"y", q.y}, {"theta", q.theta}, {"kappa", q.kappa}}};
  for (const auto& [field, value] : fields) {
    if (!std::isfinite(value)) {
      msg << name << "." << field << " must be finite (got " << value << ")";
      return msg.str();
    }
  }
  for (const auto& [field, value] : {std::pair{"x", q.x}, std::pair{"y", q.y}}) {
    if (std::abs(value) > kMaxCoordinate) {
      msg.precision(12);
      msg << name << "." << field << " must be within +-1e9 m (got " << value << ")";
      return msg.str();
    }
  }
  msg << "|" << name << ".kappa| = " << std::abs(q.kappa) << " exceeds kappa_max = " << kappa_max;
  return msg.str();
}

std::string describeBadBounds(const CurvatureBounds& b) {
  std::ostringstream msg;
  if (!std::isfinite(b.kappa_max) || b.kappa_max <= 0.0)
    msg << "kappa_max must be finite and > 0 (got " << b.kappa_max << ")";
  else if (!std::isfinite(b.sigma_min) || b.sigma_min <= 0.0)
    msg << "sigma_min must be finite and > 0 (got " << b.sigma_min << ")";
  else
    msg << "sigma_max must be finite and >= sigma_min (got sigma_min = " << b.sigma_min
        << ", sigma_max = " << b.sigma_max << ")";
  return msg.str();
}

std::string describeBadAlpha(double alpha, const char* name) {
  std::ostringstream msg;
  msg << "alpha " << name << " must be in [0, 1] (got " << alpha << ")";
  return msg.str();
}

}  // namespace ccpilot::geometry::detail
