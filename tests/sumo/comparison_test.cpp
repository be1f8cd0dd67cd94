// The comparison table's parts (figures from a summary, formatting, the table)
// and the process runner behind compare, test and sweep. The whole command,
// with real SUMO runs, is tested through the binary in tests/app/compare_command_test.cpp.
#include "ccpilot/sumo/comparison.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "ccpilot/sumo/run_processes.hpp"

namespace ccpilot::sumo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratchDir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("ccpilot_comparison_test_" + std::to_string(::getpid()) + "_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

json okSummary(double peak_avg_j_lat) {
  return {{"status", "ok"},
          {"message", "completed"},
          {"road_frame",
           {{"peak_abs_a_lat", 0.66}, {"peak_abs_j_lat", 0.61}, {"peak_avg_j_lat_0_5s", peak_avg_j_lat}, {"rms_j_lat", 0.19}}},
          {"lane_changes", {{{"duration_s", 5.8}}, {{"duration_s", 4.8}}}},
          {"fcd",
           {{"overtakes", {{{"duration_s", 21.3}, {"end_t", 22.2}}}},
            {"overtakes_completed", 1},
            {"min_gap_m", 60.6},
            {"min_ttc_s", nullptr}}},
          {"collisions", 0},
          {"footprint_overlaps", 2}};
}

TEST(Controllers, NamesMapToRunOptions) {
  EXPECT_EQ(controllerRunArgs("dcc"), (std::vector<std::string>{"--controller", "dcc"}));
  EXPECT_EQ(controllerRunArgs("pp"), (std::vector<std::string>{"--controller", "pp"}));
  EXPECT_EQ(controllerRunArgs("sumo-sl2015"), (std::vector<std::string>{"--controller", "sumo", "--sumo-lc", "sl2015"}));
  EXPECT_EQ(knownControllers().size(), 5u);
  for (const auto& name : knownControllers()) EXPECT_NO_THROW(controllerRunArgs(name)) << name;
}

TEST(Controllers, UnknownNameIsRejectedWithTheKnownOnes) {
  try {
    controllerRunArgs("sumo-lc2013");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'sumo-lc2013'"), std::string::npos) << message;
    EXPECT_NE(message.find("sumo-duration"), std::string::npos) << message;
  }
}

TEST(SumoOptions, NameEqualsValueBecomesSumosArguments) {
  using Strings = std::vector<std::string>;
  EXPECT_EQ(sumoOptionArgs("step-length=0.2"), (Strings{"--step-length", "0.2"}));
  EXPECT_EQ(sumoOptionArgs("additional-files=a.xml,b.xml"), (Strings{"--additional-files", "a.xml,b.xml"}));
  EXPECT_EQ(sumoOptionArgs("device.rerouting.probability=0.5=x"), (Strings{"--device.rerouting.probability", "0.5=x"}));
  for (const auto& [text, why] :
       {std::pair{"step-length", "no '='"}, std::pair{"=1", "no name"},
        std::pair{"--step-length=1", "give the name without dashes"}, std::pair{"step length=1", "white space"},
        std::pair{"step-length=", "no value"}}) {
    try {
      sumoOptionArgs(text);
      ADD_FAILURE() << text << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("SUMO option '") + text + "': " + why), std::string::npos)
          << e.what();
    }
  }
}

