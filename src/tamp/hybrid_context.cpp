#include "tamp/hybrid_context.h"

#include <algorithm>
#include <cmath>

#include "scene/overlap.h"

namespace htamp::tamp {

SlotTable::SlotTable(const TaskGeometry& geometry, const scene::Problem& problem, const SlotParams& params,
                     uint64_t salt)
    : geometry_(geometry), problem_(problem), params_(params), poses_(geometry.symbolic(), problem),
      rules_(problem, geometry, poses_), salt_(salt) {
  for (const scene::Literal& l : problem.goal)
    if (l.predicate == scene::Literal::Predicate::Holding)
      if (const scene::MovableObject* m = problem.find_movable(l.args.at(1)))
        keep_out_.push_back(m->pose.translation().head<2>());
  // Away slots stay off the fixed objects (a shelf, a wall, a tray), with room left beside them for the arm.
  for (const scene::FixedObject& f : problem.fixed)
    fixed_keep_out_.emplace_back(f.pose.translation().head<2>(), 0.5 * f.size.head<2>().norm() + params.fixed_keep_out);
}

reasoning::PlacementRequest SlotTable::request(int object, int slot, int arm, uint64_t seed,
                                               const WorldView* world, bool tight) const {
  reasoning::PlacementRequest r;
  const Slot& s = geometry_.symbolic().objects[object].slots[slot];
  r.surface_z = problem_.table.top_z;
  if (rules_.region(object, slot, arm, r)) {
  } else if (s.kind == Slot::Kind::Goal) {
    const scene::Region* region = problem_.find_region(s.region);
    r.center = region->pose.translation().head<2>();
    r.size = region->size;
    r.surface_z = region->pose.translation().z();
  } else {
    const double sign = arm == 0 ? 1.0 : -1.0;
    const double y0 = -params_.y_inner * sign, y1 = params_.y_outer * sign;
    r.center = Eigen::Vector2d(0.5 * (params_.x_min + params_.x_max), 0.5 * (y0 + y1));
    r.size = Eigen::Vector2d(params_.x_max - params_.x_min, std::abs(y1 - y0));
    r.yaw_pivot = reasoning::shoulder_xy(geometry::arm_of(arm));
    r.hand_from = r.yaw_pivot;
    r.most_clearance = params_.most_clearance;
    // Around each held-goal object and along the way to it from the robot (its approach corridor).
    const double radius = (tight ? 0.5 : 1.0) * params_.keep_out_radius;
    const double corridor = (tight ? 0.5 : 1.0) * params_.keep_out_corridor;
    for (const Eigen::Vector2d& c : keep_out_)
      for (double back = 0; back <= corridor + 1e-9; back += 0.5 * radius)
        r.keep_out.emplace_back(c - Eigen::Vector2d(back, 0), radius);
    for (const Eigen::Vector2d& c : in_the_way_) r.keep_out.emplace_back(c, params_.in_the_way_radius);
    r.keep_out.insert(r.keep_out.end(), fixed_keep_out_.begin(), fixed_keep_out_.end());
  }
  r.gap = tight && s.kind == Slot::Kind::Away ? params_.tight_gap : params_.gap;
  r.samples = params_.samples;
  r.seed = seed ^ (salt_ * 0xD6E8FEB86659FD93ull);
  for (int o = 0; o < geometry_.num_objects(); ++o) {
    if (o == object) continue;
    for (size_t k = 0; k < poses_.slots_of(o); ++k) {
      const std::optional<Pose>& at = poses_.stored(o, static_cast<int>(k));  // absolute: OnTop slots are ignored
      if (!at || rules_.ignores_occupant(object, slot, o, static_cast<int>(k))) continue;
      const bool vacated = world && k == 0 && s.kind == Slot::Kind::Away &&
                           (!world->present[o] || !world->poses[o].isApprox(*at, 1e-6));
      if (vacated) continue;
      r.occupied.push_back({problem_.movable[o].name, scene::solid_at(problem_.movable[o], *at)});
    }
  }
  rules_.constrain_by_regions(object, slot, arm, r);
  return r;
}

void SlotTable::forget_in_the_way(int object, int slot) {
  const std::optional<Pose>& at = poses_.stored(object, slot);
  if (at && params_.in_the_way_radius > 0 && geometry_.symbolic().objects[object].slots[slot].kind == Slot::Kind::Away)
    in_the_way_.push_back(at->translation().head<2>());
  poses_.forget(object, slot);
}

const Realized* HtampContext::realized_of(const task::State& s) const {
  auto it = realized.find(geometry.key(s));
  return it == realized.end() ? nullptr : &it->second;
}

WorldView HtampContext::world_of(const task::State& s, const DecodedState& d) const {
  if (const Realized* r = realized_of(s)) return r->world;
  WorldView w;
  for (int o = 0; o < geometry.num_objects(); ++o) {
    std::optional<Pose> p = d.slot[o] >= 0 ? slots.pose(o, d.slot[o]) : std::nullopt;
    w.poses.push_back(p ? *p : problem.movable[o].pose);
    w.present.push_back(p.has_value());
  }
  w.arm[0] = reasoning::home_config(geometry::Arm::Left);
  w.arm[1] = reasoning::home_config(geometry::Arm::Right);
  return w;
}

}  // namespace htamp::tamp
