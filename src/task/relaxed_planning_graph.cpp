#include "task/relaxed_planning_graph.h"

#include <algorithm>

namespace htamp::task {

RelaxedPlanningGraph::RelaxedPlanningGraph(const Task& task)
    : task_(task), precondition_of_(task.num_facts()), achievers_(task.num_facts()) {
  auto relaxed_adds = [&](const std::vector<FactId>& add, const std::vector<FactId>& del) {
    std::vector<FactId> out = add;
    for (FactId f : del)
      if (task.facts[f].complement >= 0) out.push_back(task.facts[f].complement);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  };
  for (ActionId a = 0; a < task.num_actions(); ++a) {
    const GroundAction& action = task.actions[a];
    operators_.push_back(RelaxedOperator{a, -1, action.pre, relaxed_adds(action.add, action.del)});
    for (size_t k = 0; k < action.conditional.size(); ++k) {
      const ConditionalEffect& e = action.conditional[k];
      RelaxedOperator op{a, static_cast<int>(k), action.pre, relaxed_adds(e.add, e.del)};
      op.pre.insert(op.pre.end(), e.condition.begin(), e.condition.end());
      std::sort(op.pre.begin(), op.pre.end());
      op.pre.erase(std::unique(op.pre.begin(), op.pre.end()), op.pre.end());
      operators_.push_back(std::move(op));
    }
  }
  for (size_t i = 0; i < operators_.size(); ++i) {
    const RelaxedOperator& op = operators_[i];
    initial_counter_.push_back(static_cast<int>(op.pre.size()));
    if (op.pre.empty()) without_precondition_.push_back(static_cast<int>(i));
    for (FactId f : op.pre) precondition_of_[f].push_back(static_cast<int>(i));
    for (FactId f : op.add) achievers_[f].push_back(static_cast<int>(i));
  }
  fact_level_.assign(task.num_facts(), kUnreached);
  op_level_.assign(operators_.size(), kUnreached);
}

bool RelaxedPlanningGraph::build(const State& s, const std::vector<FactId>& goal) {
  std::fill(fact_level_.begin(), fact_level_.end(), kUnreached);
  std::fill(op_level_.begin(), op_level_.end(), kUnreached);
  counter_ = initial_counter_;
  for (auto& l : scheduled_) l.clear();
  num_levels_ = 0;

  std::vector<FactId> new_facts;
  const std::vector<uint64_t>& words = s.words();
  for (size_t w = 0; w < words.size(); ++w) {
    uint64_t bits = words[w];
    while (bits) {
      FactId f = static_cast<FactId>(w * 64) + __builtin_ctzll(bits);
      bits &= bits - 1;
      fact_level_[f] = 0;
      new_facts.push_back(f);
    }
  }
  int goals_missing = 0;
  for (FactId g : goal)
    if (fact_level_[g] == kUnreached) ++goals_missing;

  std::vector<FactId> next;
  for (int level = 0;; ++level) {
    num_levels_ = level + 1;
    if (goals_missing == 0) return true;
    if (static_cast<int>(scheduled_.size()) <= level) scheduled_.emplace_back();
    std::vector<int>& ops = scheduled_[level];
    if (level == 0)
      for (int op : without_precondition_) {
        op_level_[op] = 0;
        ops.push_back(op);
      }
    for (FactId f : new_facts)
      for (int op : precondition_of_[f])
        if (--counter_[op] == 0) {
          op_level_[op] = level;
          ops.push_back(op);
        }
    next.clear();
    for (int op : ops)
      for (FactId f : operators_[op].add)
        if (fact_level_[f] == kUnreached) {
          fact_level_[f] = level + 1;
          next.push_back(f);
        }
    if (next.empty()) return false;
    for (FactId g : goal)
      if (fact_level_[g] == level + 1) --goals_missing;
    new_facts.swap(next);
  }
}

}  // namespace htamp::task
