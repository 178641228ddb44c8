// Plan validator: applies a plan to the lifted PDDL task, checking every action's parameter types and
// precondition and finally the goal, with full ADL semantics evaluated directly on sets of ground atoms
// (quantifiers over the objects of their types, conditional effects read in the old state, deletes
// before adds).
//
// It deliberately shares nothing with normalization and grounding, so a plan it accepts is valid
// independently of them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "pddl/ast.h"

namespace htamp::task {

struct PlanStep {
  std::string action;
  std::vector<std::string> args;
  SourceLocation where;
};

// Reads a plan in IPC form, one "(action arg ...)" per line; ';' starts a comment. InputError on
// malformed text.
std::vector<PlanStep> parse_plan(std::string_view text, const std::string& file);

struct PlanValidation {
  bool valid = false;
  int failed_step = -1;  // 0-based index of the first bad step; -1 if the steps were fine
  std::string message;   // why it is invalid, or "plan valid, N steps"
};

PlanValidation validate_plan(const pddl::Domain& domain, const pddl::Problem& problem, const std::vector<PlanStep>& plan);

}  // namespace htamp::task
