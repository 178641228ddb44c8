#include "task/solve.h"

#include "core/error.h"
#include "core/stopwatch.h"
#include "pddl/parser.h"
#include "task/ff_heuristic.h"
#include "task/grounding.h"
#include "task/plan_validator.h"
#include "task/successor.h"

namespace htamp::task {

const char* to_string(SolveOutcome::Kind k) {
  switch (k) {
    case SolveOutcome::Kind::Solved:
      return "solved";
    case SolveOutcome::Kind::Unsolvable:
      return "unsolvable";
    case SolveOutcome::Kind::Failed:
      return "failed";
    case SolveOutcome::Kind::Timeout:
      return "timeout";
    case SolveOutcome::Kind::BadInput:
      return "bad-input";
  }
  return "?";
}

SolveOutcome solve_pddl(const std::string& domain_file, const std::string& problem_file, const SolveOptions& options) {
  const Stopwatch total;
  Deadline deadline(options.timeout_seconds);
  SolveOutcome out;
  try {
    pddl::Domain domain = pddl::read_domain_file(domain_file);
    pddl::Problem problem = pddl::read_problem_file(problem_file, domain);
    out.parse_seconds = total.seconds();
    const Stopwatch grounding;
    GroundingOptions g;
    g.dynamic_predicates = options.dynamic_predicates;
    g.deadline = deadline;
    Task task = ground(domain, problem, g);
    out.ground_seconds = grounding.seconds();
    out.facts = task.num_facts();
    out.actions = task.num_actions();

    FfHeuristic ff(task);
    PlannerOptions p;
    p.mode = options.mode;
    p.deadline = deadline;
    PlannerResult r = plan_with_ff_strategy(task, ff, initial_state(task), p);
    out.search = r.result.statistics;
    out.used_fallback = r.used_fallback;
    switch (r.result.status) {
      case SearchStatus::Solved:
        out.kind = SolveOutcome::Kind::Solved;
        break;
      case SearchStatus::Unsolvable:
        out.kind = SolveOutcome::Kind::Unsolvable;
        break;
      case SearchStatus::Failed:
        out.kind = SolveOutcome::Kind::Failed;
        break;
      case SearchStatus::Timeout:
        out.kind = SolveOutcome::Kind::Timeout;
        break;
    }
    if (out.kind == SolveOutcome::Kind::Solved) {
      std::vector<PlanStep> steps;
      for (ActionId a : plan_without_auxiliary(task, r.result.plan)) {
        out.plan.push_back(task.action_name(a));
        PlanStep s;
        s.action = task.schema_names[task.actions[a].schema];
        for (int o : task.actions[a].args) s.args.push_back(task.object_names[o]);
        steps.push_back(std::move(s));
      }
      if (options.validate) {
        PlanValidation v = validate_plan(domain, problem, steps);
        out.plan_valid = v.valid;
        out.validation_message = v.message;
      }
    }
  } catch (const TimeoutError&) {
    out.kind = SolveOutcome::Kind::Timeout;
  } catch (const InputError& e) {
    out.kind = SolveOutcome::Kind::BadInput;
    out.error = e.what();
  }
  out.total_seconds = total.seconds();
  return out;
}

}  // namespace htamp::task