/// A fleet run's summary as fleet_run.cpp writes it (/work/wt/fleet_summary_example.json's
/// structure, trimmed): `controlled` vehicles driven, `p95` their peak 0.5 s avg |j_lat|'s
/// 95th percentile; with none controlled the controlled statistics are null.
json fleetSummary(int controlled, double p95) {
  const auto stat = [](int count, double mean, double p95_value, double max) {
    if (count == 0) return json{{"count", 0}, {"mean", nullptr}, {"min", nullptr}, {"p95", nullptr}, {"max", nullptr}};
    return json{{"count", count}, {"mean", mean}, {"min", 0.0}, {"p95", p95_value}, {"max", max}};
  };
  json ids = json::array();
  for (int i = 0; i < controlled; ++i) ids.push_back("cars." + std::to_string(i));
  const json group_stats = {{"vehicles", controlled},
                            {"collisions", 0},
                            {"peak_avg_abs_j_lat", stat(controlled, 0.109, p95, 0.443)},
                            {"peak_abs_a_lat", stat(controlled, 0.129, 0.622, 0.624)},
                            {"lane_changes", stat(controlled, 0.33, 2.0, 5.0)}};
  const json uncontrolled_stats = {{"vehicles", 147},
                                   {"collisions", 0},
                                   {"peak_avg_abs_j_lat", stat(147, 244.1, 2023.6, 2052.0)},
                                   {"peak_abs_a_lat", stat(147, 36.3, 297.4, 317.6)},
                                   {"lane_changes", stat(147, 0.16, 1.0, 2.0)}};
  const json controlled_traffic =
      controlled == 0
          ? json{{"vehicle_steps", 0}, {"mean_speed_mps", nullptr}, {"arrivals", 0}, {"throughput_veh_per_h", 0.0},
                 {"lane_changes", 0}, {"lane_changes_per_km_h", 0.0}}
          : json{{"vehicle_steps", 38257}, {"mean_speed_mps", 28.09}, {"arrivals", 2}, {"throughput_veh_per_h", 60.0},
                 {"lane_changes", 20}, {"lane_changes_per_km_h", 120.1}};
  return {{"status", "ok"},
          {"message", "completed: " + std::to_string(controlled) + " vehicles driven by ccpilot"},
          {"collisions", 1},
          {"footprint_overlaps", 3},
          {"fleet",
           {{"controlled", ids},
            {"dropped", {{{"id", "cars.7"}, {"t", 31.2}, {"why", "teleported"}}}},
            {"statistics", {{"all", group_stats}, {"controlled", group_stats}, {"uncontrolled", uncontrolled_stats}}},
            {"traffic",
             {{"road_length_m", 5000.0},
              {"observed_s", 119.9},
              {"controlled", controlled_traffic},
              {"uncontrolled",
               {{"vehicle_steps", 86411}, {"mean_speed_mps", 27.26}, {"arrivals", 0}, {"throughput_veh_per_h", 0.0},
                {"lane_changes", 24}, {"lane_changes_per_km_h", 144.1}}}}},
            {"footprint_overlaps", 3}}}};
}

TEST(RunFigures, ReadsEveryTableFigureFromTheSummary) {
  const RunFigures f = runFigures(okSummary(0.59));
  EXPECT_TRUE(f.ok);
  EXPECT_EQ(f.peak_abs_a_lat, 0.66);
  EXPECT_EQ(f.peak_abs_j_lat, 0.61);
  EXPECT_EQ(f.peak_avg_j_lat, 0.59);
  EXPECT_EQ(f.rms_j_lat, 0.19);
  EXPECT_EQ(f.lane_change_s, (std::vector<double>{5.8, 4.8}));
  EXPECT_EQ(f.overtakes, 1);
  ASSERT_TRUE(f.overtake_s);
  EXPECT_EQ(*f.overtake_s, 21.3);
  EXPECT_EQ(f.min_gap_m, 60.6);
  EXPECT_FALSE(f.min_ttc_s);  // null: never closing on anyone
  EXPECT_EQ(f.collisions, 0);
  EXPECT_EQ(f.footprint_overlaps, 2);
}

TEST(RunFigures, FailedRunHasItsStatusAndNoFigures) {
  const RunFigures f = runFigures({{"status", "error"}, {"message", "unknown ego id 'x'"}});
  EXPECT_FALSE(f.ok);
  EXPECT_EQ(f.status, "error");
  EXPECT_EQ(f.message, "unknown ego id 'x'");
  EXPECT_EQ(figuresCsvCells(f, RunKind::single_ego), "error,,,,,,,,,,,,");
}

TEST(RunFigures, MissingEntryIsNamed) {
  json summary = okSummary(0.59);
  summary["road_frame"].erase("rms_j_lat");
  try {
    runFigures(summary);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'rms_j_lat'"), std::string::npos) << e.what();
  }
}

TEST(RunFigures, MissingSummaryFileIsStatusMissing) {
  const RunFigures f = readRunFigures(scratchDir("missing"));
  EXPECT_FALSE(f.ok);
  EXPECT_EQ(f.status, "missing");
}

