// One run of an experiment — a problem planned with one seed and, if asked, executed in MuJoCo — and the
// files that keep them: runs.csv (one row per run, RFC 4180) and runs.jsonl (the same record with the
// physics verdict in full). A column is a RunRecord member plus one line in run_fields(); columns are
// only ever added (at the end), never renamed, so old runs files stay readable.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace htamp::harness {

struct RunRecord {
  std::string experiment;
  std::string label;             // the group
  std::string problem;           // the problem's name
  int objects = 0;               // clutter: N objects around the target (the paper's "Clutter N"); a file: its movable objects
  uint64_t scene_seed = 0;       // clutter generator seed (0 for a file)
  uint64_t planner_seed = 0;
  std::string planner;           // "solved", "no-plan", "timeout", "error", "crash", "out-of-memory"
  std::string physics;           // "success", "failure", "not-run", "timeout", "crash", "out-of-memory"
  bool success = false;          // planned, and (when executed) the physics says the goal holds undamaged
  int plan_length = 0;           // symbolic actions
  std::string plan_hash;         // FNV-1a of the symbolic plan: equal seeds must give equal hashes
  int trials = 0;
  double t_total = 0, t_grounding = 0, t_task = 0, t_reasoning = 0, t_motion = 0;  // planning, s
  double t_reachability = 0, t_spatial = 0, t_manipulation = 0;  // parts of t_reasoning, s
  double sim_time = 0;           // simulated seconds of the execution
  double t_execute = 0;          // wall seconds of the execution
  long evaluated = 0;            // heuristic evaluations
  std::string message;           // why it failed (planner message, physics damage, input error, limit)
  std::string run_id;            // "<label>/scene<S>/seed<P>", "#k" appended for the k-th repeat in a group
  int run_index = 0;             // position in the experiment's list of runs (0-based)
  std::string config_hash;       // FNV-1a of the config as run: rows of one config, for --resume and merging
  double t_wall = 0;             // wall seconds of the whole run (its process), s
  double peak_rss_mb = 0;        // the run's peak resident memory, MB (0 when not measured)
  std::string first_failing_step;  // "k: label" of the first plan step after which something went wrong
  long motion_calls = 0;         // motion-planner (RRT-Connect) queries, cached answers not counted
  long learned_facts = 0;        // facts the geometric heuristic learned (isCrit + UnReach + Infeas)
  std::string planner_name = "htamp";  // which planner ran: "htamp", "ap1", "ap2" (baselines/planner.h)
  int objects_moved = -1;        // objects the plan moves (Ap2: the target and those it pushed); -1: not recorded

  std::string verdict_json;      // the physics verdict in full (runs.jsonl only; "" when not executed)
  // The same plan run again with execution monitoring (the experiment's `monitor` key): "success",
  // "failure", or "not-run"; the headline `success` is the open-loop run's.
  std::string monitored_physics = "not-run";
  bool monitored_success = false;
  std::string monitored_verdict_json;  // runs.jsonl only
};

// A column: its name and the member it reads and writes.
struct RunField {
  const char* name;
  std::variant<std::string RunRecord::*, int RunRecord::*, long RunRecord::*, uint64_t RunRecord::*,
               double RunRecord::*, bool RunRecord::*>
      member;
  bool required = true;          // an older runs file without the column is refused (else: default value)
};

// The columns, in order.
const std::vector<RunField>& run_fields();
std::vector<std::string> run_csv_columns();
std::string run_csv_header();
std::string run_csv_row(const RunRecord& r);
// One JSON line: every column (typed), and the verdict.
std::string run_json_line(const RunRecord& r);
// Back from such a line; throws InputError (naming `source`) when it is not one.
RunRecord run_from_json_line(const std::string& line, const std::string& source);

struct RunsFile {
  std::vector<RunRecord> runs;
  bool torn = false;             // the file ended in a partly written row, which was left out
  size_t complete_bytes = 0;     // length of the file without that row
};

// Throws InputError with file:line for a malformed file (wrong header, wrong number of fields, bad value).
RunsFile read_runs_file(const std::string& path);
std::vector<RunRecord> read_run_csv(const std::string& path);

// FNV-1a 64-bit of the lines, "fnv1a64:" and 16 hex digits.
std::string plan_hash(const std::vector<std::string>& actions);

}  // namespace htamp::harness
