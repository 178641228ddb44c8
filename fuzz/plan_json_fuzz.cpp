// libFuzzer target: the hybrid plan JSON loader (plan::parse_plan_json), and the writer on what it accepts:
// an accepted plan must be written and read back to the same JSON.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "plan/plan_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  htamp::plan::HybridPlan plan;
  try {
    plan = htamp::plan::parse_plan_json(std::string(reinterpret_cast<const char*>(data), size), "plan.json");
  } catch (const htamp::InputError&) {
    return 0;
  }
  const std::string written = htamp::plan::plan_to_json(plan);
  if (htamp::plan::plan_to_json(htamp::plan::parse_plan_json(written, "written.json")) != written) std::abort();
  return 0;
}
