#pragma once
// The route corridor of a vehicle, read from the net through the SUMO API
// (libsumo's classes, or gui_api.hpp's with the same names): its route's
// edges, their lanes it may use, and the connections and junction lanes
// between them (control/corridor.hpp). A template, like the run loop.
#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ccpilot/control/corridor.hpp"

namespace ccpilot::sumo {

template <class Api>
bool drivableFor(const std::string& lane, const std::string& vclass) {
  const auto disallowed = Api::Lane::getDisallowed(lane);
  if (std::find(disallowed.begin(), disallowed.end(), vclass) != disallowed.end()) return false;
  const auto allowed = Api::Lane::getAllowed(lane);
  return allowed.empty() || std::find(allowed.begin(), allowed.end(), vclass) != allowed.end();
}

template <class Api>
control::NetLane netLane(const std::string& id, int index) {
  control::NetLane lane{id, index, Api::Lane::getWidth(id), Api::Lane::getMaxSpeed(id), {}};
  for (const auto& p : Api::Lane::getShape(id).value) lane.shape.emplace_back(p.x, p.y);
  return lane;
}

/// The route's edges from `first` on, each with its lanes `vclass` may use
/// (right to left) and its connections to the next route edge, junction
/// lanes included (followed from the link's first internal lane until the
/// approached lane). An edge with no such lane is left empty: the corridor
/// names it.
template <class Api>
std::vector<control::RouteEdge> routeEdges(const std::vector<std::string>& route, std::size_t first,
                                           const std::string& vclass, std::size_t last = std::size_t(-1)) {
  std::vector<control::RouteEdge> edges;
  for (std::size_t e = first; e < std::min(last, route.size()); ++e) {
    control::RouteEdge edge{route[e], {}, {}};
    const int count = Api::Edge::getLaneNumber(route[e]);
    for (int i = 0; i < count; ++i) {
      const std::string id = route[e] + "_" + std::to_string(i);
      if (drivableFor<Api>(id, vclass)) edge.lanes.push_back(netLane<Api>(id, i));
    }
    edges.push_back(std::move(edge));
  }
  for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
    control::RouteEdge& edge = edges[e];
    const control::RouteEdge& next = edges[e + 1];
    for (std::size_t from = 0; from < edge.lanes.size(); ++from) {
      for (const auto& link : Api::Lane::getLinks(edge.lanes[from].id)) {
        const auto to = std::find_if(next.lanes.begin(), next.lanes.end(),
                                     [&](const control::NetLane& l) { return l.id == link.approachedLane; });
        if (to == next.lanes.end()) continue;
        std::vector<control::NetLane> via;
        // Internal lanes lead one to the next until the approached lane.
        for (std::string internal = link.approachedInternal; !internal.empty() && internal != link.approachedLane &&
                                                             via.size() < 8;) {
          via.push_back(netLane<Api>(internal, 0));
          const auto onward = Api::Lane::getLinks(internal);
          internal = onward.empty() ? "" : onward.front().approachedInternal.empty() ? onward.front().approachedLane
                                                                                      : onward.front().approachedInternal;
        }
        edge.links.push_back({from, std::size_t(to - next.lanes.begin()), via, link.hasPrio});
      }
    }
  }
  return edges;
}

/// Corridors already built, shared: the vehicles of a fleet driving the same
/// edges (one flow's route) drive on one corridor, built once. Held while a
/// vehicle uses it.
class CorridorCache {
 public:
  template <class Build>
  std::shared_ptr<const control::Corridor> get(const std::string& key, Build&& build) {
    if (auto known = known_.find(key); known != known_.end())
      if (auto corridor = known->second.lock()) return corridor;
    auto corridor = build();
    if (known_.size() > 2 * kept_) {  // forget the ones no vehicle holds any more
      std::erase_if(known_, [](const auto& entry) { return entry.second.expired(); });
      kept_ = known_.size();
    }
    known_[key] = corridor;
    return corridor;
  }

 private:
  std::map<std::string, std::weak_ptr<const control::Corridor>> known_;
  std::size_t kept_ = 16;
};

/// The corridor a vehicle drives on: over a window of its route's edges, from
/// kBehindM behind it to at least `ahead_m` beyond its edge, built anew when less than
/// half of that is left ahead, so a route of 100 km costs no more at any time
/// than a few km of it; and over its new route when SUMO reroutes it.
template <class Api>
class CorridorWindow {
 public:
  static constexpr double kBehindM = 500.0;  // traffic behind the ego is seen on it (the traffic range, 400 m)

