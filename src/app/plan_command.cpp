// `ccpilot plan`: one query from the command line, or one per line of a batch:
// the paper's DCC, or the line-free lane change `run` drives, with the bounds
// given or derived from a speed and comfort limits as `run` derives them.
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "ccpilot/app/cli.hpp"
#include "ccpilot/app/commands.hpp"
#include "ccpilot/control/speed_bounds.hpp"
#include "ccpilot/geometry/lane_change.hpp"
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::app {
namespace {

using geometry::Configuration;
using nlohmann::json;

struct PlanOptions {
  std::vector<double> start, goal;
  geometry::CurvatureBounds bounds;
  std::vector<double> alpha{0.5};
  double sample_step = 0.0;
  std::string batch;
  std::optional<double> speed;  ///< given: kappa_max and sigma_max follow from it and `comfort`
  control::ComfortLimits comfort;
  bool lane_change = false;  ///< planLaneChange about lane_kappa instead of planDcc
  double lane_kappa = 0.0;
};

/// The bounds of one query: as given, or with --speed as `run` derives them
/// (σmax = j/v³, κmax = a/v² plus the lane's own curvature at the ends).
geometry::CurvatureBounds queryBounds(const PlanOptions& o, const Configuration& start, const Configuration& goal) {
  if (!o.speed) return o.bounds;
  return control::manoeuvreBounds(*o.speed, o.comfort, start.kappa, goal.kappa);
}

json configurationJson(const Configuration& q) {
  return {{"x", q.x}, {"y", q.y}, {"theta", q.theta}, {"kappa", q.kappa}};
}

json resultJson(const geometry::PlanResult& r, const Configuration& start, const Configuration& goal,
                const PlanOptions& o) {
  const geometry::CurvatureBounds b = queryBounds(o, start, goal);
  json out{{"status", geometry::toString(r.status)},
           {"message", r.message},
           {"planner", o.lane_change ? "lane_change" : "dcc"},
           {"bounds", {{"kappa_max", b.kappa_max}, {"sigma_min", b.sigma_min}, {"sigma_max", b.sigma_max}}},
           {"start", configurationJson(start)},
           {"goal", configurationJson(goal)},
           {"length", r.path.length()},
           {"segments", json::array()}};
  for (const auto& seg : r.path.segments())
    out["segments"].push_back({{"length", seg.length}, {"kappa", seg.kappa}, {"sigma", seg.sigma}});
  if (o.sample_step > 0.0) {
    out["points"] = json::array();
    for (const auto& p : r.path.sample(o.sample_step))
      out["points"].push_back({{"s", p.s}, {"x", p.q.x}, {"y", p.q.y}, {"theta", p.q.theta}, {"kappa", p.q.kappa}});
  }
  return out;
}

json malformedLineJson(std::size_t line_number, const std::string& why) {
  return {{"status", "error"},
          {"message", "line " + std::to_string(line_number) + ": " + why},
          {"length", 0.0},
          {"segments", json::array()}};
}

geometry::ClothoidAlphas alphasFrom(const std::vector<double>& a) {
  if (a.size() == 1) return {a[0], a[0], a[0], a[0]};
  return {a[0], a[1], a[2], a[3]};
}

Configuration configurationFrom(const std::vector<double>& v) { return {v[0], v[1], v[2], v[3]}; }

geometry::PlanResult plan(const PlanOptions& o, const Configuration& start, const Configuration& goal) {
  const geometry::CurvatureBounds bounds = queryBounds(o, start, goal);
  if (o.lane_change) return geometry::planLaneChange(start, goal, bounds, o.lane_kappa);
  return geometry::planDcc(start, goal, bounds, alphasFrom(o.alpha));
}

// One query per line: "x0 y0 θ0 κ0 x1 y1 θ1 κ1"; blank lines and # comments skipped.
int runBatch(const PlanOptions& o, std::istream& in) {
  bool any_malformed = false;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string content = line.substr(0, line.find('#'));
    if (content.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(content);
    std::array<double, 8> v{};
    std::size_t count = 0;
    std::string token;
    bool numeric = true;
    while (fields >> token) {
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != token.size()) {
        numeric = false;
        // Input bytes need not be UTF-8; replace invalid ones rather than abort the batch.
        std::cout << malformedLineJson(number, "'" + token + "' is not a number")
                         .dump(-1, ' ', false, json::error_handler_t::replace)
                  << "\n";
        break;
      }
      if (count < v.size()) v[count] = value;
      ++count;
    }
    if (!numeric) {
      any_malformed = true;
      continue;
    }
    if (count != v.size()) {
      any_malformed = true;
      std::cout << malformedLineJson(number, "expected 8 numbers (x0 y0 theta0 kappa0 x1 y1 theta1 kappa1), got " +
                                                 std::to_string(count))
                       .dump()
                << "\n";
      continue;
    }
    const Configuration start{v[0], v[1], v[2], v[3]}, goal{v[4], v[5], v[6], v[7]};
    auto r = plan(o, start, goal);
    if (r.status == geometry::PlanStatus::error) {
      any_malformed = true;
      r.message = "line " + std::to_string(number) + ": " + r.message;
    }
    std::cout << resultJson(r, start, goal, o).dump() << "\n";
  }
  return any_malformed ? kExitUsage : kExitOk;
}

}  // namespace

