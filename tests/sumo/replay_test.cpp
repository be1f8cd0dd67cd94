// `ccpilot replay` and `ccpilot run --gui` with real sumo-gui.
//
// Gui.* need an X display: ctest runs them as one test, sumo.Gui, under
// xvfb-run (CMakeLists.txt); the discovered sumo.* tests leave them out.
// ReplayInput.* need no display: they check what is rejected before sumo-gui starts.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccpilot/sumo/fcd_reader.hpp"
#include "ccpilot/sumo/replay.hpp"
#include "ccpilot/sumo/sumo_run.hpp"
#include "../support/tool_run.hpp"

namespace ccpilot::sumo {
namespace {

namespace fs = std::filesystem;
using ccpilot::testing::readFile;
using ccpilot::testing::runCcpilot;
using ccpilot::testing::ScratchDir;
using ccpilot::testing::ToolRun;

// The bound on replayed poses; moveToXY with keepRoute 2 is exact
// (sumo-facts.md), so anything above 0 would already be suspicious.
constexpr double kPoseTolerance = 1e-3;  // [m]
// The live run and the headless run print the same doubles (precision 6).
constexpr double kSameRunTolerance = 1e-9;  // [m]
// A blank or single-colour screenshot has grey-level variance 0; road on
// ground alone gives thousands.
constexpr double kMinGreyVariance = 100.0;
// The ego (5 m × 1.8 m) and its planned path cover hundreds of pixels at the
// view's 200 m width; a few dozen is a safe floor that absence cannot reach.
constexpr int kMinColourPixels = 30;
constexpr int kColourTolerance = 12;  // per 8-bit channel
// A planned path this long is ≥ 60 px at the view's 200 m across 1270 px.
constexpr double kLongPlan = 10.0;  // [m]

const fs::path kScenarios = fs::path(CCPILOT_SOURCE_DIR) / "sumo_scenarios";

/// Records what `ccpilot run highway_overtake --end END --out OUT [--gui]` does.
void recordRun(const fs::path& out, double end, bool gui = false) {
  RunOptions options;
  options.end_time = end;
  options.out_dir = out;
  options.progress = false;
  options.gui = gui;
  const RunResult run = runScenario(loadScenario(kScenarios / "highway_overtake"), options);
  if (!run.ok) throw std::runtime_error("recording " + out.string() + " failed: " + run.message);
}

struct Rgb {
  int r, g, b;
};

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row-major, 3 bytes a pixel
};

Image readPng(const fs::path& file) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  Image image;
  if (!png_image_begin_read_from_file(&png, file.c_str())) {
    ADD_FAILURE() << file << ": " << png.message;
    return image;
  }
  png.format = PNG_FORMAT_RGB;
  image.width = int(png.width);
  image.height = int(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) ADD_FAILURE() << file << ": " << png.message;
  return image;
}

double greyVariance(const Image& image) {
  const std::size_t pixels = image.rgb.size() / 3;
  if (pixels == 0) return 0.0;
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < pixels; ++i) {
    const double grey = (image.rgb[3 * i] + image.rgb[3 * i + 1] + image.rgb[3 * i + 2]) / 3.0;
    sum += grey;
    sum_sq += grey * grey;
  }
  const double mean = sum / double(pixels);
  return sum_sq / double(pixels) - mean * mean;
}

int pixelsOfColour(const Image& image, Rgb colour) {
  int count = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3)
    count += std::abs(image.rgb[i] - colour.r) <= kColourTolerance &&
             std::abs(image.rgb[i + 1] - colour.g) <= kColourTolerance &&
             std::abs(image.rgb[i + 2] - colour.b) <= kColourTolerance;
  return count;
}

// GuiView's colours (src/sumo/gui_api.cpp).
constexpr Rgb kEgoRed{230, 20, 20};
constexpr Rgb kPlanBlue{0, 170, 255};

/// Length [m] of the path planned at each step of plans.jsonl, by time in 0.1 s steps.
std::map<long, double> planLengths(const fs::path& plans_jsonl) {
  std::map<long, double> lengths;
  std::ifstream in(plans_jsonl);
  for (std::string line; std::getline(in, line);) {
    const auto plan = nlohmann::json::parse(line);
    double length = 0.0;
    for (const auto& segment : plan.at("segments")) length += segment.at(0).get<double>();
    lengths[std::lround(plan.at("t").get<double>() * 10)] = length;
  }
  return lengths;
}

std::size_t sampleCount(const FcdData& fcd) {
  std::size_t n = 0;
  for (const auto& [id, samples] : fcd.vehicles) n += samples.size();
  return n;
}

