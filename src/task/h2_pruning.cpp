#include "task/h2_pruning.h"

#include <algorithm>
#include <optional>

#include "core/stopwatch.h"
#include "task/mutexes.h"
#include "task/successor.h"

namespace htamp::task {

namespace {

// Firing choices of an action: each effect fires, or fails by one of its condition literals.
long count_variants(const GroundAction& a, long cap) {
  long n = 1;
  for (const ConditionalEffect& e : a.conditional) {
    n *= 1 + static_cast<long>(e.condition.size());
    if (n > cap) return cap + 1;
  }
  return n;
}

std::vector<FactId> sorted_unique(std::vector<FactId> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// Enumerates the firing choices of `source` from effect `i` on, adding one operator per consistent
// choice to `out`.
void split(const Task& view, const GroundAction& source, size_t i, GroundAction& partial, std::vector<GroundAction>& out) {
  if (i == source.conditional.size()) {
    GroundAction op;
    op.schema = source.schema;
    op.args = source.args;
    op.auxiliary = source.auxiliary;
    op.pre = sorted_unique(partial.pre);
    for (FactId f : op.pre)
      if (std::binary_search(op.pre.begin(), op.pre.end(), view.facts[f].complement)) return;  // f and not-f
    op.add = sorted_unique(partial.add);
    // All deletes happen before all adds: what is both added and deleted stays true.
    for (FactId f : sorted_unique(partial.del))
      if (!std::binary_search(op.add.begin(), op.add.end(), f)) op.del.push_back(f);
    out.push_back(std::move(op));
    return;
  }
  const ConditionalEffect& e = source.conditional[i];
  const size_t pre = partial.pre.size(), add = partial.add.size(), del = partial.del.size();
  // Fires.
  partial.pre.insert(partial.pre.end(), e.condition.begin(), e.condition.end());
  partial.add.insert(partial.add.end(), e.add.begin(), e.add.end());
  partial.del.insert(partial.del.end(), e.del.begin(), e.del.end());
  split(view, source, i + 1, partial, out);
  partial.pre.resize(pre);
  partial.add.resize(add);
  partial.del.resize(del);
  // Does not fire: some condition literal is false.
  for (FactId c : e.condition) {
    partial.pre.push_back(view.facts[c].complement);
    split(view, source, i + 1, partial, out);
    partial.pre.resize(pre);
  }
}

}  // namespace

Task compile_conditional_effects(const Task& task, int max_variants_per_action) {
  Task view;
  view.predicate_names = task.predicate_names;
  view.object_names = task.object_names;
  view.schema_names = task.schema_names;
  view.facts = task.facts;
  view.initial_facts = task.initial_facts;
  view.goal = task.goal;
  const int n = task.num_facts();
  std::vector<char> initially(n, 0);
  for (FactId f : task.initial_facts) initially[f] = 1;
  for (FactId f = 0; f < n; ++f) {
    if (view.facts[f].is_complement || view.facts[f].complement >= 0) continue;
    Fact c = view.facts[f];
    c.is_complement = true;
    c.complement = f;
    view.facts[f].complement = view.num_facts();
    if (!initially[f]) view.initial_facts.push_back(view.num_facts());
    view.facts.push_back(std::move(c));
  }
  std::sort(view.initial_facts.begin(), view.initial_facts.end());

  for (const GroundAction& a : task.actions) {
    if (a.conditional.empty() || count_variants(a, max_variants_per_action) > max_variants_per_action) {
      view.actions.push_back(a);
      continue;
    }
    GroundAction partial;
    partial.pre = a.pre;
    partial.add = a.add;
    partial.del = a.del;
    split(view, a, 0, partial, view.actions);
  }
  return view;
}

H2DeadEndDetector::H2DeadEndDetector(const Task& task, int max_variants_per_action)
    : task_(task), view_(compile_conditional_effects(task, max_variants_per_action)), h2_(view_, view_.num_facts()) {}

bool H2DeadEndDetector::dead_end(const State& s, const std::vector<FactId>& goal, const Deadline& deadline) const {
  State v(view_.num_facts());
  for (FactId f = 0; f < task_.num_facts(); ++f)
    if (s.test(f)) v.set(f);
  for (FactId f = task_.num_facts(); f < view_.num_facts(); ++f)
    if (!s.test(view_.facts[f].complement)) v.set(f);  // a complement the view added
  return !h2_.pairwise_reachable_from(v, goal, deadline);
}

ProbedH2DeadEnds::ProbedH2DeadEnds(const Task& task, int max_facts, long probe) : probe_(probe) {
  if (task.num_facts() > max_facts || std::any_of(task.facts.begin(), task.facts.end(), [](const Fact& f) { return f.dynamic; }))
    return;
  detector_ = std::make_unique<H2DeadEndDetector>(task);
  if (detector_->view_facts() > max_facts) detector_.reset();
}

bool ProbedH2DeadEnds::dead_end(const State& s, const std::vector<FactId>& goal, const Deadline& deadline) {
  if (!detector_) return false;
  ++checks_;
  bool dead = detector_->dead_end(s, goal, deadline);
  if (dead) ++dead_;
  if (dead_ == 0 && checks_ >= probe_) detector_.reset();
  return dead;
}

H2PruningStatistics prune_by_h2(Task& task, const Deadline& deadline, const H2PruningOptions& options) {
  const Stopwatch watch;
  H2PruningStatistics stats;
  auto finish = [&] {
    stats.seconds = watch.seconds();
    return stats;
  };
  if (task.num_facts() == 0 || task.num_facts() > options.max_facts) return finish();
  long operators = 0;
  for (const GroundAction& a : task.actions) operators += count_variants(a, options.max_variants_per_action);
  stats.operators = operators;
  if (operators > options.max_operators) return finish();

  const Task view = compile_conditional_effects(task, options.max_variants_per_action);
  stats.operators = view.num_actions();
  Deadline budget(options.budget_seconds);
  std::optional<MutexTable> mutexes;
  try {
    mutexes.emplace(view, initial_state(view), budget, view.num_facts());
  } catch (const TimeoutError&) {
    deadline.check();
    return finish();
  }
  deadline.check();
  const MutexTable& m = *mutexes;
  if (!m.computed()) return finish();
  stats.computed = true;

  for (FactId f = 0; f < task.num_facts(); ++f)
    if (!m.reachable(f)) ++stats.unreachable_facts;

  if (!m.pairwise_reachable(task.goal)) {
    stats.goal_unreachable = true;
    stats.pruned_actions = task.num_actions();
    task.actions.clear();
    Fact impossible;  // predicate -1: an artificial fact, as for a goal without any disjunct
    task.facts.push_back(impossible);
    task.goal = {task.num_facts() - 1};
    return finish();
  }

  if (!options.prune_actions) return finish();
  std::vector<GroundAction> kept;
  kept.reserve(task.actions.size());
  for (GroundAction& a : task.actions) {
    if (!m.pairwise_reachable(a.pre)) {
      ++stats.pruned_actions;
      continue;
    }
    std::vector<ConditionalEffect> effects;
    for (ConditionalEffect& e : a.conditional) {
      std::vector<FactId> both = sorted_unique([&] {
        std::vector<FactId> v = a.pre;
        v.insert(v.end(), e.condition.begin(), e.condition.end());
        return v;
      }());
      if (m.pairwise_reachable(both))
        effects.push_back(std::move(e));
      else
        ++stats.pruned_effects;
    }
    a.conditional = std::move(effects);
    kept.push_back(std::move(a));
  }
  task.actions = std::move(kept);
  return finish();
}

}  // namespace htamp::task
