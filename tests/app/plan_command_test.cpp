// `ccpilot plan` through the real binary: the JSON it prints, batch mode and its
// exit codes, and that garbage input never crashes it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Figures printed by the tool go through decimal text: they round-trip exactly,
// but sums over segments and sampled end points collect a little rounding.
constexpr double kLengthTolerance = 1e-9;     // [m]
constexpr double kCurvatureTolerance = 1e-9;  // [1/m]
constexpr double kEndTolerance = 1e-6;        // [m], [rad]: the issue's closure tolerance

struct ToolRun {
  int exit_code = -1;
  std::string out, err;
  std::vector<std::string> lines() const {
    std::vector<std::string> result;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) result.push_back(line);
    return result;
  }
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A scratch file unique to this process and test, removed at scope exit.
class TempFile {
 public:
  explicit TempFile(const std::string& tag) {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("ccpilot_plan_test_" + std::to_string(::getpid()) + "_" +
                                         info->name() + "_" + tag);
  }
  ~TempFile() {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const fs::path& path() const { return path_; }
  void write(const std::string& content) const { std::ofstream(path_, std::ios::binary) << content; }

 private:
  fs::path path_;
};

/// Runs `ccpilot <args>` (args already shell-quoted where needed), feeding `input`
/// on stdin, and collects exit code, stdout and stderr.
ToolRun runCcpilot(const std::string& args, const std::string& input = "") {
  const TempFile in("stdin"), out("stdout"), err("stderr");
  in.write(input);
  const std::string command = "'" CCPILOT_BINARY "' " + args + " < '" + in.path().string() +
                              "' > '" + out.path().string() + "' 2> '" + err.path().string() + "'";
  const int status = std::system(command.c_str());
  ToolRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = readFile(out.path());
  run.err = readFile(err.path());
  return run;
}

void expectConfiguration(const json& q, double x, double y, double theta, double kappa) {
  EXPECT_EQ(q.at("x").get<double>(), x);
  EXPECT_EQ(q.at("y").get<double>(), y);
  EXPECT_EQ(q.at("theta").get<double>(), theta);
  EXPECT_EQ(q.at("kappa").get<double>(), kappa);
}

/// Segments are {length ≥ 0, kappa, sigma}, chained without curvature jumps,
/// starting at `start_kappa`, and their lengths add up to the path length.
void expectConsistentSegments(const json& plan, double start_kappa) {
  const json& segments = plan.at("segments");
  ASSERT_TRUE(segments.is_array());
  ASSERT_FALSE(segments.empty());
  double kappa = start_kappa, total = 0.0;
  for (const json& seg : segments) {
    ASSERT_EQ(seg.size(), 3u) << seg;
    const double length = seg.at("length").get<double>();
    EXPECT_GE(length, 0.0);
    EXPECT_NEAR(seg.at("kappa").get<double>(), kappa, kCurvatureTolerance) << seg;
    kappa = seg.at("kappa").get<double>() + seg.at("sigma").get<double>() * length;
    total += length;
  }
  EXPECT_NEAR(total, plan.at("length").get<double>(), kLengthTolerance);
}

TEST(PlanCommand, SingleQueryPrintsTheDocumentedJson) {
  const ToolRun run = runCcpilot("plan --start 0,0,0,0 --goal 10,2,0,0");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json plan = json::parse(run.out);  // exactly one JSON object, nothing else
  ASSERT_TRUE(plan.is_object());
  for (const char* key : {"status", "message", "start", "goal", "length", "segments"})
    EXPECT_TRUE(plan.contains(key)) << key;
  EXPECT_FALSE(plan.contains("points"));  // only with --sample
  EXPECT_EQ(plan.at("status"), "ok");
  EXPECT_EQ(plan.at("message"), "");
  expectConfiguration(plan.at("start"), 0, 0, 0, 0);
  expectConfiguration(plan.at("goal"), 10, 2, 0, 0);
  EXPECT_GT(plan.at("length").get<double>(), std::hypot(10.0, 2.0));
  expectConsistentSegments(plan, 0.0);
}

TEST(PlanCommand, SampleAddsPointsFromStartToGoal) {
  constexpr double kStep = 0.25;
  const ToolRun run = runCcpilot("plan --start 1,-2,0.3,0.2 --goal 9,4,2.0,-0.4 --sample 0.25");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json plan = json::parse(run.out);
  ASSERT_EQ(plan.at("status"), "ok") << plan.at("message");
  expectConsistentSegments(plan, 0.2);
  const json& points = plan.at("points");
  ASSERT_GE(points.size(), 2u);
  const double length = plan.at("length").get<double>();
  EXPECT_EQ(points.size(), std::size_t(std::ceil(length / kStep)) + 1);
  const json& first = points.front();
  EXPECT_EQ(first.at("s").get<double>(), 0.0);
  expectConfiguration(first, 1, -2, 0.3, 0.2);
  const json& last = points.back();
  EXPECT_NEAR(last.at("s").get<double>(), length, kLengthTolerance);
  EXPECT_NEAR(last.at("x").get<double>(), 9, kEndTolerance);
  EXPECT_NEAR(last.at("y").get<double>(), 4, kEndTolerance);
  EXPECT_NEAR(last.at("theta").get<double>(), 2.0, kEndTolerance);
  EXPECT_NEAR(last.at("kappa").get<double>(), -0.4, kCurvatureTolerance);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double ds = points[i].at("s").get<double>() - points[i - 1].at("s").get<double>();
    EXPECT_GT(ds, 0.0) << i;
    EXPECT_LE(ds, kStep + kLengthTolerance) << i;
    // Consecutive points are no further apart than the arc between them.
    const double chord = std::hypot(points[i].at("x").get<double>() - points[i - 1].at("x").get<double>(),
                                    points[i].at("y").get<double>() - points[i - 1].at("y").get<double>());
    EXPECT_LE(chord, ds + kLengthTolerance) << i;
  }
}