TEST(RunFigures, CsvCellsMatchTheHeader) {
  const auto count = [](const std::string& line) { return std::count(line.begin(), line.end(), ','); };
  const std::string cells = figuresCsvCells(runFigures(okSummary(0.59)), RunKind::single_ego);
  EXPECT_EQ(count(cells), count(figuresCsvHeader(RunKind::single_ego)));
  EXPECT_EQ(cells, "ok,0.66,0.61,0.59,0.19,2,5.3,1,21.3,60.6,,0,2");
}

TEST(RunFigures, FleetSummaryGivesTheFleetFigures) {
  const RunFigures f = runFigures(fleetSummary(60, 0.389));
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.kind, RunKind::fleet);
  EXPECT_EQ(f.fleet.controlled, 60);
  EXPECT_EQ(f.fleet.dropped, 1);
  EXPECT_EQ(f.collisions, 1);
  EXPECT_EQ(f.footprint_overlaps, 3);
  EXPECT_EQ(f.fleet.peak_avg_j_lat_mean, 0.109);
  EXPECT_EQ(f.fleet.peak_avg_j_lat_p95, 0.389);
  EXPECT_EQ(f.fleet.peak_avg_j_lat_max, 0.443);
  EXPECT_EQ(f.fleet.peak_abs_a_lat_max, 0.624);  // the controlled vehicles', not the uncontrolled 317.6
  EXPECT_EQ(f.fleet.controlled_traffic.mean_speed_mps, 28.09);
  EXPECT_EQ(f.fleet.uncontrolled_traffic.mean_speed_mps, 27.26);
  EXPECT_EQ(f.fleet.controlled_traffic.lane_changes_per_km_h, 120.1);
  EXPECT_EQ(f.fleet.uncontrolled_traffic.lane_changes_per_km_h, 144.1);
  EXPECT_EQ(f.fleet.controlled_traffic.throughput_veh_per_h, 60.0);
  EXPECT_EQ(f.fleet.uncontrolled_traffic.throughput_veh_per_h, 0.0);
  const std::string cells = figuresCsvCells(f, RunKind::fleet);
  EXPECT_EQ(cells, "ok,60,1,1,3,0.109,0.389,0.443,0.624,28.09,27.26,120.1,144.1,60,0");
  const auto count = [](const std::string& line) { return std::count(line.begin(), line.end(), ','); };
  EXPECT_EQ(count(cells), count(figuresCsvHeader(RunKind::fleet)));
  EXPECT_EQ(figuresCsvHeader(RunKind::fleet).rfind("status,controlled,dropped,collisions,footprint_overlaps,", 0), 0u);
}

TEST(RunFigures, FleetWithNoneControlledHasEmptyControlledFigures) {
  const RunFigures f = runFigures(fleetSummary(0, 0.0));
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.fleet.controlled, 0);
  EXPECT_FALSE(f.fleet.peak_avg_j_lat_p95);
  EXPECT_FALSE(f.fleet.peak_abs_a_lat_max);
  EXPECT_FALSE(f.fleet.controlled_traffic.mean_speed_mps);
  EXPECT_EQ(f.fleet.uncontrolled_traffic.mean_speed_mps, 27.26);
  EXPECT_FALSE(f.fleet.controlled_traffic.lane_changes_per_km_h);  // the summary's 0 is a rate over no vehicle
  EXPECT_FALSE(f.fleet.controlled_traffic.throughput_veh_per_h);
  EXPECT_EQ(figuresCsvCells(f, RunKind::fleet), "ok,0,1,1,3,,,,,,27.26,,144.1,,0");
}

TEST(RunFigures, FleetEntryMissingIsNamed) {
  json summary = fleetSummary(60, 0.389);
  summary["fleet"]["traffic"].erase("uncontrolled");
  try {
    runFigures(summary);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'fleet.traffic.uncontrolled'"), std::string::npos) << e.what();
  }
}

