#include "tamp/split_carries.h"

#include "task/successor.h"

namespace htamp::tamp {

namespace {

using Kind = ActionRef::Kind;

bool applies(const task::Task& task, task::State s, const std::vector<task::ActionId>& plan) {
  for (task::ActionId a : plan) {
    if (!task::is_applicable(task, s, a)) return false;
    s = task::apply(task, s, a);
  }
  return true;
}

// The MoveHolding of `arm` carrying `object` from slot `from` to slot `to`, -1 if the task has none.
task::ActionId carry(const TaskGeometry& g, int arm, int object, int from, int to) {
  const int n = static_cast<int>(g.task().actions.size());
  for (task::ActionId a = 0; a < n; ++a) {
    const ActionRef r = g.action(a);
    if (r.kind == Kind::MoveHolding && r.arm == arm && r.object == object && r.from_slot == from && r.to_slot == to)
      return a;
  }
  return -1;
}

}  // namespace

std::vector<task::ActionId> merge_split_carries(const TaskGeometry& geometry, const task::State& start,
                                                const std::vector<task::ActionId>& plan) {
  std::vector<task::ActionId> out = plan;
  for (size_t i = 0; i < out.size(); ++i) {
    const ActionRef first = geometry.action(out[i]);
    if (first.kind != Kind::MoveHolding) continue;
    for (size_t j = i + 1; j < out.size(); ++j) {
      const ActionRef next = geometry.action(out[j]);
      if (next.arm != first.arm) continue;
      // The arm's next action: a carry of the same object on from where the first left it.
      if (next.kind != Kind::MoveHolding || next.object != first.object || next.from_slot != first.to_slot) break;
      if (next.to_slot == first.from_slot) break;  // there and back: a loop, not a split carry
      const task::ActionId merged = carry(geometry, first.arm, first.object, first.from_slot, next.to_slot);
      if (merged < 0) break;
      std::vector<task::ActionId> candidate(out.begin(), out.begin() + static_cast<long>(i));
      candidate.insert(candidate.end(), out.begin() + static_cast<long>(i) + 1, out.begin() + static_cast<long>(j));
      candidate.push_back(merged);
      candidate.insert(candidate.end(), out.begin() + static_cast<long>(j) + 1, out.end());
      if (applies(geometry.task(), start, candidate)) {
        out = std::move(candidate);
        --i;  // the merged carry may itself be the first of another split
      }
      break;
    }
  }
  return out;
}

}  // namespace htamp::tamp
