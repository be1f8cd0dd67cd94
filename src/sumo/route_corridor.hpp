#pragma once
// The route corridor of a vehicle, read from the net through the SUMO API
// (libsumo's classes, or gui_api.hpp's with the same names): its route's
// edges, their lanes it may use, and the connections and junction lanes
// between them (control/corridor.hpp). A template, like the run loop.
#include <algorithm>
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
                                           const std::string& vclass) {
  std::vector<control::RouteEdge> edges;
  for (std::size_t e = first; e < route.size(); ++e) {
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

}  // namespace ccpilot::sumo
