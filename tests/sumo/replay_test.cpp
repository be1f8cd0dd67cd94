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
#include <regex>
#include <set>
#include <sstream>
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

// The issue's bound on replayed poses; moveToXY with keepRoute 2 is exact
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
// A planned path this long is ≥ 120 px at the view's 100 m across 1270 px.
constexpr double kLongPlan = 10.0;  // [m]
// The box around the ego's red pixels centres on its middle to a pixel
// (0.08 m at 12.7 px/m); a view tracking it a step late is off by 3 m.
constexpr double kCentreTolerance = 0.2;  // [m]
// A lane marking, dashed 3 m on 3 m off, whitens half its row of pixels;
// vehicle ids (white text) never a fifth.
constexpr double kMarkingRowFraction = 0.2;
constexpr int kWhiteLevel = 235;  // per 8-bit channel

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

/// Runs of consecutive pixel rows that are lane markings (white across a fifth
/// of the row or more): on a straight east-west road, one per line of paint.
int markingLines(const Image& image) {
  int lines = 0;
  bool in_line = false;
  for (int row = 0; row < image.height; ++row) {
    int white = 0;
    for (int col = 0; col < image.width; ++col) {
      const unsigned char* p = &image.rgb[3 * (std::size_t(row) * image.width + col)];
      white += p[0] >= kWhiteLevel && p[1] >= kWhiteLevel && p[2] >= kWhiteLevel;
    }
    const bool marking = white >= kMarkingRowFraction * image.width;
    lines += marking && !in_line;
    in_line = marking;
  }
  return lines;
}

/// The box around the pixels of one colour: its centre [px] and the pixel count.
struct ColourBox {
  double centre_x = 0, centre_y = 0;
  int width = 0;  ///< [px]
  int pixels = 0;
};

ColourBox boxOfColour(const Image& image, Rgb colour) {
  int x0 = image.width, x1 = -1, y0 = image.height, y1 = -1;
  ColourBox box;
  for (int row = 0; row < image.height; ++row)
    for (int col = 0; col < image.width; ++col) {
      const unsigned char* p = &image.rgb[3 * (std::size_t(row) * image.width + col)];
      if (std::abs(p[0] - colour.r) <= kColourTolerance && std::abs(p[1] - colour.g) <= kColourTolerance &&
          std::abs(p[2] - colour.b) <= kColourTolerance) {
        x0 = std::min(x0, col), x1 = std::max(x1, col), y0 = std::min(y0, row), y1 = std::max(y1, row);
        ++box.pixels;
      }
    }
  // Pixel i covers [i, i + 1): the box's centre is halfway between its outer edges.
  if (box.pixels > 0) box.centre_x = 0.5 * (x0 + x1 + 1), box.centre_y = 0.5 * (y0 + y1 + 1), box.width = x1 - x0 + 1;
  return box;
}

/// Pixels that differ between two images of one size (all of them if the sizes differ).
std::size_t differingPixels(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return std::max(a.rgb.size(), b.rgb.size()) / 3;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < a.rgb.size(); i += 3)
    n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  return n;
}

// highway_overtake: lanes 1–3 open, lane 0 a verge: white lines at its right
// edge, between 1|2 and 2|3 (dashed), and at lane 3's left edge.
constexpr int kHighwayMarkingLines = 4;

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

struct VideoProbe {
  std::string codec;
  int frames = -1, width = 0;
  double duration_s = -1.0;
};

/// What ffprobe reads from a video file: codec, decoded frame count, width, duration.
VideoProbe probeVideo(const fs::path& file) {
  const std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=codec_name,nb_read_frames,width:format=duration -of json '" +
                              file.string() + "'";
  std::string text;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
    ::pclose(pipe);
  }
  VideoProbe probe;
  const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.contains("streams") || j["streams"].empty()) {
    ADD_FAILURE() << "ffprobe cannot read " << file << ": " << text;
    return probe;
  }
  const auto& stream = j["streams"][0];
  probe.codec = stream.value("codec_name", "");
  probe.frames = std::stoi(stream.value("nb_read_frames", "-1"));
  probe.width = stream.value("width", 0);
  probe.duration_s = std::stod(j["format"].value("duration", "-1"));
  return probe;
}

