#include "ccpilot/control/reference_path.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ccpilot::control {
namespace {

using geometry::Configuration;

constexpr double kMinEdgeLength = 1e-9;  // [m]
// A projection this close to a corner's arc length is the corner (rounding in s0 + u).
constexpr double kCornerMatch = 1e-12;  // [m]
// A curved piece is searched in sub-intervals that turn at most this much: the
// squared distance then has at most one local minimum in each.
constexpr double kMaxSearchTurn = 0.25;  // [rad]

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

ReferenceProjection projectionAt(double s, const Configuration& c, double x, double y) {
  const double dx = x - c.x, dy = y - c.y;
  const double side = cross(std::cos(c.theta), std::sin(c.theta), dx, dy);
  return {s, c.x, c.y, c.theta, c.kappa, std::copysign(std::hypot(dx, dy), side)};
}

}  // namespace

void ReferencePath::append(const Configuration& start, const geometry::Segment& segment) {
  pieces_.push_back({length_, start, segment});
  length_ += segment.length;
}

ReferencePath ReferencePath::polyline(const std::vector<Point2>& points) {
  if (points.size() < 2) {
    std::ostringstream msg;
    msg << "a polyline reference needs at least 2 points (got " << points.size() << ")";
    throw std::invalid_argument(msg.str());
  }
  ReferencePath ref;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Point2 a = points[i], b = points[i + 1];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (!std::isfinite(length) || length < kMinEdgeLength) {
      std::ostringstream msg;
      msg << "polyline points " << i << " (" << a.x << ", " << a.y << ") and " << i + 1 << " (" << b.x
          << ", " << b.y << ") must be finite and distinct";
      throw std::invalid_argument(msg.str());
    }
    const double heading = std::atan2(b.y - a.y, b.x - a.x);
    if (!ref.pieces_.empty() && geometry::wrapAngle(heading - ref.pieces_.back().start.theta) != 0.0)
      ref.corners_.push_back(ref.length_);
    ref.append({a.x, a.y, heading, 0.0}, {length, 0.0, 0.0});
  }
  return ref;
}

ReferencePath ReferencePath::fromPath(const geometry::Path& path) {
  if (path.empty() || !(path.length() > 0.0))
    throw std::invalid_argument("a reference built from a path needs a path of positive length");
  ReferencePath ref;
  Configuration q = path.start();
  for (const geometry::Segment& seg : path.segments()) {
    q.kappa = seg.kappa;
    ref.append(q, seg);
    q = geometry::advance(q, seg.sigma, seg.length);
  }
  return ref;
}

Configuration ReferencePath::at(double s) const {
  if (s < 0.0) {
    Configuration q = pieces_.front().start;
    q.kappa = 0.0;
    return geometry::advance(q, 0.0, s);
  }
  if (s >= length_) {
    const Piece& last = pieces_.back();
    Configuration q = geometry::advance(last.start, last.segment.sigma, last.segment.length);
    q.kappa = 0.0;
    return geometry::advance(q, 0.0, s - length_);
  }
  // The piece holding s: the last one starting at or before it.
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                   [](double value, const Piece& p) { return value < p.s0; });
  const Piece& piece = *std::prev(it);
  return geometry::advance(piece.start, piece.segment.sigma, std::min(s - piece.s0, piece.segment.length));
}

