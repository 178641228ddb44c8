// The rules that stacking (OnTop slots, tamp/stacking_symbols.h) and hand-over (zone slots) add to Alg. 1
// and Alg. 3, in one object: where their slots are sampled, which objects a relaxed action's world leaves
// out, which failures are re-sampled instead of learned, and what the motion layer checks before carrying
// an object to them. A task without OnTop or zone slots gets rules that change nothing: its plans stay as
// they are.
//
// Sampling: an OnTop slot on the bottom object's top face at the bottom's slot pose, a Handover slot inside
// its zone (slots of other objects in the same zone may overlap it: the zone lets one object in at a
// time); goal slots in regions with a capacity are packed (one cell each) and refused beyond the capacity;
// in hand-over scenes away slots keep out of the zones and the goal regions.
#pragma once

#include <vector>

#include "reasoning/spatial.h"
#include "reasoning/world_view.h"
#include "scene/problem.h"
#include "tamp/slot_poses.h"
#include "tamp/task_geometry.h"

namespace htamp::tamp {

// m a packed slot's footprint keeps from the region's ends (tray walls): the in-hand error along the
// fingers' plane, which closing does not centre, is 1-3 mm after a hand-over.
constexpr double kPackedWallMargin = 0.003;
constexpr double kPackedPlay = 0.0015;  // m a packed slot's centre strays from the middle across the cells

class StackingRules {
 public:
  // All must outlive this object; `poses` are the slot poses sampled so far (read when asked).
  StackingRules(const scene::Problem& problem, const TaskGeometry& geometry, const SlotPoses& poses);

  // --- Slot sampling (SlotTable::request) ---
  // Fills the request's region for OnTop and Handover slots (true), else leaves it (false).
  bool region(int object, int slot, int arm, reasoning::PlacementRequest& request) const;
  // Is other object's slot no obstacle to this slot's placement (it stands on top of something, it is this
  // slot's bottom, or both are in the same zone)?
  bool ignores_occupant(int object, int slot, int other, int other_slot) const;
  // Capacity, packing, sample counts and hand-over keep-outs; call last (occupants filled). An OnTop slot
  // whose bottom has no pose at its slot yet gets no samples.
  void constrain_by_regions(int object, int slot, int arm, reasoning::PlacementRequest& request) const;

  // --- Alg. 1: the relaxed worlds and what is learned ---
  // An OnTop slot whose bottom has no pose at its slot yet: nothing to check until the bottom's place is known.
  bool waits_for_bottom(int object, int slot) const;
  // A Move or MoveHolding into a zone slot: the zone's other occupants (objects standing in its area, where
  // the state or the relaxed plan put them) are taken out: the zone admits the object only after they left.
  void clear_zone(int object, int slot, reasoning::WorldView& world) const;
  // Carrying an object to a slot: objects the relaxed plan already stacked on it there (standing at their
  // OnTop slot on this slot) are taken out: they come after it.
  void clear_stacked_on(int object, int slot, reasoning::WorldView& world) const;
  // A MoveHolding leaves out the objects the state knows critical for its pick configuration (of an object
  // not yet held) and for its destination configuration: the relaxed plan moved them away to make the
  // action applicable, though it may have put them down in place. Tasks without stacking or hand-over:
  // unchanged.
  void clear_known_blockers(const task::State& s, int object, int slot, int arm, reasoning::WorldView& world) const;
  // Hand-over and OnTop slots that no longer fit a transfer are sampled again (nothing stands there: the
  // tight zone and top face make a slot's fit depend on IK restarts), as slots carried to with a held grasp
  // are; when no sample fits, the heuristic learns no UnReach / Infeas for them (only blockers): the lazy
  // motion planning decides.
  bool resampled_on_failure(int object, int slot) const;

  // --- Alg. 3: the motions ---
  // May the object be carried to the slot in this world (an OnTop slot needs its bottom standing at its slot)?
  bool bottom_in_place(const reasoning::WorldView& world, int object, int slot) const;
  // The objects standing in the zone of the slot (none for a slot outside zones), other than `object`.
  std::vector<int> zone_occupants(const reasoning::WorldView& world, int object, int slot) const;
  // The per-finger opening to approach an object at a slot with: a hand-over slot's object stands where the
  // other hand let it go (millimetres off the slot, nothing beside it in the one-object zone), so the hand
  // comes fully open; elsewhere `opening`.
  double pick_opening(int object, int slot, double opening) const;

 private:
  const Slot& slot_of(int object, int slot) const { return sym_.objects[object].slots[slot]; }
  void pack(const scene::Region& region, int object, reasoning::PlacementRequest& r) const;

  const scene::Problem& problem_;
  const TaskGeometry& geometry_;
  const SymbolicTask& sym_;
  const SlotPoses& poses_;
  bool stacking_ = false;  // any OnTop or zone slot
};

}  // namespace htamp::tamp
