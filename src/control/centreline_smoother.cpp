#include "ccpilot/control/centreline_smoother.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ccpilot::control {
namespace {

// Rounds of reweighting the points beyond the tolerance, and how strongly.
constexpr int kMaxRounds = 12;
constexpr double kEndWeight = 1e9;  // pins the ends to the polyline's ends

std::vector<Eigen::Vector2d> resample(const std::vector<Eigen::Vector2d>& polyline, double spacing,
                                      std::vector<double>& arc) {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> cumulative{0.0};
  points.push_back(polyline.front());
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const double step = (polyline[i] - points.back()).norm();
    if (step <= 1e-9) continue;
    points.push_back(polyline[i]);
    cumulative.push_back(cumulative.back() + step);
  }
  if (points.size() < 2) throw std::invalid_argument("smoothPolyline: needs at least two distinct points");
  const double length = cumulative.back();
  const auto count = std::size_t(std::max(2.0, std::round(length / spacing) + 1.0));
  std::vector<Eigen::Vector2d> out;
  out.reserve(count);
  arc.resize(count);
  std::size_t segment = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double s = length * double(k) / double(count - 1);
    while (segment + 2 < cumulative.size() && cumulative[segment + 1] < s) ++segment;
    const double u = std::clamp((s - cumulative[segment]) / (cumulative[segment + 1] - cumulative[segment]), 0.0, 1.0);
    out.push_back(points[segment] + u * (points[segment + 1] - points[segment]));
    arc[k] = s;
  }
  return out;
}

}  // namespace

SmoothedPolyline smoothPolyline(const std::vector<Eigen::Vector2d>& polyline, const SmoothingOptions& options) {
  for (const auto& p : polyline)
    if (!p.allFinite()) throw std::invalid_argument("smoothPolyline: a point is not finite");
  if (!(options.spacing > 0) || !(options.smoothing_length > 0) || !(options.tolerance > 0) ||
      !(options.max_tolerance >= options.tolerance))
    throw std::invalid_argument("smoothPolyline: spacing, smoothing length and tolerances must be > 0 "
                                "(max_tolerance >= tolerance)");
  if (polyline.size() < 2) throw std::invalid_argument("smoothPolyline: needs at least two distinct points");
  SmoothedPolyline out;
  const std::vector<Eigen::Vector2d> raw = resample(polyline, options.spacing, out.input_arc);
  const auto n = Eigen::Index(raw.size());
  out.points = raw;
  if (n < 4) return out;
  // Whittaker–Henderson: (W + λ DᵀD) p = W r, D the third differences. Its
  // gain 1 / (1 + λ (2 sin(ω/2))⁶) halves at wavelength 2π λ^(1/6) samples:
  // λ sets that wavelength to the smoothing length.
  const double h = out.input_arc[1] - out.input_arc[0];
  const double lambda = std::pow(options.smoothing_length / (2.0 * M_PI * h), 6);
  std::vector<Eigen::Triplet<double>> penalty;
  penalty.reserve(std::size_t(n) * 16);
  constexpr double kThirdDifference[4] = {-1.0, 3.0, -3.0, 1.0};
  for (Eigen::Index i = 0; i + 3 < n; ++i)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        penalty.emplace_back(i + a, i + b, lambda * kThirdDifference[a] * kThirdDifference[b]);
  Eigen::SparseMatrix<double> smoothness(n, n);
  smoothness.setFromTriplets(penalty.begin(), penalty.end());
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(n);
  weight(0) = weight(n - 1) = kEndWeight;
  Eigen::MatrixX2d target(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) target.row(i) = raw[std::size_t(i)].transpose();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  Eigen::MatrixX2d smoothed = target;
  for (int round = 0; round < kMaxRounds; ++round) {
    Eigen::SparseMatrix<double> system = smoothness;
    for (Eigen::Index i = 0; i < n; ++i) system.coeffRef(i, i) += weight(i);
    solver.compute(system);
    if (solver.info() != Eigen::Success) throw std::runtime_error("smoothPolyline: the smoothing system is singular");
    smoothed = solver.solve(weight.asDiagonal() * target);
    const Eigen::VectorXd deviation = (smoothed - target).rowwise().norm();
    if (deviation.maxCoeff() <= options.tolerance) break;
    // Pull the points beyond the tolerance back: their weight grows with the
    // square of the excess, so a corner is held where it must be and the
    // curve stays free elsewhere.
    for (Eigen::Index i = 0; i < n; ++i)
      if (deviation(i) > options.tolerance) weight(i) *= 4.0 * std::pow(deviation(i) / options.tolerance, 2);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Vector2d p = smoothed.row(i).transpose();
    // Still beyond max_tolerance after the rounds: moved onto that bound.
    const Eigen::Vector2d offset = p - raw[std::size_t(i)];
    if (offset.norm() > options.max_tolerance) p = raw[std::size_t(i)] + offset * (options.max_tolerance / offset.norm());
    out.points[std::size_t(i)] = p;
    out.max_deviation = std::max(out.max_deviation, (p - raw[std::size_t(i)]).norm());
  }
  return out;
}

}  // namespace ccpilot::control