ReferenceProjection ReferencePath::projectOnto(const Piece& piece, double x, double y, double from,
                                               double to) const {
  const Configuration& q0 = piece.start;
  const geometry::Segment& seg = piece.segment;
  const auto at_local = [&](double u) { return geometry::advance(q0, seg.sigma, u); };
  if (seg.kappa == 0.0 && seg.sigma == 0.0) {
    // A line: the foot of the perpendicular, clamped to the interval.
    const double along = (x - q0.x) * std::cos(q0.theta) + (y - q0.y) * std::sin(q0.theta);
    const double u = std::clamp(along, from, to);
    return projectionAt(piece.s0 + u, at_local(u), x, y);
  }
  // g(u) = (c(u) − p)·t(u) is the half-derivative of the squared distance; a
  // local minimum is a root where g goes from − to +, else an interval end.
  const auto g = [&](const Configuration& c) {
    return (c.x - x) * std::cos(c.theta) + (c.y - y) * std::sin(c.theta);
  };
  const double max_kappa = std::max(std::abs(seg.kappa + seg.sigma * from), std::abs(seg.kappa + seg.sigma * to));
  const int count = std::max(1, int(std::ceil(max_kappa * (to - from) / kMaxSearchTurn)));
  ReferenceProjection best = projectionAt(piece.s0 + from, at_local(from), x, y);
  auto keep = [&](double u, const Configuration& c) {
    const ReferenceProjection p = projectionAt(piece.s0 + u, c, x, y);
    if (std::abs(p.cross_track) < std::abs(best.cross_track)) best = p;
  };
  double lo = from;
  Configuration c_lo = at_local(lo);
  for (int i = 1; i <= count; ++i) {
    const double hi = i == count ? to : from + (to - from) * i / count;
    const Configuration c_hi = at_local(hi);
    keep(hi, c_hi);
    if (g(c_lo) < 0.0 && g(c_hi) > 0.0) {
      // Newton on g, g' = 1 + κ (c − p)·n, kept inside the bracket by bisection.
      constexpr double kConverged = 1e-14;  // relative step in u
      double a = lo, b = hi, u = 0.5 * (lo + hi);
      for (int k = 0; k < 100 && b - a > kConverged * (1.0 + std::abs(b)); ++k) {
        const Configuration c = at_local(u);
        const double gu = g(c);
        if (gu == 0.0) break;
        if (gu < 0.0) a = u; else b = u;
        const double normal = -(c.x - x) * std::sin(c.theta) + (c.y - y) * std::cos(c.theta);
        const double slope = 1.0 + c.kappa * normal;
        const double newton = slope > 0.0 ? u - gu / slope : a - 1.0;
        if (std::abs(newton - u) <= kConverged * (1.0 + std::abs(u))) {
          u = newton;
          break;
        }
        u = (newton > a && newton < b) ? newton : 0.5 * (a + b);
      }
      keep(u, at_local(u));
    }
    lo = hi;
    c_lo = c_hi;
  }
  return best;
}

ReferenceProjection ReferencePath::project(double x, double y) const { return project(x, y, 0.0, length_); }

ReferenceProjection ReferencePath::project(double x, double y, double s_min, double s_max) const {
  const double from = s_min, to = s_max;
  if (!(from <= to) || !std::isfinite(from) || !std::isfinite(to)) {
    std::ostringstream msg;
    msg << "projection interval [" << s_min << ", " << s_max << "] must be finite and not empty";
    throw std::invalid_argument(msg.str());
  }
  // The pieces, plus the straight continuations of at() where the interval reaches past the ends.
  std::vector<Piece> extensions;
  if (from < 0.0) extensions.push_back({from, at(from), {-from, 0.0, 0.0}});
  if (to > length_) extensions.push_back({length_, at(length_), {to - length_, 0.0, 0.0}});
  ReferenceProjection best;
  bool found = false;
  const auto search = [&](const Piece& piece) {
    const double end = piece.s0 + piece.segment.length;
    if (end < from || piece.s0 > to) return;
    const ReferenceProjection p =
        projectOnto(piece, x, y, std::max(from, piece.s0) - piece.s0, std::min(to, end) - piece.s0);
    if (!found || std::abs(p.cross_track) < std::abs(best.cross_track)) best = p;
    found = true;
  };
  for (const Piece& piece : pieces_) search(piece);
  for (const Piece& piece : extensions) search(piece);
  // Nearest to a corner itself: the side is judged against the bisector of the
  // two edges, so a point outside a left-turning corner is right of both.
  const auto corner = std::lower_bound(corners_.begin(), corners_.end(), best.s - kCornerMatch);
  if (corner != corners_.end() && std::abs(*corner - best.s) <= kCornerMatch) {
    const double before = at(*corner - kCornerMatch).theta, after = at(*corner).theta;
    const double bisector = before + 0.5 * geometry::wrapAngle(after - before);
    const double side = cross(std::cos(bisector), std::sin(bisector), x - best.x, y - best.y);
    best.cross_track = std::copysign(best.cross_track, side);
  }
  return best;
}

}  // namespace ccpilot::control