std::size_t sampleCount(const FcdData& fcd) {
  std::size_t n = 0;
  for (const auto& [id, samples] : fcd.vehicles) n += samples.size();
  return n;
}

// The vehicles of GuiView's fleet palette (gui_view.hpp) that the fleet tests colour.
Rgb toRgb(ccpilot::sumo::Rgb c) { return {c.r, c.g, c.b}; }

/// Whether `image` shows a pixel of any fleet palette colour.
bool showsFleetColour(const Image& image) {
  for (const auto& c : kFleetPalette)
    if (pixelsOfColour(image, toRgb(c)) > 0) return true;
  return false;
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
  for (const auto& [t, png, polygons] : r.screenshots) {
    ASSERT_TRUE(fs::exists(png)) << png;
    const Image image = readPng(png);
    EXPECT_GT(image.width * image.height, 0) << png;
    EXPECT_GT(greyVariance(image), kMinGreyVariance) << png;
    EXPECT_EQ(markingLines(image), kHighwayMarkingLines) << png << ": lane markings not drawn across the road";
    const ColourBox ego = boxOfColour(image, kEgoRed);
    EXPECT_GE(ego.pixels, kMinColourPixels) << png << ": ego not highlighted";
    EXPECT_FALSE(showsFleetColour(image)) << png << ": a single-ego run has no fleet colours";
    const double px_per_m = image.width / ViewOptions{}.width_m;
    EXPECT_NEAR(ego.centre_x, 0.5 * image.width, kCentreTolerance * px_per_m) << png << ": ego not centred";
    EXPECT_NEAR(ego.centre_y, 0.5 * image.height, kCentreTolerance * px_per_m) << png << ": ego not centred";
    // Lane keeping plans a step or two ahead only; lane changes plan tens of metres.
    const auto plan = plan_lengths.find(std::lround(t * 10));
    if (plan == plan_lengths.end()) {
      EXPECT_EQ(pixelsOfColour(image, kPlanBlue), 0) << png << ": a path drawn at a step that planned none";
      EXPECT_TRUE(polygons.empty()) << png << ": a path drawn at a step that planned none";
    } else if (plan->second >= kLongPlan) {
      ++frames_with_long_plans;
      EXPECT_GE(pixelsOfColour(image, kPlanBlue), kMinColourPixels) << png << ": planned path not drawn";
      EXPECT_EQ(polygons, std::vector<std::string>{kEgoPlanPolygon}) << png;
    }
  }
  // The overtake's first lane change (about 1 to 7 s) is in the window.
  EXPECT_GE(frames_with_long_plans, 3);
}

TEST(Gui, SameTimeGivesTheSamePictureWhateverBeginAndEvery) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 4.0);
  ReplayOptions from_start;
  from_start.screenshot_dir = scratch.path() / "from_start";
  from_start.every = 10;  // 0, 1, 2, 3, and the last step (3.9 s)
  ReplayOptions later;
  later.screenshot_dir = scratch.path() / "later";
  later.begin = 1.7;
  later.every = 3;  // 1.7, 2.0, 2.3, …, 3.5, 3.8, and the last step
  const ReplayResult a = replayRun(run, from_start), b = replayRun(run, later);
  std::map<long, fs::path> by_time;
  for (const auto& [t, png, polygons] : a.screenshots) by_time[std::lround(t * 10)] = png;
  int compared = 0;
  for (const auto& [t, png, polygons] : b.screenshots) {
    const auto same = by_time.find(std::lround(t * 10));
    if (same == by_time.end()) continue;
    ++compared;
    EXPECT_EQ(differingPixels(readPng(same->second), readPng(png)), 0u) << same->second << " vs " << png;
  }
  EXPECT_EQ(compared, 2);  // 2.0 and 3.9 s
}

