#include "sim/plan_runner.h"

#include "core/error.h"
#include "sim/problem_hash.h"

namespace htamp::sim {

void check_plan_matches_problem(const HybridPlan& plan, const scene::Problem& problem, const std::string& plan_source) {
  const std::string hash = problem_hash(problem);
  if (plan.problem.name != problem.name || plan.problem.hash != hash) {
    throw InputError(SourceLocation{plan_source, 0, 0},
                     "the plan is for problem '" + plan.problem.name + "' (" + plan.problem.hash +
                         "), not for problem '" + problem.name + "' (" + hash + ")");
  }
}

PlanRunner::PlanRunner(const scene::Problem& problem, const RunOptions& options)
    : problem_(problem),
      options_(options),
      binding_(yumi_binding()),
      scene_(build_scene(problem, options.scene)),
      data_(make_data(scene_.model.get())),
      robot_(resolve_robot(scene_.model.get(), binding_)) {
  apply_robot_start(scene_.model.get(), data_.get(), problem_, binding_);
}

Verdict PlanRunner::run(const HybridPlan& plan, const std::string& plan_source, ExecutionObserver* observer) {
  check_plan_matches_problem(plan, problem_, plan_source);
  check_plan_against_model(plan, scene_.model.get(), binding_, plan_source);
  // Displacements are measured from where the problem puts the objects (the state the planner reasoned on).
  const std::vector<ObjectPose> start = object_poses(data_.get(), scene_.index);
  Executor executor(scene_.model.get(), data_.get(), binding_);
  ExecutionOptions exec = options_.execution;
  exec.observer = observer;
  execution_ = executor.run(plan, exec);
  Verdict v = judge(problem_, scene_.model.get(), data_.get(), scene_.index, robot_, start, execution_.manipulated,
                    options_.thresholds);
  v.diverged = execution_.diverged;
  return v;
}

}  // namespace htamp::sim