  /// `route`: the vehicle's route, on which it is at edge `index`.
  /// `cache`: where corridors over the same edges are shared (none: each its own).
  CorridorWindow(std::vector<std::string> route, std::size_t index, std::string vclass, double ahead_m,
                 CorridorCache* cache = nullptr)
      : vclass_(std::move(vclass)), ahead_m_(ahead_m), cache_(cache), start_(index) {
    append(std::move(route), 0);
    build(index);
  }

  const std::shared_ptr<const control::Corridor>& corridor() const { return corridor_; }
  /// The route as driven: its edges before a reroute, then the new route's.
  const std::vector<std::string>& route() const { return route_; }
  /// Where the vehicle started on route().
  std::size_t start() const { return start_; }
  /// The corridor reaches the route's end (else the lanes reaching its end go on).
  bool reachesRouteEnd() const { return last_ == route_.size(); }
  bool coversWholeRoute() const { return first_ == start_ && reachesRouteEnd(); }
  int builds() const { return builds_; }

  /// At `s` along the corridor: whether it is time for the next stretch.
  bool wantsNextStretch(double s) const { return !reachesRouteEnd() && corridor_->length() - s <= 0.5 * ahead_m_; }
  /// The next stretch, from `index` on SUMO's route.
  void nextStretch(std::size_t index) { build(offset_ + index); }

  /// SUMO gave the vehicle a route, on which it is at `index`: false when its
  /// edges from there on are the ones followed already, else followed now.
  bool follow(std::vector<std::string> route, std::size_t index) {
    // Where the vehicle is on the route followed so far: its edge on the new
    // route, at or after the last position known on the old one.
    std::size_t here = std::min(position_, route_.size() - 1);
    if (index < route.size()) {
      const auto at = std::find(route_.begin() + std::ptrdiff_t(here), route_.end(), route[index]);
      if (at != route_.end()) here = std::size_t(at - route_.begin());
    }
    if (index < route.size() && route.size() - index == route_.size() - here &&
        std::equal(route.begin() + std::ptrdiff_t(index), route.end(), route_.begin() + std::ptrdiff_t(here)))
      return false;
    // The edges driven so far stay: the new route starts where the vehicle is.
    route_.resize(here);
    length_.resize(here);
    const std::size_t kept = index < route.size() ? index : 0;
    append(std::vector<std::string>(route.begin() + std::ptrdiff_t(kept), route.end()), here - kept);
    build(here);
    return true;
  }

 private:
  void append(std::vector<std::string> edges, std::size_t offset) {
    offset_ = offset;
    for (auto& edge : edges) {
      length_.push_back(Api::Lane::getLength(edge + "_0"));
      route_.push_back(std::move(edge));
    }
  }

  void build(std::size_t index) {
    position_ = std::min(index, route_.size() - 1);
    std::size_t first = position_, last = position_ + 1;
    for (double behind = 0.0; first > start_ && behind < kBehindM;) behind += length_[--first];
    // At least ahead_m_ beyond the end of the vehicle's edge (it may be
    // anywhere on it): else a long edge would be a window of its own, ending
    // just ahead of a vehicle near its end.
    for (double ahead = 0.0; last < route_.size() && ahead < ahead_m_;) ahead += length_[last++];
    const auto build = [&] {
      return std::make_shared<const control::Corridor>(routeEdges<Api>(route_, first, vclass_, last));
    };
    if (cache_) {
      std::string key = vclass_;
      for (std::size_t e = first; e < last; ++e) key += '\n' + route_[e];
      corridor_ = cache_->get(key, build);
    } else {
      corridor_ = build();
    }
    first_ = first;
    last_ = last;
    ++builds_;
  }

  std::string vclass_;
  double ahead_m_;
  CorridorCache* cache_;
  std::vector<std::string> route_;
  std::vector<double> length_;
  std::shared_ptr<const control::Corridor> corridor_;
  std::size_t start_ = 0, offset_ = 0, position_ = 0, first_ = 0, last_ = 0;
  int builds_ = 0;
};

/// Follows SUMO's rerouting of vehicle `id` (its route id changes when its
/// route is replaced): true when `window` now follows a new route.
template <class Api>
bool followReroute(const std::string& id, std::string& route_id, CorridorWindow<Api>& window) {
  std::string now = Api::Vehicle::getRouteID(id);
  if (now == route_id) return false;
  route_id = std::move(now);
  return window.follow(Api::Vehicle::getRoute(id), std::size_t(std::max(Api::Vehicle::getRouteIndex(id), 0)));
}

}  // namespace ccpilot::sumo
