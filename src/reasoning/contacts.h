// What one arm posture touches, split the way HTAMP's feedback needs it: movable objects (which the
// planner can move away: isCrit) and everything else (table, fixed obstacles, the robot itself), which
// makes the posture unusable.
#pragma once

#include <set>
#include <string>

#include "reasoning/world_view.h"

namespace htamp::reasoning {

struct Contacts {
  std::set<std::string> movable;  // names of movable objects touched
  bool hard = false;              // touches an obstacle or the robot

  bool free() const { return movable.empty() && !hard; }
  void merge(const Contacts& o) {
    movable.insert(o.movable.begin(), o.movable.end());
    hard = hard || o.hard;
  }
};

// The arm at q with the fingers at `opening` (and what it holds if with_held) against the scene. Contacts
// with `ignore` (the object being grasped or released) are left out.
Contacts arm_contacts(scene::CollisionScene& scene, Arm arm, const ArmConfig& q, double opening, bool with_held,
                      const std::string& ignore);

}  // namespace htamp::reasoning
