// Small helpers shared by the task tests: load a PDDL pair, ground it, name facts and actions.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "pddl/parser.h"
#include "task/grounding.h"
#include "task/task.h"

namespace htamp::task::testing {

struct Loaded {
  pddl::Domain domain;
  pddl::Problem problem;
  Task task;
};

std::string data_file(const std::string& name);  // tests/pddl/data/<name>
// h2_pruning: GroundingOptions::h2_pruning (off for tests of what the search does without it).
Loaded load(const std::string& domain_file, const std::string& problem_file, const std::set<std::string>& dynamic = {},
            bool h2_pruning = true);
Loaded load_text(const std::string& domain_text, const std::string& problem_text, const std::set<std::string>& dynamic = {},
                 bool h2_pruning = true);

FactId fact(const Task& task, const std::string& predicate, const std::vector<std::string>& args);
ActionId action(const Task& task, const std::string& ipc_name);  // "(stack a b)"
std::vector<std::string> names(const Task& task, const std::vector<ActionId>& actions);

}  // namespace htamp::task::testing
