// Relaxed geometric reasoning on real scenes: the clutter target is blocked and the reasoner names ring
// blockers; a free object is reachable; placements avoid what stands in the region; a transfer finds a
// grasp valid at both ends; the cache answers repeated queries.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "geometry/model_paths.h"
#include "reasoning/reasoner.h"
#include "scene/clutter.h"
#include "script/pick_place.h"

namespace htamp::reasoning {
namespace {

const geometry::RobotModel& yumi() {
  static const geometry::RobotModel model = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
  return model;
}

scene::ClutterScene clutter(int n, uint64_t seed) {
  scene::ClutterParams p;
  p.objects = n;
  p.seed = seed;
  return scene::generate_clutter(p);
}

// A sweep meets exactly the boxes that overlap one of its own: a box inside the union of two L-placed
// boxes but beside both is not met (the union is only the first, cheap test).
TEST(Sweep, MeetsWhatOverlapsOneOfItsBoxesNotJustTheirUnion) {
  auto box = [](double x0, double y0, double x1, double y1) {
    collision::Aabb b;
    b.lo << x0, y0, 0;
    b.hi << x1, y1, 1;
    return b;
  };
  Sweep s;
  s.add(box(0, 0, 1, 0.2));    // along x
  s.add(box(0.8, 0, 1, 1));    // up the far side: an L
  EXPECT_TRUE(s.meets(box(0.4, 0.1, 0.5, 0.3)));   // overlaps the first
  EXPECT_TRUE(s.meets(box(0.9, 0.6, 1.2, 0.7)));   // overlaps the second
  EXPECT_FALSE(s.meets(box(0.2, 0.5, 0.6, 0.9)));  // inside the union's box, beside both
  EXPECT_FALSE(s.meets(box(2, 2, 3, 3)));          // outside the union
}

TEST(Reachability, ClutterTargetIsBlockedByItsRing) {
  const scene::ClutterScene cs = clutter(15, 1);
  Reasoner r(cs.problem, yumi(), MotionParams{}, 1);
  const WorldView w = initial_world(cs.problem);
  const int red = r.object_index(cs.target);
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ReachAnswer a = r.reach_removable(w, arm, red, cs.problem.movable[red].pose, {red});
    EXPECT_FALSE(a.ok) << arm_name(arm);
    ASSERT_TRUE(a.kinematic) << arm_name(arm);
    ASSERT_FALSE(a.blockers.empty());
    for (const std::string& b : a.blockers) EXPECT_NE(b, cs.target);
    // The blocked grasp reported is blocked by ring objects (and perhaps their outer neighbours).
    EXPECT_TRUE(std::any_of(a.blockers.begin(), a.blockers.end(), [&](const std::string& b) {
      return std::find(cs.ring.begin(), cs.ring.end(), b) != cs.ring.end();
    }));
  }
}

TEST(Reachability, RemovingTheBlockersFreesTheGrasp) {
  const scene::ClutterScene cs = clutter(15, 1);
  Reasoner r(cs.problem, yumi(), MotionParams{}, 1);
  WorldView w = initial_world(cs.problem);
  const int red = r.object_index(cs.target);
  const ReachAnswer blocked = r.reach_removable(w, Arm::Right, red, cs.problem.movable[red].pose, {red});
  ASSERT_FALSE(blocked.ok);
  for (const std::string& b : blocked.blockers) w.present[r.object_index(b)] = false;
  const ReachAnswer freed = r.reach(w, Arm::Right, red, cs.problem.movable[red].pose, nullptr, blocked.grasp);
  EXPECT_TRUE(freed.ok);
  const PickMotion& m = r.pick(w, Arm::Right, red, cs.problem.movable[red].pose, blocked.grasp);
  EXPECT_TRUE(m.free());
  EXPECT_GT(m.approach.size(), 2u);
  EXPECT_GT(m.lift.size(), 2u);
}

TEST(Reachability, SameQueryIsAnsweredFromTheCache) {
  const script::PickPlaceScene s = script::make_pick_place_scene(1);
  Reasoner r(s.problem, yumi(), MotionParams{}, 1);
  const WorldView w = initial_world(s.problem);
  const int a = r.object_index("a");
  const ReachAnswer first = r.reach(w, Arm::Right, a, s.problem.movable[a].pose);
  ASSERT_TRUE(first.ok);
  const long misses = r.cache().misses;
  const ReachAnswer again = r.reach(w, Arm::Right, a, s.problem.movable[a].pose);
  EXPECT_EQ(again.grasp, first.grasp);
  EXPECT_EQ(r.cache().misses, misses);
  EXPECT_GT(r.cache().hits, 0);
}

// A placement request over a rectangle of `size` centred on the region, on its surface.
PlacementRequest request_over(const scene::Region& region, const Eigen::Vector2d& size) {
  PlacementRequest req;
  req.center = region.pose.translation().head<2>();
  req.size = size;
  req.surface_z = region.pose.translation().z();
  return req;
}

TEST(Spatial, PlacementAvoidsOccupantsAndNamesThem) {
  const script::PickPlaceScene s = script::make_pick_place_scene(1);
  const scene::MovableObject& a = *s.problem.find_movable("a");
  const scene::Region& goal = *s.problem.find_region("goal");
  PlacementRequest req = request_over(goal, goal.size);
  req.gap = 0.01;
  req.seed = 3;
  const PlacementResult free = sample_placement(a, a.pose, req);
  ASSERT_TRUE(free.ok);
  EXPECT_NEAR(free.pose.translation().z(), req.surface_z + 0.5 * a.height(), 1e-9);
  // A big box covering the whole region: nothing fits, and it is named.
  scene::MovableObject big;
  big.name = "slab";
  big.size = Eigen::Vector3d(0.3, 0.3, 0.02);
  big.pose = goal.pose;
  big.pose.translation().z() += 0.01;
  req.occupied.push_back({"slab", scene::solid_of(big)});
  const PlacementResult blocked = sample_placement(a, a.pose, req);
  EXPECT_FALSE(blocked.ok);
  EXPECT_EQ(blocked.colliders.count("slab"), 1u);
}

TEST(Spatial, MostClearanceKeepsTheRoomiestClearSample) {
  const script::PickPlaceScene s = script::make_pick_place_scene(1);
  const scene::MovableObject& a = *s.problem.find_movable("a");
  const scene::Region& goal = *s.problem.find_region("goal");
  PlacementRequest req = request_over(goal, Eigen::Vector2d(0.3, 0.3));
  req.gap = 0.005;
  req.samples = 40;
  scene::MovableObject peg;
  peg.name = "peg";
  peg.size = Eigen::Vector3d(0.03, 0.03, 0.05);
  peg.pose = goal.pose;
  peg.pose.translation().z() += 0.025;
  req.occupied.push_back({"peg", scene::solid_of(peg)});  // in the middle of the region
  auto distance = [&](const PlacementResult& p) {
    return (p.pose.translation().head<2>() - peg.pose.translation().head<2>()).norm();
  };
  int farther = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    req.seed = seed;
    req.most_clearance = false;
    const PlacementResult first = sample_placement(a, a.pose, req);
    req.most_clearance = true;
    req.enough_clearance = 1.0;  // never enough: the best of all samples
    const PlacementResult best = sample_placement(a, a.pose, req);
    ASSERT_TRUE(first.ok && best.ok);
    EXPECT_GE(distance(best), distance(first) - 1e-12);
    farther += distance(best) > distance(first) + 1e-3;
    req.enough_clearance = 0.0;  // any clear sample is enough: the first one
    EXPECT_TRUE(sample_placement(a, a.pose, req).pose.isApprox(first.pose));
  }
  EXPECT_GT(farther, 5);
}

