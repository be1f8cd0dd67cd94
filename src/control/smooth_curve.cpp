#include "ccpilot/control/smooth_curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ccpilot::control {

SmoothCurve::SmoothCurve(std::vector<Eigen::Vector2d> points) {
  for (const auto& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("SmoothCurve: a point is not finite");
    if (points_.empty() || (p - points_.back()).norm() > 1e-9) points_.push_back(p);
  }
  if (points_.size() < 2) throw std::invalid_argument("SmoothCurve: needs at least two distinct points");
  const std::size_t n = points_.size();
  t_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) t_[i] = t_[i - 1] + (points_[i] - points_[i - 1]).norm();
  knot_index_ = IntervalIndex(t_);
  for (std::size_t first = 0; first + 1 < n; first += kSegmentsPerChunk) {
    Chunk chunk{{}, first, std::min(first + kSegmentsPerChunk, n - 1)};
    for (std::size_t i = chunk.first; i <= chunk.last; ++i) chunk.box.extend(points_[i]);
    chunks_.push_back(chunk);
  }
  // Natural spline (zero second derivative at both ends): tridiagonal system
  // h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = 6 (Δ[i] − Δ[i-1]), Thomas algorithm.
  moments_.assign(n, Eigen::Vector2d::Zero());
  if (n < 3) return;
  std::vector<double> diag(n, 1.0), upper(n, 0.0);
  std::vector<Eigen::Vector2d> rhs(n, Eigen::Vector2d::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
    const Eigen::Vector2d slope0 = (points_[i] - points_[i - 1]) / h0;
    const Eigen::Vector2d slope1 = (points_[i + 1] - points_[i]) / h1;
    const double lower = h0;
    const double m = lower / diag[i - 1];
    diag[i] = 2.0 * (h0 + h1) - m * upper[i - 1];
    upper[i] = h1;
    rhs[i] = 6.0 * (slope1 - slope0) - m * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    moments_[i] = (rhs[i] - upper[i] * moments_[i + 1]) / diag[i];
  }
}

std::size_t SmoothCurve::segmentAt(double s) const { return knot_index_.find(t_, s); }

SmoothCurve::Derivatives SmoothCurve::evaluate(double s) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segmentAt(s);
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - s) / h, b = (s - t_[i]) / h;
  const Eigen::Vector2d &p0 = points_[i], &p1 = points_[i + 1];
  const Eigen::Vector2d &m0 = moments_[i], &m1 = moments_[i + 1];
  Derivatives d;
  d.r = a * p0 + b * p1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * (h * h / 6.0);
  d.d1 = (p1 - p0) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * (h / 6.0);
  d.d2 = a * m0 + b * m1;
  return d;
}

geometry::Configuration SmoothCurve::at(double s) const {
  const Derivatives d = evaluate(s);
  const double speed = d.d1.norm();
  const double kappa = (d.d1.x() * d.d2.y() - d.d1.y() * d.d2.x()) / (speed * speed * speed);
  return {d.r.x(), d.r.y(), std::atan2(d.d1.y(), d.d1.x()), kappa};
}

CurveProjection SmoothCurve::project(const Eigen::Vector2d& p) const {
  return project(p, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
}

CurveProjection SmoothCurve::project(const Eigen::Vector2d& p, double s_from, double s_to) const {
  // Closest polyline segment first, then Newton on (r(s) − p)·r'(s) = 0. The
  // segments are searched chunk by chunk, nearest bounding box first, and a
  // chunk whose box is farther than the best segment so far holds no better one.
  // The chunks are in order along the curve: those of the window by bisection.
  const auto first = std::partition_point(chunks_.begin(), chunks_.end(),
                                          [&](const Chunk& c) { return t_[c.last] < s_from; });
  const auto last = std::partition_point(first, chunks_.end(), [&](const Chunk& c) { return t_[c.first] <= s_to; });
  // Most windows span a few chunks: sorted in place on the stack (called per
  // vehicle and step, a heap allocation here cost as much as the search).
  constexpr std::size_t kOnStack = 32;
  std::array<std::pair<double, const Chunk*>, kOnStack> local;
  std::vector<std::pair<double, const Chunk*>> many;
  const std::size_t count = std::max<std::size_t>(std::size_t(last - first), 1);
  if (count > kOnStack) many.resize(count);
  std::pair<double, const Chunk*>* order = count > kOnStack ? many.data() : local.data();
  std::size_t n = 0;
  for (auto chunk = first; chunk != last; ++chunk) order[n++] = {chunk->box.squaredExteriorDistance(p), &*chunk};
  if (n == 0) {  // the window lies beyond an end: the nearest end chunk
    const Chunk& end = s_from > length() ? chunks_.back() : chunks_.front();
    order[n++] = {end.box.squaredExteriorDistance(p), &end};
  }
  std::sort(order, order + n, [](const auto& a, const auto& b) { return a.first < b.first; });
  // Within the chunks, only the segments the window touches: a window
  // narrower than a chunk (the ego's own pose each step) costs its few segments.
  const std::size_t segment_from = segmentAt(s_from), segment_to = segmentAt(s_to);
  const bool window_beyond_ends = first == last;
  double best_distance = std::numeric_limits<double>::infinity(), s = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& [box_distance, chunk] = order[k];
    if (box_distance > best_distance) break;
    const std::size_t begin = window_beyond_ends ? chunk->first : std::max(chunk->first, segment_from);
    const std::size_t end = window_beyond_ends ? chunk->last : std::min(chunk->last, segment_to + 1);
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector2d seg = points_[i + 1] - points_[i];
      const double u = std::clamp((p - points_[i]).dot(seg) / seg.squaredNorm(), 0.0, 1.0);
      const double distance = (points_[i] + u * seg - p).squaredNorm();
      if (distance < best_distance) {
        best_distance = distance;
        s = t_[i] + u * (t_[i + 1] - t_[i]);
      }
    }
  }
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Derivatives d = evaluate(s);
    const Eigen::Vector2d offset = d.r - p;
    const double f = offset.dot(d.d1), df = d.d1.squaredNorm() + offset.dot(d.d2);
    if (!(df > 0.0)) break;
    const double next = std::clamp(s - f / df, 0.0, length());
    const bool converged = std::abs(next - s) < 1e-10;
    s = next;
    if (converged) break;
  }
  const Derivatives d = evaluate(s);
  const Eigen::Vector2d tangent = d.d1.normalized();
  const Eigen::Vector2d offset = p - d.r;
  return {s, tangent.x() * offset.y() - tangent.y() * offset.x()};
}

}  // namespace ccpilot::control
