#include "task/plan_loops.h"

#include "task/successor.h"

namespace htamp::task {

std::vector<ActionId> without_loops(const Task& task, const State& start, const std::vector<ActionId>& plan) {
  std::vector<State> states{start};
  for (ActionId a : plan) states.push_back(apply(task, states.back(), a));
  std::vector<ActionId> out;
  size_t i = 0;
  while (i < plan.size()) {
    size_t last = i;  // the last visit of state i
    for (size_t j = plan.size(); j > i; --j)
      if (states[j] == states[i]) {
        last = j;
        break;
      }
    if (last > i) {
      i = last;
      continue;
    }
    out.push_back(plan[i]);
    ++i;
  }
  return out;
}

}  // namespace htamp::task
