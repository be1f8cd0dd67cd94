// Fleet selection: ids, vType, share with a seed (repeatable, order-independent,
// the specified hash), and the errors for bad options.
#include "ccpilot/control/fleet_selection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace ccpilot::control {
namespace {

std::vector<std::string> flowIds(const std::string& flow, int count) {
  std::vector<std::string> ids;
  for (int i = 0; i < count; ++i) ids.push_back(flow + "." + std::to_string(i));
  return ids;
}

std::set<std::string> chosen(const FleetSelection& selection, const std::vector<std::string>& ids,
                             std::string_view vclass = "passenger") {
  std::set<std::string> result;
  for (const auto& id : ids)
    if (selection.drives({id, "car", vclass})) result.insert(id);
  return result;
}

FleetSelection byShare(double share, std::uint64_t seed) {
  FleetSelectionOptions options;
  options.share = share;
  options.seed = seed;
  return FleetSelection(options);
}

TEST(FleetSelection, HashIsTheSpecifiedOne) {
  // Published test vectors: FNV-1a 64 ("" and "a"), splitmix64's first output from state 0.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
  const double u = shareDraw(7, "cars.0");
  EXPECT_EQ(u, static_cast<double>(splitmix64(fnv1a64("cars.0") ^ splitmix64(7)) >> 11) / 9007199254740992.0);
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
}

TEST(FleetSelection, SameSeedSameVehicles) {
  const auto ids = flowIds("cars", 2000);
  EXPECT_EQ(chosen(byShare(0.3, 42), ids), chosen(byShare(0.3, 42), ids));
}

TEST(FleetSelection, DifferentSeedDifferentVehicles) {
  const auto ids = flowIds("cars", 2000);
  const auto a = chosen(byShare(0.3, 42), ids), b = chosen(byShare(0.3, 43), ids);
  EXPECT_NE(a, b);
  std::vector<std::string> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  // Independent draws: about 0.3 * 0.3 of the ids in both, not nearly all of a.
  EXPECT_LT(static_cast<double>(common.size()), 0.5 * static_cast<double>(a.size()));
}

TEST(FleetSelection, ShareZeroNoneOneAllPassengerVehicles) {
  const auto ids = flowIds("cars", 1000);
  EXPECT_TRUE(chosen(byShare(0.0, 1), ids).empty());
  EXPECT_EQ(chosen(byShare(1.0, 1), ids).size(), ids.size());
  // Only passenger vehicles take part in the share draw.
  EXPECT_TRUE(chosen(byShare(1.0, 1), ids, "truck").empty());
}

TEST(FleetSelection, ShareOfTenThousandWithinThreeSigma) {
  const auto ids = flowIds("cars", 10000);
  const double n = 10000.0, p = 0.3;
  for (std::uint64_t seed : {0ULL, 1ULL, 12345ULL}) {
    const double count = static_cast<double>(chosen(byShare(p, seed), ids).size());
    EXPECT_LE(std::abs(count - n * p), 3.0 * std::sqrt(n * p * (1.0 - p))) << "seed " << seed;
  }
}

TEST(FleetSelection, OrderIndependent) {
  auto ids = flowIds("cars", 500);
  const FleetSelection selection = byShare(0.3, 9);
  const auto in_order = chosen(selection, ids);
  std::mt19937 rng(3);
  std::shuffle(ids.begin(), ids.end(), rng);
  std::set<std::string> shuffled;
  for (const auto& id : ids)  // asked in another order, each once
    if (selection.drives({id, "car", "passenger"})) shuffled.insert(id);
  EXPECT_EQ(in_order, shuffled);
  // Asking again about a vehicle gives the same answer.
  for (const auto& id : ids) EXPECT_EQ(selection.drives({id, "car", "passenger"}), in_order.contains(id));
}

TEST(FleetSelection, ListedIds) {
  FleetSelectionOptions options;
  options.ids = {"cars.3", "trucks.0"};
  const FleetSelection selection(options);
  EXPECT_TRUE(selection.drives({"cars.3", "car", "passenger"}));
  EXPECT_TRUE(selection.drives({"trucks.0", "truck", "truck"}));  // listed: whatever its class
  EXPECT_FALSE(selection.drives({"cars.4", "car", "passenger"}));
  EXPECT_FALSE(selection.drives({"cars.30", "car", "passenger"}));
  const FleetSelection copy = selection;  // the copy owns its ids
  EXPECT_TRUE(copy.drives({"cars.3", "car", "passenger"}));
}

TEST(FleetSelection, EveryVehicleOfAType) {
  FleetSelectionOptions options;
  options.vtype = "truck";
  const FleetSelection selection(options);
  EXPECT_TRUE(selection.drives({"trucks.0", "truck", "truck"}));
  EXPECT_TRUE(selection.drives({"trucks.17", "truck", "truck"}));
  EXPECT_FALSE(selection.drives({"cars.0", "car", "passenger"}));
}

TEST(FleetSelection, CriteriaCombine) {
  FleetSelectionOptions options;
  options.ids = {"cars.1"};
  options.vtype = "truck";
  options.share = 0.0;
  const FleetSelection selection(options);
  EXPECT_TRUE(selection.drives({"cars.1", "car", "passenger"}));
  EXPECT_TRUE(selection.drives({"trucks.2", "truck", "truck"}));
  EXPECT_FALSE(selection.drives({"cars.2", "car", "passenger"}));
}

TEST(FleetSelection, BadOptionsAreRejected) {
  for (double share : {-0.01, 1.01, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()}) {
    FleetSelectionOptions options;
    options.share = share;
    EXPECT_THROW(FleetSelection{options}, std::invalid_argument) << share;
  }
  FleetSelectionOptions with_empty_id;
  with_empty_id.ids = {"cars.0", ""};
  try {
    FleetSelection{with_empty_id};
    ADD_FAILURE() << "no exception for an empty id";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("id 2 of 2 in the list is empty"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FleetSelection{FleetSelectionOptions{}}, std::invalid_argument);
}

}  // namespace
}  // namespace ccpilot::control
