// An experiment: which problems to plan, with which planner seeds and limits, and what success rate
// each group of runs must reach (the check CI makes). Read from YAML (docs/experiments.md):
//
//   name: clutter
//   timeout: 60                    # s of planning per run
//   run_limit: 180                 # wall s per run, planning and execution (its process is killed after)
//   memory_limit: 4096             # MB of address space per run
//   media: failures                # contact sheets of failed runs (all, none); media_video: true adds MP4s
//   planner_seeds: [1, 2, 3]       # or one integer; every problem is planned once per seed
//   planners: [htamp, ap1, ap2]    # or one name (default htamp); every problem and seed by each
//   execute: true                  # run every plan in MuJoCo: success is the physics verdict
//   settle: 1.0                    # simulated s after the last step before the verdict
//   monitor: true                  # also run every plan with execution monitoring (sim/execution_monitor.h)
//   groups:
//     - label: clutter-15
//       clutter: {objects: 15, seeds: [1, 2, 3, 4, 5]}   # generated scenes (scene/clutter.h)
//       require: 1.0                                     # minimum success rate (optional)
//     - label: pick-place
//       pick_place: {seeds: [1, 2, 3]}                   # one object to a goal region (script/pick_place.h)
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

enum class Media { None, Failures, All };

struct Experiment {
  std::string name;
  std::string source;                  // the config file
  double timeout = 60;                 // s of planning per run
  double run_limit = 0;                // wall s per run process, planning and execution (default: 3 timeout + 60)
  long memory_limit_mb = 4096;         // address space per run process, MB
  Media media = Media::None;           // which runs get a contact sheet in media/
  bool media_video = false;            // ... and an MP4
  int trials = 200;                    // HTAMP restarts per run (tamp::HtampOptions::max_trials's default)
  std::vector<uint64_t> planner_seeds{1};
  std::vector<std::string> planners{"htamp"};  // every run is planned by each (baselines/planner.h names)
  bool execute = true;
  double settle = 1.0;                 // simulated s after the plan's last step, before the verdict
  bool monitor = false;                // each executed plan runs a second time, monitored; success stays open-loop
  std::vector<ProblemGroup> groups;
  std::string config_as_run;           // the YAML after --set overrides, comments dropped
  std::string config_hash;             // FNV-1a of config_as_run without the media keys: which runs belong together
};

// The runs of an experiment, in order: every group, every scene seed, every planner, every planner seed.
struct RunSpec {
  int index = 0;                       // position in the list
  const ProblemGroup* group = nullptr;
  uint64_t scene_seed = 0, planner_seed = 0;
  std::string planner = "htamp";
  std::string id;                      // "<label>/scene<S>/seed<P>" ("<label>/<planner>/scene..." for a
                                       // baseline), "#k" added for the k-th repeat
};
std::vector<RunSpec> list_runs(const Experiment& experiment);

// Throws InputError with file:line:column for malformed YAML, unknown keys, wrong types or values.
// `overrides` are "key=value" (value in YAML, e.g. "planner_seeds=[1,2]") replacing top-level keys.
Experiment load_experiment_file(const std::string& path, const std::vector<std::string>& overrides = {});
Experiment load_experiment_string(const std::string& yaml, const std::string& source_name,
                                  const std::string& base_dir = ".", const std::vector<std::string>& overrides = {});

}  // namespace htamp::harness
