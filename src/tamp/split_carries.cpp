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

// Merges the carry at `i` with the same arm's next action if that carries the object on; true if it did.
bool merge_at(const TaskGeometry& geometry, const task::State& start, std::vector<task::ActionId>& plan, size_t i) {
  const ActionRef first = geometry.action(plan[i]);
  if (first.kind != Kind::MoveHolding) return false;
  for (size_t j = i + 1; j < plan.size(); ++j) {
    const ActionRef next = geometry.action(plan[j]);
    if (next.arm != first.arm) continue;
    // The arm's next action: a carry of the same object on from where the first left it.
    if (next.kind != Kind::MoveHolding || next.object != first.object || next.from_slot != first.to_slot) return false;
    if (next.to_slot == first.from_slot) return false;  // there and back: a loop, not a split carry
    const task::ActionId merged = carry(geometry, first.arm, first.object, first.from_slot, next.to_slot);
    if (merged < 0) return false;
    std::vector<task::ActionId> candidate(plan.begin(), plan.begin() + static_cast<long>(i));
    candidate.insert(candidate.end(), plan.begin() + static_cast<long>(i) + 1, plan.begin() + static_cast<long>(j));
    candidate.push_back(merged);
    candidate.insert(candidate.end(), plan.begin() + static_cast<long>(j) + 1, plan.end());
    if (!applies(geometry.task(), start, candidate)) return false;
    plan = std::move(candidate);
    return true;
  }
  return false;
}

}  // namespace

std::vector<task::ActionId> merge_split_carries(const TaskGeometry& geometry, const task::State& start,
                                                const std::vector<task::ActionId>& plan) {
  std::vector<task::ActionId> out = plan;
  // After a merge, position i holds the action that followed the removed carry: look at it again.
  for (size_t i = 0; i < out.size();)
    if (!merge_at(geometry, start, out, i)) ++i;
  return out;
}

}  // namespace htamp::tamp
