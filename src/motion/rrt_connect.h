// The planner facade: OMPL's RRT-Connect between two states of a configured SpaceInformation, with a
// per-query seed and time budget. It knows nothing of robots: a configuration space (RealVectorStateSpace),
// a StateValidityChecker and a MotionValidator are all it sees. Internal to the motion layer (OMPL headers).
#pragma once

#include <cstdint>
#include <vector>

#include <ompl/base/SpaceInformation.h>

namespace htamp::motion {

struct RrtConnectParams {
  uint64_t seed = 0;         // every random choice of the query derives from it
  // The budget that decides the answer: RRT-Connect's termination checks (one per extension round, plus
  // one per start/goal sample); 0 = unbounded. Counting them, not seconds, keeps the result independent of
  // machine load: same seed, same world, same answer.
  unsigned max_iterations = 0;
  double time_budget = 1.0;  // s of wall-clock time: a safety valve only, when max_iterations bounds the query
  double range = 0.0;        // longest tree extension (state-space distance); 0: OMPL's default
};

struct RrtConnectResult {
  bool solved = false;                     // false: the budget ran out (or start/goal were rejected)
  std::vector<std::vector<double>> path;   // start .. goal when solved
  double seconds = 0;
  unsigned tree_states = 0;                // states in both trees at the end
  unsigned iterations = 0;                 // termination checks made (see RrtConnectParams::max_iterations)
};

// si must be set up, with a RealVectorStateSpace. The state space's sampler allocator is replaced by a
// seeded one (see seeded_state_sampler.h), which is what makes the query reproducible.
RrtConnectResult plan_rrt_connect(const ompl::base::SpaceInformationPtr& si, const std::vector<double>& start,
                                  const std::vector<double>& goal, const RrtConnectParams& params);

}  // namespace htamp::motion
