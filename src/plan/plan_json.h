// Reading and writing hybrid plans as JSON (format "htamp-plan", version 1; see docs/plan-format.md).
#pragma once

#include <string>

#include "plan/plan.h"

namespace htamp::plan {

// Parses and checks the structure of a plan (shapes, kinds, increasing times). Names of joints and objects
// are checked later against the model (sim::check_plan_against_model). Throws htamp::InputError with
// "source:line:column" for malformed JSON and "source: steps[i].field: ..." for a wrong field.
HybridPlan parse_plan_json(const std::string& text, const std::string& source_name);
HybridPlan read_plan_file(const std::string& path);

std::string plan_to_json(const HybridPlan& plan);  // pretty-printed, round-trips through parse_plan_json
void write_plan_file(const HybridPlan& plan, const std::string& path);

}  // namespace htamp::plan
