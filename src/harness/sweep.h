// Runs an experiment: every problem of every group with every planner seed, through HTAMP and, when the
// experiment says so, through MuJoCo. Each run is its own process with the experiment's wall-clock and
// memory limits, up to `jobs` at a time; a crash, hang or out-of-memory is that run's recorded outcome and
// the sweep goes on. Each run is written to the output folder as soon as it ends (runs_folder.h).
#pragma once

#include <csignal>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "geometry/robot_model.h"
#include "harness/experiment.h"
#include "harness/run_record.h"
#include "harness/runs_folder.h"

namespace htamp::harness {

// What a run's process does with a run; told `executing` when planning is over, with the record so far.
using RunWork = std::function<RunRecord(const RunSpec& spec, const std::function<void(const RunRecord&)>& executing)>;

struct SweepOptions {
  std::string out_dir;                  // runs.csv, runs.jsonl, manifest.json, report.md, plans/ ("": nowhere)
  ExistingOutput existing = ExistingOutput::Refuse;
  std::vector<std::string> only;        // run only these group labels (empty: all)
  int jobs = 1;                         // runs at a time, each in its own process
  int shard = 1, shards = 1;            // run only the runs whose index % shards == shard - 1
  std::ostream* progress = nullptr;     // progress and heartbeats
  bool progress_on_terminal = false;    // one updating line instead of one line per run
  double heartbeat_seconds = 30;        // a line for a run still planning or executing after this long
  const volatile std::sig_atomic_t* stop = nullptr;  // set (by a signal handler) to stop: the report covers what finished
  std::string command_line;             // for the manifest
  RunWork work;                         // empty: run_one (plan, write the plan, execute)
};

struct GroupCheck {
  std::string label;
  double required = 0, achieved = 0;
  bool met = true;
};

struct SweepResult {
  std::vector<RunRecord> runs;          // this sweep's rows (resumed ones included), in run order
  std::vector<GroupCheck> checks;       // groups with a `require`
  // Groups where a (scene, seed) pair planned twice gave two different plans.
  std::vector<std::string> nondeterministic;
  bool interrupted = false;             // stopped before every run was done
  int resumed = 0;                      // runs kept from an earlier invocation
  // The checks a sweep makes (CI): every required success rate reached, every repeated pair the same.
  bool checks_met() const {
    for (const GroupCheck& c : checks)
      if (!c.met) return false;
    return nondeterministic.empty() && !interrupted;
  }
};

// The runs of this shard (and of `only`). Throws InputError for an unknown label in `only` or a bad shard.
std::vector<RunSpec> select_runs(const Experiment& experiment, const SweepOptions& options);

// Throws InputError for an unknown label, a bad shard, or an output folder it must not write to.
SweepResult run_experiment(const Experiment& experiment, const geometry::RobotModel& robot, const SweepOptions& options);

// One run in the calling process: plan, write the plan, execute, record (what a run's process does).
// `scene_ready` is told when the problem is made and planning starts, `executing` when planning is over
// and execution starts, each with the record so far. A generated clutter scene is kept in
// `out_dir`/scenes/ (when out_dir is set) and read from there by the sweep's other runs of it.
RunRecord run_one(const Experiment& experiment, const RunSpec& spec, const geometry::RobotModel& robot,
                  const std::string& out_dir, const std::function<void(const RunRecord&)>& executing,
                  const std::function<void(const RunRecord&)>& scene_ready = {});

}  // namespace htamp::harness
