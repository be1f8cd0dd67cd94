#include "ccpilot/control/corridor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace ccpilot::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A lane's lateral position is sampled this often along it [m].
constexpr double kOffsetSampleM = 5.0;
// Where the reference goes on beside a lane, it is sampled this often [m].
constexpr double kReferenceStepM = 4.0;
// Projections that follow a curve point by point search this far around the last [m].
constexpr double kTrackingWindowM = 60.0;

// A chain of net lanes joined by connections, before smoothing.
struct RawChain {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> arc;  // cumulative length at each point
  std::vector<std::pair<double, CorridorLane::Piece>> pieces;  // raw arc where each starts
  std::vector<bool> yields;  // per junction the chain crosses: its connection has no priority
  std::size_t first_edge = 0, last_edge = 0;
  std::size_t last_lane = 0;  // position of its last edge lane in that edge's lanes

  void append(const NetLane& lane, const std::string& edge) {
    if (lane.shape.size() < 2)
      throw CorridorError("lane '" + lane.id + "' has no shape (fewer than two points)");
    for (const auto& p : lane.shape)
      if (!p.allFinite()) throw CorridorError("lane '" + lane.id + "' has a non-finite shape point");
    CorridorLane::Piece piece{lane.id, edge, lane.sumo_index, lane.width, lane.speed_limit, 0.0};
    for (const auto& p : lane.shape) {
      if (!points.empty() && (p - points.back()).norm() <= 1e-9) {
        if (&p == &lane.shape.front()) pieces.emplace_back(arc.back(), piece);
        continue;
      }
      arc.push_back(points.empty() ? 0.0 : arc.back() + (p - points.back()).norm());
      points.push_back(p);
      if (&p == &lane.shape.front()) pieces.emplace_back(arc.back(), piece);
    }
  }
  double length() const { return arc.empty() ? 0.0 : arc.back(); }
};

// Chains over the route: each lane of the first edge starts one; at every edge
// boundary the connections are matched one to one, straightest first (the
// connection whose lanes meet with the smallest gap), so a lane continues
// into at most one lane and a lane is continued by at most one. A lane left
// unmatched ends there (a lane drop, a merge, a lane the route leaves); a lane
// of the next edge left unmatched starts a chain (an acceleration lane).
std::vector<RawChain> buildChains(const std::vector<RouteEdge>& route) {
  std::vector<RawChain> chains;
  std::vector<std::size_t> open;  // chain of each lane of the current edge
  for (std::size_t k = 0; k < route.front().lanes.size(); ++k) {
    RawChain& c = chains.emplace_back();
    c.append(route.front().lanes[k], route.front().id);
    c.first_edge = c.last_edge = 0;
    c.last_lane = k;
    open.push_back(chains.size() - 1);
  }
  for (std::size_t e = 0; e + 1 < route.size(); ++e) {
    const RouteEdge& edge = route[e];
    const RouteEdge& next = route[e + 1];
    if (next.lanes.empty()) throw CorridorError("edge '" + next.id + "' has no lane the vehicle may use");
    std::vector<std::pair<double, const RouteEdge::Link*>> candidates;
    for (const auto& link : edge.links) {
      if (link.from >= edge.lanes.size() || link.to >= next.lanes.size())
        throw CorridorError("a connection of edge '" + edge.id + "' names a lane it does not have");
      const double gap = (edge.lanes[link.from].shape.back() - next.lanes[link.to].shape.front()).norm();
      candidates.emplace_back(gap, &link);
    }
    if (candidates.empty())
      throw CorridorError("no drivable connection from edge '" + edge.id + "' to edge '" + next.id +
                          "' for the vehicle's class");
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<bool> from_used(edge.lanes.size(), false), to_used(next.lanes.size(), false);
    std::vector<std::size_t> next_open(next.lanes.size(), std::size_t(-1));
    for (const auto& [gap, link] : candidates) {
      if (from_used[link->from] || to_used[link->to]) continue;
      from_used[link->from] = to_used[link->to] = true;
      RawChain& c = chains[open[link->from]];
      for (const NetLane& via : link->via) c.append(via, "");
      if (!link->via.empty()) c.yields.push_back(!link->priority);
      c.append(next.lanes[link->to], next.id);
      c.last_edge = e + 1;
      c.last_lane = link->to;
      next_open[link->to] = open[link->from];
    }
    for (std::size_t k = 0; k < next.lanes.size(); ++k) {
      if (to_used[k]) continue;
      RawChain& c = chains.emplace_back();
      c.append(next.lanes[k], next.id);
      c.first_edge = c.last_edge = e + 1;
      c.last_lane = k;
      next_open[k] = chains.size() - 1;
    }
    open = next_open;
  }
  return chains;
}

