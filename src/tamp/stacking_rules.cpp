#include "tamp/stacking_rules.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/yumi_constants.h"
#include "reasoning/reachability.h"
#include "scene/overlap.h"

namespace htamp::tamp {

using reasoning::Pose;

namespace {

// The top face of a movable object: a box's footprint, a cylinder's inscribed square.
Eigen::Vector2d top_face(const scene::MovableObject& m) {
  if (m.shape == scene::ShapeKind::Cylinder) return Eigen::Vector2d::Constant(std::sqrt(2.0) * m.radius());
  return m.size.head<2>();
}

double half_diagonal(const Eigen::Vector2d& size) { return 0.5 * size.norm(); }

// A top face or a one-object zone leaves the centre a few millimetres of play: many cheap samples.
constexpr int kTightSamples = 10;

}  // namespace

StackingRules::StackingRules(const scene::Problem& problem, const TaskGeometry& geometry, const SlotPoses& poses)
    : problem_(problem), geometry_(geometry), sym_(geometry.symbolic()), poses_(poses) {
  stacking_ = !sym_.zones.empty();
  for (const ObjectSymbols& o : sym_.objects)
    for (const Slot& k : o.slots) stacking_ = stacking_ || k.support >= 0;
}

bool StackingRules::region(int object, int slot, int arm, reasoning::PlacementRequest& r) const {
  const Slot& s = slot_of(object, slot);
  if (s.kind == Slot::Kind::Handover) {
    const scene::Region& area = problem_.reach.both[s.zone];
    r.center = area.pose.translation().head<2>();
    r.size = area.size;
    r.surface_z = problem_.table.top_z;
    // As for away slots, the held grasp keeps its direction relative to the carrying arm, to the nearest
    // quarter turn for a box (the zone fits one object with its axes kept).
    r.yaw_pivot = reasoning::shoulder_xy(geometry::arm_of(arm));
    if (problem_.movable[object].shape == scene::ShapeKind::Box) r.turn_step = 0.5 * M_PI;
    return true;
  }
  if (s.kind != Slot::Kind::OnTop) return false;
  // On a box top a box turns by quarter turns only (its footprint stays aligned with the bottom's).
  r.yaw_pivot = reasoning::shoulder_xy(geometry::arm_of(arm));
  if (problem_.movable[object].shape == scene::ShapeKind::Box) r.turn_step = 0.5 * M_PI;
  const std::optional<Pose> base = poses_.pose(s.support, s.support_slot);
  const scene::MovableObject& bottom = problem_.movable[s.support];
  r.center = base ? Eigen::Vector2d(base->translation().head<2>()) : Eigen::Vector2d::Zero();
  r.size = top_face(bottom);
  r.surface_z = base ? base->translation().z() + 0.5 * bottom.height() : 0.0;
  return true;
}

bool StackingRules::ignores_occupant(int object, int slot, int other, int other_slot) const {
  const Slot& s = slot_of(object, slot);
  const Slot& o = slot_of(other, other_slot);
  if (o.kind == Slot::Kind::OnTop) return true;  // above its bottom, whose slots count
  if (s.kind == Slot::Kind::OnTop && other == s.support) return true;
  return s.zone >= 0 && s.zone == o.zone;
}

void StackingRules::constrain_by_regions(int object, int slot, int arm, reasoning::PlacementRequest& r) const {
  const Slot& s = slot_of(object, slot);
  if (s.kind == Slot::Kind::OnTop) {
    r.gap = 0;  // the bottom's neighbours keep their distance from the bottom
    r.samples = poses_.pose(s.support, s.support_slot) ? r.samples * kTightSamples : 0;
    return;
  }
  if (s.kind == Slot::Kind::Handover) {
    r.samples *= kTightSamples;
    return;
  }
  if (s.kind == Slot::Kind::Goal) {
    const scene::Region* region = problem_.find_region(s.region);
    if (!region) return;
    // Hand-over scenes: goal slots turn with the carrying arm as away slots do (quarter turns in packed
    // regions, where a box must keep its axes to fit); not under a ceiling (a shelf is entered straight).
    if (!sym_.zones.empty() && !std::isfinite(region->clearance)) {
      r.yaw_pivot = reasoning::shoulder_xy(geometry::arm_of(arm));
      if (region->capacity > 0 && problem_.movable[object].shape == scene::ShapeKind::Box) r.turn_step = 0.5 * M_PI;
    }
    if (region->capacity > 0) pack(*region, object, r);
    return;
  }
  if (s.kind != Slot::Kind::Away || sym_.zones.empty()) return;
  // Hand-over scenes: away slots stay out of the zones and the arms' ways there (kZoneKeepOut around each:
  // an object put away nearer is in the way of an arm placing in the zone), and off the goal regions.
  constexpr double kZoneKeepOut = 0.25;
  for (size_t z = 0; z < sym_.zones.size() && z < problem_.reach.both.size(); ++z)
    r.keep_out.emplace_back(problem_.reach.both[z].pose.translation().head<2>(),
                            std::max(kZoneKeepOut, half_diagonal(problem_.reach.both[z].size) + 0.05));
  for (const ObjectSymbols& o : sym_.objects)
    for (const Slot& g : o.slots)
      if (g.kind == Slot::Kind::Goal)
        if (const scene::Region* region = problem_.find_region(g.region))
          r.keep_out.emplace_back(region->pose.translation().head<2>(), half_diagonal(region->size) + 0.04);
}

// Packed: the region's long side is cut into `capacity` cells, one object each; the slot goes into the
// first cell where no other object has a slot standing directly (so the capacity holds and the first
// objects leave room for the others). Across the cells the object stands in the middle (kPackedPlay):
// sampled anywhere, a box in a tray 16 mm wider than it may end a fraction of a millimetre from a wall,
// where the few millimetres a hand-over adds to the grasp tip it onto the wall. Along them the footprint
// keeps kPackedWallMargin from the region's ends, for the same reason, and the rest of the slack is left
// to the samples: the hand placing an object beside one already there needs it between them.
void StackingRules::pack(const scene::Region& region, int object, reasoning::PlacementRequest& r) const {
  r.gap = 0;  // the cells keep the objects apart; the room a hand needs between them is the motion checks
  const int axis = region.size.x() >= region.size.y() ? 0 : 1;
  const int cells = region.capacity;
  Eigen::Vector2d cell = region.size;
  cell[axis] /= cells;
  std::vector<bool> used(cells, false);
  for (size_t o = 0; o < sym_.objects.size(); ++o) {
    if (static_cast<int>(o) == object) continue;
    for (size_t k = 0; k < sym_.objects[o].slots.size(); ++k) {
      const std::optional<Pose> at = poses_.pose(static_cast<int>(o), static_cast<int>(k));
      if (!at || sym_.objects[o].slots[k].kind == Slot::Kind::OnTop) continue;
      if (!scene::point_inside(at->translation().head<2>(), region.pose, region.size, 1e-9)) continue;
      const double local = (region.pose.inverse() * at->translation())[axis] + 0.5 * region.size[axis];
      used[std::clamp(static_cast<int>(local / cell[axis]), 0, cells - 1)] = true;
    }
  }
  const int samples = r.samples * kTightSamples;
  r.samples = 0;
  for (int c = 0; c < cells; ++c) {
    if (used[c]) continue;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    const double lo = c == 0 ? kPackedWallMargin : 0.0, hi = c == cells - 1 ? kPackedWallMargin : 0.0;
    offset[axis] = (c + 0.5) * cell[axis] - 0.5 * region.size[axis] + 0.5 * (lo - hi);
    r.center = (region.pose * offset).head<2>();
    r.size = cell;
    r.size[axis] -= lo + hi;
    r.samples = samples;
    r.sample_size = r.size;
    (*r.sample_size)[1 - axis] = std::min(cell[1 - axis], 2 * kPackedPlay);
    break;
  }
}

bool StackingRules::waits_for_bottom(int object, int slot) const {
  const Slot& s = slot_of(object, slot);
  return s.kind == Slot::Kind::OnTop && !poses_.pose(s.support, s.support_slot);
}

void StackingRules::clear_zone(int object, int slot, reasoning::WorldView& world) const {
  for (int o : zone_occupants(world, object, slot)) world.present[o] = false;
}

void StackingRules::clear_stacked_on(int object, int slot, reasoning::WorldView& world) const {
  for (size_t o = 0; o < sym_.objects.size(); ++o)
    for (size_t k = 0; k < sym_.objects[o].slots.size(); ++k) {
      const Slot& s = sym_.objects[o].slots[k];
      if (s.kind != Slot::Kind::OnTop || s.support != object || s.support_slot != slot) continue;
      const std::optional<Pose> at = poses_.pose(static_cast<int>(o), static_cast<int>(k));
      if (at && world.present[o] && (world.poses[o].translation() - at->translation()).norm() < 1e-6)
        world.present[o] = false;
    }
}

void StackingRules::clear_known_blockers(const task::State& s, int object, int slot, int arm,
                                         reasoning::WorldView& world) const {
  if (!stacking_ || slot_of(object, slot).conf[arm].empty()) return;
  for (int b : geometry_.known_critical(s, object, slot, arm)) world.present[b] = false;
}

bool StackingRules::resampled_on_failure(int object, int slot) const {
  const Slot::Kind k = slot_of(object, slot).kind;
  return k == Slot::Kind::Handover || k == Slot::Kind::OnTop;
}

bool StackingRules::bottom_in_place(const reasoning::WorldView& world, int object, int slot) const {
  const Slot& s = slot_of(object, slot);
  if (s.kind != Slot::Kind::OnTop) return true;
  const std::optional<Pose> base = poses_.pose(s.support, s.support_slot);
  return base && world.present[s.support] &&
         (world.poses[s.support].translation() - base->translation()).norm() < 1e-6;
}

std::vector<int> StackingRules::zone_occupants(const reasoning::WorldView& world, int object, int slot) const {
  std::vector<int> out;
  const int zone = slot_of(object, slot).zone;
  if (zone < 0) return out;
  const scene::Region& area = problem_.reach.both[zone];
  for (size_t o = 0; o < world.poses.size(); ++o)
    if (static_cast<int>(o) != object && world.present[o] &&
        scene::point_inside(world.poses[o].translation().head<2>(), area.pose, area.size, 1e-9))
      out.push_back(static_cast<int>(o));
  return out;
}

double StackingRules::pick_opening(int object, int slot, double opening) const {
  return slot_of(object, slot).kind == Slot::Kind::Handover ? geometry::yumi::kFingerStroke : opening;
}

}  // namespace htamp::tamp
