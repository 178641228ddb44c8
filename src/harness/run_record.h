// One run of an experiment — a problem planned with one seed and, if asked, executed in MuJoCo — and
// the CSV file that keeps them (one row per run, written and flushed as each run ends, so a sweep that
// is interrupted keeps every finished run).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace htamp::harness {

struct RunRecord {
  std::string experiment;
  std::string label;             // the group
  std::string problem;           // the problem's name
  int objects = 0;               // clutter: N objects around the target (the paper's "Clutter N"); a file: its movable objects
  uint64_t scene_seed = 0;       // clutter generator seed (0 for a file)
  uint64_t planner_seed = 0;
  std::string planner;           // "solved", "no-plan", "timeout", "error"
  std::string physics;           // "success", "failure", "not-run"
  bool success = false;          // planned, and (when executed) the physics says the goal holds undamaged
  int plan_length = 0;           // symbolic actions
  std::string plan_hash;         // FNV-1a of the symbolic plan: equal seeds must give equal hashes
  int trials = 0;
  double t_total = 0, t_grounding = 0, t_task = 0, t_reasoning = 0, t_motion = 0;  // planning, s
  double t_reachability = 0, t_spatial = 0, t_manipulation = 0;  // parts of t_reasoning, s
  double sim_time = 0;           // simulated seconds of the execution
  double t_execute = 0;          // wall seconds of the execution
  long evaluated = 0;
  std::string message;           // why it failed (planner message, physics damage, input error)
};

// The column names, in order.
const std::vector<std::string>& run_csv_columns();
void write_run_csv_header(std::ostream& out);
void write_run_csv_row(std::ostream& out, const RunRecord& r);
// Throws InputError with file:line for a malformed file (wrong header, wrong number of fields, bad value).
std::vector<RunRecord> read_run_csv(const std::string& path);

// FNV-1a 64-bit of the lines, "fnv1a64:" and 16 hex digits.
std::string plan_hash(const std::vector<std::string>& actions);

}  // namespace htamp::harness
