#pragma once
// Which departing vehicles ccpilot drives in a fleet run (issue #12): listed ids,
// every vehicle of one vType, and/or each departing passenger car with probability
// `share`. The share decision is a pure function of (seed, id) through a hash
// specified here, so a run picks the same vehicles every time, on every platform,
// whatever order they depart in:
//   key  = FNV-1a 64 of the id's bytes (offset basis 0xcbf29ce484222325, prime 0x100000001b3)
//   draw = splitmix64(key XOR splitmix64(seed)) >> 11, a 53-bit integer
//   u    = draw / 2^53, uniform in [0, 1); chosen iff u < share
// (splitmix64: z += 0x9e3779b97f4a7c15; z = (z ^ z>>30) * 0xbf58476d1ce4e5b9;
//  z = (z ^ z>>27) * 0x94d049bb133111eb; z ^ z>>31; Steele, Lea & Flood 2014.)
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ccpilot/control/string_key.hpp"

namespace ccpilot::control {

/// What the run knows of a vehicle as it departs.
struct DepartingVehicle {
  std::string_view id;
  std::string_view vtype;
  std::string_view vclass;  ///< SUMO's vClass name, e.g. "passenger", "truck"
};

struct FleetSelectionOptions {
  std::vector<std::string> ids;  ///< these vehicles
  std::string vtype;             ///< every vehicle of this vType ("" = none)
  std::optional<double> share;   ///< each passenger vehicle with this probability, in [0, 1]
  std::uint64_t seed = 0;        ///< for the share draw
};

/// FNV-1a, 64 bit, of the bytes of `text`.
std::uint64_t fnv1a64(std::string_view text);
/// The splitmix64 output function (finaliser) applied to `value`.
std::uint64_t splitmix64(std::uint64_t value);
/// The uniform draw u in [0, 1) of vehicle `id` under `seed` (see the header comment).
double shareDraw(std::uint64_t seed, std::string_view id);

class FleetSelection {
 public:
  /// Throws std::invalid_argument for a share outside [0, 1] or NaN, an empty id in
  /// the list, or options that select by nothing (no ids, no vType, no share).
  explicit FleetSelection(FleetSelectionOptions options);

  /// True if ccpilot drives this vehicle: its id is listed, or its vType is the
  /// chosen one, or it is a "passenger" vehicle and its share draw is below the share.
  bool drives(const DepartingVehicle& vehicle) const;

  const FleetSelectionOptions& options() const { return options_; }

 private:
  FleetSelectionOptions options_;
  StringSet ids_;
};

}  // namespace ccpilot::control
