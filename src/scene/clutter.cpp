#include "scene/clutter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/random.h"
#include "scene/validate.h"

namespace htamp::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Colours for the clutter, none of them red (the target is the only red object).
const Rgba kPalette[] = {
    {0.20f, 0.45f, 0.85f, 1}, {0.15f, 0.65f, 0.30f, 1}, {0.95f, 0.80f, 0.15f, 1}, {0.55f, 0.35f, 0.75f, 1},
    {0.20f, 0.70f, 0.75f, 1}, {0.60f, 0.60f, 0.60f, 1}, {0.90f, 0.55f, 0.20f, 1}, {0.45f, 0.30f, 0.20f, 1},
};

Pose upright(double x, double y, double z, double yaw) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

double round_to(double v, double step) { return std::round(v / step) * step; }

// A random object sized for the YuMi gripper: graspable widths 20-45 mm, heights in [h_min, h_max].
MovableObject random_object(Random& rng, const std::string& name, double h_min, double h_max,
                            double w_min = 0.025, double w_max = 0.042) {
  MovableObject o;
  o.name = name;
  const double h = round_to(rng.uniform(h_min, h_max), 0.001);
  if (rng.chance(0.5)) {
    o.shape = ShapeKind::Box;
    o.size = {round_to(rng.uniform(w_min, w_max), 0.001), round_to(rng.uniform(w_min, w_max), 0.001), h};
  } else {
    o.shape = ShapeKind::Cylinder;
    const double d = round_to(rng.uniform(w_min, w_max), 0.001);
    o.size = {d, d, h};
  }
  o.mass = round_to(rng.uniform(0.05, 0.2), 0.005);
  o.color = kPalette[rng.integer(0, static_cast<int>(std::size(kPalette)) - 1)];
  // Features for the stacking rule: footprint or height decide big/small, mass heavy/light.
  const double width = std::max(o.size.x(), o.size.y());
  o.features.big = width >= 0.038 || h >= 0.11;
  o.features.small = !o.features.big && (width <= 0.03 || h <= 0.07);
  o.features.heavy = o.mass >= 0.15;
  o.features.light = o.mass <= 0.08;
  return o;
}

// The side grasp of `object` whose approach points closest to `yaw` (world frame); among equals (within
// 1e-9) the one nearest the object's mid-height, then the first (roll 0). The corridor grasp of the target
// faces the corridor yaw; a ring blocker's grasp faces the target.
const Grasp* side_grasp_facing(const std::vector<Grasp>& grasps, const MovableObject& object, double yaw) {
  const Grasp* best = nullptr;
  double best_err = 1e9;
  for (const Grasp& g : grasps) {
    if (g.kind != Grasp::Kind::Side) continue;
    const Eigen::Vector3d a = object.pose.linear() * g.approach();
    const double err = std::abs(std::remainder(std::atan2(a.y(), a.x()) - yaw, 2 * kPi)) +
                       1e-3 * std::abs(g.height - 0.5 * object.height());
    if (err < best_err - 1e-9) {
      best_err = err;
      best = &g;
    }
  }
  return best;
}

bool clear_of(const UprightSolid& s, const std::vector<UprightSolid>& others, double gap) {
  for (const UprightSolid& o : others)
    if (footprints_overlap(s, o, -gap)) return false;
  return true;
}

}  // namespace

UprightSolid side_grasp_hand_solid(const Pose& world_T_object, const Grasp& grasp, double extra_back,
                                   const GripperGeometry& g) {
  const Pose tcp = world_T_object * grasp.object_T_tcp;
  const Eigen::Vector3d approach = tcp.linear().col(2);
  // The body spans tcp z from -tcp_offset (flange) to -(tcp_offset - body_length) (its front face).
  const double front = -(g.tcp_offset - g.body_length);
  const double back = -g.tcp_offset - extra_back;
  UprightSolid s;
  s.center = (tcp.translation() + approach * (0.5 * (front + back))).head<2>();
  s.yaw = std::atan2(approach.y(), approach.x());
  s.half = Eigen::Vector2d(0.5 * (front - back), g.body_half_width);
  s.z_min = tcp.translation().z() - g.body_half_height;
  s.z_max = tcp.translation().z() + g.body_half_height;
  return s;
}