TEST(Gui, VideoHasTheFramesAndDurationOfItsSpeedAndFrameRate) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 3.0);  // 30 steps of 0.1 s
  // A small window keeps the test quick.
  const std::string common = "replay '" + run.string() + "' --window 640x480";
  const fs::path mp4 = scratch.path() / "overtake.mp4", gif = scratch.path() / "overtake.gif";
  const ToolRun video = runCcpilot(common + " --view-width 50 --video '" + mp4.string() + "' --speed 2");
  ASSERT_EQ(video.exit_code, 0) << video.err;
  EXPECT_NE(video.err.find("rendering t = "), std::string::npos) << video.err;  // the progress line
  EXPECT_EQ(video.err.find("lane markings need"), std::string::npos) << video.err;  // 12.6 px/m
  // 3 s at twice real time is 1.5 s of video, 37.5 frames at 25 fps: 38 frames, 1.52 s.
  EXPECT_NE(video.out.find("38 frames at 25 fps, 1.52 s"), std::string::npos) << video.out;
  const VideoProbe probe = probeVideo(mp4);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.frames, 38);
  EXPECT_NEAR(probe.duration_s, 1.52, 1e-3);
  // At four times real time and 10 fps a frame shows every fourth step: 0.75 s of video, 7.5 frames: 8, 0.8 s.
  const ToolRun animated = runCcpilot(common + " --video '" + gif.string() + "' --speed 4 --fps 10 --quiet");
  ASSERT_EQ(animated.exit_code, 0) << animated.err;
  EXPECT_EQ(animated.err.find("rendering"), std::string::npos) << animated.err;  // --quiet
  // The default 100 m across ~630 px: 6.3 px/m, too coarse for the markings, and said so.
  EXPECT_NE(animated.err.find("lane markings need 10"), std::string::npos) << animated.err;
  const VideoProbe gif_probe = probeVideo(gif);
  EXPECT_EQ(gif_probe.codec, "gif");
  EXPECT_EQ(gif_probe.frames, 8);
  EXPECT_NEAR(gif_probe.duration_s, 0.8, 1e-3);
  EXPECT_LE(gif_probe.width, 640);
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

// A hand-made fleet output (the format `ccpilot run` writes for a fleet, see
// replay.hpp) from a single-ego run: two more vehicles on the ego's track a
// lane to its left, one 20 m ahead (it leaves at 2.2 s), one 15 m behind, each
// with straight plans of kFleetPlanLength from its pose at the times given.
// (Not to the right: that is highway_overtake's closed verge at first, and a
// vehicle put there makes sumo-gui keep an earlier frame's view in about two
// screenshots of three, with or without this change; see the README.)
constexpr const char* kAhead = "fleet_ahead";
constexpr const char* kBehind = "fleet_behind";
constexpr double kLaneWidth = 3.5;          // [m], highway_overtake
constexpr double kFleetPlanLength = 20.0;   // [m]
// A coloured box this long is a vehicle (5 m) and its plan; a vehicle alone is shorter.
constexpr double kPlanDrawnLength = 15.0;   // [m]
constexpr double kVehicleAloneLength = 7.0; // [m]

struct FleetVehicle {
  std::string id;
  double dx, dy;                   ///< offset from the ego's pose [m]
  std::vector<double> plan_times;  ///< [s], on the 0.1 s grid
  double leaves = 1e9;             ///< last recorded after this [s]
};

constexpr double kAheadLeaves = 2.2;  // [s]
const std::vector<FleetVehicle> kFleet{{kAhead, 20.0, kLaneWidth, {0.0, 1.0, 2.0}, kAheadLeaves},
                                       {kBehind, -15.0, kLaneWidth, {0.0}}};

