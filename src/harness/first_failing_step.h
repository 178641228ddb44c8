// Watches an execution for the first plan step after which an object the plan never names has moved,
// tipped or fallen: the step to look at when the verdict reports collateral damage.
#pragma once

#include <string>
#include <vector>

#include "sim/executor.h"
#include "plan/plan.h"
#include "sim/scene_builder.h"
#include "sim/verdict.h"

namespace htamp::harness {

class FirstFailingStep : public sim::ExecutionObserver {
 public:
  // Calls are passed on to `inner` (e.g. a frame recorder) when given.
  FirstFailingStep(const plan::HybridPlan& plan, const scene::Problem& problem, const sim::SceneIndex& index,
                   const sim::VerdictThresholds& thresholds, sim::ExecutionObserver* inner);

  void on_start(const mjModel* m, mjData* d) override;
  void on_physics_step(const mjModel* m, mjData* d, int step_index) override;
  void on_step_end(const mjModel* m, mjData* d, int step_index, const std::string& label) override;

  // "k: label (what happened)", or "" when no step disturbed an object.
  const std::string& found() const { return found_; }

 private:
  const sim::SceneIndex& index_;
  sim::VerdictThresholds thresholds_;
  sim::ExecutionObserver* inner_;
  std::vector<std::string> names_;
  std::vector<bool> watched_;         // per movable object: not named by any plan step
  std::vector<sim::ObjectPose> start_;
  std::string found_;
};

}  // namespace htamp::harness