// The reference line: the chain reaching farthest from the first edge; where
// it ends before the route does, it goes on parallel to the nearest chain
// beside it that reaches farther, at the same lateral distance from that one
// as it had when the first ended, and so on to the route's end. So every
// lane's lateral position d(s) stays continuous, and a vehicle keeping its
// lane keeps its d, wherever lanes end or begin.
std::vector<Eigen::Vector2d> referencePolyline(const std::vector<RawChain>& chains, const std::vector<RouteEdge>& route) {
  const auto better = [&](std::size_t a, std::size_t b) {  // farther, then rightmost
    return chains[a].last_edge != chains[b].last_edge ? chains[a].last_edge > chains[b].last_edge
                                                      : chains[a].last_lane < chains[b].last_lane;
  };
  std::size_t current = 0;
  for (std::size_t i = 1; i < chains.size(); ++i)
    if (chains[i].first_edge == 0 && better(i, current)) current = i;
  std::vector<Eigen::Vector2d> points = chains[current].points;
  while (chains[current].last_edge + 1 < route.size()) {
    const RawChain& a = chains[current];
    std::optional<std::size_t> next;
    double nearest = kInf;
    for (std::size_t i = 0; i < chains.size(); ++i) {
      const RawChain& b = chains[i];
      if (b.first_edge > a.last_edge || b.last_edge <= a.last_edge) continue;
      const double d = std::abs(SmoothCurve(b.points).project(points.back()).lateral);
      if (d < nearest) nearest = d, next = i;
    }
    if (!next)
      throw CorridorError("no lane of edge '" + route[a.last_edge].id + "' leads on to edge '" +
                          route[a.last_edge + 1].id + "' for the vehicle's class");
    const RawChain& b = chains[*next];
    const SmoothCurve b_line(b.points);
    const CurveProjection join = b_line.project(points.back());
    for (double u = join.s + kReferenceStepM; u < b_line.length(); u += kReferenceStepM) {
      const geometry::Configuration q = b_line.at(u);
      points.emplace_back(q.x - join.lateral * std::sin(q.theta), q.y + join.lateral * std::cos(q.theta));
    }
    const geometry::Configuration end = b_line.at(b_line.length());
    points.emplace_back(end.x - join.lateral * std::sin(end.theta), end.y + join.lateral * std::cos(end.theta));
    current = *next;
  }
  return points;
}

}  // namespace

namespace {
// Linear interpolation of samples `values` at `s` in interval i of the increasing `at`, clamped to its ends.
double interpolate(const std::vector<double>& at, const std::vector<double>& values, std::size_t i, double s) {
  if (at.size() == 1) return values.front();
  const double span = at[i + 1] - at[i];
  const double w = span > 0 ? std::clamp((s - at[i]) / span, 0.0, 1.0) : 0.0;
  return values[i] + w * (values[i + 1] - values[i]);
}

double interpolate(const std::vector<double>& at, const std::vector<double>& values, double s) {
  if (at.size() == 1) return values.front();
  const auto it = std::upper_bound(at.begin(), at.end(), s);
  return interpolate(at, values, std::min<std::size_t>(std::max<std::ptrdiff_t>(it - at.begin() - 1, 0), at.size() - 2), s);
}

// The interval of the lane's offset samples that holds reference s.
std::size_t sampleInterval(const CorridorLane& lane, double s) {
  return lane.offset_samples_s.size() < 2 ? 0 : lane.offset_index.find(lane.offset_samples_s, s);
}
}  // namespace

double CorridorLane::offsetAt(double s) const {
  return interpolate(offset_samples_s, offset_samples_d, sampleInterval(*this, s), s);
}

