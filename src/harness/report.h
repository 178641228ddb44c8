// Tables from the runs of an experiment, beside the paper's: Table 1 (success rate and planning time per
// clutter size), Table 2 (where the planning time goes), and one row per other scene. Success is the
// physics verdict (runs not executed count by the planner's answer and are marked so).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "harness/run_record.h"

namespace htamp::harness {

struct GroupSummary {
  std::string label;            // group_key: the group's label, with a baseline's name
  std::string planner = "htamp";  // RunRecord::planner_name of its runs
  int objects = 0;              // of the group's scenes (0 if they differ)
  int runs = 0;
  int planned = 0;              // the planner returned a plan
  int executed = 0;             // ... that ran in MuJoCo
  int successes = 0;            // RunRecord::success
  int monitored = 0;            // runs also executed with execution monitoring
  int monitored_successes = 0;  // ... where that run succeeded
  double success_rate = 0;      // successes / runs
  // Planning time over the runs that planned (a failed run counts with the time it took; a run refused
  // before planning, status "error", has no planning time and is left out), s.
  std::vector<double> totals;   // each such run's planning time, in run order
  double mean_total = 0, median_total = 0, max_total = 0;
  double q1_total = 0, q3_total = 0;  // quartiles
  double wilson_low = 0, wilson_high = 0;  // 95 % Wilson score interval of the success rate
  double mean_task = 0, mean_reasoning = 0, mean_motion = 0;
  double mean_reachability = 0, mean_spatial = 0, mean_manipulation = 0;
  double median_plan_length = 0;
  int timed = 0;                // runs that planned (not refused before planning): the times are over these
  double mean_motion_calls = 0, mean_trials = 0, mean_learned_facts = 0;  // over the runs that planned
  int moved_recorded = 0;       // solved runs whose objects_moved was recorded
  double mean_objects_moved = 0;  // over those
  bool deterministic = true;    // runs with the same scene and planner seed have the same plan hash
  int repeated_pairs = 0;       // solved runs whose (scene, planner seed) was solved before in the group
};

// Groups in order of first appearance.
std::vector<GroupSummary> summarize(const std::vector<RunRecord>& runs);
// The summary a run belongs to: its group's label, with the planner's name for a baseline
// ("clutter-15 (ap1)"), so that each planner's runs get their own rows.
std::string group_key(const RunRecord& r);

// The 95 % Wilson score interval [low, high] of `successes` out of `n` (z = 1.96); [0, 1] for n = 0.
std::pair<double, double> wilson_interval(int successes, int n);

struct ReportOptions {
  bool times = true;            // false: every wall-clock figure reads "-" (reports of equal runs are equal)
  std::vector<std::string> figures;  // image files beside report.md to embed
};

// The Markdown report: a header naming the experiment, then the tables.
std::string markdown_report(const std::vector<RunRecord>& runs, const std::string& title, const ReportOptions& options = {});

// What the figures show, per group, with the paper's numbers where it has them (JSON for the plotter).
std::string summary_json(const std::vector<RunRecord>& runs, const std::string& title);

}  // namespace htamp::harness
