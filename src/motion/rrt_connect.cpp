#include "motion/rrt_connect.h"

#include <chrono>
#include <memory>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "core/deadline.h"
#include "core/stopwatch.h"
#include "motion/seeded_state_sampler.h"

namespace htamp::motion {

namespace ob = ompl::base;
namespace og = ompl::geometric;

RrtConnectResult plan_rrt_connect(const ob::SpaceInformationPtr& si, const std::vector<double>& start,
                                  const std::vector<double>& goal, const RrtConnectParams& params) {
  const Stopwatch watch;
  RrtConnectResult out;
  const ob::StateSpacePtr& space = si->getStateSpace();
  space->setStateSamplerAllocator(seeded_sampler_allocator(params.seed));

  ob::ScopedState<> s(space), g(space);
  for (size_t i = 0; i < start.size(); ++i) s[i] = start[i];
  for (size_t i = 0; i < goal.size(); ++i) g[i] = goal[i];
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);

  auto planner = std::make_shared<og::RRTConnect>(si);
  if (params.range > 0) planner->setRange(params.range);
  planner->setProblemDefinition(pdef);
  planner->setup();
  unsigned checks = 0;
  const ob::PlannerTerminationCondition out_of_iterations([&checks, &params] {
    ++checks;
    return params.max_iterations > 0 && checks > params.max_iterations;
  });
  // Not ob::timedPlannerTerminationCondition: its now + seconds overflows for budgets near 1e10 s.
  const auto end = deadline_after(params.time_budget);
  const ob::PlannerTerminationCondition out_of_time([end] { return std::chrono::steady_clock::now() >= end; });
  const ob::PlannerStatus status = planner->solve(ob::plannerOrTerminationCondition(out_of_iterations, out_of_time));
  out.iterations = checks;
  out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (out.solved) {
    auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    const unsigned dim = space->getDimension();
    for (const ob::State* st : path.getStates()) {
      const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
      out.path.emplace_back(v, v + dim);
    }
  }
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  out.tree_states = data.numVertices();
  // Restore the default sampler so the space does not keep a reference to this query's generator.
  space->clearStateSamplerAllocator();
  out.seconds = watch.seconds();
  return out;
}

}  // namespace htamp::motion
