// The whole pipeline for one PDDL instance: parse, ground, FF search, validate the plan. Used by the
// `htamp pddl` and `htamp bench-pddl` commands and by the IPC sweep test.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "task/ff_planner.h"
#include "task/search.h"

namespace htamp::task {

struct SolveOptions {
  SearchMode mode = SearchMode::EnforcedHillClimbing;
  double timeout_seconds = 0;  // 0: none; covers parsing, grounding and search
  std::set<std::string> dynamic_predicates;
  bool validate = true;
};

struct SolveOutcome {
  enum class Kind { Solved, Unsolvable, Failed, Timeout, BadInput };
  Kind kind = Kind::Failed;
  std::string error;               // BadInput: the InputError's what()
  std::vector<std::string> plan;   // IPC form, auxiliary actions left out
  bool plan_valid = false;         // set when validated
  std::string validation_message;
  bool used_fallback = false;      // EHC failed and best-first search ran
  SearchStatistics search;
  int facts = 0;
  int actions = 0;
  double parse_seconds = 0;
  double ground_seconds = 0;
  double total_seconds = 0;
};

const char* to_string(SolveOutcome::Kind k);

SolveOutcome solve_pddl(const std::string& domain_file, const std::string& problem_file, const SolveOptions& options);

}  // namespace htamp::task