namespace {

// Thrown when random placement jams; generate_clutter then retries with the next derived stream.
struct PlacementJam {};

ClutterScene generate_clutter_once(const ClutterParams& params, uint64_t stream) {
  Random rng(((params.seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(params.objects)) ^
                    (stream * 0xD1B54A32D192ED03ULL)) +
                   params.variant * 0x94D049BB133111EBULL);
  ClutterScene scene;
  Problem& p = scene.problem;
  const std::string variant = params.variant ? "_v" + std::to_string(params.variant) : "";
  p.name = "clutter_" + std::to_string(params.objects) + "_s" + std::to_string(params.seed) + variant;
  p.description = "Cluttered table (HTAMP paper, section 8): hold the red target among " +
                  std::to_string(params.objects) + " objects, side grasps only; seed " + std::to_string(params.seed) +
                  (params.variant ? ", variant " + std::to_string(params.variant) : "") + ".";
  p.table = params.table;
  p.grasps.top = false;
  p.grasps.side = true;
  p.grasps.side_heights = {0.35, 0.5, 0.65};
  p.grasps.cylinder_side_directions = 8;
  const double z0 = p.table.top_z;

  // The target: a red cylinder near the middle.
  MovableObject target;
  target.name = scene.target = "red";
  target.shape = ShapeKind::Cylinder;
  const double td = round_to(rng.uniform(0.036, 0.042), 0.001), th = round_to(rng.uniform(0.095, 0.11), 0.001);
  target.size = {td, td, th};
  target.mass = 0.1;
  target.color = {0.9f, 0.05f, 0.05f, 1};
  target.pose = upright(round_to(rng.uniform(params.target_x_min, params.target_x_max), 0.001),
                        round_to(rng.uniform(params.target_y_min, params.target_y_max), 0.001), z0 + 0.5 * th, 0);
  p.movable.push_back(target);
  const Eigen::Vector2d tc = target.pose.translation().head<2>();

  int next_id = 1;
  auto next_name = [&] {
    char buf[16];
    std::snprintf(buf, sizeof buf, "obj%02d", next_id++);
    return std::string(buf);
  };

  // The ring: evenly spaced blockers facing the target, each its own random gap away; where neighbours
  // would come closer than ring_neighbour_gap (room for a finger) the whole ring moves out in small steps.
  // From N = 25 a ring of 7 narrower blockers (rings of 8 with finger-wide gaps left the N = 35 tables
  // emptier than the N = 30 ones).
  const int ring_size = std::min(params.objects, params.objects < 25 ? 6 : 7);
  const double ring_w_max = ring_size <= 6 ? 0.040 : 0.036;
  const double phase = rng.uniform(0, 2 * kPi / ring_size);
  std::vector<MovableObject> ring;
  std::vector<double> ring_gap;
  for (int i = 0; i < ring_size; ++i) {
    ring.push_back(random_object(rng, next_name(), 0.085, 0.12, 0.025, ring_w_max));
    ring_gap.push_back(rng.uniform(params.ring_gap_min, params.ring_gap_max));
  }
  const double kRingNeighbourGap = params.ring_neighbour_gap;
  for (double extra = 0;; extra += 0.002) {
    if (extra > 0.1) throw InputError("clutter: cannot close the ring around the target");
    for (int i = 0; i < ring_size; ++i) {
      MovableObject& b = ring[i];
      const double angle = phase + 2 * kPi * i / ring_size;
      const double half_depth = b.shape == ShapeKind::Box ? 0.5 * b.size.x() : b.radius();
      const double r = target.radius() + ring_gap[i] + half_depth + extra;
      b.pose = upright(round_to(tc.x() + r * std::cos(angle), 0.0005), round_to(tc.y() + r * std::sin(angle), 0.0005),
                       z0 + 0.5 * b.height(), round_to(angle, 0.001));
    }
    bool clear = true;
    for (int i = 0; i < ring_size && clear; ++i)
      clear = !footprints_overlap(solid_of(ring[i]), solid_of(ring[(i + 1) % ring_size]), -kRingNeighbourGap);
    if (clear) break;
  }
  for (const MovableObject& b : ring) {
    p.movable.push_back(b);
    scene.ring.push_back(b.name);
  }

  // The corridor: the path of the hand along the corridor grasp, widened; nothing but ring blockers in it.
  const std::vector<Grasp> target_grasps = object_grasps(p, p.movable[0]);
  const Grasp* cg = side_grasp_facing(target_grasps, p.movable[0], params.corridor_yaw);
  if (!cg) throw InputError("clutter: the target has no side grasp");
  UprightSolid corridor = side_grasp_hand_solid(p.movable[0].pose, *cg, params.corridor_length);
  corridor.half.y() = std::max(corridor.half.y(), params.corridor_half_width);
  // Ring blockers in the corridor or near the corridor grasp's fingers must be moved to free that grasp.
  constexpr double kFingerMargin = 0.006;
  const auto fingers = side_grasp_finger_solids(p.movable[0].pose, *cg, kFingerMargin);
  for (const MovableObject& b : ring) {
    const UprightSolid sb = solid_of(b);
    if (footprints_overlap(corridor, sb, 0.0) || footprints_overlap(fingers[0], sb, 0.0) ||
        footprints_overlap(fingers[1], sb, 0.0))
      scene.corridor_ring.push_back(b.name);
  }

  // Everything placed so far, inflated later by min_gap when testing a new object.
  std::vector<UprightSolid> placed;
  for (const MovableObject& m : p.movable) placed.push_back(solid_of(m));

  // Each corridor ring blocker's grasp from outside: its fingers must miss the target and the other ring
  // blockers (else try another stream), and its hand path is kept free of the objects placed below.
  std::vector<UprightSolid> keep_out{corridor};
  for (const std::string& name : scene.corridor_ring) {
    const MovableObject& b = *p.find_movable(name);
    const std::vector<Grasp> bg = object_grasps(p, b);
    const Grasp* g = ring_grasp(bg, b, p.movable[0]);
    if (!g) throw PlacementJam{};
    UprightSolid hand = side_grasp_hand_solid(b.pose, *g, params.ring_grasp_path);
    const auto bf = side_grasp_finger_solids(b.pose, *g, params.ring_finger_margin);
    for (const MovableObject& m : p.movable) {
      if (m.name == b.name) continue;
      const UprightSolid sm = solid_of(m);
      if (solids_overlap(bf[0], sm, kOverlapTolerance) || solids_overlap(bf[1], sm, kOverlapTolerance) ||
          solids_overlap(hand, sm, kOverlapTolerance))
        throw PlacementJam{};
    }
    keep_out.push_back(hand);
  }

  // Rejection sampling of a pose whose whole footprint is inside the zone, off the corridor and min_gap
  // clear of everything placed so far.
  auto place = [&](MovableObject o, double x_lo, double x_hi, double y_lo, double y_hi) {
    Pose zone = Pose::Identity();
    zone.translation() = Eigen::Vector3d(0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi), 0);
    const Eigen::Vector2d zone_size(x_hi - x_lo, y_hi - y_lo);
    for (int attempt = 0; attempt < params.max_attempts_per_object; ++attempt) {
      const double yaw = round_to(rng.uniform(-kPi, kPi), 0.001);
      const double x = round_to(rng.uniform(x_lo, x_hi), 0.0005), y = round_to(rng.uniform(y_lo, y_hi), 0.0005);
      o.pose = upright(x, y, z0 + 0.5 * o.height(), yaw);
      const UprightSolid s = solid_of(o);
      if (!footprint_inside(s, zone, zone_size, 0.0)) continue;
      if (!clear_of(s, keep_out, params.min_gap)) continue;
      if (!clear_of(s, placed, params.min_gap)) continue;
      placed.push_back(s);
      p.movable.push_back(o);
      return o.name;
    }
    throw PlacementJam{};
  };

