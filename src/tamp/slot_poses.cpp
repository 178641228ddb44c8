#include "tamp/slot_poses.h"

namespace htamp::tamp {

SlotPoses::SlotPoses(const SymbolicTask& symbolic, const scene::Problem& problem) : symbolic_(symbolic) {
  for (size_t o = 0; o < symbolic.objects.size(); ++o) {
    poses_.emplace_back(symbolic.objects[o].slots.size());
    poses_[o][0] = problem.movable[o].pose;
  }
}

std::optional<reasoning::Pose> SlotPoses::pose(int object, int slot) const {
  const Slot& s = symbolic_.objects[object].slots[slot];
  if (s.kind != Slot::Kind::OnTop || !poses_[object][slot]) return poses_[object][slot];
  const std::optional<reasoning::Pose> base = pose(s.support, s.support_slot);
  if (!base) return std::nullopt;
  return *base * *poses_[object][slot];
}

void SlotPoses::assign(int object, int slot, const reasoning::Pose& pose) {
  const Slot& s = symbolic_.objects[object].slots[slot];
  const std::optional<reasoning::Pose> base =
      s.kind == Slot::Kind::OnTop ? this->pose(s.support, s.support_slot) : std::nullopt;
  poses_[object][slot] = base ? base->inverse() * pose : pose;
}

}  // namespace htamp::tamp
