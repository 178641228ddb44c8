// A geometric world for one reasoning query: where every movable object is (or that it is held and out of
// the scene), and both arms' configurations. The relaxed worlds of the paper (section 4.1, Def. 5) are
// WorldViews; applying one to a collision scene moves the scene's objects and arms there.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "geometry/types.h"
#include "scene/collision_scene.h"
#include "scene/problem.h"

namespace htamp::reasoning {

using geometry::Arm;
using geometry::ArmConfig;
using geometry::Pose;

struct WorldView {
  std::vector<Pose> poses;     // Problem::movable order
  std::vector<bool> present;   // false: held (carried by the query itself or out of the way)
  ArmConfig arm[2] = {ArmConfig::Zero(), ArmConfig::Zero()};

  // Quantized (0.1 mm, 1e-4 rad) fingerprint: equal worlds give equal keys.
  uint64_t key() const;
  // The fingerprint of what a query about `object` standing at `at` by `arm` depends on: the objects
  // within `radius` (m, in x-y) of it, the object itself at `at`, and the other arm (the querying arm
  // starts from home in every query). The cache's key. radius < 0: no other object.
  uint64_t local_key(int object, const Pose& at, Arm arm, double radius) const;
  // The same with the other objects that count chosen by `counts` (index, pose); with_other_arm false
  // leaves the other arm out.
  uint64_t query_key(int object, const Pose& at, Arm arm, const std::function<bool(int, const Pose&)>& counts,
                     bool with_other_arm = true) const;
};

// The problem's start: objects where they stand, arms at the problem's start.
WorldView initial_world(const scene::Problem& problem);

// Moves the scene's movable objects (absent ones far below the floor) and both arms to the view.
// Detaches anything held first. `scene` must be made from the same problem.
void apply_world(const WorldView& view, const scene::Problem& problem, scene::CollisionScene& scene);

ArmConfig to_config(const std::array<double, 7>& q);
ArmConfig home_config(Arm arm);

// `arm`'s other arm at home in `w`, and the world as it is once that arm has gone home: a query that fails
// only where the other arm stands says nothing lasting about `arm` (the other arm moves away).
bool other_arm_home(const WorldView& w, Arm arm);
WorldView with_other_arm_home(WorldView w, Arm arm);

}  // namespace htamp::reasoning