  const int remaining = params.objects - ring_size;
  const int per_side = std::min(remaining / 2, params.one_arm_objects_per_side + (params.objects >= 30 ? 1 : 0));
  for (int i = 0; i < per_side; ++i) {
    // One-arm objects stay short enough that their side grasps are low (the other arm's reach grows with
    // height).
    scene.left_only.push_back(place(random_object(rng, next_name(), 0.06, params.one_arm_max_height), params.one_arm_x_min,
                                    params.one_arm_x_max, params.one_arm_y_min, params.one_arm_y_max));
    scene.right_only.push_back(place(random_object(rng, next_name(), 0.06, params.one_arm_max_height), params.one_arm_x_min,
                                     params.one_arm_x_max, -params.one_arm_y_max, -params.one_arm_y_min));
  }
  // The rest anywhere in the general area.
  while (static_cast<int>(p.movable.size()) < params.objects + 1)
    place(random_object(rng, next_name(), 0.06, 0.12), params.x_min, params.x_max, params.y_min, params.y_max);

  for (MovableObject& m : p.movable) m.support = "table";
  Literal goal;
  goal.predicate = Literal::Predicate::Holding;
  goal.args = {"?arm", scene.target};
  p.goal.push_back(goal);
  validate_problem(p);
  const std::string broken = check_clutter_construction(scene);
  if (!broken.empty()) throw InputError("clutter: construction check failed: " + broken);
  return scene;
}

}  // namespace

std::array<UprightSolid, 2> side_grasp_finger_solids(const Pose& world_T_object, const Grasp& grasp, double margin,
                                                     const GripperGeometry& g) {
  const Pose tcp = world_T_object * grasp.object_T_tcp;
  const Eigen::Vector3d closing = tcp.linear().col(0), approach = tcp.linear().col(2);
  // Along the approach the fingers span flange z finger_start .. finger_end, i.e. tcp z from
  // finger_start - tcp_offset to finger_end - tcp_offset.
  const double near = g.finger_start - g.tcp_offset, far = g.finger_end - g.tcp_offset;
  std::array<UprightSolid, 2> fingers;
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? -1.0 : 1.0;
    UprightSolid& s = fingers[k];
    const Eigen::Vector3d c = tcp.translation() + closing * side * (grasp.opening + 0.5 * g.finger_thickness) +
                              approach * (0.5 * (near + far));
    s.center = c.head<2>();
    s.yaw = std::atan2(approach.y(), approach.x());
    s.half = Eigen::Vector2d(0.5 * (far - near) + margin, 0.5 * g.finger_thickness + margin);
    s.z_min = tcp.translation().z() - g.finger_half_width - margin;
    s.z_max = tcp.translation().z() + g.finger_half_width + margin;
  }
  return fingers;
}