TEST(Manipulation, TransferGraspWorksAtPickAndPlace) {
  const script::PickPlaceScene s = script::make_pick_place_scene(2);
  Reasoner r(s.problem, yumi(), MotionParams{}, 1);
  const WorldView w = initial_world(s.problem);
  const int a = r.object_index("a");
  Pose to = s.problem.movable[a].pose;
  to.translation().head<2>() = s.problem.find_region("goal")->pose.translation().head<2>();
  const TransferChoice t = r.transfer(w, Arm::Right, a, s.problem.movable[a].pose, to);
  ASSERT_TRUE(t.ok);
  EXPECT_TRUE(r.pick(w, Arm::Right, a, s.problem.movable[a].pose, t.grasp).free());
  const PlaceMotion& p = r.place(w, Arm::Right, a, to, t.grasp);
  EXPECT_TRUE(p.free());
  EXPECT_GT(p.descend.size(), 2u);
  EXPECT_GT(p.retreat.size(), 2u);
}

TEST(Reachability, PickAnswersDependOnlyOnObjectsNearTheGrasp) {
  const scene::ClutterScene cs = clutter(15, 1);
  Reasoner r(cs.problem, yumi(), MotionParams{}, 1);
  WorldView w = initial_world(cs.problem);
  const int red = r.object_index(cs.target);
  const Pose& at = cs.problem.movable[red].pose;
  const ReachAnswer blocked = r.reach_removable(w, Arm::Right, red, at, {red});
  ASSERT_FALSE(blocked.ok);
  ASSERT_GE(blocked.grasp, 0);
  const PickMotion first = r.pick(w, Arm::Right, red, at, blocked.grasp);
  // The object farthest from the target goes away: the answer comes from the cache, unchanged.
  int far = -1;
  for (int o = 0; o < static_cast<int>(w.poses.size()); ++o)
    if (o != red && (far < 0 || (w.poses[o].translation() - at.translation()).norm() >
                                    (w.poses[far].translation() - at.translation()).norm()))
      far = o;
  w.present[far] = false;
  const long misses = r.cache().misses;
  const PickMotion& again = r.pick(w, Arm::Right, red, at, blocked.grasp);
  EXPECT_EQ(r.cache().misses, misses);
  EXPECT_EQ(again.contacts.movable, first.contacts.movable);
  // A blocker goes away: the query is answered anew (same skeleton, no new IK) without it.
  const long skeletons = r.stats().pick_skeletons;
  const std::string gone = *first.contacts.movable.begin();
  w.present[r.object_index(gone)] = false;
  const PickMotion& without = r.pick(w, Arm::Right, red, at, blocked.grasp);
  EXPECT_EQ(r.cache().misses, misses + 1);
  EXPECT_EQ(r.stats().pick_skeletons, skeletons);
  EXPECT_EQ(without.contacts.movable.count(gone), 0u);
}