double CorridorLane::centreAt(double s) const {
  return interpolate(offset_samples_s, offset_samples_u, sampleInterval(*this, s), s);
}

double CorridorLane::peakCurvature(double u_from, double u_to) const {
  double peak = 0.0;
  for (auto i = std::size_t(std::max(u_from, 0.0) / kPeakCurvatureStepM);
       i < peak_curvature.size() && double(i) * kPeakCurvatureStepM <= u_to; ++i)
    peak = std::max(peak, peak_curvature[i]);
  return peak;
}

const CorridorLane::Piece& CorridorLane::pieceAt(double u) const {
  const auto it = std::upper_bound(pieces.begin(), pieces.end(), u,
                                   [](double value, const Piece& p) { return value < p.begin; });
  return it == pieces.begin() ? pieces.front() : *std::prev(it);
}

const CorridorLane::Junction* CorridorLane::nextJunction(double s) const {
  const auto it = std::find_if(junctions.begin(), junctions.end(), [&](const Junction& j) { return j.entry_s > s; });
  return it == junctions.end() ? nullptr : &*it;
}

Corridor::Corridor(const std::vector<RouteEdge>& route, const CorridorOptions& options)
    : Corridor(build(route, options)) {}

Corridor::Corridor(Parts parts) : lanes_(std::move(parts.lanes)), reference_(std::move(parts.reference)) {}

Corridor::Parts Corridor::build(const std::vector<RouteEdge>& route, const CorridorOptions& options) {
  if (route.empty()) throw CorridorError("the route has no edge");
  if (route.front().lanes.empty()) throw CorridorError("edge '" + route.front().id + "' has no lane the vehicle may use");
  const std::vector<RawChain> chains = buildChains(route);
  Parts parts{{}, SmoothCurve(smoothPolyline(referencePolyline(chains, route), options.smoothing).points)};
  const SmoothCurve& reference = parts.reference;
  for (const RawChain& raw : chains) {
    const SmoothedPolyline smoothed = smoothPolyline(raw.points, options.smoothing);
    CorridorLane lane{SmoothCurve(smoothed.points), {}, 0.0, 0.0, raw.last_edge + 1 == route.size(),
                      smoothed.max_deviation, {}, {}, {}, {}, {}};
    // A piece's start: its raw arc carried onto the smoothed curve's
    // parameter through the resampled points (each knows its raw arc).
    std::vector<double> knot{0.0};
    for (std::size_t i = 1; i < smoothed.points.size(); ++i)
      knot.push_back(knot.back() + (smoothed.points[i] - smoothed.points[i - 1]).norm());
    for (const auto& [raw_arc, piece] : raw.pieces) {
      const auto it = std::upper_bound(smoothed.input_arc.begin(), smoothed.input_arc.end(), raw_arc);
      const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - smoothed.input_arc.begin() - 1, 0),
                                                  smoothed.input_arc.size() - 1);
      const double span = i + 1 < knot.size() ? smoothed.input_arc[i + 1] - smoothed.input_arc[i] : 0.0;
      const double w = span > 0 ? (raw_arc - smoothed.input_arc[i]) / span : 0.0;
      CorridorLane::Piece p = piece;
      p.begin = i + 1 < knot.size() ? knot[i] + w * (knot[i + 1] - knot[i]) : knot.back();
      lane.pieces.push_back(p);
    }
    // Its lateral position along the reference, followed point by point.
    double s_hint = reference.project(smoothed.points.front()).s;
    for (double u = 0.0;; u = std::min(u + kOffsetSampleM, lane.centre.length())) {
      const auto q = lane.centre.at(u);
      const CurveProjection p = reference.project({q.x, q.y}, s_hint - kTrackingWindowM, s_hint + kTrackingWindowM);
      if (lane.offset_samples_s.empty() || p.s > lane.offset_samples_s.back()) {
        lane.offset_samples_s.push_back(p.s);
        lane.offset_samples_d.push_back(p.lateral);
        lane.offset_samples_u.push_back(u);
      }
      s_hint = p.s;
      if (u >= lane.centre.length()) break;
    }
    for (double u = 0.0; u <= lane.centre.length() + CorridorLane::kPeakCurvatureStepM;
         u += CorridorLane::kPeakCurvatureStepM) {
      double peak = 0.0;
      for (double v = u; v < u + CorridorLane::kPeakCurvatureStepM; v += 1.0)
        peak = std::max(peak, std::abs(lane.centre.at(v).kappa));
      lane.peak_curvature.push_back(peak);
    }
    if (lane.offset_samples_s.size() >= 2) lane.offset_index = IntervalIndex(lane.offset_samples_s);
    lane.s_begin = lane.offset_samples_s.front();
    lane.s_end = lane.offset_samples_s.back();
    // Junctions: each run of internal lanes (no edge), from its first piece's
    // start to the next edge lane's, carried onto the reference.
    const auto reference_s = [&](double u) { return interpolate(lane.offset_samples_u, lane.offset_samples_s, u); };
    for (std::size_t i = 0, crossed = 0; i < lane.pieces.size(); ++i) {
      if (!lane.pieces[i].edge.empty() || (i > 0 && lane.pieces[i - 1].edge.empty())) continue;
      std::size_t after = i;
      while (after < lane.pieces.size() && lane.pieces[after].edge.empty()) ++after;
      const double exit_u = after < lane.pieces.size() ? lane.pieces[after].begin : lane.centre.length();
      lane.junctions.push_back({lane.pieces[i].id, i > 0 ? lane.pieces[i - 1].id : "",
                                after < lane.pieces.size() ? lane.pieces[after].id : "",
                                reference_s(lane.pieces[i].begin), reference_s(exit_u),
                                crossed < raw.yields.size() ? !raw.yields[crossed] : true});
      ++crossed;
    }
    parts.lanes.push_back(std::move(lane));
  }
  return parts;
}