TEST(Gui, ReplayPutsEveryVehicleAtItsRecordedPoseAndSavesScreenshots) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 15.0);
  const FcdData fcd = readFcd(run / "fcd.xml");
  ReplayOptions options;
  options.screenshot_dir = scratch.path() / "png";
  options.every = 10;
  const ReplayResult r = replayRun(run, options);
  EXPECT_EQ(r.steps, 150u);  // 0.0 … 14.9 s at 0.1 s
  EXPECT_EQ(r.vehicles, fcd.vehicles.size());
  EXPECT_EQ(r.samples_compared, sampleCount(fcd));  // every vehicle at every step
  EXPECT_LE(r.max_deviation_m, kPoseTolerance) << r.worst_vehicle << " at t = " << r.worst_time;
  std::cout << "max deviation " << r.max_deviation_m << " m over " << r.samples_compared << " poses\n";
  // One a second, and the last step.
  ASSERT_EQ(r.screenshots.size(), 16u);
  const auto plan_lengths = planLengths(run / "plans.jsonl");
  int frames_with_long_plans = 0;
  for (const auto& [t, png] : r.screenshots) {
    ASSERT_TRUE(fs::exists(png)) << png;
    const Image image = readPng(png);
    EXPECT_GT(image.width * image.height, 0) << png;
    EXPECT_GT(greyVariance(image), kMinGreyVariance) << png;
    EXPECT_GE(pixelsOfColour(image, kEgoRed), kMinColourPixels) << png << ": ego not highlighted";
    // Lane keeping plans a step or two ahead only; lane changes plan tens of metres.
    const auto plan = plan_lengths.find(std::lround(t * 10));
    if (plan == plan_lengths.end()) {
      EXPECT_EQ(pixelsOfColour(image, kPlanBlue), 0) << png << ": a path drawn at a step that planned none";
    } else if (plan->second >= kLongPlan) {
      ++frames_with_long_plans;
      EXPECT_GE(pixelsOfColour(image, kPlanBlue), kMinColourPixels) << png << ": planned path not drawn";
    }
  }
  // The overtake's first lane change (about 1 to 7 s) is in the window.
  EXPECT_GE(frames_with_long_plans, 3);
}

TEST(Gui, LiveRunDrivesTheSameTrajectoryAsTheHeadlessRun) {
  ScratchDir scratch;
  recordRun(scratch.path() / "headless", 2.0);
  recordRun(scratch.path() / "gui", 2.0, /*gui=*/true);
  const FcdData headless = readFcd(scratch.path() / "headless" / "fcd.xml");
  const FcdData gui = readFcd(scratch.path() / "gui" / "fcd.xml");
  ASSERT_EQ(gui.vehicles.size(), headless.vehicles.size());
  ASSERT_GT(sampleCount(gui), 0u);
  for (const auto& [id, samples] : headless.vehicles) {
    const auto& live = gui.vehicle(id);
    ASSERT_EQ(live.size(), samples.size()) << id;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      EXPECT_NEAR(live[i].x, samples[i].x, kSameRunTolerance) << id << " at t = " << samples[i].t;
      EXPECT_NEAR(live[i].y, samples[i].y, kSameRunTolerance) << id << " at t = " << samples[i].t;
    }
  }
  EXPECT_EQ(readFile(scratch.path() / "gui" / "plans.jsonl"), readFile(scratch.path() / "headless" / "plans.jsonl"));
}

TEST(ReplayInput, DirectoryThatIsNotARunExitsWithUsageCode) {
  ScratchDir scratch;
  const ToolRun r = runCcpilot("replay '" + (scratch.path() / "missing").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is not a directory"), std::string::npos) << r.err;
}

TEST(ReplayInput, MissingFcdExitsWithUsageCode) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 1.0);
  fs::remove(run / "fcd.xml");
  const ToolRun r = runCcpilot("replay '" + run.string() + "' --screenshots '" + scratch.path().string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("has no fcd.xml"), std::string::npos) << r.err;
}

TEST(ReplayInput, FcdOfAnotherNetworkExitsWithUsageCode) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 1.0);
  // Point the run at the lane_change network (edge "road"), keeping highway_overtake's fcd.
  auto summary = nlohmann::json::parse(readFile(run / "summary.json"));
  summary["sumocfg"] = (kScenarios / "lane_change" / "lane_change.sumocfg").string();
  std::ofstream(run / "summary.json") << summary.dump();
  const ToolRun r = runCcpilot("replay '" + run.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("which is not in the network"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the run used another network"), std::string::npos) << r.err;
}

TEST(ReplayInput, TimeWindowWithoutStepsIsRejected) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 1.0);
  ReplayOptions options;
  options.begin = 5.0;
  options.end = 6.0;
  EXPECT_THROW(replayRun(run, options), ReplayInputError);
  options = {};
  options.every = 0;
  EXPECT_THROW(replayRun(run, options), std::invalid_argument);
}

TEST(ReplayInput, NoDisplayPointsToXvfbRun) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 1.0);
  const ToolRun replay = runCcpilot("replay '" + run.string() + "'", "env -u DISPLAY");
  EXPECT_EQ(replay.exit_code, 2);
  EXPECT_NE(replay.err.find("xvfb-run -a -s \"-screen 0 1280x800x24\" ccpilot replay"), std::string::npos)
      << replay.err;
  EXPECT_NE(replay.err.find("--screenshots"), std::string::npos) << replay.err;
  const ToolRun live = runCcpilot("run --gui --end 1 --out '" + (scratch.path() / "live").string() + "'",
                                  "env -u DISPLAY");
  EXPECT_EQ(live.exit_code, 2);
  EXPECT_NE(live.err.find("xvfb-run"), std::string::npos) << live.err;
}

}  // namespace
}  // namespace ccpilot::sumo