TEST(PlanCommand, BoundsAndAlphasReachThePlanner) {
  constexpr double kKappaMax = 0.5, kSigmaMin = 0.2, kSigmaMax = 0.3;
  const ToolRun run = runCcpilot(
      "plan --start 0,0,0,0 --goal 6,12,3,0 --kappa-max 0.5 --sigma-min 0.2 --sigma-max 0.3 --alpha 0,1,0,1");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json plan = json::parse(run.out);
  ASSERT_EQ(plan.at("status"), "ok") << plan.at("message");
  expectConsistentSegments(plan, 0.0);
  bool saw_sigma_min = false, saw_sigma_max = false;
  for (const json& seg : plan.at("segments")) {
    const double kappa = seg.at("kappa").get<double>(), sigma = seg.at("sigma").get<double>();
    const double end_kappa = kappa + sigma * seg.at("length").get<double>();
    EXPECT_LE(std::abs(kappa), kKappaMax * (1 + 1e-12));
    EXPECT_LE(std::abs(end_kappa), kKappaMax * (1 + 1e-12));
    if (sigma == 0.0) continue;
    // α = 0 and α = 1 put each clothoid on one of the two bounds (eq. 2–5).
    saw_sigma_min |= std::abs(sigma) == kSigmaMin;
    saw_sigma_max |= std::abs(sigma) == kSigmaMax;
    EXPECT_TRUE(std::abs(sigma) == kSigmaMin || std::abs(sigma) == kSigmaMax) << seg;
  }
  EXPECT_TRUE(saw_sigma_min);
  EXPECT_TRUE(saw_sigma_max);
}

TEST(PlanCommand, AGoalOnlyALoopReachesIsPlannedWithTheLoop) {
  // Straight behind with the opposite heading: no DCC turns the short way there;
  // the planner answers with a loop (a turn the long way round).
  const ToolRun run = runCcpilot("plan --start 0,0,0,0 --goal -5,0,3.141592653589793,0");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const json plan = json::parse(run.out);
  EXPECT_EQ(plan.at("status"), "ok") << plan;
  expectConfiguration(plan.at("goal"), -5, 0, 3.141592653589793, 0);
  expectConsistentSegments(plan, 0.0);
  double turning = 0.0;
  for (const json& seg : plan.at("segments")) {
    const double length = seg.at("length"), kappa = seg.at("kappa"), sigma = seg.at("sigma");
    turning += std::abs(length * (kappa + 0.5 * sigma * length));
  }
  EXPECT_GT(turning, 3.141592653589793);
}

TEST(PlanCommand, NoSolutionIsAnAnswerNotAnError) {
  // The line-free lane change has no path to a goal behind the start.
  const ToolRun run = runCcpilot("plan --start 0,0,0,0 --goal -5,0,3.141592653589793,0 --lane-change");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const json plan = json::parse(run.out);
  EXPECT_EQ(plan.at("status"), "no_solution");
  EXPECT_FALSE(plan.at("message").get<std::string>().empty());
  EXPECT_TRUE(plan.at("segments").empty());
}

