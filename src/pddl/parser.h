// PDDL domain and problem parser for the STRIPS/ADL fragment htamp plans with:
// :strips :typing (hierarchies, either) :negative-preconditions :disjunctive-preconditions
// :equality :existential-preconditions :universal-preconditions :quantified-preconditions
// :conditional-effects :adl, constants, objects and '='.
//
// Everything outside that fragment (numeric fluents, durative actions, derived predicates,
// preferences, constraints, action costs) is refused by name with an InputError, never guessed at.
// Every error is an htamp::InputError whose what() is "file:line:column: message", the message
// saying what was expected.
#pragma once

#include <string>
#include <string_view>

#include "pddl/ast.h"

namespace htamp::pddl {

Domain parse_domain(std::string_view text, const std::string& file);
Problem parse_problem(std::string_view text, const std::string& file, const Domain& domain);

// Read a file and parse it; a missing or unreadable file is an InputError too.
Domain read_domain_file(const std::string& path);
Problem read_problem_file(const std::string& path, const Domain& domain);

}  // namespace htamp::pddl
