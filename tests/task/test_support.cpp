#include "test_support.h"

#include <stdexcept>

namespace htamp::task::testing {

std::string data_file(const std::string& name) { return std::string(HTAMP_PDDL_TEST_DATA) + "/" + name; }

Loaded load(const std::string& domain_file, const std::string& problem_file, const std::set<std::string>& dynamic,
            bool h2_pruning) {
  Loaded l;
  l.domain = pddl::read_domain_file(domain_file);
  l.problem = pddl::read_problem_file(problem_file, l.domain);
  GroundingOptions o;
  o.dynamic_predicates = dynamic;
  o.h2_pruning = h2_pruning;
  l.task = ground(l.domain, l.problem, o);
  return l;
}

Loaded load_text(const std::string& domain_text, const std::string& problem_text, const std::set<std::string>& dynamic,
                 bool h2_pruning) {
  Loaded l;
  l.domain = pddl::parse_domain(domain_text, "domain.pddl");
  l.problem = pddl::parse_problem(problem_text, "problem.pddl", l.domain);
  GroundingOptions o;
  o.dynamic_predicates = dynamic;
  o.h2_pruning = h2_pruning;
  l.task = ground(l.domain, l.problem, o);
  return l;
}

FactId fact(const Task& task, const std::string& predicate, const std::vector<std::string>& args) {
  auto f = task.find_fact(predicate, args);
  if (!f) throw std::runtime_error("no fact " + predicate);
  return *f;
}

ActionId action(const Task& task, const std::string& ipc_name) {
  for (ActionId a = 0; a < task.num_actions(); ++a)
    if (task.action_name(a) == ipc_name) return a;
  throw std::runtime_error("no action " + ipc_name);
}

std::vector<std::string> names(const Task& task, const std::vector<ActionId>& actions) {
  std::vector<std::string> out;
  for (ActionId a : actions) out.push_back(task.action_name(a));
  return out;
}

}  // namespace htamp::task::testing