TEST(PlanCommand, BatchAnswersEveryQueryInOrder) {
  const TempFile batch("queries");
  batch.write(
      "# x0 y0 theta0 kappa0 x1 y1 theta1 kappa1\n"  // 1: comment
      "0 0 0 0 10 2 0 0\n"                          // 2: lane change
      "\n"                                          // 3: blank
      "0 0 0 0 -5 0 3.141592653589793 0\n"          // 4: a loop
      "0 0 0 0 10 2 0\n"                            // 5: seven numbers
      "  \t # only a comment\n"                     // 6: skipped
      "0 0 0 0.3 8 -3 -0.6 0.2   # curved ends\n"   // 7: ok, trailing comment
      "0 0 zero 0 1 1 1 0\n"                        // 8: not a number
      "0 0 0 0 5 5 1.5707963267948966 2\n");        // 9: |kappa| > kappa_max
  const ToolRun run = runCcpilot("plan --batch '" + batch.path().string() + "'");
  EXPECT_EQ(run.exit_code, 2) << "malformed lines make the exit status 2";
  const std::vector<std::string> lines = run.lines();
  ASSERT_EQ(lines.size(), 6u) << run.out;
  std::vector<json> plans;
  for (const std::string& line : lines) plans.push_back(json::parse(line));
  EXPECT_EQ(plans[0].at("status"), "ok");
  expectConfiguration(plans[0].at("goal"), 10, 2, 0, 0);
  expectConsistentSegments(plans[0], 0.0);
  EXPECT_EQ(plans[1].at("status"), "ok");
  expectConsistentSegments(plans[1], 0.0);
  EXPECT_EQ(plans[2].at("status"), "error");
  EXPECT_NE(plans[2].at("message").get<std::string>().find("line 5"), std::string::npos) << plans[2];
  EXPECT_EQ(plans[3].at("status"), "ok");
  expectConfiguration(plans[3].at("start"), 0, 0, 0, 0.3);
  expectConsistentSegments(plans[3], 0.3);
  EXPECT_EQ(plans[4].at("status"), "error");
  EXPECT_NE(plans[4].at("message").get<std::string>().find("line 8"), std::string::npos) << plans[4];
  EXPECT_NE(plans[4].at("message").get<std::string>().find("zero"), std::string::npos) << plans[4];
  EXPECT_EQ(plans[5].at("status"), "error");
  EXPECT_NE(plans[5].at("message").get<std::string>().find("line 9"), std::string::npos) << plans[5];
  EXPECT_NE(plans[5].at("message").get<std::string>().find("kappa"), std::string::npos) << plans[5];
}

TEST(PlanCommand, BatchWithoutMalformedLinesExitsZero) {
  // no_solution is an answer: it does not make the run fail.
  const ToolRun run = runCcpilot("plan --batch - --speed 25 --lane-change", "0 0 0 0 180 3.5 0 0\n0 0 0 0 -5 0 3.14159 0\n");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const std::vector<std::string> lines = run.lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(json::parse(lines[0]).at("status"), "ok");
  EXPECT_EQ(json::parse(lines[1]).at("status"), "no_solution");
}

// ---- fuzz-style: seeded garbage through stdin --------------------------
std::string randomToken(std::mt19937_64& rng) {
  static const std::vector<std::string> specials{
      "nan", "-nan", "NaN", "inf", "-inf", "infinity", "1e308", "-1e308", "1e400", "1e-400",
      "1e300", "-1e300", "4.9e-324", "0x1p3", "1,5", "--1", "+", ".", "1e", "0.5.5", "\xff\xfe",
      "\xc3\x28", "#", "1#2"};
  std::uniform_int_distribution<int> kind(0, 3);
  switch (kind(rng)) {
    case 0: return specials[std::uniform_int_distribution<std::size_t>(0, specials.size() - 1)(rng)];
    case 1: return std::to_string(std::uniform_real_distribution<double>(-30, 30)(rng));
    case 2: return std::to_string(std::uniform_real_distribution<double>(-1, 1)(rng));
    default: {
      const double magnitude = std::pow(10.0, std::uniform_real_distribution<double>(-300, 300)(rng));
      std::ostringstream s;
      s << (kind(rng) < 2 ? -magnitude : magnitude);
      return s.str();
    }
  }
}

