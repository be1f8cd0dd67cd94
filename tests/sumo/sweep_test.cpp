// `ccpilot sweep`'s cross product, its parameter validation, --index and --collect,
// the last two with real `ccpilot run` processes on a short scenario.
#include "ccpilot/sumo/sweep.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ccpilot::sumo {
namespace {

namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

const fs::path kScenarios = fs::path(CCPILOT_SOURCE_DIR) / "sumo_scenarios";

std::string setError(const std::string& text) {
  try {
    parseSweepSet(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

Strings csvLines(const fs::path& file) {
  std::ifstream in(file);
  Strings lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(SweepParameters, ParsesNameAndValues) {
  const SweepParameter p = parseSweepSet("j_lat_max=0.25,0.5,1");
  EXPECT_EQ(p.name, "j_lat_max");
  EXPECT_EQ(p.values, (Strings{"0.25", "0.5", "1"}));
  EXPECT_EQ(parseSweepSet("controller=dcc,sumo-sl2015").values, (Strings{"dcc", "sumo-sl2015"}));
  EXPECT_EQ(parseSweepSet("seed=-3,4").values, (Strings{"-3", "4"}));
}

TEST(SweepParameters, BadNamesAndValuesAreNamed) {
  EXPECT_NE(setError("speed=20,30").find("unknown parameter 'speed' (known: j_lat_max"), std::string::npos);
  EXPECT_NE(setError("j_lat_max=0.5,abc").find("--set j_lat_max: bad value 'abc' (expected number > 0"), std::string::npos);
  EXPECT_NE(setError("a_lat_max=0").find("bad value '0'"), std::string::npos);
  EXPECT_NE(setError("a_lat_max=1.5x").find("bad value '1.5x'"), std::string::npos);
  EXPECT_NE(setError("seed=1.5").find("bad value '1.5'"), std::string::npos);
  EXPECT_NE(setError("controller=dcc,lc2013").find("bad value 'lc2013'"), std::string::npos);
  EXPECT_NE(setError("j_lat_max=0.5,,1").find("empty value"), std::string::npos);
  EXPECT_NE(setError("j_lat_max=0.5,").find("empty value"), std::string::npos);
  EXPECT_NE(setError("j_lat_max=").find("empty value"), std::string::npos);
  EXPECT_NE(setError("j_lat_max").find("expected NAME=V1,V2"), std::string::npos);
}

TEST(SweepParameters, FleetShareFromZeroToOneAndVehicleType) {
  EXPECT_EQ(parseSweepSet("ego_share=0,0.1,0.3,1").values, (Strings{"0", "0.1", "0.3", "1"}));
  EXPECT_NE(setError("ego_share=0.3,1.5").find("--set ego_share: bad value '1.5' (expected number in [0, 1]"),
            std::string::npos) << setError("ego_share=0.3,1.5");
  EXPECT_NE(setError("ego_share=-0.1").find("bad value '-0.1'"), std::string::npos);
  EXPECT_NE(setError("ego_share=nan").find("bad value 'nan'"), std::string::npos);
  EXPECT_NE(setError("ego_share=0.3x").find("bad value '0.3x'"), std::string::npos);
  EXPECT_NE(setError("ego_type=").find("empty value"), std::string::npos);
  const std::vector<SweepParameter> params{parseSweepSet("ego_share=0,0.3"), parseSweepSet("ego_type=truck,bus")};
  EXPECT_EQ(combinationRunArgs(params, 2), (Strings{"--ego-share", "0.3", "--ego-type", "truck"}));
}

TEST(SweepParameters, SweptOptionAlsoGivenToEveryRunIsRejected) {
  const std::vector<SweepParameter> params{parseSweepSet("ego_share=0,0.3"), parseSweepSet("sumo:step-length=0.1")};
  EXPECT_NO_THROW(checkNotAlsoGivenToEveryRun(params, {"--end", "40", "--ego-type", "truck"}));
  try {
    checkNotAlsoGivenToEveryRun(params, {"--end", "40", "--ego-share", "0.1"});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set ego_share and --ego-share are both given: the swept values set --ego-share of each run");
  }
  EXPECT_THROW(checkNotAlsoGivenToEveryRun({parseSweepSet("end=10,20")}, {"--end", "5"}), std::invalid_argument);
}

TEST(SweepParameters, SumoOptionsPassThroughAsRunOptions) {
  const SweepParameter p = parseSweepSet("sumo:step-length=0.1,0.2");
  EXPECT_EQ(p.name, "sumo:step-length");
  EXPECT_EQ(p.values, (Strings{"0.1", "0.2"}));
  const std::vector<SweepParameter> params{parseSweepSet("seed=1,2"), p};
  EXPECT_EQ(combinationRunArgs(params, 3), (Strings{"--seed", "2", "--sumo-opt", "step-length=0.2"}));
  // Whether SUMO knows the name is SUMO's to say when the run starts; the form is checked here.
  EXPECT_EQ(parseSweepSet("sumo:no-such-option=x").values, Strings{"x"});
  EXPECT_NE(setError("sumo:=1").find("--set sumo:: SUMO option '=1': no name"), std::string::npos) << setError("sumo:=1");
  EXPECT_NE(setError("sumo:--seed=1").find("give the name without dashes"), std::string::npos);
  EXPECT_NE(setError("sumo:step-length=0.1,,0.2").find("empty value"), std::string::npos);
}

TEST(SweepCombinations, CrossProductWithTheFirstParameterSlowest) {
  const std::vector<SweepParameter> params{parseSweepSet("j_lat_max=0.25,0.5,1"), parseSweepSet("controller=dcc,pp")};
  ASSERT_EQ(combinationCount(params), 6u);
  std::vector<Strings> all;
  for (std::size_t i = 0; i < 6; ++i) all.push_back(combinationValues(params, i));
  EXPECT_EQ(all, (std::vector<Strings>{{"0.25", "dcc"}, {"0.25", "pp"}, {"0.5", "dcc"},
                                       {"0.5", "pp"}, {"1", "dcc"}, {"1", "pp"}}));
  EXPECT_EQ(combinationRunArgs(params, 3), (Strings{"--j-lat-max", "0.5", "--controller", "pp"}));
  try {
    combinationValues(params, 6);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("--index 6 is out of range: the sweep has 6 combinations (0..5)"),
              std::string::npos) << e.what();
  }
}

TEST(SweepCombinations, RepeatedOrNoParameterIsRejected) {
  EXPECT_THROW(combinationCount({}), std::invalid_argument);
  EXPECT_THROW(combinationCount({parseSweepSet("seed=1"), parseSweepSet("seed=2")}), std::invalid_argument);
  EXPECT_EQ(sweepRunDir("out", 7), fs::path("out/runs/0007"));
  EXPECT_EQ(sweepRunDir("out", 12345), fs::path("out/runs/12345"));
}

TEST(SweepProgress, DoneTotalFailuresElapsedAndRemainingAtThePaceSoFar) {
  EXPECT_EQ(sweepProgressLine(0, 4, 0, 0.4), "sweep [------------------------------] 0/4 runs, 0 failed, 0s elapsed, ? left");
  EXPECT_EQ(sweepProgressLine(1, 4, 1, 30.0),
            "sweep [#######-----------------------] 1/4 runs, 1 failed, 30s elapsed, ~1m30s left");
  EXPECT_EQ(sweepProgressLine(3, 4, 0, 7250.0),
            "sweep [######################--------] 3/4 runs, 0 failed, 2h00m elapsed, ~40m17s left");
  EXPECT_EQ(sweepProgressLine(4, 4, 0, 65.0), "sweep [##############################] 4/4 runs, 0 failed, 1m05s elapsed, ~0s left");
}

TEST(SweepRun, IndexRunsOneCombinationAndCollectTabulatesWhatIsThere) {
  SweepOptions o;
  o.scenario = kScenarios / "lane_change";
  o.out_dir = fs::temp_directory_path() / ("ccpilot_sweep_test_" + std::to_string(::getpid()));
  fs::remove_all(o.out_dir);
  o.parameters = {parseSweepSet("j_lat_max=0.5,1"), parseSweepSet("controller=dcc,pp")};
  o.executable = CCPILOT_BINARY;
  o.scripts_dir = fs::path(CCPILOT_SOURCE_DIR) / "scripts";
  o.run_args = {"--end", "10", "--lane-change", "2:left"};
  o.progress = false;

  // One array task: combination 2 (j_lat_max 1, dcc) only.
  o.index = 2;
  const SweepResult one = runSweep(o);
  EXPECT_EQ(one.combinations, 4u);
  EXPECT_EQ(one.runs_started, 1u);
  EXPECT_EQ(one.failed, 0u);
  EXPECT_TRUE(one.csv.empty());
  EXPECT_TRUE(fs::exists(sweepRunDir(o.out_dir, 2) / "summary.json"));
  EXPECT_FALSE(fs::exists(sweepRunDir(o.out_dir, 0)));
  o.index = 5;
  EXPECT_THROW(runSweep(o), std::out_of_range);

  // The collecting step after the array: one row a combination, missing ones marked.
  o.index.reset();
  o.collect_only = true;
  const SweepResult collected = runSweep(o);
  EXPECT_EQ(collected.runs_started, 0u);
  EXPECT_EQ(collected.failed, 3u);
  EXPECT_EQ(collected.not_ok, (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_EQ(combinationsWithoutResult(o.out_dir, 4), (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_TRUE(collected.plot_warning.empty()) << collected.plot_warning;
  const Strings lines = csvLines(collected.csv);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("index,j_lat_max,controller,status,peak_abs_a_lat,", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("0,0.5,dcc,missing,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[3].rfind("2,1,dcc,ok,", 0), 0u) << lines[3];
  for (const char* png : {"sweep_j_lat_max.png", "sweep_controller.png"}) EXPECT_TRUE(fs::exists(o.out_dir / png)) << png;
  fs::remove_all(o.out_dir);
}

/// Writes DIR/runs/<index>/summary.json as a fleet run (`controlled` vehicles) or a single-ego one wrote it.
void writeSummary(const fs::path& out_dir, std::size_t index, const std::string& json_text) {
  fs::create_directories(sweepRunDir(out_dir, index));
  std::ofstream(sweepRunDir(out_dir, index) / "summary.json") << json_text;
}

std::string fleetSummaryText(int controlled, const std::string& p95) {
  const std::string stat = controlled == 0
                               ? R"({"count": 0, "mean": null, "min": null, "p95": null, "max": null})"
                               : R"({"count": 2, "mean": 0.1, "min": 0.05, "p95": )" + p95 + R"(, "max": 0.44})";
  std::string ids;
  for (int i = 0; i < controlled; ++i) ids += (i ? ", " : "") + std::string("\"cars.") + std::to_string(i) + "\"";
  const std::string steps = controlled == 0 ? "0" : "100";
  const std::string traffic =
      R"({"vehicle_steps": )" + steps + R"(, "mean_speed_mps": 27.5, "arrivals": 0, "throughput_veh_per_h": 0.0,
          "lane_changes": 2, "lane_changes_per_km_h": 12.0})";
  const std::string uncontrolled =
      R"({"vehicle_steps": 300, "mean_speed_mps": 27.5, "arrivals": 0, "throughput_veh_per_h": 0.0,
          "lane_changes": 2, "lane_changes_per_km_h": 12.0})";
  return R"({"status": "ok", "message": "completed", "collisions": 0, "footprint_overlaps": 0,
    "fleet": {"controlled": [)" + ids + R"(], "dropped": [],
      "statistics": {"controlled": {"vehicles": )" + std::to_string(controlled) + R"(, "collisions": 0,
        "peak_avg_abs_j_lat": )" + stat + R"(, "peak_abs_a_lat": )" + stat + R"(}},
      "traffic": {"road_length_m": 5000.0, "observed_s": 40.0, "controlled": )" + traffic +
         R"(, "uncontrolled": )" + uncontrolled + R"(}}})";
}

TEST(SweepRun, FleetRunsGiveFleetColumnsAndTheirPlots) {
  SweepOptions o;
  o.scenario = kScenarios / "motorway_fleet";
  o.out_dir = fs::temp_directory_path() / ("ccpilot_sweep_fleet_test_" + std::to_string(::getpid()));
  fs::remove_all(o.out_dir);
  o.parameters = {parseSweepSet("ego_share=0,0.3,1")};
  o.scripts_dir = fs::path(CCPILOT_SOURCE_DIR) / "scripts";
  o.collect_only = true;
  o.progress = false;
  writeSummary(o.out_dir, 0, fleetSummaryText(0, ""));
  writeSummary(o.out_dir, 1, fleetSummaryText(2, "0.39"));  // run 2 has no result
  const SweepResult r = runSweep(o);
  EXPECT_EQ(r.failed, 1u);
  const Strings lines = csvLines(r.csv);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].rfind("index,ego_share,status,controlled,dropped,collisions,footprint_overlaps,", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1], "0,0,ok,0,0,0,0,,,,,,27.5,,12,,0");
  EXPECT_EQ(lines[2], "1,0.3,ok,2,0,0,0,0.1,0.39,0.44,0.44,27.5,27.5,12,12,0,0");
  EXPECT_EQ(lines[3], "2,1,missing,,,,,,,,,,,,,,");
  EXPECT_TRUE(r.plot_warning.empty()) << r.plot_warning;
  EXPECT_TRUE(fs::exists(o.out_dir / "sweep_ego_share.png"));

  // A single-ego run among them: no table, and the message says which runs differ.
  writeSummary(o.out_dir, 2, R"({"status": "error", "message": "unknown ego id 'ego'"})");
  try {
    runSweep(o);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("run 0 ("), std::string::npos) << what;
    EXPECT_NE(what.find("is a fleet run"), std::string::npos) << what;
    EXPECT_NE(what.find("run 2 ("), std::string::npos) << what;
    EXPECT_NE(what.find("a single-ego run"), std::string::npos) << what;
  }
  fs::remove_all(o.out_dir);
}

TEST(SweepRun, AllCombinationsRunInParallelOneRowEach) {
  SweepOptions o;
  o.scenario = kScenarios / "lane_change";
  o.out_dir = fs::temp_directory_path() / ("ccpilot_sweep_all_test_" + std::to_string(::getpid()));
  fs::remove_all(o.out_dir);
  o.parameters = {parseSweepSet("j_lat_max=0.25,1")};
  o.executable = CCPILOT_BINARY;
  o.scripts_dir = fs::path(CCPILOT_SOURCE_DIR) / "scripts";
  o.run_args = {"--end", "12", "--lane-change", "1:left", "--no-keep-right"};
  o.jobs = 2;
  o.progress = false;
  const SweepResult r = runSweep(o);
  EXPECT_EQ(r.runs_started, 2u);
  EXPECT_EQ(r.failed, 0u);
  const Strings lines = csvLines(r.csv);
  ASSERT_EQ(lines.size(), 3u);
  // The jerk bound shows in what SUMO executed: the fifth cell is peak |j_lat|.
  const auto peak_jerk = [](const std::string& line) {
    std::stringstream cells(line);
    std::string cell;
    for (int column = 0; column < 5; ++column) std::getline(cells, cell, ',');
    return std::stod(cell);
  };
  EXPECT_EQ(lines[1].rfind("0,0.25,ok,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("1,1,ok,", 0), 0u) << lines[2];
  EXPECT_LT(peak_jerk(lines[1]), peak_jerk(lines[2]));
  EXPECT_EQ(r.plots, (std::vector<fs::path>{o.out_dir / "sweep_j_lat_max.png"}));
  EXPECT_TRUE(fs::exists(r.plots.front()));
  fs::remove_all(o.out_dir);
}

}  // namespace
}  // namespace ccpilot::sumo
