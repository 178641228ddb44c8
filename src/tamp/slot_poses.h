// The poses sampled so far for the task's slots (tamp/symbolic_task.h): a slot has none until it is
// sampled; the initial slot has the object's start pose; an OnTop slot is kept relative to its bottom
// object's slot pose and follows it.
#pragma once

#include <optional>
#include <vector>

#include "reasoning/world_view.h"
#include "scene/problem.h"
#include "tamp/symbolic_task.h"

namespace htamp::tamp {

class SlotPoses {
 public:
  // Both must outlive this object.
  SlotPoses(const SymbolicTask& symbolic, const scene::Problem& problem);
  // An OnTop slot's pose follows its bottom object's slot pose (nullopt while that has none).
  std::optional<reasoning::Pose> pose(int object, int slot) const;
  void assign(int object, int slot, const reasoning::Pose& pose);
  void forget(int object, int slot) { poses_[object][slot].reset(); }
  // The stored pose: an OnTop slot's relative to its bottom.
  const std::optional<reasoning::Pose>& stored(int object, int slot) const { return poses_[object][slot]; }
  size_t slots_of(int object) const { return poses_[object].size(); }

 private:
  const SymbolicTask& symbolic_;
  std::vector<std::vector<std::optional<reasoning::Pose>>> poses_;
};

}  // namespace htamp::tamp