std::string randomLine(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> shape(0, 9);
  std::string line;
  switch (shape(rng)) {
    case 0: {  // raw bytes, anything but the line break; \v and \f are left out
               // because whether they make a line "blank" is not specified
      const int length = std::uniform_int_distribution<int>(0, 200)(rng);
      std::uniform_int_distribution<int> byte(0, 255);
      for (int i = 0; i < length; ++i) {
        const char c = char(byte(rng));
        if (c != '\n' && c != '\v' && c != '\f') line += c;
      }
      return line;
    }
    case 1: {  // a very long line
      const int tokens = std::uniform_int_distribution<int>(1000, 20000)(rng);
      for (int i = 0; i < tokens; ++i) line += randomToken(rng) + " ";
      return line;
    }
    case 2:
      return std::uniform_int_distribution<int>(0, 1)(rng) ? "" : "   # a comment";
    default: {  // mostly the right count of mostly plausible numbers
      const int count = shape(rng) < 3 ? std::uniform_int_distribution<int>(0, 12)(rng) : 8;
      for (int i = 0; i < count; ++i) line += randomToken(rng) + (i % 3 ? " " : "\t");
      if (shape(rng) == 0) line += "# trailing";
      return line;
    }
  }
}

/// Whether the tool owes an answer for this line: not blank, not only a comment.
bool isQuery(const std::string& line) {
  const std::string content = line.substr(0, line.find('#'));
  return content.find_first_not_of(" \t\r") != std::string::npos;
}

TEST(PlanCommand, BatchSurvivesGarbageOnStdin) {
  constexpr unsigned kSeed = 20110828;
  constexpr int kLines = 600;
  std::mt19937_64 rng(kSeed);
  std::string input;
  std::vector<std::size_t> query_line_numbers;
  for (int i = 1; i <= kLines; ++i) {
    const std::string line = randomLine(rng);
    if (isQuery(line)) query_line_numbers.push_back(std::size_t(i));
    input += line + "\n";
  }
  const ToolRun run = runCcpilot("plan --batch -", input);
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 2)
      << "seed " << kSeed << ": exit " << run.exit_code << ", stderr: " << run.err;
  EXPECT_EQ(run.exit_code, 2) << "garbage must be reported as malformed";
  const std::vector<std::string> lines = run.lines();
  ASSERT_EQ(lines.size(), query_line_numbers.size()) << "seed " << kSeed;
  int answers[3] = {0, 0, 0};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    json plan;
    ASSERT_NO_THROW(plan = json::parse(lines[i])) << "output line " << i + 1 << ": " << lines[i];
    const std::string status = plan.at("status");
    ASSERT_TRUE(status == "ok" || status == "no_solution" || status == "error") << status;
    ++answers[status == "ok" ? 0 : status == "no_solution" ? 1 : 2];
    if (status == "error") {
      // Errors name the input line they answer, which also checks the order.
      const std::string tag = "line " + std::to_string(query_line_numbers[i]) + ":";
      EXPECT_EQ(plan.at("message").get<std::string>().rfind(tag, 0), 0u) << plan.at("message");
    }
  }
  EXPECT_GT(answers[0], 0) << "the generator also makes feasible queries";
  EXPECT_GT(answers[2], 0);
}

// ---- road users: bounds from a speed, the lane change `run` drives ------
// A 3.5 m lane change over 180 m at 25 m/s, as on a highway.
constexpr double kRoadSpeed = 25.0;                        // [m/s]
constexpr double kJerkMax = 0.4, kAccelerationMax = 0.8;  // [m/s³], [m/s²]
const std::string kRoadQuery = "plan --start 0,0,0,0 --goal 180,3.5,0,0 --speed 25 --j-lat-max 0.4 --a-lat-max 0.8";

/// The largest |κ| and |σ| of a plan's segments (κ at both ends of each).
std::pair<double, double> peakCurvatureAndSharpness(const json& plan) {
  double kappa = 0.0, sigma = 0.0;
  for (const json& seg : plan.at("segments")) {
    const double k0 = seg.at("kappa").get<double>(), s = seg.at("sigma").get<double>();
    kappa = std::max({kappa, std::abs(k0), std::abs(k0 + s * seg.at("length").get<double>())});
    sigma = std::max(sigma, std::abs(s));
  }
  return {kappa, sigma};
}

