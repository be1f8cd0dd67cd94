#include "ccpilot/sumo/fcd_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccpilot/control/comfort_metrics.hpp"

namespace ccpilot::sumo {
namespace {

// Fixture written by real SUMO 1.15 (tests/data/fcd/regenerate.sh): 10 s at 0.1 s,
// --precision 6, on a straight two-lane road with 3.5 m lanes; ego (25 m/s) brakes
// behind leader (15 m/s) and overtakes with --lanechange.duration 3.
const std::filesystem::path kFixtureDir = std::filesystem::path(CCPILOT_SOURCE_DIR) / "tests/data/fcd";
const std::filesystem::path kFixture = kFixtureDir / "overtake.fcd.xml";
constexpr double kPrinted = 1e-9;       // values compared with the file's own digits
constexpr double kFileRounding = 5e-7;  // half a unit in the 6th decimal [m], [deg], [m/s]
constexpr double kLaneWidth = 3.5;      // [m], from regenerate.sh
constexpr double kStep = 0.1;           // [s]

TEST(FcdReader, ReadsEveryVehicleOfTheSumoFixture) {
  const FcdData data = readFcd(kFixture);
  EXPECT_EQ(data.file, kFixture);
  ASSERT_EQ(data.vehicles.size(), 3u);
  const auto& ego = data.vehicle("ego");
  const auto& leader = data.vehicle("leader");
  const auto& oncoming = data.vehicle("oncoming");
  EXPECT_EQ(ego.size(), 100u);
  EXPECT_EQ(leader.size(), 100u);
  EXPECT_EQ(oncoming.size(), 80u);  // departs at 2 s
  EXPECT_NEAR(ego.front().t, 0.0, kPrinted);
  EXPECT_NEAR(ego.back().t, 9.9, kPrinted);
  EXPECT_NEAR(oncoming.front().t, 2.0, kPrinted);

  const FcdSample& start = ego.front();
  EXPECT_NEAR(start.x, 10.0, kPrinted);
  EXPECT_NEAR(start.y, -5.25, kPrinted);  // lane 0 centre: −(3.5 + 1.75)
  EXPECT_NEAR(start.angle_deg, 90.0, kPrinted);
  EXPECT_NEAR(start.speed_mps, 25.0, kPrinted);
  EXPECT_EQ(start.lane, "A0B0_0");
  ASSERT_TRUE(start.pos_m && start.pos_lat_m && start.acceleration_mps2);
  EXPECT_NEAR(*start.pos_m, 10.0, kPrinted);
  EXPECT_NEAR(*start.pos_lat_m, 0.0, kPrinted);
  EXPECT_NEAR(*start.acceleration_mps2, 0.0, kPrinted);

  // Two steps into the lane change (line 306 of the fixture).
  const FcdSample& changing = ego.at(57);
  EXPECT_NEAR(changing.t, 5.7, kPrinted);
  EXPECT_NEAR(changing.x, 140.533688, kPrinted);
  EXPECT_NEAR(changing.y, -5.016667, kPrinted);
  EXPECT_NEAR(changing.angle_deg, 88.666667, kPrinted);
  EXPECT_NEAR(changing.speed_mps, 19.862323, kPrinted);
  EXPECT_NEAR(*changing.acceleration_mps2, -0.917419, kPrinted);
  EXPECT_NEAR(*changing.pos_lat_m, 0.233333, kPrinted);
  EXPECT_EQ(changing.lane, "A0B0_0");
  // Past the half-way point the front bumper is on lane 1: posLat jumps by a lane width.
  EXPECT_EQ(ego.at(76).lane, "A0B0_1");
  EXPECT_NEAR(*ego.at(76).pos_lat_m, -1.05, kPrinted);
  EXPECT_NEAR(*ego.at(76).pos_m, 176.696167, kPrinted);

  EXPECT_EQ(oncoming.front().lane, "B0A0_1");
  EXPECT_NEAR(oncoming.front().x, 390.0, kPrinted);
  EXPECT_NEAR(oncoming.front().angle_deg, 270.0, kPrinted);
}

TEST(FcdReader, ConvertsToComfortInputWithCcpilotHeadings) {
  const FcdData data = readFcd(kFixture);
  const auto& ego = data.vehicle("ego");
  const auto poses = toTimedPoses(ego);
  ASSERT_EQ(poses.size(), ego.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(poses[i].t, ego[i].t);
    EXPECT_EQ(poses[i].x, ego[i].x);
    EXPECT_EQ(poses[i].y, ego[i].y);
  }
  constexpr double kAngleRounding = kFileRounding * std::numbers::pi / 180.0;          // [rad]
  EXPECT_NEAR(poses.front().heading, 0.0, kAngleRounding);                             // east
  EXPECT_NEAR(poses.at(70).heading, 10.0 * std::numbers::pi / 180.0, kAngleRounding);  // angle 80°
  // Westbound: 270° is heading π, on the (−π, π] side.
  EXPECT_NEAR(toTimedPoses(data.vehicle("oncoming")).front().heading, std::numbers::pi, kAngleRounding);
}

/// Lateral offset from lane 0's centre: posLat plus whole lanes (uniform 3.5 m lanes).
std::vector<double> offsetFromLaneZero(const std::vector<FcdSample>& samples) {
  std::vector<double> offsets;
  for (const FcdSample& sample : samples) {
    const int lane_index = std::stoi(sample.lane.substr(sample.lane.rfind('_') + 1));
    offsets.push_back(*sample.pos_lat_m + kLaneWidth * lane_index);
  }
  return offsets;
}

TEST(FcdReader, SumoTimedLaneChangeSpikesAtTheCorners) {
  // docs/comfort-metrics.md: --lanechange.duration 3 at 0.1 s gives ≈ 12 m/s² spikes:
  // lateral speed 3.5/3 m/s starting and stopping within one step.
  const FcdData data = readFcd(kFixture);
  const auto& ego = data.vehicle("ego");
  const auto analysis = control::analyzeComfort(toTimedPoses(ego), {}, offsetFromLaneZero(ego));
  const double corner = kLaneWidth / 3.0 / kStep;  // 11.67 m/s²
  // Road frame: second differences of posLat, whose 6 printed decimals allow
  // 4·kFileRounding/h² of error.
  const double offset_tol = 4.0 * kFileRounding / (kStep * kStep);
  ASSERT_TRUE(analysis.summary.road_lateral.has_value());
  EXPECT_NEAR(analysis.summary.road_lateral->peak_abs_acceleration, corner, offset_tol);
  EXPECT_NEAR(analysis.series.road_lateral_acceleration.at(55), corner, offset_tol);   // t = 5.5 s
  EXPECT_NEAR(analysis.series.road_lateral_acceleration.at(85), -corner, offset_tol);  // t = 8.5 s
  // Vehicle frame: the same spikes, tilted by the lateral slope (≤ 0.03 rad), which
  // mixes in up to 0.03·|a_long| ≤ 0.08 m/s² of SUMO's longitudinal acceleration.
  constexpr double kTiltTol = 0.1;  // [m/s²]
  EXPECT_NEAR(analysis.summary.lateral.peak_abs_acceleration, corner, kTiltTol);
  EXPECT_NEAR(analysis.series.lateral_acceleration.at(55), corner, kTiltTol);
  EXPECT_NEAR(analysis.series.lateral_acceleration.at(85), -corner, kTiltTol);
  // ISO 11270 / UN R79 limit the 0.5 s average of |lateral jerk| to 5 m/s³.
  EXPECT_GT(analysis.summary.lateral.peak_average_abs_jerk, 5.0);
  EXPECT_NEAR(analysis.summary.peak_deceleration, 1.5, 0.1);  // SUMO's braking behind leader
}

/// Writes `text` to a file under the temporary directory, named per process so that
/// concurrent runs (other build trees, ctest -j) do not share it.
std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / ("ccpilot_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path;
}

void expectReadError(const std::filesystem::path& file, const std::vector<std::string>& fragments) {
  try {
    readFcd(file);
    ADD_FAILURE() << "read " << file << " without error";
  } catch (const std::runtime_error& error) {
    for (const std::string& fragment : fragments)
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
          << "'" << error.what() << "' lacks '" << fragment << "'";
  }
}

std::string fcdWithVehicle(const std::string& attributes) {
  return "<fcd-export>\n  <timestep time=\"1.50\">\n    <vehicle id=\"ego\" " + attributes +
         "/>\n  </timestep>\n</fcd-export>\n";
}

TEST(FcdReader, RejectsMissingAndForeignFiles) {
  const auto missing = kFixtureDir / "no_such_file.fcd.xml";
  expectReadError(missing, {"cannot open fcd file", missing.string()});
  const auto garbage = writeTemp("garbage.fcd.xml", "<fcd-export>\n<timestep time=\"0\">\n</fcd-export>\n");
  expectReadError(garbage, {garbage.string() + ":3:", "not well-formed XML"});
  const auto net = kFixtureDir / "straight_two_lane.net.xml";
  expectReadError(net, {net.string(), "not an fcd file: root element is <net>"});
}

TEST(FcdReader, RejectsMalformedAttributesNamingThem) {
  const auto bad_x = writeTemp("bad_x.fcd.xml", fcdWithVehicle(R"(x="1.2.3" y="0" angle="90" speed="1")"));
  expectReadError(bad_x, {bad_x.string() + ":3:", "vehicle 'ego' at time 1.5",
                          "attribute x=\"1.2.3\" is not a finite number"});
  const auto no_angle = writeTemp("no_angle.fcd.xml", fcdWithVehicle(R"(x="1" y="0" speed="1")"));
  expectReadError(no_angle,
                  {no_angle.string() + ":3:", "vehicle 'ego' at time 1.5: missing attribute angle"});
  const auto bad_pos_lat =
      writeTemp("bad_pos_lat.fcd.xml", fcdWithVehicle(R"(x="1" y="0" angle="90" speed="1" posLat="nan")"));
  expectReadError(bad_pos_lat, {"attribute posLat=\"nan\" is not a finite number"});
  const auto bad_time =
      writeTemp("bad_time.fcd.xml", "<fcd-export>\n<timestep time=\"soon\"/>\n</fcd-export>\n");
  expectReadError(bad_time,
                  {bad_time.string() + ":2:", "<timestep>: attribute time=\"soon\" is not a finite number"});
}

TEST(FcdReader, RejectsTimeThatDoesNotIncrease) {
  const std::string vehicle = R"(<vehicle id="ego" x="0" y="0" angle="90" speed="1"/>)";
  const auto repeated = writeTemp("repeated.fcd.xml", "<fcd-export>\n<timestep time=\"1\">" + vehicle +
                                                          "</timestep>\n<timestep time=\"1\">" + vehicle +
                                                          "</timestep>\n</fcd-export>\n");
  expectReadError(repeated, {repeated.string() + ":3:", "vehicle 'ego' at time 1: time does not increase"});
}

TEST(FcdReader, UnknownVehicleIsAnErrorNamingIt) {
  const FcdData data = readFcd(kFixture);
  try {
    data.vehicle("ghost");
    ADD_FAILURE() << "found vehicle 'ghost'";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("no vehicle 'ghost'"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace ccpilot::sumo
