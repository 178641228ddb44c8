// Reading and writing problem files (YAML; format in docs/problem-format.md).
#pragma once

#include <string>

#include "scene/problem.h"

namespace htamp::scene {

// Parses, expands (tray/shelf parts and regions, resting heights) and validates a problem.
// Every error is an htamp::InputError "file:line:column: message" (malformed YAML, unknown keys, wrong
// types, negative sizes, duplicate or unknown names, overlapping or floating objects, objects off the table).
Problem load_problem_file(const std::string& path);
Problem load_problem_string(const std::string& yaml, const std::string& source_name);

// Writes a problem as YAML that load_problem_string() reads back to the same problem (generated regions
// are left out: they come back from their tray/shelf).
std::string write_problem_yaml(const Problem& problem);

}  // namespace htamp::scene