TEST(PlanCommand, SpeedDerivesTheBoundsAsRunDoes) {
  const ToolRun run = runCcpilot(kRoadQuery + " --alpha 1");  // at alpha 0.5 DCC finds no path
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json plan = json::parse(run.out);
  ASSERT_EQ(plan.at("status"), "ok") << plan.at("message");
  EXPECT_EQ(plan.at("planner"), "dcc");
  // σmax = j/v³, κmax = a/v² (straight ends), σmin run's 1e-6.
  const json& bounds = plan.at("bounds");
  EXPECT_DOUBLE_EQ(bounds.at("sigma_max").get<double>(), kJerkMax / (kRoadSpeed * kRoadSpeed * kRoadSpeed));
  EXPECT_DOUBLE_EQ(bounds.at("kappa_max").get<double>(), kAccelerationMax / (kRoadSpeed * kRoadSpeed));
  EXPECT_DOUBLE_EQ(bounds.at("sigma_min").get<double>(), 1e-6);
  const auto [kappa, sigma] = peakCurvatureAndSharpness(plan);
  EXPECT_LE(kRoadSpeed * kRoadSpeed * kappa, kAccelerationMax * (1 + 1e-9));
  EXPECT_LE(kRoadSpeed * kRoadSpeed * kRoadSpeed * sigma, kJerkMax * (1 + 1e-9));

  // Curved ends: a bounds what the manoeuvre adds to the lane's own curvature.
  const ToolRun curved = runCcpilot("plan --start 0,0,0,0.001 --goal 180,20,0.18,0.001 --speed 25 --a-lat-max 0.8");
  ASSERT_EQ(curved.exit_code, 0) << curved.err;
  EXPECT_DOUBLE_EQ(json::parse(curved.out).at("bounds").at("kappa_max").get<double>(),
                   kAccelerationMax / (kRoadSpeed * kRoadSpeed) + 0.001);
  // Without --speed the bounds are the ones given.
  const json given = json::parse(runCcpilot("plan --start 0,0,0,0 --goal 10,2,0,0 --kappa-max 0.5").out);
  EXPECT_EQ(given.at("bounds"), (json{{"kappa_max", 0.5}, {"sigma_min", 0.1}, {"sigma_max", 1.0}}));
}

TEST(PlanCommand, LaneChangePlansTheLineFreeProfileRunDrives) {
  const ToolRun dcc = runCcpilot(kRoadQuery + " --alpha 1");  // its clothoids at sigma_max
  const ToolRun lane_change = runCcpilot(kRoadQuery + " --lane-change --sample 1");
  ASSERT_EQ(dcc.exit_code, 0) << dcc.err;
  ASSERT_EQ(lane_change.exit_code, 0) << lane_change.err;
  const json with_line = json::parse(dcc.out), line_free = json::parse(lane_change.out);
  // The paper's DCC puts a straight between its two turns (38.6 m here).
  double longest_line = 0.0;
  for (const json& seg : with_line.at("segments"))
    if (seg.at("sigma") == 0.0 && seg.at("kappa") == 0.0)
      longest_line = std::max(longest_line, seg.at("length").get<double>());
  EXPECT_GT(longest_line, 1.0) << with_line.at("segments");
  ASSERT_EQ(line_free.at("status"), "ok") << line_free.at("message");
  EXPECT_EQ(line_free.at("planner"), "lane_change");
  EXPECT_EQ(line_free.at("bounds"), with_line.at("bounds"));
  // Four clothoids of one sharpness, no line, inside the derived bounds, ending at the goal.
  const json& segments = line_free.at("segments");
  ASSERT_EQ(segments.size(), 4u) << segments;
  for (const json& seg : segments) {
    EXPECT_NEAR(std::abs(seg.at("sigma").get<double>()), std::abs(segments[0].at("sigma").get<double>()), 1e-15) << seg;
    EXPECT_NE(seg.at("sigma").get<double>(), 0.0) << seg;
  }
  expectConsistentSegments(line_free, 0.0);
  const auto [kappa, sigma] = peakCurvatureAndSharpness(line_free);
  EXPECT_LE(kRoadSpeed * kRoadSpeed * kappa, kAccelerationMax * (1 + 1e-9));
  EXPECT_LE(kRoadSpeed * kRoadSpeed * kRoadSpeed * sigma, kJerkMax * (1 + 1e-9));
  const json& last = line_free.at("points").back();
  EXPECT_NEAR(last.at("x").get<double>(), 180, kEndTolerance);
  EXPECT_NEAR(last.at("y").get<double>(), 3.5, kEndTolerance);
  EXPECT_NEAR(last.at("theta").get<double>(), 0, kEndTolerance);

  // In a curve the two turns meet at the lane's curvature (--lane-kappa), not at 0.
  // Lane of radius 500 m about (0, 500), 3.5 m to the inner lane over 0.4 rad (200 m).
  constexpr double kRadius = 500.0, kTarget = kRadius - 3.5, kTurn = 0.4;
  std::ostringstream curved_query;
  curved_query << std::setprecision(17) << "plan --start 0,0,0," << 1 / kRadius << " --goal " << kTarget * std::sin(kTurn)
               << "," << kRadius - kTarget * std::cos(kTurn) << "," << kTurn << "," << 1 / kTarget
               << " --speed 25 --lane-change --lane-kappa " << 1 / kRadius;
  const ToolRun curved = runCcpilot(curved_query.str());
  ASSERT_EQ(curved.exit_code, 0) << curved.err;
  const json curved_plan = json::parse(curved.out);
  ASSERT_EQ(curved_plan.at("status"), "ok") << curved_plan.at("message");
  EXPECT_NEAR(curved_plan.at("segments")[2].at("kappa").get<double>(), 1 / kRadius, 1e-12) << curved_plan.at("segments");

  // Batch queries go to the same planner.
  const ToolRun batch = runCcpilot("plan --batch - --speed 25 --lane-change", "0 0 0 0 180 3.5 0 0\n");
  ASSERT_EQ(batch.exit_code, 0) << batch.err;
  EXPECT_EQ(json::parse(batch.lines().at(0)).at("planner"), "lane_change");
}