void addPlanCommand(CLI::App& parent, CommandAction& run) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "plan", "Plan a path between two configurations (angles in radians) and print it as JSON: the paper's DCC, "
              "or with --lane-change the line-free lane change `ccpilot run` drives");
  auto* start = cmd->add_option("--start", options->start, "start configuration x,y,theta,kappa")
                    ->delimiter(',')->expected(4);
  auto* goal = cmd->add_option("--goal", options->goal, "goal configuration x,y,theta,kappa")
                   ->delimiter(',')->expected(4);
  auto* kappa_max = cmd->add_option("--kappa-max", options->bounds.kappa_max, "curvature bound [1/m]")
                        ->capture_default_str();
  auto* sigma_min = cmd->add_option("--sigma-min", options->bounds.sigma_min,
                                    "lower sharpness bound [1/m^2] (with --speed default 1e-6, capped at sigma_max)")
                        ->capture_default_str();
  auto* sigma_max = cmd->add_option("--sigma-max", options->bounds.sigma_max, "upper sharpness bound [1/m^2]")
                        ->capture_default_str();
  auto* speed = cmd->add_option("--speed", options->speed,
                                "speed [m/s]: sigma_max = j/v^3 and kappa_max = min(0.2, a/v^2 + the larger |kappa| of "
                                "start and goal), as `ccpilot run` bounds a manoeuvre (instead of --kappa-max, "
                                "--sigma-max)")
                    ->check(CLI::PositiveNumber);
  auto* j_lat = cmd->add_option("--j-lat-max", options->comfort.lateral_jerk_max,
                                "with --speed: lateral jerk bound j [m/s^3]")
                    ->check(CLI::PositiveNumber)->capture_default_str();
  auto* a_lat = cmd->add_option("--a-lat-max", options->comfort.lateral_acceleration_max,
                                "with --speed: lateral acceleration a manoeuvre may add to the lane's own, a [m/s^2]")
                    ->check(CLI::PositiveNumber)->capture_default_str();
  auto* alpha = cmd->add_option("--alpha", options->alpha, "clothoid parameters a1,a2,b1,b2 in [0,1] (or one for all)")
                    ->delimiter(',')->expected(1, 4)->capture_default_str()
                    ->check([](const std::string& s) { return s.empty() ? "alpha needs a value" : std::string(); });
  auto* lane_change = cmd->add_flag("--lane-change", options->lane_change,
                                    "plan the line-free lane change `ccpilot run` drives (four clothoids of one "
                                    "sharpness, planLaneChange) instead of the paper's DCC");
  auto* lane_kappa = cmd->add_option("--lane-kappa", options->lane_kappa,
                                     "with --lane-change: the lane's curvature the change is made about [1/m]")
                         ->capture_default_str();
  cmd->add_option("--sample", options->sample_step, "also print points every STEP metres")
      ->check(CLI::PositiveNumber);
  auto* batch = cmd->add_option("--batch", options->batch,
                                "read queries 'x0 y0 theta0 kappa0 x1 y1 theta1 kappa1', one per line, "
                                "from FILE or - (stdin); prints one JSON line per query");
  batch->excludes(start)->excludes(goal);
  speed->excludes(kappa_max)->excludes(sigma_max);
  j_lat->needs(speed);
  a_lat->needs(speed);
  lane_change->excludes(alpha);
  lane_kappa->needs(lane_change);
  cmd->footer("JSON: status, message, planner (dcc | lane_change), bounds {kappa_max, sigma_min, sigma_max} as used, "
              "start, goal, length, segments [{length, kappa, sigma}], with --sample also points.");
  cmd->callback([options, start, goal, batch, sigma_min, &run] {
    if (batch->count() == 0 && (start->count() == 0 || goal->count() == 0))
      throw CLI::RequiredError("--start and --goal (or --batch)");
    if (sigma_min->count() > 0) options->comfort.sharpness_min = options->bounds.sigma_min;
    run = [options] {
      const PlanOptions& o = *options;
      if (o.alpha.size() != 1 && o.alpha.size() != 4) {
        std::cerr << "ccpilot plan: --alpha takes 1 or 4 values, got " << o.alpha.size() << "\n";
        return kExitUsage;
      }
      if (!o.batch.empty()) {
        if (o.batch == "-") return runBatch(o, std::cin);
        std::ifstream file(o.batch);
        if (!file) {
          std::cerr << "ccpilot plan: cannot read batch file '" << o.batch << "'\n";
          return kExitUsage;
        }
        return runBatch(o, file);
      }
      const Configuration s = configurationFrom(o.start), g = configurationFrom(o.goal);
      const auto r = plan(o, s, g);
      std::cout << resultJson(r, s, g, o).dump(2) << "\n";
      if (r.status == geometry::PlanStatus::error) {
        std::cerr << "ccpilot plan: " << r.message << "\n";
        return kExitUsage;
      }
      return kExitOk;
    };
  });
}

}  // namespace ccpilot::app
