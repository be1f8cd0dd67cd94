#include "ccpilot/control/fleet_selection.hpp"

#include <cmath>
#include <stdexcept>

namespace ccpilot::control {

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::uint64_t splitmix64(std::uint64_t value) {
  std::uint64_t z = value + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double shareDraw(std::uint64_t seed, std::string_view id) {
  const std::uint64_t draw = splitmix64(fnv1a64(id) ^ splitmix64(seed)) >> 11;
  return static_cast<double>(draw) * 0x1.0p-53;  // exact: draw < 2^53
}

FleetSelection::FleetSelection(FleetSelectionOptions options) : options_(std::move(options)) {
  if (options_.share) {
    const double share = *options_.share;
    if (!(share >= 0.0 && share <= 1.0))  // also rejects NaN
      throw std::invalid_argument("fleet selection: share must be in [0, 1], got " + std::to_string(share));
  }
  for (std::size_t i = 0; i < options_.ids.size(); ++i) {
    if (options_.ids[i].empty())
      throw std::invalid_argument("fleet selection: id " + std::to_string(i + 1) + " of " +
                                  std::to_string(options_.ids.size()) + " in the list is empty");
    ids_.insert(options_.ids[i]);
  }
  if (options_.ids.empty() && options_.vtype.empty() && !options_.share)
    throw std::invalid_argument("fleet selection: nothing to select by (give ids, a vType or a share)");
}

bool FleetSelection::drives(const DepartingVehicle& vehicle) const {
  if (ids_.find(vehicle.id) != ids_.end()) return true;
  if (!options_.vtype.empty() && vehicle.vtype == options_.vtype) return true;
  return options_.share && vehicle.vclass == "passenger" && shareDraw(options_.seed, vehicle.id) < *options_.share;
}

}  // namespace ccpilot::control