/// Adds kFleet to the run's fcd.xml and plans.jsonl; summary.json's "fleet"
/// lists `controlled`. The ego's own lines get "id" on every other one.
void makeFleetOutput(const fs::path& run, const std::vector<std::string>& controlled) {
  const std::regex ego_sample(R"re(^(\s*)<vehicle id="ego" x="([^"]+)" y="([^"]+)"(.*)$)re");
  std::istringstream fcd(readFile(run / "fcd.xml"));
  std::ostringstream fleet_fcd, plans;
  std::map<long, std::pair<double, double>> ego_front;  // by 0.1 s step
  long step = -1;
  const std::regex timestep(R"re(<timestep time="([^"]+)")re");
  for (std::string line; std::getline(fcd, line);) {
    fleet_fcd << line << "\n";
    std::smatch m;
    if (std::regex_search(line, m, timestep)) step = std::lround(std::stod(m[1]) * 10);
    if (!std::regex_match(line, m, ego_sample)) continue;
    const double x = std::stod(m[2]), y = std::stod(m[3]);
    ego_front[step] = {x, y};
    for (const auto& v : kFleet)
      if (step <= std::lround(v.leaves * 10))
        fleet_fcd << m[1] << "<vehicle id=\"" << v.id << "\" x=\"" << x + v.dx << "\" y=\"" << y + v.dy << "\""
                << m[4] << "\n";
  }
  std::ofstream(run / "fcd.xml") << fleet_fcd.str();
  std::istringstream ego_plans(readFile(run / "plans.jsonl"));
  int n = 0;
  for (std::string line; std::getline(ego_plans, line); ++n) {
    auto plan = nlohmann::json::parse(line);
    if (n % 2) plan["id"] = "ego";
    plans << plan.dump() << "\n";
  }
  for (const auto& v : kFleet)
    for (const double t : v.plan_times) {
      const auto [x, y] = ego_front.at(std::lround(t * 10));
      const nlohmann::json plan{{"t", t},
                                {"id", v.id},
                                {"start", {{"x", x + v.dx}, {"y", y + v.dy}, {"theta", 0.0}, {"kappa", 0.0}}},
                                {"segments", {{kFleetPlanLength, 0.0, 0.0}}},
                                {"manoeuvre", "keep_lane"}};
      plans << plan.dump() << "\n";
    }
  std::ofstream(run / "plans.jsonl") << plans.str();
  auto summary = nlohmann::json::parse(readFile(run / "summary.json"));
  summary["fleet"] = {{"controlled", controlled}};
  std::ofstream(run / "summary.json") << summary.dump();
}

/// The length along the (east-west) road [m] of the box around `colour`'s pixels.
double boxLength(const Image& image, Rgb colour) {
  return boxOfColour(image, colour).width / (image.width / ViewOptions{}.width_m);
}

TEST(Gui, FleetReplayColoursEveryControlledVehicleAndDrawsItsCurrentPlan) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 3.0);
  makeFleetOutput(run, {"ego", kAhead, kBehind});
  ReplayOptions options;
  options.screenshot_dir = scratch.path() / "png";
  options.every = 5;  // 0.0, 0.5, …, 2.5 and 2.9 s
  const ReplayResult r = replayRun(run, options);
  EXPECT_LE(r.max_deviation_m, kPoseTolerance) << r.worst_vehicle << " at t = " << r.worst_time;
  ASSERT_EQ(r.screenshots.size(), 7u);
  // In fleet order but the followed ego: the palette's first two colours.
  const Rgb ahead_colour = toRgb(fleetColour(0)), behind_colour = toRgb(fleetColour(1));
  for (const auto& [t, png, polygons] : r.screenshots) {
    const Image image = readPng(png);
    const std::set<std::string> drawn(polygons.begin(), polygons.end());
    // Ahead plans every second: current while it is there. Behind planned at 0 s only: current up to 1.0 s.
    const bool ahead_there = t <= kAheadLeaves, behind_current = t <= 1.0 + 1e-9;
    std::set<std::string> expected;
    if (ahead_there) expected.insert(fleetPlanPolygon(kAhead));
    if (behind_current) expected.insert(fleetPlanPolygon(kBehind));
    if (t > 0.05) expected.insert(kEgoPlanPolygon);  // the ego's first plan is at 0.1 s
    EXPECT_EQ(drawn, expected) << png;
    const ColourBox ego = boxOfColour(image, kEgoRed);
    EXPECT_GE(ego.pixels, kMinColourPixels) << png << ": the followed ego is not red";
    const double px_per_m = image.width / ViewOptions{}.width_m;
    EXPECT_NEAR(ego.centre_x, 0.5 * image.width, kCentreTolerance * px_per_m) << png << ": ego not centred";
    EXPECT_GE(pixelsOfColour(image, behind_colour), kMinColourPixels) << png << ": " << kBehind << " not coloured";
    if (ahead_there) {
      EXPECT_GE(pixelsOfColour(image, ahead_colour), kMinColourPixels) << png << ": " << kAhead << " not coloured";
      EXPECT_GE(boxLength(image, ahead_colour), kPlanDrawnLength) << png << ": " << kAhead << "'s plan not drawn";
    } else {
      EXPECT_EQ(pixelsOfColour(image, ahead_colour), 0) << png << ": " << kAhead << " or its plan is left behind";
    }
    if (behind_current)
      EXPECT_GE(boxLength(image, behind_colour), kPlanDrawnLength) << png << ": " << kBehind << "'s plan not drawn";
    else
      EXPECT_LE(boxLength(image, behind_colour), kVehicleAloneLength)
          << png << ": " << kBehind << "'s plan, more than 1 s old, is drawn";
  }
}