// The removal depth is the least fixpoint of depth(o) = min over (arm, grasp) of 1 + the deepest blocker
// (0 for a free grasp): checked against a plain fixpoint iteration over every object's pick answers, on a
// dense scene where blockers block each other in cycles.
TEST(Reachability, RemovalDepthIsTheFixpointOverEveryGrasp) {
  const scene::ClutterScene cs = clutter(40, 1);  // a depth-first search with a visited set found 2 of its objects unremovable
  Reasoner r(cs.problem, yumi(), MotionParams{}, 1);
  const WorldView w = initial_world(cs.problem);
  const int red = r.object_index(cs.target);
  const int n = static_cast<int>(w.poses.size());
  // Every usable grasp's blockers, per object (either arm).
  std::vector<std::vector<std::set<int>>> options(n);
  std::vector<std::set<int>> blocked_by(n);
  for (int o = 0; o < n; ++o)
    for (Arm arm : {Arm::Left, Arm::Right})
      for (int g : candidate_grasps(arm, w.poses[o], r.grasps(o), r.params().max_grasps)) {
        const PickMotion& m = r.pick(w, arm, o, w.poses[o], g);
        if (!m.kinematic || m.contacts.hard) continue;
        std::set<int> blockers;
        for (const std::string& b : m.contacts.movable) blockers.insert(r.object_index(b));
        blocked_by[o].insert(blockers.begin(), blockers.end());
        options[o].push_back(std::move(blockers));
      }
  bool cycle = false;
  for (int o = 0; o < n; ++o)
    for (int b : blocked_by[o]) cycle = cycle || (b != red && o != red && blocked_by[b].count(o));
  std::vector<int> oracle(n, Reasoner::kUnremovable);
  for (bool changed = true; changed;) {
    changed = false;
    for (int o = 0; o < n; ++o) {
      if (o == red) continue;
      for (const std::set<int>& blockers : options[o]) {
        int d = 0;
        for (int b : blockers) d = std::max(d, b == red ? Reasoner::kUnremovable : oracle[b] + 1);
        if (d <= Reasoner::kMaxDepth && d < oracle[o]) {
          oracle[o] = d;
          changed = true;
        }
      }
    }
  }
  int removable = 0, deep = 0;
  for (int o = 0; o < n; ++o) {
    if (o == red) continue;
    EXPECT_EQ(r.removal_depth(w, o, {red}), oracle[o]) << cs.problem.movable[o].name;
    removable += oracle[o] < Reasoner::kUnremovable;
    deep += oracle[o] >= 2 && oracle[o] < Reasoner::kUnremovable;
  }
  EXPECT_GT(removable, 0);
  EXPECT_GT(deep, 0);  // chains, not only free objects
  EXPECT_TRUE(cycle);  // somewhere a blocker's grasp is blocked by the object it blocks
}

