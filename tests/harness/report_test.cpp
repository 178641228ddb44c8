// The runs file (CSV) and the report made from it: numbers computed from the records, beside the paper's.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <unistd.h>

#include "core/error.h"
#include "harness/paper_results.h"
#include "harness/report.h"
#include "harness/run_record.h"

namespace htamp::harness {
namespace {

RunRecord run(const std::string& label, int objects, uint64_t scene, uint64_t seed, bool success, double t,
              const std::string& hash = "h") {
  // (Copied from named strings: GCC 12 warns falsely (-Wrestrict) on assigning short literals here.)
  static const std::string kExperiment = "t", kProblem = "p";
  RunRecord r;
  r.experiment = kExperiment;
  r.label = label;
  r.problem = kProblem;
  r.objects = objects;
  r.scene_seed = scene;
  r.planner_seed = seed;
  r.planner = "solved";
  r.physics = success ? "success" : "failure";
  r.success = success;
  r.plan_length = 4;
  r.plan_hash = hash;
  r.t_total = t;
  r.t_reasoning = t / 2;
  r.t_motion = t / 4;
  return r;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("htamp_report_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

TEST(RunCsv, RoundTripKeepsEveryFieldEvenQuotedText) {
  RunRecord r = run("clutter-15", 15, 3, 2, false, 0.25);
  r.message = "(on-region red goal): \"moved\", 3 cm";
  r.t_spatial = 0.125;
  r.sim_time = 12.5;
  r.objects_moved = 7;
  std::string path = temp_path("roundtrip.csv");
  {
    std::ofstream out(path);
    out << run_csv_header() << run_csv_row(r) << run_csv_row(run("tray", 9, 0, 1, true, 1.5));
  }
  std::vector<RunRecord> back = read_run_csv(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].label, "clutter-15");
  EXPECT_EQ(back[0].scene_seed, 3u);
  EXPECT_EQ(back[0].planner_seed, 2u);
  EXPECT_FALSE(back[0].success);
  EXPECT_EQ(back[0].physics, "failure");
  EXPECT_EQ(back[0].message, r.message);
  EXPECT_DOUBLE_EQ(back[0].t_total, 0.25);
  EXPECT_DOUBLE_EQ(back[0].t_spatial, 0.125);
  EXPECT_DOUBLE_EQ(back[0].sim_time, 12.5);
  EXPECT_EQ(back[0].objects_moved, 7);
  EXPECT_EQ(back[1].objects_moved, -1);
  EXPECT_TRUE(back[1].success);
  std::remove(path.c_str());
}

TEST(RunCsv, MalformedFilesNameTheLine) {
  std::string path = temp_path("bad.csv");
  {
    std::ofstream out(path);
    out << run_csv_header() << run_csv_row(run("a", 15, 1, 1, true, 1)) << "a,b,c\n";
  }
  try {
    read_run_csv(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(path);
    out << "not,a,runs,file\n";
  }
  EXPECT_THROW(read_run_csv(path), InputError);
  std::remove(path.c_str());
}

TEST(Report, WilsonIntervalsAndQuartiles) {
  // Wilson score interval, z = 1.96: 9/10 -> [0.596, 0.982], 0/5 -> [0, 0.434], 10/10 -> [0.722, 1].
  auto [lo, hi] = wilson_interval(9, 10);
  EXPECT_NEAR(lo, 0.5958, 1e-3);
  EXPECT_NEAR(hi, 0.9821, 1e-3);
  std::tie(lo, hi) = wilson_interval(0, 5);
  EXPECT_DOUBLE_EQ(lo, 0);
  EXPECT_NEAR(hi, 0.4345, 1e-3);
  std::tie(lo, hi) = wilson_interval(10, 10);
  EXPECT_NEAR(lo, 0.7225, 1e-3);
  EXPECT_DOUBLE_EQ(hi, 1);
}

TEST(Report, WithoutTimesEqualOutcomesGiveEqualReports) {
  std::vector<RunRecord> a = {run("clutter-15", 15, 1, 1, true, 0.2), run("pp", 2, 1, 1, false, 0.4)};
  std::vector<RunRecord> b = a;
  b[0].t_total = 0.7;
  b[1].t_reasoning = 3;
  ReportOptions no_times;
  no_times.times = false;
  EXPECT_EQ(markdown_report(a, "t", no_times), markdown_report(b, "t", no_times));
  EXPECT_NE(markdown_report(a, "t"), markdown_report(b, "t"));
  b[1].success = true;
  EXPECT_NE(markdown_report(a, "t", no_times), markdown_report(b, "t", no_times));
}

TEST(Report, SummaryCountsSuccessesAndTimes) {
  std::vector<RunRecord> runs = {run("clutter-15", 15, 1, 1, true, 0.2), run("clutter-15", 15, 2, 1, false, 0.4),
                                 run("clutter-15", 15, 3, 1, true, 0.9), run("clutter-40", 40, 1, 1, true, 2.0)};
  runs[1].planner = "no-plan";
  std::vector<GroupSummary> s = summarize(runs);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].label, "clutter-15");
  EXPECT_EQ(s[0].runs, 3);
  EXPECT_EQ(s[0].planned, 2);
  EXPECT_EQ(s[0].successes, 2);
  EXPECT_NEAR(s[0].success_rate, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(s[0].median_total, 0.4, 1e-12);
  EXPECT_NEAR(s[0].mean_total, 0.5, 1e-12);
  EXPECT_NEAR(s[0].max_total, 0.9, 1e-12);
  EXPECT_NEAR(s[0].mean_reasoning, 0.25, 1e-12);
  EXPECT_TRUE(s[0].deterministic);
  EXPECT_EQ(s[1].objects, 40);
}

// A run refused before planning (a scene without a witness: status "error", no planning time) is a failure
// in the success rate but stays out of the time statistics, where its 0 s would pull the median down.
TEST(Report, RunsRefusedBeforePlanningHaveNoTime) {
  std::vector<RunRecord> runs = {run("clutter-40", 40, 1, 1, true, 20.0), run("clutter-40", 40, 2, 1, false, 0.0),
                                 run("clutter-40", 40, 3, 1, true, 30.0)};
  runs[1].planner = "error";
  const GroupSummary g = summarize(runs)[0];
  EXPECT_EQ(g.runs, 3);
  EXPECT_EQ(g.timed, 2);
  EXPECT_NEAR(g.success_rate, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(g.median_total, 25.0, 1e-12);
  EXPECT_NEAR(g.mean_total, 25.0, 1e-12);
  EXPECT_NEAR(g.mean_reasoning, 12.5, 1e-12);
  runs[0].motion_calls = 4;
  runs[2].motion_calls = 8;
  EXPECT_NEAR(summarize(runs)[0].mean_motion_calls, 6.0, 1e-12);
}

// The counters per planner: means over the runs, objects moved over the solved runs that recorded it
// (runs files written before the column read as "not recorded").
TEST(Report, CountersStandPerPlanner) {
  RunRecord a = run("clutter-15", 15, 1, 1, true, 1.0), b = run("clutter-15", 15, 2, 1, true, 1.0);
  a.motion_calls = 10;
  b.motion_calls = 30;
  a.trials = 1;
  b.trials = 3;
  a.objects_moved = 4;
  b.objects_moved = 6;
  RunRecord old = run("clutter-15", 15, 1, 1, true, 5.0);
  old.planner_name = "ap1";
  old.motion_calls = 80;
  const std::vector<GroupSummary> g = summarize({a, b, old});
  ASSERT_EQ(g.size(), 2u);
  EXPECT_NEAR(g[0].mean_motion_calls, 20.0, 1e-12);
  EXPECT_NEAR(g[0].mean_trials, 2.0, 1e-12);
  EXPECT_EQ(g[0].moved_recorded, 2);
  EXPECT_NEAR(g[0].mean_objects_moved, 5.0, 1e-12);
  EXPECT_EQ(g[1].moved_recorded, 0);
  const std::string md = markdown_report({a, b, old}, "sweep");
  EXPECT_NE(md.find("| clutter-15 | 2 | 20.0 | 2.0 | 0 | 5.0 (2) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| clutter-15 (ap1) | 1 | 80.0 | 0.0 | 0 | n/a |"), std::string::npos) << md;
}

TEST(Report, RepeatedSeedWithAnotherPlanIsFlagged) {
  std::vector<RunRecord> runs = {run("c", 15, 1, 1, true, 0.2, "x"), run("c", 15, 1, 1, true, 0.2, "y")};
  EXPECT_FALSE(summarize(runs)[0].deterministic);
  EXPECT_EQ(summarize(runs)[0].repeated_pairs, 1);
  std::string md = markdown_report(runs, "t");
  EXPECT_NE(md.find("gave different plans"), std::string::npos);
}

TEST(Report, SlowerThanThePaperReadsAsAFractionalSpeedUp) {
  const std::string md = markdown_report({run("clutter-20", 20, 1, 1, false, 40.0)}, "sweep");
  EXPECT_NE(md.find("| 0.3x |"), std::string::npos) << md;  // 11.8 s / 40 s
}

TEST(Report, TablesStandBesideThePapersNumbers) {
  std::vector<RunRecord> runs = {run("clutter-20", 20, 1, 1, true, 0.5), run("tray-shelf", 9, 0, 1, true, 3.0)};
  std::string md = markdown_report(runs, "sweep");
  auto paper = paper_clutter_row(20);
  ASSERT_TRUE(paper.has_value());
  EXPECT_DOUBLE_EQ(paper->time_htamp, 11.8);  // Table 1 of the paper
  EXPECT_NE(md.find("| clutter-20 | 1 | 100 (1/1) | 100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 11.8 |"), std::string::npos) << md;
  EXPECT_NE(md.find("24x"), std::string::npos) << md;  // 11.8 s / 0.5 s
  EXPECT_NE(md.find("## Table 2"), std::string::npos);
  EXPECT_NE(md.find("| tray-shelf | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("33-action plan"), std::string::npos);
  EXPECT_FALSE(paper_clutter_row(17).has_value());
  EXPECT_NE(md.find("no (scene, seed) pair was planned twice"), std::string::npos);
  // The Fig. 1 line only where the tray/shelf scene was run.
  EXPECT_EQ(markdown_report({run("pick-place", 2, 1, 1, true, 0.1)}, "t").find("33-action"), std::string::npos);
}

// Runs of two planners on one group: a row each, and a baseline's speed-up is against the paper's same
// planner (clutter-15: Ap1 32 s in the paper, HTAMP 10.1 s).
TEST(Report, EachPlannerHasItsRowAndItsPapersTime) {
  RunRecord ours = run("clutter-15", 15, 1, 1, true, 1.0);
  RunRecord ap1 = run("clutter-15", 15, 1, 1, false, 16.0);
  ap1.planner_name = "ap1";
  const std::vector<GroupSummary> g = summarize({ours, ap1});
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].label, "clutter-15");
  EXPECT_EQ(g[1].label, "clutter-15 (ap1)");
  EXPECT_EQ(g[1].planner, "ap1");
  EXPECT_EQ(g[1].successes, 0);
  const std::string md = markdown_report({ours, ap1}, "sweep");
  EXPECT_NE(md.find("| clutter-15 | 1 | 100 (1/1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| clutter-15 (ap1) | 1 | 0 (0/1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 10x |"), std::string::npos) << md;  // 10.1 s / 1 s
  EXPECT_NE(md.find("| 2.0x |"), std::string::npos) << md;  // 32 s / 16 s
}

// Monitored executions are counted beside the open-loop ones (the headline), in a table of their own that
// only appears when some run was monitored; the columns survive the runs file.
TEST(Report, MonitoredSuccessStandsBesideOpenLoop) {
  std::vector<RunRecord> runs;
  for (int k = 0; k < 4; ++k) {
    RunRecord r = run("tray-shelf", 6, 0, k + 1, k == 0, 1.0);
    r.monitored_physics = k < 3 ? "success" : "failure";
    r.monitored_success = k < 3;
    runs.push_back(r);
  }
  const std::vector<GroupSummary> g = summarize(runs);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].successes, 1);
  EXPECT_EQ(g[0].monitored, 4);
  EXPECT_EQ(g[0].monitored_successes, 3);
  const std::string md = markdown_report(runs, "sweep");
  EXPECT_NE(md.find("| tray-shelf | 4 | 1/4 | 3/4 |"), std::string::npos) << md;
  EXPECT_EQ(markdown_report({run("tray-shelf", 6, 0, 1, true, 1.0)}, "sweep").find("monitored"), std::string::npos);
  const std::string path = temp_path("monitored.csv");
  {
    std::ofstream out(path);
    out << run_csv_header();
    for (const RunRecord& r : runs) out << run_csv_row(r);
  }
  const std::vector<RunRecord> back = read_run_csv(path);
  ASSERT_EQ(back.size(), 4u);
  EXPECT_EQ(back[3].monitored_physics, "failure");
  EXPECT_TRUE(back[2].monitored_success);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace htamp::harness
