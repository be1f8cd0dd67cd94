#include "ccpilot/control/paper_experiments.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ccpilot::control {
namespace {

namespace fs = std::filesystem;
using geometry::Configuration;

constexpr double kExact = 1e-12;  // [m]

// A run along the x-axis at 1 m/s whose cross-track at each period start is `ys`
// (heading +x, straight): just enough of a ClosedLoopRun for the metrics.
ClosedLoopRun runThrough(const std::vector<double>& ys, const ControllerSettings& s) {
  ClosedLoopRun run;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    const double x = double(i) * s.speed_mps * s.period_s;
    const Configuration q{x, ys[i], 0.0, 0.0};
    run.steps.push_back({double(i) * s.period_s, q, x, {x, x, 0, 0, 0, ys[i]},
                         geometry::Path(q, {{s.speed_mps * s.period_s, 0.0, 0.0}}), CommandSource::planned, ""});
  }
  run.final_t_s = double(ys.size()) * s.period_s;
  run.final_state = {run.final_t_s * s.speed_mps, ys.back(), 0, 0};
  run.final_progress_s = run.final_state.x;
  run.final_nearest = {run.final_state.x, run.final_state.x, 0, 0, 0, ys.back()};
  run.reached_end = true;
  return run;
}

TEST(RunMetrics, OvershootIsTheFarthestExcursionRightOfTheReference) {
  ControllerSettings s;
  s.speed_mps = 1.0;
  s.lookahead_m = 1.0;
  const ReferencePath line = ReferencePath::polyline({{0, 0}, {10, 0}});
  const RunMetrics m = measureRun(runThrough({0.8, 0.3, -0.25, -0.1, 0.04, 0.01, 0.0}, s), line, s);
  EXPECT_NEAR(m.overshoot_m, 0.25, kExact);
  // Last sample at or above 5 cm is index 3 (t = 0.3 s): settled from t = 0.4 s, 0.4 m.
  ASSERT_EQ(m.settling_by_window_m.size(), 1u);
  ASSERT_TRUE(m.settling_distance_m.has_value());
  EXPECT_NEAR(*m.settling_distance_m, 0.4, kExact);
  EXPECT_NEAR(m.path_length_m, 0.7, kExact);
  EXPECT_EQ(m.max_kappa_jump, 0.0);
  EXPECT_FALSE(m.half_turn_distance_m.has_value());  // starts aligned
}

TEST(RunMetrics, AWindowStillOffTheReferenceAtItsEndIsNotSettled) {
  ControllerSettings s;
  s.speed_mps = 1.0;
  s.lookahead_m = 1.0;
  const ReferencePath line = ReferencePath::polyline({{0, 0}, {10, 0}});
  const RunMetrics m = measureRun(runThrough({0.0, 0.01, 0.2, 0.06}, s), line, s);
  ASSERT_EQ(m.settling_by_window_m.size(), 1u);
  EXPECT_FALSE(m.settling_by_window_m.front().has_value());
  EXPECT_FALSE(m.settling_distance_m.has_value());
  EXPECT_NEAR(m.overshoot_m, 0.0, kExact);
}

TEST(RunMetrics, SquareHasOneSettlingWindowPerCornerPassed) {
  const PaperRun run = paperRun(PaperCase::square, ControllerKind::pure_pursuit, 2.0, 3.0);
  const ReferencePath reference = ReferencePath::polyline(run.reference_points);
  const ClosedLoopRun closed = runClosedLoop(reference, run.start, run.settings, run.max_duration_s);
  const RunMetrics m = measureRun(closed, reference, run.settings);
  EXPECT_EQ(m.settling_by_window_m.size(), 1u + reference.corners().size());  // the start and 7 corners
  double overshoot = 0.0;
  for (const ExecutedStep& step : closed.steps) overshoot = std::max(overshoot, -step.nearest.cross_track);
  EXPECT_NEAR(m.overshoot_m, std::max(overshoot, -closed.final_nearest.cross_track), kExact);
  EXPECT_GT(m.max_kappa_jump, 0.0);  // pure pursuit
  EXPECT_EQ(m.max_abs_sigma, 0.0);   // arcs only
  EXPECT_EQ(m.pure_pursuit_steps, closed.steps.size());
}

TEST(PaperSquare, IsTwoCounterClockwiseLapsOfTheSixMetreSquare) {
  const std::vector<Point2> points = paperSquareTwoLaps();
  ASSERT_EQ(points.size(), 9u);
  const ReferencePath square = ReferencePath::polyline(points);
  EXPECT_NEAR(square.length(), 2 * 4 * 6.0, kExact);
  EXPECT_EQ(square.corners().size(), 7u);  // the last point closes the loop without turning
  // Shoelace over one lap: +36 m² for a 6 m square driven counter-clockwise.
  double twice_area = 0.0;
  for (std::size_t i = 0; i < 4; ++i)
    twice_area += points[i].x * points[i + 1].y - points[i + 1].x * points[i].y;
  EXPECT_NEAR(twice_area / 2, 36.0, kExact);
}

