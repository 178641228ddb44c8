// The geometry of the stacking and hand-over slots (tamp/stacking_symbols.h) for the slot table: an OnTop
// slot is sampled on the bottom object's top face at the bottom's slot pose (and follows it: the table
// keeps it relative to the bottom), a Handover slot inside its zone (slots of other objects in the same
// zone may overlap it: the zone lets one object in at a time), goal slots in regions with a capacity are
// packed (SlotParams::packed_gap) and refused beyond the capacity, and in hand-over scenes away slots keep
// out of the zones and the goal regions.
#pragma once

#include <vector>

#include "reasoning/spatial.h"
#include "reasoning/world_view.h"
#include "scene/problem.h"
#include "tamp/symbolic_task.h"
#include "tamp/task_geometry.h"

namespace htamp::tamp {

class SlotTable;

constexpr double kPackedGap = 0.004;  // m between slots in a region with a capacity (tray surface)

// Fills the request's region for OnTop and Handover slots (true), else leaves it (false).
bool stacking_region(const scene::Problem& problem, const SymbolicTask& symbolic, const SlotTable& slots, int object,
                     int slot, int arm, reasoning::PlacementRequest& request);

// Is other object's slot no obstacle to this slot's placement (it stands on top of something, it is this
// slot's bottom, or both are in the same zone)?
bool ignores_occupant(const SymbolicTask& symbolic, int object, int slot, int other, int other_slot);

// Capacity, packing, sample counts and hand-over keep-outs (see above); call last (occupants filled). An
// OnTop slot whose bottom has no pose at its slot yet gets no samples.
void constrain_by_regions(const scene::Problem& problem, const SymbolicTask& symbolic, const SlotTable& slots,
                          int object, int slot, int arm, reasoning::PlacementRequest& request);

}  // namespace htamp::tamp

namespace htamp::tamp {

// An OnTop slot whose bottom has no pose at its slot yet: nothing to check until the bottom's place is known.
bool waits_for_bottom(const SymbolicTask& symbolic, const SlotTable& slots, int object, int slot);
// May the object be carried to the slot in this world (an OnTop slot needs its bottom standing at its slot)?
bool bottom_in_place(const SymbolicTask& symbolic, const SlotTable& slots, const reasoning::WorldView& world,
                     int object, int slot);

}  // namespace htamp::tamp

namespace htamp::tamp {

// The relaxed world of a Move or MoveHolding into a zone slot: the zone's other occupants (objects standing
// in its area, where the state or the relaxed plan put them) are taken out: the zone admits the object only
// after they left.
void clear_zone(const scene::Problem& problem, const SymbolicTask& symbolic, int object, int slot,
                reasoning::WorldView& world);
// The objects standing in the zone of the slot (none for a slot outside zones), other than `object`.
std::vector<int> zone_occupants(const scene::Problem& problem, const SymbolicTask& symbolic,
                                const reasoning::WorldView& world, int object, int slot);

}  // namespace htamp::tamp

namespace htamp::tamp {

// Stacking / hand-over tasks: the relaxed world of a MoveHolding leaves out the objects the state knows
// critical for its pick configuration (of an object not yet held) and for its destination configuration:
// the relaxed plan moved them away to make the action applicable, though it may have put them down in
// place. Other tasks: unchanged (their plans stay as they are).
void clear_known_blockers(const TaskGeometry& geometry, const task::State& s, int object, int slot, int arm,
                          reasoning::WorldView& world);

}  // namespace htamp::tamp

namespace htamp::tamp {

// Hand-over and OnTop slots that no longer fit a transfer are sampled again (nothing stands there: the
// tight zone and top face make a slot's fit depend on IK restarts), as slots carried to with a held grasp
// are; when no sample fits, the heuristic learns no UnReach / Infeas for them (only blockers): the lazy
// motion planning decides.
bool resampled_on_failure(const SymbolicTask& symbolic, int object, int slot);

}  // namespace htamp::tamp

namespace htamp::tamp {

// The relaxed world of carrying an object to a slot: objects the relaxed plan already stacked on it there
// (standing at their OnTop slot on this slot) are taken out: they come after it.
void clear_stacked_on(const SymbolicTask& symbolic, const SlotTable& slots, int object, int slot,
                      reasoning::WorldView& world);

}  // namespace htamp::tamp

namespace htamp::tamp {

// The per-finger opening to approach an object at a slot with: a hand-over slot's object stands where the
// other hand let it go (millimetres off the slot, nothing beside it in the one-object zone), so the hand
// comes fully open; elsewhere `opening`.
double pick_opening(const SymbolicTask& symbolic, int object, int slot, double opening);

}  // namespace htamp::tamp