std::optional<std::size_t> Corridor::laneAt(double s, double d) const {
  std::optional<std::size_t> best;
  double best_distance = kInf;
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    const CorridorLane& lane = lanes_[i];
    if (s < lane.s_begin || s > lane.s_end) continue;
    const double distance = std::abs(d - lane.offsetAt(s));
    const double half_width = 0.5 * lane.widthAt(s);
    if (distance <= half_width && distance < best_distance) best_distance = distance, best = i;
  }
  return best;
}

std::size_t Corridor::nearestLane(double s, double d) const {
  std::size_t best = 0;
  double best_distance = kInf;
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    const CorridorLane& lane = lanes_[i];
    const double outside = std::max({lane.s_begin - s, s - lane.s_end, 0.0});
    const double distance = std::hypot(outside, d - lane.offsetAt(s));
    if (distance < best_distance) best_distance = distance, best = i;
  }
  return best;
}

std::optional<std::size_t> Corridor::neighbour(std::size_t lane, double s, int side) const {
  const double own = lanes_[lane].offsetAt(s);
  std::optional<std::size_t> best;
  double best_step = kInf;
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    if (i == lane || s < lanes_[i].s_begin || s > lanes_[i].s_end) continue;
    const double step = side * (lanes_[i].offsetAt(s) - own);
    // The next lane over: beside it, not two lanes away or overlapping it.
    if (step > 0.5 && step < 6.0 && step < best_step) best_step = step, best = i;
  }
  return best;
}

double Corridor::remaining(std::size_t lane, double s) const {
  return lanes_[lane].continues ? kInf : lanes_[lane].s_end - s;
}

std::optional<Corridor::RequiredChange> Corridor::requiredChange(std::size_t lane, double s) const {
  if (lanes_[lane].continues) return std::nullopt;
  std::optional<RequiredChange> best;
  double best_end = lanes_[lane].s_end;
  for (int side : {-1, +1}) {
    std::size_t at = lane;
    for (int count = 1; count <= 8; ++count) {
      const auto next = neighbour(at, s, side);
      if (!next) break;
      at = *next;
      const double end = lanes_[at].continues ? kInf : lanes_[at].s_end;
      // The nearest lane that goes on farther; of two at the same count, the one going farthest.
      if (end > best_end + 1.0 && (!best || count < best->count || (count == best->count && end > best_end))) {
        best = RequiredChange{side, count, *neighbour(lane, s, side)};
        best_end = end;
      }
      if (best && count >= best->count) break;
    }
  }
  return best;
}

}  // namespace ccpilot::control
