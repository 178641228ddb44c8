#include "task/plan_validator.h"

#include <algorithm>
#include <functional>
#include <set>

#include "pddl/sexpr.h"

namespace htamp::task {

namespace {

using pddl::Effect;
using pddl::Formula;
using AtomKey = std::vector<int>;  // predicate, args
using AtomSet = std::set<AtomKey>;

class Evaluator {
 public:
  Evaluator(const pddl::Domain& d, const pddl::Problem& p) : domain_(d), problem_(p) {}

  AtomKey key(int predicate, const std::vector<pddl::Term>& args, const std::vector<int>& binding) const {
    AtomKey k{predicate};
    for (const pddl::Term& t : args) k.push_back(t.is_variable ? binding[t.index] : t.index);
    return k;
  }

  void for_each(const std::vector<int>& vars, const std::vector<pddl::Variable>& table, std::vector<int>& binding,
                const std::function<bool()>& f, size_t i = 0, bool* stop = nullptr) const {
    bool local = false;
    if (!stop) stop = &local;
    if (*stop) return;
    if (i == vars.size()) {
      if (!f()) *stop = true;
      return;
    }
    for (size_t o = 0; o < problem_.objects.size() && !*stop; ++o) {
      if (!pddl::object_has_type(domain_, problem_.objects[o], table[vars[i]].type)) continue;
      binding[vars[i]] = static_cast<int>(o);
      for_each(vars, table, binding, f, i + 1, stop);
    }
  }

  bool holds(const Formula& f, const AtomSet& s, const std::vector<pddl::Variable>& table, std::vector<int>& binding) const {
    switch (f.kind) {
      case Formula::Kind::True:
        return true;
      case Formula::Kind::False:
        return false;
      case Formula::Kind::Atom:
        return s.count(key(f.predicate, f.args, binding)) > 0;
      case Formula::Kind::Equals: {
        auto v = [&](const pddl::Term& t) { return t.is_variable ? binding[t.index] : t.index; };
        return v(f.args[0]) == v(f.args[1]);
      }
      case Formula::Kind::Not:
        return !holds(f.children[0], s, table, binding);
      case Formula::Kind::And:
        for (const Formula& c : f.children)
          if (!holds(c, s, table, binding)) return false;
        return true;
      case Formula::Kind::Or:
        for (const Formula& c : f.children)
          if (holds(c, s, table, binding)) return true;
        return false;
      case Formula::Kind::Imply:
        return !holds(f.children[0], s, table, binding) || holds(f.children[1], s, table, binding);
      case Formula::Kind::Exists: {
        bool found = false;
        for_each(f.bound_variables, table, binding, [&] {
          found = holds(f.children[0], s, table, binding);
          return !found;
        });
        return found;
      }
      case Formula::Kind::Forall: {
        bool all = true;
        for_each(f.bound_variables, table, binding, [&] {
          all = holds(f.children[0], s, table, binding);
          return all;
        });
        return all;
      }
    }
    return false;
  }

  void collect(const Effect& e, const AtomSet& s, const std::vector<pddl::Variable>& table, std::vector<int>& binding,
               AtomSet& add, AtomSet& del) const {
    switch (e.kind) {
      case Effect::Kind::And:
        for (const Effect& c : e.children) collect(c, s, table, binding, add, del);
        break;
      case Effect::Kind::Forall:
        for_each(e.bound_variables, table, binding, [&] {
          collect(e.children[0], s, table, binding, add, del);
          return true;
        });
        break;
      case Effect::Kind::When:
        if (holds(e.condition[0], s, table, binding)) collect(e.children[0], s, table, binding, add, del);
        break;
      case Effect::Kind::Add:
        add.insert(key(e.predicate, e.args, binding));
        break;
      case Effect::Kind::Delete:
        del.insert(key(e.predicate, e.args, binding));
        break;
    }
  }

 private:
  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
};

std::string step_text(const PlanStep& step) {
  std::string s = "(" + step.action;
  for (const std::string& a : step.args) s += " " + a;
  return s + ")";
}

}  // namespace

std::vector<PlanStep> parse_plan(std::string_view text, const std::string& file) {
  // Wrap the steps in one list so the s-expression reader handles comments and positions.
  std::string wrapped = "(\n";
  wrapped.append(text);
  wrapped.append("\n)");
  pddl::SExpr all = pddl::read_sexpr(wrapped, file);
  std::vector<PlanStep> plan;
  for (const pddl::SExpr& step : all.children) {
    SourceLocation where = step.where;
    where.line -= 1;  // the wrapper's first line
    if (!step.is_list || step.children.empty())
      throw InputError(where, "expected a plan step '(action arg ...)', found " + step.describe());
    PlanStep p;
    p.where = where;
    for (size_t i = 0; i < step.children.size(); ++i) {
      if (step.children[i].is_list) throw InputError(where, "expected names only in a plan step");
      if (i == 0)
        p.action = step.children[i].symbol;
      else
        p.args.push_back(step.children[i].symbol);
    }
    plan.push_back(std::move(p));
  }
  return plan;
}

PlanValidation validate_plan(const pddl::Domain& domain, const pddl::Problem& problem, const std::vector<PlanStep>& plan) {
  PlanValidation v;
  Evaluator eval(domain, problem);
  AtomSet state;
  for (const pddl::GroundAtom& a : problem.init) {
    AtomKey k{a.predicate};
    k.insert(k.end(), a.args.begin(), a.args.end());
    state.insert(k);
  }
  for (size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& step = plan[i];
    auto fail = [&](const std::string& why) {
      v.failed_step = static_cast<int>(i);
      v.message = "step " + std::to_string(i + 1) + " " + step_text(step) + ": " + why;
      return v;
    };
    const pddl::ActionSchema* schema = nullptr;
    for (const pddl::ActionSchema& a : domain.actions)
      if (a.name == step.action) schema = &a;
    if (!schema) return fail("unknown action");
    if (static_cast<int>(step.args.size()) != schema->num_parameters)
      return fail("expected " + std::to_string(schema->num_parameters) + " arguments");
    std::vector<int> binding(schema->variables.size(), 0);
    for (int p = 0; p < schema->num_parameters; ++p) {
      auto it = problem.object_index.find(step.args[p]);
      if (it == problem.object_index.end()) return fail("unknown object '" + step.args[p] + "'");
      if (!pddl::object_has_type(domain, problem.objects[it->second], schema->variables[p].type))
        return fail("object '" + step.args[p] + "' does not have the type of " + schema->variables[p].name);
      binding[p] = it->second;
    }
    if (!eval.holds(schema->precondition, state, schema->variables, binding)) return fail("precondition does not hold");
    AtomSet add, del;
    eval.collect(schema->effect, state, schema->variables, binding, add, del);
    for (const AtomKey& k : del) state.erase(k);
    for (const AtomKey& k : add) state.insert(k);
  }
  std::vector<int> goal_binding(problem.goal_variables.size(), 0);
  if (!eval.holds(problem.goal, state, problem.goal_variables, goal_binding)) {
    v.message = "the goal does not hold after the plan (" + std::to_string(plan.size()) + " steps)";
    return v;
  }
  v.valid = true;
  v.message = "plan valid, " + std::to_string(plan.size()) + " steps";
  return v;
}

}  // namespace htamp::task
