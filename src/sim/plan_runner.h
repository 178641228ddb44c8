// A plan run end to end: build the problem's scene, check the plan belongs to it, execute, settle, judge.
#pragma once

#include <cstdio>
#include <string>

#include "scene/problem.h"
#include "sim/executor.h"
#include "plan/plan.h"
#include "sim/scene_builder.h"
#include "sim/verdict.h"

namespace htamp::sim {

struct RunOptions {
  SceneBuildOptions scene;
  ExecutionOptions execution;     // its observer is set by run()
  VerdictThresholds thresholds;
  // Where to trace the run: when each object first moves (> 5 mm) or tilts (> 5 deg) in a step, what it
  // touches then, each step's displacements and joint tracking error (the CLI hands in stderr under
  // --trace); null: no trace.
  std::FILE* trace = nullptr;
};

// Throws htamp::InputError at `plan_source` when the plan names another problem (or a different version of
// it: the hash differs).
void check_plan_matches_problem(const plan::HybridPlan& plan, const scene::Problem& problem, const std::string& plan_source);

class PlanRunner {
 public:
  // Builds the scene and puts the robot at the problem's start (throws InputError for a bad scene).
  PlanRunner(const scene::Problem& problem, const RunOptions& options);

  const mjModel* model() const { return scene_.model.get(); }
  mjData* data() { return data_.get(); }
  const BuiltScene& scene() const { return scene_; }

  // Checks the plan against the problem and the model (InputError naming `plan_source`), runs it once.
  Verdict run(const plan::HybridPlan& plan, const std::string& plan_source, ExecutionObserver* observer = nullptr);
  const ExecutionResult& execution() const { return execution_; }
  const ResolvedRobot& robot() const { return robot_; }

 private:
  const scene::Problem& problem_;
  RunOptions options_;
  RobotBinding binding_;
  BuiltScene scene_;
  DataPtr data_;
  ResolvedRobot robot_;
  ExecutionResult execution_;
};

}  // namespace htamp::sim
