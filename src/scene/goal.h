// Goal literals in the problem file's s-expression syntax: "(on-region A tray)", "(not (on B A))",
// "(and (on B A) (in-region C shelf2))", "(holding ?arm red)".
#pragma once

#include <string>
#include <vector>

#include "scene/problem.h"

namespace htamp::scene {

// Parses one literal, a (not ...) literal, or an (and ...) of them. Checks the predicate name and its arity;
// names are checked against the problem later (validate_problem). Throws InputError at `where`.
std::vector<Literal> parse_goal(const std::string& text, const SourceLocation& where);

// The goal without repeated literals (same predicate, arguments and sign; the first is kept): a literal
// written twice would otherwise ask the planner for two goal slots of one object.
std::vector<Literal> without_repeats(const std::vector<Literal>& goal);

}  // namespace htamp::scene
