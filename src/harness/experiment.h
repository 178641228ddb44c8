// An experiment: which problems to plan, with which planner seeds and limits, and what success rate
// each group of runs must reach (the check CI makes). Read from YAML (docs/experiments.md):
//
//   name: clutter
//   timeout: 60                    # s of planning per run
//   planner_seeds: [1, 2, 3]       # or one integer; every problem is planned once per seed
//   execute: true                  # run every plan in MuJoCo: success is the physics verdict
//   groups:
//     - label: clutter-15
//       clutter: {objects: 15, seeds: [1, 2, 3, 4, 5]}   # generated scenes (scene/clutter.h)
//       require: 1.0                                     # minimum success rate (optional)
//     - label: pick-place
//       pick_place: {seeds: [1, 2, 3]}                   # one object to a goal region (sim/pick_place.h)
//     - label: tray-shelf
//       file: ../domains/tray_shelf/tray_shelf.yaml      # relative to the config file
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace htamp::harness {

struct ProblemGroup {
  enum class Source { Clutter, PickPlace, File };
  std::string label;                   // a row of the report, e.g. "clutter-15"
  Source source = Source::File;
  // Generated scenes (Clutter, PickPlace), one per seed ...
  int clutter_objects = 0;             // Clutter: N objects around the target
  std::vector<uint64_t> scene_seeds;
  // ... or a problem file.
  std::string file;                    // absolute, or relative to the working directory
  std::optional<double> require;       // minimum success rate in [0, 1] over the group's runs
  SourceLocation where;                // the group's entry in the config, for messages
};

struct Experiment {
  std::string name;
  std::string source;                  // the config file
  double timeout = 60;                 // s of planning per run
  int trials = 5;                      // HTAMP restarts per run
  std::vector<uint64_t> planner_seeds{1};
  bool execute = true;
  std::vector<ProblemGroup> groups;
};

// Throws InputError with file:line:column for malformed YAML, unknown keys, wrong types or values.
Experiment load_experiment_file(const std::string& path);
Experiment load_experiment_string(const std::string& yaml, const std::string& source_name,
                                  const std::string& base_dir = ".");

}  // namespace htamp::harness