TEST(Gui, FleetWithoutAnEgoFollowsTheFirstControlledVehicleAndSaysSo) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 3.0);
  makeFleetOutput(run, {kAhead, kBehind});
  auto summary = nlohmann::json::parse(readFile(run / "summary.json"));
  summary.erase("ego");
  std::ofstream(run / "summary.json") << summary.dump();
  // Every ego line now needs its id: there is no summary ego to give it to.
  std::ostringstream plans;
  std::istringstream lines(readFile(run / "plans.jsonl"));
  for (std::string line; std::getline(lines, line);) {
    auto plan = nlohmann::json::parse(line);
    if (!plan.contains("id")) plan["id"] = "ego";
    plans << plan.dump() << "\n";
  }
  std::ofstream(run / "plans.jsonl") << plans.str();
  const fs::path png_dir = scratch.path() / "png";
  const ToolRun replay = runCcpilot("replay '" + run.string() + "' --screenshots '" + png_dir.string() +
                                    "' --every 5 --end 0.5 --window 1270x600 --quiet");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const std::string note = "summary.json names no ego: the view follows the first controlled vehicle";
  const auto at = replay.err.find(note);
  EXPECT_NE(at, std::string::npos) << replay.err;
  EXPECT_EQ(replay.err.find(note, at + 1), std::string::npos) << "said more than once: " << replay.err;
  const Image image = readPng(png_dir / "t0000.50.png");
  // Ahead is followed: red and centred; behind keeps its palette colour; the
  // uncontrolled "ego" neither.
  const ColourBox followed = boxOfColour(image, kEgoRed);
  ASSERT_GE(followed.pixels, kMinColourPixels);
  const double px_per_m = image.width / ViewOptions{}.width_m;
  EXPECT_NEAR(followed.centre_x, 0.5 * image.width, kCentreTolerance * px_per_m);
  EXPECT_NEAR(followed.centre_y, 0.5 * image.height, kCentreTolerance * px_per_m);
  EXPECT_EQ(pixelsOfColour(image, toRgb(fleetColour(0))), 0);
  EXPECT_GE(boxLength(image, toRgb(fleetColour(1))), kPlanDrawnLength);
  EXPECT_GE(pixelsOfColour(image, kPlanBlue), kMinColourPixels) << "the followed vehicle's plan is not drawn";
}