const Grasp* ring_grasp(const std::vector<Grasp>& grasps, const MovableObject& blocker, const MovableObject& target) {
  const Eigen::Vector2d to_target = (target.pose.translation() - blocker.pose.translation()).head<2>();
  return side_grasp_facing(grasps, blocker, std::atan2(to_target.y(), to_target.x()));
}

ClutterScene generate_clutter(const ClutterParams& params) {
  if (params.objects < 1 || params.objects > 60)
    throw InputError("clutter: --objects must lie in 1..60, got " + std::to_string(params.objects));
  // Rejection sampling can jam when the table is full; a few fresh streams (still a function of the seed)
  // get past that.
  constexpr int kStreams = 48;
  for (int stream = 0; stream < kStreams; ++stream) {
    try {
      return generate_clutter_once(params, static_cast<uint64_t>(stream));
    } catch (const PlacementJam&) {
    }
  }
  throw InputError("clutter: could not place " + std::to_string(params.objects) +
                   " objects in the workspace without overlaps (seed " + std::to_string(params.seed) + ")");
}

std::string check_clutter_construction(const ClutterScene& scene, const GripperGeometry& gripper) {
  const Problem& p = scene.problem;
  const MovableObject* target = p.find_movable(scene.target);
  if (!target) return "no target '" + scene.target + "'";
  const std::vector<Grasp> grasps = object_grasps(p, *target, gripper);
  if (grasps.empty()) return "the target has no grasp";
  for (const Grasp& g : grasps) {
    if (g.kind != Grasp::Kind::Side) return "the target allows a non-side grasp " + g.name;
    const UprightSolid hand = side_grasp_hand_solid(target->pose, g, 0.0, gripper);
    bool blocked = false;
    for (const std::string& name : scene.ring) {
      const MovableObject* b = p.find_movable(name);
      if (b && solids_overlap(hand, solid_of(*b), kOverlapTolerance)) blocked = true;
    }
    if (!blocked) return "side grasp " + g.name + " of the target is not blocked by the ring";
  }
  // The corridor grasp is free once the corridor's ring blockers are gone.
  bool one_free = false;
  for (const Grasp& g : grasps) {
    const UprightSolid path = side_grasp_hand_solid(target->pose, g, 0.15, gripper);
    bool hit = false;
    for (const MovableObject& m : p.movable) {
      if (m.name == target->name) continue;
      if (std::find(scene.corridor_ring.begin(), scene.corridor_ring.end(), m.name) != scene.corridor_ring.end()) continue;
      if (solids_overlap(path, solid_of(m), kOverlapTolerance)) { hit = true; break; }
    }
    if (!hit) { one_free = true; break; }
  }
  if (!one_free) return "no side grasp of the target is free after moving the corridor's ring blockers";
  // Each corridor ring blocker can be grasped from outside in the initial scene: hand path and open fingers
  // touch no other object.
  for (const std::string& name : scene.corridor_ring) {
    const MovableObject* b = p.find_movable(name);
    if (!b) return "missing corridor ring blocker " + name;
    const std::vector<Grasp> bg = object_grasps(p, *b, gripper);
    const Grasp* g = ring_grasp(bg, *b, *target);
    if (!g) return "corridor ring blocker " + name + " has no side grasp";
    const UprightSolid hand = side_grasp_hand_solid(b->pose, *g, 0.10, gripper);
    const auto fingers = side_grasp_finger_solids(b->pose, *g, 0.0, gripper);
    for (const MovableObject& m : p.movable) {
      if (m.name == name) continue;
      const UprightSolid sm = solid_of(m);
      if (solids_overlap(hand, sm, kOverlapTolerance) || solids_overlap(fingers[0], sm, kOverlapTolerance) ||
          solids_overlap(fingers[1], sm, kOverlapTolerance))
        return "grasp " + g->name + " of corridor ring blocker " + name + " touches " + m.name;
    }
  }
  for (const std::string& n : scene.left_only)
    if (!p.find_movable(n)) return "missing left-only object " + n;
  for (const std::string& n : scene.right_only)
    if (!p.find_movable(n)) return "missing right-only object " + n;
  return "";
}

}  // namespace htamp::scene
