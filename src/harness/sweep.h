// Runs an experiment: every problem of every group with every planner seed, through HTAMP and, when the
// experiment says so, through MuJoCo. Each run is written to runs.csv as soon as it ends; one failing run
// (bad problem file, planner error) is recorded and the sweep goes on.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "geometry/robot_model.h"
#include "harness/experiment.h"
#include "harness/run_record.h"

namespace htamp::harness {

struct SweepOptions {
  std::string out_dir;                  // runs.csv, report.md and plans/ go here ("" : nowhere)
  std::vector<std::string> only;        // run only these group labels (empty: all)
  std::ostream* progress = nullptr;     // one line per run
};

struct GroupCheck {
  std::string label;
  double required = 0, achieved = 0;
  bool met = true;
};

struct SweepResult {
  std::vector<RunRecord> runs;
  std::vector<GroupCheck> checks;       // groups with a `require`
  // Groups where a (scene, seed) pair planned twice gave two different plans.
  std::vector<std::string> nondeterministic;
  // The checks a sweep makes (CI): every required success rate reached, every repeated pair the same.
  bool checks_met() const {
    for (const GroupCheck& c : checks)
      if (!c.met) return false;
    return nondeterministic.empty();
  }
};

// Throws InputError for an unknown label in `only`.
SweepResult run_experiment(const Experiment& experiment, const geometry::RobotModel& robot, const SweepOptions& options);

}  // namespace htamp::harness