TEST(PaperRuns, CoverThePapersGrid) {
  const std::vector<PaperRun> square = paperRuns(PaperCase::square);
  EXPECT_EQ(square.size(), 2u * 3u * 4u);  // controller × v ∈ {0.5, 1, 2} × LA ∈ {1, 1.5, 2, 3}
  std::set<std::string> names;
  for (const PaperRun& r : square) {
    names.insert(r.name);
    EXPECT_EQ(r.reference_points.size(), 9u);  // two laps of the square
    EXPECT_EQ(r.settings.period_s, 0.1);
  }
  EXPECT_EQ(names.size(), square.size());
  const std::vector<PaperRun> line = paperRuns(PaperCase::line);
  ASSERT_EQ(line.size(), 4u);  // σmax ∈ {0.25, 0.5, 1} and pure pursuit
  EXPECT_EQ(line[0].settings.bounds.sigma_max, 0.25);
  EXPECT_EQ(line[0].settings.lookahead_m, 10.0);
  EXPECT_NEAR(line[0].start.theta, -135.0 * geometry::kPi / 180.0, kExact);
  EXPECT_EQ(paperRuns(PaperCase::waypoints).front().reference_points.size(), 5u);
  EXPECT_GE(paperRuns(PaperCase::lookahead).size(), 2u * 4u);
}

