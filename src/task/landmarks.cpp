#include "task/landmarks.h"

#include <algorithm>

#include "task/relaxed_exploration.h"

namespace htamp::task {

namespace {

bool test_bit(const LandmarkGraph::Reached& r, int i) { return (r[i >> 6] >> (i & 63)) & 1u; }
void set_bit(LandmarkGraph::Reached& r, int i) { r[i >> 6] |= uint64_t{1} << (i & 63); }

}  // namespace

LandmarkGraph::LandmarkGraph(const Task& task, const State& start, const Deadline& deadline,
                             const std::vector<std::vector<FactId>>& agenda, int max_candidates) {
  RelaxedExploration ex(task);
  ex.explore(start, -1);
  std::vector<FactId> reachable;
  for (FactId f = 0; f < task.num_facts(); ++f)
    if (ex.reached(f)) reachable.push_back(f);
  for (FactId g : task.goal)
    if (!ex.reached(g)) return;  // relaxed dead end: no landmarks needed
  std::vector<char> goal(task.num_facts(), 0);
  for (FactId g : task.goal) goal[g] = 1;

  // Candidates: goal facts, and facts false at the start (true ones are trivially landmarks and
  // carry no guidance, except goals, which count when lost again).
  std::vector<FactId> candidates;
  for (FactId f : reachable)
    if (goal[f] || !start.test(f)) candidates.push_back(f);
  if (static_cast<int>(candidates.size()) > max_candidates) return;

  std::vector<int> index_of(task.num_facts(), -1);
  std::vector<std::vector<FactId>> unreachable_without;
  for (FactId f : candidates) {
    deadline.check();
    if (goal[f] && start.test(f)) {
      index_of[f] = static_cast<int>(facts_.size());
      facts_.push_back(f);
      unreachable_without.emplace_back();
      continue;
    }
    ex.explore(start, f);
    bool needed = false;
    for (FactId g : task.goal) needed = needed || !ex.reached(g);
    if (!needed) continue;
    index_of[f] = static_cast<int>(facts_.size());
    facts_.push_back(f);
    std::vector<FactId> lost;
    for (FactId h : candidates)
      if (h != f && !ex.reached(h)) lost.push_back(h);
    unreachable_without.push_back(std::move(lost));
  }
  predecessors_.assign(facts_.size(), {});
  is_goal_.assign(facts_.size(), 0);
  std::vector<std::vector<char>> after(facts_.size(), std::vector<char>(facts_.size(), 0));
  for (size_t l = 0; l < facts_.size(); ++l) {
    is_goal_[l] = goal[facts_[l]];
    for (FactId h : unreachable_without[l])
      if (index_of[h] >= 0) after[l][index_of[h]] = 1;
  }
  // Facts added together by the only achiever (holding x and clear y by unstack x y) each look
  // necessary for the other: such mutual orderings say nothing about order and are dropped.
  for (size_t l = 0; l < facts_.size(); ++l)
    for (size_t m = 0; m < facts_.size(); ++m)
      if (after[l][m] && !after[m][l]) predecessors_[m].push_back(static_cast<int>(l));
  // Goals of an agenda entry come after those of the entry before.
  for (size_t k = 1; k < agenda.size(); ++k)
    for (FactId g : agenda[k])
      for (FactId before : agenda[k - 1])
        if (index_of[g] >= 0 && index_of[before] >= 0 && !after[index_of[g]][index_of[before]])
          predecessors_[index_of[g]].push_back(index_of[before]);
}

LandmarkGraph::Reached LandmarkGraph::initial_reached(const State& start) const {
  Reached r((facts_.size() + 63) / 64, 0);
  for (size_t l = 0; l < facts_.size(); ++l)
    if (start.test(facts_[l])) set_bit(r, static_cast<int>(l));
  return r;
}

LandmarkGraph::Reached LandmarkGraph::progress(const Reached& parent, const State& s) const {
  Reached r = parent;
  // A landmark is reached when true and its predecessors are reached (before or now).
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t l = 0; l < facts_.size(); ++l) {
      if (test_bit(r, static_cast<int>(l)) || !s.test(facts_[l])) continue;
      bool ready = true;
      for (int p : predecessors_[l])
        if (!test_bit(r, p)) {
          ready = false;
          break;
        }
      if (ready) {
        set_bit(r, static_cast<int>(l));
        changed = true;
      }
    }
  }
  return r;
}

int LandmarkGraph::count(const Reached& reached, const State& s) const {
  int h = 0;
  for (size_t l = 0; l < facts_.size(); ++l) {
    bool got = test_bit(reached, static_cast<int>(l));
    if (!got || (is_goal_[l] && !s.test(facts_[l]))) ++h;
  }
  return h;
}

}  // namespace htamp::task