TEST(RunFigures, TableKindIsTheRunsOrAnErrorWhenTheyMix) {
  const auto label = [](std::size_t i) { return "run " + std::to_string(i); };
  RunFigures failed_fleet = runFigures({{"status", "error"}, {"message", "SUMO failed"}, {"fleet", json::object()}});
  EXPECT_EQ(failed_fleet.kind, RunKind::fleet);
  EXPECT_EQ(figuresCsvCells(failed_fleet, RunKind::fleet), "error,,,,,,,,,,,,,,");
  const RunFigures missing = readRunFigures(scratchDir("kind_missing"));
  EXPECT_FALSE(missing.kind);
  const RunFigures fleet = runFigures(fleetSummary(3, 0.2)), single = runFigures(okSummary(0.5));
  EXPECT_EQ(tableKind({missing, fleet, failed_fleet}, label), RunKind::fleet);
  EXPECT_EQ(tableKind({single, missing}, label), RunKind::single_ego);
  EXPECT_EQ(tableKind({missing}, label), RunKind::single_ego);
  try {
    tableKind({missing, single, fleet}, label);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("run 2 is a fleet run"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run 1 a single-ego run"), std::string::npos) << e.what();
  }
  EXPECT_THROW(comparisonMarkdown("mixed", {{"dcc", fleet}, {"pp", single}}), std::runtime_error);
}

TEST(FormatFigure, ThreeSignificantDigitsWithoutExponent) {
  EXPECT_EQ(formatFigure(0.59221), "0.592");
  EXPECT_EQ(formatFigure(0.0999999), "0.100");
  EXPECT_EQ(formatFigure(5.8), "5.80");
  EXPECT_EQ(formatFigure(23.3337), "23.3");
  EXPECT_EQ(formatFigure(99.96), "100");
  EXPECT_EQ(formatFigure(1750.0000001), "1750");
  EXPECT_EQ(formatFigure(-0.0123456), "-0.0123");
  EXPECT_EQ(formatFigure(0.0), "0");
}

TEST(ComparisonTable, OneRowPerControllerAndTheRatiosToDcc) {
  RunFigures failed;
  failed.status = "error";
  failed.message = "SUMO failed\nto start";
  const std::vector<ComparisonRow> rows{{"dcc", runFigures(okSummary(0.5))},
                                        {"sumo-instant", runFigures(okSummary(1400.0))},
                                        {"pp", failed}};
  const std::string md = comparisonMarkdown("highway_overtake", rows);
  EXPECT_NE(md.find("**highway_overtake**"), std::string::npos);
  EXPECT_NE(md.find("| dcc | 0.660 | 0.610 | 0.500 | 0.190 | 5.80, 4.80 | 21.3 | 60.6 | — | 0 / 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sumo-instant | 0.660 | 0.610 | 1400 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| pp | error: SUMO failed to start |"), std::string::npos) << md;
  EXPECT_NE(md.find("relative to DCC's (0.500 m/s³): sumo-instant 2800×."), std::string::npos) << md;

  const fs::path dir = scratchDir("csv");
  writeComparisonCsv(dir / "comparison.csv", rows);
  std::istringstream csv(readFile(dir / "comparison.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "controller," + figuresCsvHeader(RunKind::single_ego));
  EXPECT_EQ(lines[2].rfind("sumo-instant,ok,0.66,0.61,1400,", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3], "pp,error,,,,,,,,,,,,");
}

TEST(ComparisonTable, FleetRowsAndTheRatiosOfTheControlledP95ToDcc) {
  RunFigures failed = runFigures({{"status", "error"}, {"message", "SUMO failed"}, {"fleet", json::object()}});
  const std::vector<ComparisonRow> rows{{"dcc", runFigures(fleetSummary(60, 0.4))},
                                        {"sumo-instant", runFigures(fleetSummary(60, 1800.0))},
                                        {"pp", failed}};
  const std::string md = comparisonMarkdown("motorway_fleet", rows);
  EXPECT_NE(md.find("| controller | controlled | peak 0.5 s avg"), std::string::npos) << md;
  EXPECT_NE(md.find("| dcc | 60 (1 dropped) | 0.109 / 0.400 / 0.443 | 0.624 | 28.1 / 27.3 | 120 / 144 | 60.0 / 0 | 1 / 3 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| pp | error: SUMO failed | | | | | | |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("relative to DCC's (0.400 m/s³): sumo-instant 4500×."), std::string::npos) << md;
  const auto columns = [](const std::string& line) {  // cell borders: the '|' not escaped as \|
    long borders = 0;
    for (std::size_t i = 0; i < line.size(); ++i) borders += line[i] == '|' && (i == 0 || line[i - 1] != '\\');
    return borders;
  };
  std::istringstream lines(md);
  std::string line;
  std::vector<long> counts;
  while (std::getline(lines, line))
    if (!line.empty() && line.front() == '|') counts.push_back(columns(line));
  ASSERT_EQ(counts.size(), 5u);  // header, rule, three rows
  for (long c : counts) EXPECT_EQ(c, counts.front()) << md;

  const fs::path dir = scratchDir("fleet_csv");
  writeComparisonCsv(dir / "comparison.csv", rows);
  std::istringstream csv(readFile(dir / "comparison.csv"));
  std::vector<std::string> csv_lines;
  for (std::string l; std::getline(csv, l);) csv_lines.push_back(l);
  ASSERT_EQ(csv_lines.size(), 4u);
  EXPECT_EQ(csv_lines[0], "controller," + figuresCsvHeader(RunKind::fleet));
  EXPECT_EQ(csv_lines[1].rfind("dcc,ok,60,1,1,3,0.109,0.4,", 0), 0u) << csv_lines[1];
  EXPECT_EQ(csv_lines[3], "pp,error,,,,,,,,,,,,,,");
}

TEST(CompareControllers, RejectsUnknownOrRepeatedControllersBeforeRunningAnything) {
  CompareOptions o;
  o.scenario = "unused";
  o.out_dir = scratchDir("reject");
  o.executable = "/nonexistent/ccpilot";
  o.controllers = {"dcc", "nonsense"};
  EXPECT_THROW(compareControllers(o), std::invalid_argument);
  o.controllers = {"dcc", "dcc"};
  EXPECT_THROW(compareControllers(o), std::invalid_argument);
  o.controllers = {"dcc"};
  o.jobs = 0;
  EXPECT_THROW(compareControllers(o), std::invalid_argument);
}

TEST(RunProcesses, ExitCodesAndOutputOfEveryJobAtMostNAtATime) {
  const fs::path dir = scratchDir("processes");
  // Each job records itself in a shared file while it runs (start, then end);
  // with two at a time, never more than two starts are open.
  const fs::path trace = dir / "trace";
  std::vector<ProcessJob> jobs;
  for (int i = 0; i < 5; ++i)
    jobs.push_back({{"-c", "echo start >> " + trace.string() + "; echo job " + std::to_string(i) + "; sleep 0.05; echo end >> " +
                               trace.string() + "; exit " + std::to_string(i)},
                    dir / ("job" + std::to_string(i) + ".log")});
  std::set<std::size_t> reported;
  const auto outcomes = runProcesses("/bin/sh", jobs, 2, [&](std::size_t i, const ProcessOutcome& o) {
    EXPECT_EQ(o.exit_code, int(i));
    reported.insert(i);
  });
  ASSERT_EQ(outcomes.size(), 5u);
  EXPECT_EQ(reported.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(outcomes[std::size_t(i)].exit_code, i);
    EXPECT_EQ(readFile(dir / ("job" + std::to_string(i) + ".log")), "job " + std::to_string(i) + "\n");
  }
  int open = 0, most = 0;
  std::istringstream lines(readFile(trace));
  for (std::string line; std::getline(lines, line);) {
    open += line == "start" ? 1 : -1;
    most = std::max(most, open);
  }
  EXPECT_EQ(open, 0);
  EXPECT_LE(most, 2);
}

TEST(RunProcesses, SignalAndMissingProgram) {
  const fs::path dir = scratchDir("signal");
  const auto outcomes = runProcesses("/bin/sh", {{{"-c", "kill -TERM $$"}, dir / "log"}}, 1);
  EXPECT_EQ(outcomes.front().exit_code, 128 + SIGTERM);
  EXPECT_THROW(runProcesses("/nonexistent/program", {{{}, dir / "log"}}, 1), std::runtime_error);
  EXPECT_THROW(runProcesses("/bin/sh", {}, 0), std::invalid_argument);
}

TEST(RunProcesses, LogTailAndProgressBar) {
  const fs::path dir = scratchDir("tail");
  std::ofstream(dir / "log") << "one\n\ntwo\r  t = 3.0 / 60.0\nthree\n";
  EXPECT_EQ(logTail(dir / "log", 2), "\n    t = 3.0 / 60.0\n  three");
  EXPECT_EQ(progressBar(0, 4, 4), "[----] 0/4");
  EXPECT_EQ(progressBar(3, 4, 4), "[###-] 3/4");
  EXPECT_EQ(progressBar(4, 4, 4), "[####] 4/4");
}

}  // namespace
}  // namespace ccpilot::sumo
