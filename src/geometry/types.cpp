#include "geometry/types.h"

#include <string>

#include "core/error.h"

namespace htamp::geometry {

const char* arm_name(Arm arm) { return arm == Arm::Left ? "left" : "right"; }

Arm parse_arm(std::string_view name) {
  if (name == "left" || name == "l") return Arm::Left;
  if (name == "right" || name == "r") return Arm::Right;
  throw InputError("unknown arm '" + std::string(name) + "' (expected left, l, right or r)");
}

}  // namespace htamp::geometry