TEST(PaperRuns, SingleRunRejectsBadValues) {
  try {
    paperRun(PaperCase::square, ControllerKind::dcc, -1.0, 1.5);
    FAIL() << "negative speed accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speed_mps"), std::string::npos) << e.what();
  }
  EXPECT_THROW(paperRun(PaperCase::square, ControllerKind::dcc, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(paperRun(PaperCase::lookahead, ControllerKind::dcc), std::invalid_argument);
  EXPECT_EQ(paperRun(PaperCase::line, ControllerKind::dcc).settings.lookahead_m, 10.0);
  EXPECT_EQ(paperCaseFromString("square"), PaperCase::square);
  EXPECT_EQ(paperCaseFromString("circle"), std::nullopt);
}

TEST(WriteRun, WritesOneRowPerPeriodAndTheSummary) {
  const fs::path dir = fs::temp_directory_path() / ("ccpilot_paper_test_" + std::to_string(::getpid()));
  const PaperRun run = paperRun(PaperCase::square, ControllerKind::dcc, 2.0, 3.0);
  const RunMetrics m = writeRun(run, dir);
  std::ifstream csv(dir / "trajectory.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,x,y,theta,kappa,sigma,v,cross_track");
  std::size_t rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_NEAR(double(rows) * run.settings.speed_mps * run.settings.period_s, m.path_length_m, 1e-9);
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  for (const char* key : {"overshoot_m", "settling_distance_m", "max_abs_kappa", "max_abs_sigma",
                          "max_kappa_jump", "path_length_m", "params"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["params"]["controller"], "dcc");
  EXPECT_EQ(summary["params"]["speed_mps"], 2.0);
  EXPECT_EQ(summary["max_kappa_jump"], 0.0);
  EXPECT_TRUE(fs::exists(dir / "reference.csv"));
  fs::remove_all(dir);
}

TEST(PaperSetup, SquareAndSweepRunsTakeTheSetupsBoundsAndTarget) {
  const PaperSetup setup{{3.0, 0.2, 20.0}, DccTarget::loop_free};
  for (PaperCase which : {PaperCase::square, PaperCase::lookahead}) {
    for (const PaperRun& r : paperRuns(which, setup)) {
      EXPECT_EQ(r.settings.bounds.kappa_max, 3.0);
      EXPECT_EQ(r.settings.bounds.sigma_min, 0.2);
      EXPECT_EQ(r.settings.bounds.sigma_max, 20.0);
      EXPECT_EQ(r.settings.target, DccTarget::loop_free);
    }
  }
  EXPECT_EQ(paperRun(PaperCase::square, ControllerKind::dcc, 1.0, 1.5, setup).settings.bounds.kappa_max, 3.0);
  // The default is the paper's.
  EXPECT_EQ(paperRuns(PaperCase::square).front().settings.bounds.sigma_max, kPaperBounds.sigma_max);
  EXPECT_EQ(paperRuns(PaperCase::square).front().settings.target, DccTarget::shortest);
  // Line and way-points keep the paper's bounds: another setup is refused, not ignored.
  EXPECT_THROW(paperRuns(PaperCase::line, setup), std::invalid_argument);
  EXPECT_THROW(paperRun(PaperCase::waypoints, ControllerKind::dcc, 1.0, 3.0, setup), std::invalid_argument);
  // σmax below σmin is refused by the single run's validation.
  EXPECT_THROW(paperRun(PaperCase::square, ControllerKind::dcc, 1.0, 1.5, PaperSetup{{1.0, 2.0, 1.0}}),
               std::invalid_argument);
}

TEST(QuarterTurnExtent, IsThePapersAndShrinksWithTheBounds) {
  EXPECT_NEAR(quarterTurnExtent(kPaperBounds), 1.537, 1e-3);  // REPORT.md: 2D = 3.07 m
  EXPECT_LT(quarterTurnExtent({1.0, 0.1, 10.0}), quarterTurnExtent({1.0, 0.1, 1.0}));
  EXPECT_LT(quarterTurnExtent({10.0, 0.1, 10.0}), quarterTurnExtent({1.0, 0.1, 10.0}));
  // Without a reachable κmax the turn is two clothoids and κmax stops mattering.
  EXPECT_NEAR(quarterTurnExtent({5.0, 0.1, 1.0}), quarterTurnExtent({20.0, 0.1, 1.0}), 1e-9);
}

TEST(BoundsGrid, RejectsBadGridsNamingTheValue) {
  const auto rejects = [](const BoundsGrid& grid, const std::string& mentioned) {
    try {
      validate(grid);
      ADD_FAILURE() << "accepted a grid that should mention " << mentioned;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(mentioned), std::string::npos) << e.what();
    }
  };
  BoundsGrid grid;
  EXPECT_NO_THROW(validate(grid));
  grid.kappa_max = {};
  rejects(grid, "kappa_max");
  grid.kappa_max = {2.0, 1.0};
  rejects(grid, "increasing");
  grid.kappa_max = {1.0};
  grid.sigma_max = {0.05};  // below σmin = 0.1
  rejects(grid, "0.05");
  grid.sigma_max = {1.0};
  grid.sigma_min = -1.0;
  rejects(grid, "sigma_min");
}

// Two cells: the paper's κmax with very sharp clothoids (2D = 2.02 m, the
// shortest DCC still loops at LA ≤ 2 m) and an agile vehicle (2D = 0.42 m).
TEST(BoundsStudy, SaysWhichClaimsHoldInEachCellAndChoosesTheBest) {
  const fs::path dir = fs::temp_directory_path() / ("ccpilot_bounds_test_" + std::to_string(::getpid()));
  BoundsGrid grid;
  grid.kappa_max = {1.0, 10.0};
  grid.sigma_max = {50.0};
  std::ostringstream log;
  const BoundsStudy study =
      runBoundsStudy(grid, dir, {"/usr/bin/python3", std::string(CCPILOT_SOURCE_DIR) + "/scripts/plot_paper.py"}, log);
  ASSERT_EQ(study.cells.size(), 2u);
  const auto verdict = [&](std::size_t cell, const std::string& key) {
    for (const ClaimVerdict& c : study.cells[cell].claims)
      if (c.key == key) return c.holds;
    ADD_FAILURE() << "no claim " << key;
    return false;
  };
  EXPECT_NEAR(study.cells[0].turn_extent_m, 1.010, 1e-3);
  EXPECT_FALSE(verdict(0, "over_damped"));
  EXPECT_GT(study.cells[0].worst_dcc_overshoot_m, 1.0);
  EXPECT_TRUE(verdict(1, "over_damped"));
  EXPECT_LT(study.cells[1].worst_dcc_overshoot_m, kSettlingTolerance);
  EXPECT_TRUE(verdict(1, "overshoot_vs_pp"));
  for (std::size_t cell : {0u, 1u}) EXPECT_TRUE(verdict(cell, "continuity"));
  // Per look-ahead, the same verdict as the claim over all of them.
  bool every_lookahead = true;
  for (const auto& at : study.cells[1].by_lookahead) every_lookahead = every_lookahead && at.over_damped;
  EXPECT_TRUE(every_lookahead);
  // Neither cell has every claim hold (the settling claim fails in both), so the
  // figures go to the one with more claims holding.
  EXPECT_TRUE(study.smallest_holding.empty());
  EXPECT_EQ(study.chosen, 1u);
  std::ifstream csv(dir / "bounds.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_NE(header.find("over_damped"), std::string::npos) << header;
  std::size_t rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, 2u);
  for (const char* file : {"claims.png", "extent.png", "BOUNDS.md", "runs.csv"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ccpilot::control