TEST(Clearance, TheReasoningSceneKeepsTheRobotOffMovableObjects) {
  // A box near the right gripper at home, `d` from it: within the reasoning scene's clearance it counts as
  // touched, farther away it does not; the table and the robot are checked as before.
  const script::PickPlaceScene s = script::make_pick_place_scene(1);
  scene::Problem p = s.problem;
  p.movable.erase(std::remove_if(p.movable.begin(), p.movable.end(), [](const scene::MovableObject& m) { return m.name != "a"; }),
                  p.movable.end());
  scene::CollisionScene plain = scene::make_collision_scene(yumi(), p, shrunk(0.0));
  const collision::ObjectId a = plain.id("a");
  plain.world.set_robot_state(scene::start_state(p));
  const collision::RobotQuery arm = collision::RobotQuery::only_arm(Arm::Right);
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(5, 5, -5);
  plain.world.set_object_pose(a, far);
  const double without = plain.world.min_distance(arm, 0.2);
  Pose near = plain.world.tcp_pose(Arm::Right);
  near.linear() = Eigen::Matrix3d::Identity();
  near.translation().z() -= 0.1;
  plain.world.set_object_pose(a, near);
  const double d = plain.world.min_distance(arm, 0.2);
  ASSERT_GT(d, 0.0);
  ASSERT_LT(d + 0.003, without);  // the box is the nearest thing
  for (double clearance : {d - 0.002, d + 0.002}) {
    MotionParams mp;
    mp.object_shrink = 0.0;
    mp.clearance = clearance;
    scene::CollisionScene rs = scene::make_collision_scene(yumi(), p, reasoning_world(mp));
    rs.world.set_robot_state(scene::start_state(p));
    rs.world.set_object_pose(rs.id("a"), near);
    const Contacts c = arm_contacts(rs, Arm::Right, rs.world.robot_state().q(Arm::Right),
                                    rs.world.robot_state().gripper[1], false, "");
    EXPECT_EQ(c.movable.count("a"), clearance > d ? 1u : 0u) << "clearance " << clearance << ", distance " << d;
    EXPECT_FALSE(c.hard);
  }
}

}  // namespace
}  // namespace htamp::reasoning
