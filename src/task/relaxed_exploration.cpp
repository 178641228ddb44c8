#include "task/relaxed_exploration.h"

#include <algorithm>

namespace htamp::task {

RelaxedExploration::RelaxedExploration(const Task& task)
    : graph_(task), pre_of_(task.num_facts()), counter_(graph_.operators().size()), reached_(task.num_facts(), 0) {
  const auto& ops = graph_.operators();
  for (size_t i = 0; i < ops.size(); ++i)
    for (FactId f : ops[i].pre) pre_of_[f].push_back(static_cast<int>(i));
}

void RelaxedExploration::explore(const State& start, FactId excluded) {
  const auto& ops = graph_.operators();
  std::fill(reached_.begin(), reached_.end(), 0);
  std::vector<FactId> queue;
  std::vector<int> ready;
  for (size_t i = 0; i < ops.size(); ++i) {
    counter_[i] = static_cast<int>(ops[i].pre.size());
    if (ops[i].pre.empty()) ready.push_back(static_cast<int>(i));
  }
  for (FactId f = 0; f < static_cast<FactId>(reached_.size()); ++f)
    if (start.test(f)) {
      reached_[f] = 1;
      queue.push_back(f);
    }
  size_t head = 0;
  while (true) {
    while (head < queue.size())
      for (int op : pre_of_[queue[head++]])
        if (--counter_[op] == 0) ready.push_back(op);
    if (ready.empty()) break;
    int op = ready.back();
    ready.pop_back();
    const auto& add = ops[op].add;
    if (excluded >= 0 && std::binary_search(add.begin(), add.end(), excluded)) continue;
    for (FactId f : add)
      if (!reached_[f]) {
        reached_[f] = 1;
        queue.push_back(f);
      }
  }
}

std::vector<int> RelaxedExploration::first_achievers(FactId f) const {
  std::vector<int> out;
  for (int op : graph_.achievers(f)) {
    const auto& pre = graph_.operators()[op].pre;
    if (std::all_of(pre.begin(), pre.end(), [&](FactId p) { return reached_[p] != 0; })) out.push_back(op);
  }
  return out;
}

}  // namespace htamp::task
