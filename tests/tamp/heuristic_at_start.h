// What HTAMP's geometric heuristic (Alg. 2 running Alg. 1) learns in a problem's start state: the facts,
// by name, and the checker's counts. Shared by the tests of Alg. 1's outcomes and of stacking.
#pragma once

#include <string>
#include <vector>

#include "../yumi_model.h"
#include "reasoning/world_view.h"
#include "tamp/geometric_checker.h"
#include "tamp/htamp_planner.h"
#include "task/checked_heuristic.h"
#include "task/ff_heuristic.h"
#include "task/successor.h"

namespace htamp::tamp::testing {

struct LearnedAtStart {
  std::vector<std::string> facts;
  CheckerStats stats;
};

inline LearnedAtStart learned_at_start(const scene::Problem& p, const SymbolicOptions& options = {}) {
  const reasoning::MotionParams mp;
  const auto reaches = arm_reach(p, htamp::testing::yumi(), mp);
  const SymbolicTask sym = build_symbolic_task(p, reaches, options);
  const TaskGeometry g(sym);
  reasoning::Reasoner reasoner(p, htamp::testing::yumi(), mp, 1);
  reasoner.set_arm_reach(reaches);
  SlotTable slots(g, p, SlotParams{});
  HtampContext ctx{p, g, reasoner, slots, {}, {}};
  // The start is realized as the planner has it: the arms where the problem puts them.
  const task::State start = task::initial_state(sym.task);
  ctx.realized[g.key(start)].world = reasoning::initial_world(p);
  GeometricChecker checker(ctx);
  task::FfHeuristic ff(sym.task);
  task::CheckedRelaxedPlanHeuristic h(sym.task, ff, checker, 20);
  const task::Evaluation e = h.evaluate(start);
  LearnedAtStart out;
  for (task::FactId f : e.learned_facts) out.facts.push_back(sym.task.fact_name(f));
  out.stats = checker.stats();
  return out;
}

}  // namespace htamp::tamp::testing