TEST(PlanCommand, RoadOptionsThatContradictEachOtherAreUsageErrors) {
  for (const char* args : {"--speed 25 --kappa-max 0.1", "--speed 25 --sigma-max 0.1", "--j-lat-max 0.5",
                           "--a-lat-max 1", "--lane-change --alpha 0.2", "--lane-kappa 0.01", "--speed 0"}) {
    const ToolRun run = runCcpilot(std::string("plan --start 0,0,0,0 --goal 180,3.5,0,0 ") + args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out;
    EXPECT_FALSE(run.err.empty()) << args;
  }
}

// ---- arguments ----------------------------------------------------------
TEST(PlanCommand, RejectsBadArgumentsWithAClearMessage) {
  const ToolRun unknown = runCcpilot("plan --start 0,0,0,0 --goal 10,2,0,0 --bogus");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--bogus"), std::string::npos) << unknown.err;

  const ToolRun kappa = runCcpilot("plan --start 0,0,0,0 --goal 10,2,0,0 --kappa-max -1");
  EXPECT_EQ(kappa.exit_code, 2);
  EXPECT_EQ(json::parse(kappa.out).at("status"), "error");
  EXPECT_NE(kappa.err.find("kappa_max"), std::string::npos) << kappa.err;
  EXPECT_NE(kappa.err.find("-1"), std::string::npos) << kappa.err;

  const ToolRun alpha = runCcpilot("plan --start 0,0,0,0 --goal 10,2,0,0 --alpha 0.1,0.2,0.3");
  EXPECT_EQ(alpha.exit_code, 2);
  EXPECT_NE(alpha.err.find("--alpha"), std::string::npos) << alpha.err;
  EXPECT_TRUE(alpha.out.empty()) << alpha.out;

  const ToolRun out_of_range = runCcpilot("plan --start 0,0,0,0 --goal 10,2,0,0 --alpha 1.5");
  EXPECT_EQ(out_of_range.exit_code, 2);
  EXPECT_NE(out_of_range.err.find("alpha"), std::string::npos) << out_of_range.err;

  const ToolRun short_start = runCcpilot("plan --start 0,0,0 --goal 10,2,0,0");
  EXPECT_EQ(short_start.exit_code, 2);
  EXPECT_NE(short_start.err.find("--start"), std::string::npos) << short_start.err;

  const ToolRun no_goal = runCcpilot("plan --start 0,0,0,0");
  EXPECT_EQ(no_goal.exit_code, 2);
  EXPECT_NE(no_goal.err.find("--goal"), std::string::npos) << no_goal.err;

  const ToolRun missing_file = runCcpilot("plan --batch /nonexistent/queries.txt");
  EXPECT_EQ(missing_file.exit_code, 2);
  EXPECT_NE(missing_file.err.find("/nonexistent/queries.txt"), std::string::npos) << missing_file.err;
}

TEST(PlanCommand, HelpListsTheOptions) {
  const ToolRun run = runCcpilot("plan --help");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* option :
       {"--start", "--goal", "--kappa-max", "--sigma-min", "--sigma-max", "--alpha", "--sample", "--batch", "--speed",
        "--j-lat-max", "--a-lat-max", "--lane-change", "--lane-kappa", "planLaneChange", "sigma_max = j/v^3"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

}  // namespace
