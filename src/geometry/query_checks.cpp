#include "query_checks.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <utility>

namespace ccpilot::geometry::detail {
namespace {

// Positions farther out are a units or initialisation error, not a pose: a
// double resolves them to 1e-7 m or worse, and their squares overflow from 1e154.
constexpr double kMaxCoordinate = 1e9;  // [m]

}  // namespace

std::optional<std::string> checkConfiguration(const Configuration& q, const char* name,
                                              double kappa_max) {
  const std::array<std::pair<const char*, double>, 4> fields{
      {{"x", q.x}, {"y", q.y}, {"theta", q.theta}, {"kappa", q.kappa}}};
  for (const auto& [field, value] : fields) {
    if (!std::isfinite(value)) {
      std::ostringstream msg;
      msg << name << "." << field << " must be finite (got " << value << ")";
      return msg.str();
    }
  }
  for (const auto& [field, value] : {std::pair{"x", q.x}, std::pair{"y", q.y}}) {
    if (std::abs(value) > kMaxCoordinate) {
      std::ostringstream msg;
      msg.precision(12);
      msg << name << "." << field << " must be within +-1e9 m (got " << value << ")";
      return msg.str();
    }
  }
  if (std::abs(q.kappa) > kappa_max) {
    std::ostringstream msg;
    msg << "|" << name << ".kappa| = " << std::abs(q.kappa) << " exceeds kappa_max = " << kappa_max;
    return msg.str();
  }
  return std::nullopt;
}

std::optional<std::string> checkBounds(const CurvatureBounds& b) {
  const bool kappa_max_bad = !std::isfinite(b.kappa_max) || b.kappa_max <= 0.0;
  const bool sigma_min_bad = !std::isfinite(b.sigma_min) || b.sigma_min <= 0.0;
  const bool sigma_max_bad = !std::isfinite(b.sigma_max) || b.sigma_max < b.sigma_min;
  if (!kappa_max_bad && !sigma_min_bad && !sigma_max_bad) return std::nullopt;
  // A stream only for the message: constructing one costs more than a plan's scan.
  std::ostringstream msg;
  if (kappa_max_bad)
    msg << "kappa_max must be finite and > 0 (got " << b.kappa_max << ")";
  else if (sigma_min_bad)
    msg << "sigma_min must be finite and > 0 (got " << b.sigma_min << ")";
  else
    msg << "sigma_max must be finite and >= sigma_min (got sigma_min = " << b.sigma_min
        << ", sigma_max = " << b.sigma_max << ")";
  return msg.str();
}

}  // namespace ccpilot::geometry::detail
