#include "harness/witnessed_clutter.h"

#include "sim/plan_runner.h"

namespace htamp::harness {

std::string physics_failure(const scene::Problem& problem, const plan::HybridPlan& plan) {
  sim::PlanRunner runner(problem, sim::RunOptions{});
  const sim::Verdict v = runner.run(plan, "witness");
  if (v.success()) return "";
  if (v.diverged) return "in MuJoCo: the simulation diverged";
  for (const sim::LiteralOutcome& l : v.literals)
    if (!l.holds) return "in MuJoCo: " + l.literal + ": " + l.reason;
  return "in MuJoCo: " + (v.damage.empty() ? std::string("failure") : v.damage.front());
}

tamp::WitnessedClutterOptions witnessed_clutter_options() {
  tamp::WitnessedClutterOptions o;
  o.judge = physics_failure;
  return o;
}

}  // namespace htamp::harness