TEST(Gui, SingleEgoRunInTheFleetFormatLooksAsBefore) {
  ScratchDir scratch;
  const fs::path old_format = scratch.path() / "old";
  recordRun(old_format, 2.0);
  const fs::path fleet_format = scratch.path() / "fleet";
  fs::copy(old_format, fleet_format);
  std::ostringstream plans;
  std::istringstream lines(readFile(fleet_format / "plans.jsonl"));
  for (std::string line; std::getline(lines, line);) {
    auto plan = nlohmann::json::parse(line);
    plan["id"] = "ego";
    plans << plan.dump() << "\n";
  }
  std::ofstream(fleet_format / "plans.jsonl") << plans.str();
  auto summary = nlohmann::json::parse(readFile(fleet_format / "summary.json"));
  summary["fleet"] = {{"controlled", {"ego"}}};
  std::ofstream(fleet_format / "summary.json") << summary.dump();
  ReplayOptions a, b;
  a.screenshot_dir = scratch.path() / "old_png";
  b.screenshot_dir = scratch.path() / "fleet_png";
  a.every = b.every = 5;
  const ReplayResult old_replay = replayRun(old_format, a), fleet_replay = replayRun(fleet_format, b);
  ASSERT_EQ(old_replay.screenshots.size(), fleet_replay.screenshots.size());
  for (std::size_t i = 0; i < old_replay.screenshots.size(); ++i) {
    EXPECT_EQ(old_replay.screenshots[i].polygons, fleet_replay.screenshots[i].polygons);
    EXPECT_EQ(differingPixels(readPng(old_replay.screenshots[i].file), readPng(fleet_replay.screenshots[i].file)), 0u)
        << old_replay.screenshots[i].file << " vs " << fleet_replay.screenshots[i].file;
  }
}

TEST(ReplayInput, PlanLineWithoutIdAndNoEgoIsRejected) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 1.0);
  auto summary = nlohmann::json::parse(readFile(run / "summary.json"));
  summary.erase("ego");
  summary["fleet"] = {{"controlled", {"ego"}}};
  std::ofstream(run / "summary.json") << summary.dump();
  // Lines as older runs wrote them, without "id".
  std::stringstream lines(readFile(run / "plans.jsonl"));
  std::ofstream plans(run / "plans.jsonl");
  for (std::string line; std::getline(lines, line);) {
    auto j = nlohmann::json::parse(line);
    j.erase("id");
    plans << j.dump() << "\n";
  }
  plans.close();
  const ToolRun r = runCcpilot("replay '" + run.string() + "'", "env -u DISPLAY");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("plans.jsonl:1: a line without \"id\", and summary.json names no \"ego\""), std::string::npos)
      << r.err;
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

TEST(ReplayInput, BadArgumentsExitWithUsageCode) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  recordRun(run, 1.0);
  const std::string replay = "replay '" + run.string() + "'";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases{
      {"replay --video x.mp4", "outdir is required"},
      {replay + " --video '" + (scratch.path() / "no_such_dir" / "x.mp4").string() + "'", "cannot be written"},
      {replay + " --video '" + (scratch.path() / "x.avi").string() + "'", "must be .mp4 (H.264) or .gif"},
      {replay + " --video '" + scratch.path().string() + "/.mp4'", "must be .mp4"},
      {replay + " --window 1280", "expected WIDTHxHEIGHT"},
      {replay + " --window 0x600", "expected WIDTHxHEIGHT"},
      {replay + " --view-width -5", "--view-width"},
      {replay + " --fps 0", "--fps"},
      {replay + " --speed 0", "--speed"},
  };
  for (const auto& c : cases) {
    const ToolRun r = runCcpilot(c.args, "env -u DISPLAY");
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  // Without ffmpeg on PATH --video says so before anything is rendered.
  const ToolRun no_ffmpeg = runCcpilot(replay + " --video '" + (scratch.path() / "x.mp4").string() + "'",
                                       "env -u DISPLAY PATH=/nonexistent");
  EXPECT_EQ(no_ffmpeg.exit_code, 2) << no_ffmpeg.err;
  EXPECT_NE(no_ffmpeg.err.find("needs ffmpeg, which is not on PATH"), std::string::npos) << no_ffmpeg.err;
  // A DISPLAY that names no X server is reported as such.
  const ToolRun bad_display = runCcpilot(replay + " --screenshots '" + (scratch.path() / "png").string() + "'",
                                         "env DISPLAY=:987654");
  EXPECT_EQ(bad_display.exit_code, 2) << bad_display.err;
  EXPECT_NE(bad_display.err.find("cannot open the X display DISPLAY=:987654"), std::string::npos) << bad_display.err;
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
