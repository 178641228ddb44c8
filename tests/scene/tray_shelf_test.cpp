// Proofs of the constraints of the tray/shelf scene (HTAMP paper §1.1, Fig. 1; domains/tray_shelf), each
// with the foundation's IK (geometry) and collision checks (collision), or with exact packing arguments.
// IK claims are numerical: "no solution" means none in ReachOptions::max_attempts seeded restarts per grasp
// from an IK solver that finds reachable poses reliably (tests/geometry).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "scene/fixed_objects.h"
#include "scene/robot_check.h"
#include "scene/overlap.h"
#include "scene/stacking.h"
#include "scene/support.h"
#include "scene_fixture.h"

namespace htamp::scene {
namespace {

using geometry::Arm;
using namespace testing;

constexpr double kPi = 3.14159265358979323846;

const MovableObject& object(const std::string& name) {
  const MovableObject* o = tray_shelf().find_movable(name);
  EXPECT_NE(o, nullptr) << name;
  return *o;
}

CollisionScene fresh_scene() { return make_collision_scene(yumi(), tray_shelf()); }

std::vector<GraspReach> grasps_of(CollisionScene& scene, const std::string& name, Arm arm) {
  const MovableObject& o = object(name);
  return check_grasps(scene, ik(arm), o, object_grasps(tray_shelf(), o));
}

void move_to(CollisionScene& scene, const std::string& name, const Pose& pose) {
  scene.world.set_object_pose(scene.id(name), pose);
}

// --- exact packing lemma ----------------------------------------------------------------------------------
// Every footprint here contains its inscribed disc (radius: half the smaller side of a box, the radius of a
// cylinder). Discs i, j inside a W x L rectangle, not overlapping, have centres at least r_i + r_j apart;
// their x offset is at most W - r_i - r_j, so their y offset is at least
//   s_ij = sqrt((r_i + r_j)^2 - (W - r_i - r_j)^2)   (when W - r_i - r_j < r_i + r_j).
// Sorted by y, three discs a, b, c need s_ab + s_bc <= L - r_a - r_c; two discs need s_ab <= L - r_a - r_b.
// If that fails for every order, they cannot all be in the rectangle. (Only the lower bound on y spacing is
// used, so "impossible" is proven; "possible" needs an explicit placement.)
double inscribed_radius(const MovableObject& o) {
  return o.shape == ShapeKind::Cylinder ? o.radius() : 0.5 * std::min(o.size.x(), o.size.y());
}

double min_y_separation(double ri, double rj, double width) {
  const double dx = width - ri - rj;
  if (dx < 0) return 1e9;  // a single disc alone does not fit across
  if (dx >= ri + rj) return 0;
  return std::sqrt((ri + rj) * (ri + rj) - dx * dx);
}

bool discs_cannot_fit(std::vector<double> r, double width, double length) {
  std::sort(r.begin(), r.end());
  do {
    double needed = 0;
    for (size_t k = 0; k + 1 < r.size(); ++k) needed += min_y_separation(r[k], r[k + 1], width);
    if (needed <= length - r.front() - r.back()) return false;
  } while (std::next_permutation(r.begin(), r.end()));
  return true;
}

TEST(TrayShelf, LoadsAndRestsOnTheTable) {
  const Problem& p = tray_shelf();
  EXPECT_EQ(p.movable.size(), 6u);
  ASSERT_NE(p.find_region("tray"), nullptr);
  ASSERT_NE(p.find_region("shelf2"), nullptr);
  ASSERT_NE(p.find_region("middle"), nullptr);
  EXPECT_EQ(object("D").support, "table");
  EXPECT_EQ(objects_on_region(p, *p.find_region("middle")).size(), 1u);
  // The robot's start touches nothing.
  CollisionScene scene = fresh_scene();
  EXPECT_FALSE(scene.world.robot_in_collision()) << scene.world.describe(scene.world.check_robot(
      collision::RobotQuery::whole_robot(collision::QueryMode::AllObjects)));
}

// The start is within the joint limits and collision-free; the per-object reach computed from the model
// agrees with the scene's design.
TEST(TrayShelf, RobotStartIsValidAndObjectReachMatchesTheDesign) {
  EXPECT_NO_THROW(validate_robot_start(yumi(), tray_shelf()));
  for (const ObjectReach& r : object_reach(yumi(), tray_shelf())) {
    const bool right_side = r.object == "A" || r.object == "B" || r.object == "H" || r.object == "I";
    EXPECT_EQ(r.left, !right_side) << r.object;
    EXPECT_TRUE(r.right) << r.object;
  }
}

// A, B, I and H stand out of the left arm's reach: no IK solution for any of their grasps, collisions ignored.
TEST(TrayShelf, LeftArmCannotReachTheRightSideObjects) {
  CollisionScene scene = fresh_scene();
  for (const char* name : {"A", "B", "I", "H"}) {
    const auto reach = grasps_of(scene, name, Arm::Left);
    ASSERT_FALSE(reach.empty());
    EXPECT_FALSE(any_kinematic(reach)) << "the left arm reaches " << name;
  }
}

// The tray and shelf 2 are out of the right arm's reach: no IK for placing any goal object there.
TEST(TrayShelf, RightArmCannotReachTheTrayOrTheShelf) {
  const Problem& p = tray_shelf();
  CollisionScene scene = fresh_scene();
  const Region& tray = *p.find_region("tray");
  const Region& shelf2 = *p.find_region("shelf2");
  for (const char* name : {"A", "B", "I"}) {
    const MovableObject& o = object(name);
    for (double dy : {-0.025, 0.025}) {
      const Pose place = standing(o, tray.pose.translation().x(), tray.pose.translation().y() + dy, tray.pose.translation().z());
      EXPECT_FALSE(any_kinematic(check_placements(scene, ik(Arm::Right), o, place, object_grasps(p, o))))
          << "the right arm reaches the tray with " << name;
    }
  }
  const MovableObject& c = object("C");
  const Pose in_shelf = standing(c, shelf2.pose.translation().x(), shelf2.pose.translation().y(), shelf2.pose.translation().z());
  EXPECT_FALSE(any_kinematic(check_placements(scene, ik(Arm::Right), c, in_shelf, object_grasps(p, c))));
}

// The middle region is the shared one: both arms can grasp D there, and both can put an object there.
TEST(TrayShelf, MiddleRegionIsReachableByBothArms) {
  const Problem& p = tray_shelf();
  CollisionScene scene = fresh_scene();
  for (Arm arm : {Arm::Left, Arm::Right}) EXPECT_TRUE(any_collision_free(grasps_of(scene, "D", arm))) << arm_name(arm);
  scene.world.remove_object(scene.id("D"));
  const Region& middle = *p.find_region("middle");
  for (const char* name : {"A", "I"}) {
    const MovableObject& o = object(name);
    const Pose place = standing(o, middle.pose.translation().x(), middle.pose.translation().y(), middle.pose.translation().z());
    for (Arm arm : {Arm::Left, Arm::Right})
      EXPECT_TRUE(any_collision_free(check_placements(scene, ik(arm), o, place, object_grasps(p, o))))
          << arm_name(arm) << " cannot put " << name << " in the middle";
  }
}

// The middle region fits exactly one object (any of them alone; no two at once), forbids stacking, and D
// occupies it at the start.
TEST(TrayShelf, MiddleRegionFitsExactlyOneObjectAndForbidsStacking) {
  const Problem& p = tray_shelf();
  const Region& middle = *p.find_region("middle");
  EXPECT_EQ(middle.capacity, 1);
  EXPECT_FALSE(middle.stacking);
  const auto on = objects_on_region(p, middle);
  ASSERT_EQ(on.size(), 1u);
  EXPECT_EQ(on[0]->name, "D");
  for (const MovableObject& o : p.movable) {
    EXPECT_TRUE(footprint_inside(solid_at(o, standing(o, middle.pose.translation().x(), middle.pose.translation().y(),
                                                   middle.pose.translation().z())),
                                 middle.pose, middle.size, 0.0))
        << o.name << " does not fit in the middle region";
    for (const MovableObject& other : p.movable) {
      if (&other == &o) continue;
      EXPECT_TRUE(discs_cannot_fit({inscribed_radius(o), inscribed_radius(other)}, middle.size.x(), middle.size.y()))
          << o.name << " and " << other.name << " might fit together";
    }
  }
}

// The tray's surface has room for exactly two of the footprints: A and I side by side fit (an explicit
// placement), and no three objects fit (packing lemma).
TEST(TrayShelf, TraySurfaceHoldsExactlyTwoFootprints) {
  const Problem& p = tray_shelf();
  const Region& tray = *p.find_region("tray");
  EXPECT_EQ(tray.capacity, 2);
  const FixedObject& tray_object = *p.find_fixed("tray");
  const MovableObject& a = object("A");
  const MovableObject& i = object("I");
  const Eigen::Vector3d c = tray.pose.translation();
  const Pose pa = standing(a, c.x(), c.y() - 0.5 * tray.size.y() + 0.5 * a.size.y() + 0.004, c.z());
  const Pose pi = standing(i, c.x(), c.y() + 0.5 * tray.size.y() - 0.5 * i.size.y() - 0.004, c.z());
  for (const auto& [o, pose] : {std::pair{&a, pa}, std::pair{&i, pi}}) {
    EXPECT_TRUE(footprint_inside(solid_at(*o, pose), tray.pose, tray.size, 0.0)) << o->name;
    for (const BoxPart& part : tray_object.parts) EXPECT_FALSE(solids_overlap(solid_at(*o, pose), solid_of(tray_object, part), 1e-9));
  }
  EXPECT_FALSE(solids_overlap(solid_at(a, pa), solid_at(i, pi), 1e-9));
  const auto& m = p.movable;
  for (size_t x = 0; x < m.size(); ++x)
    for (size_t y = x + 1; y < m.size(); ++y)
      for (size_t z = y + 1; z < m.size(); ++z)
        EXPECT_TRUE(discs_cannot_fit({inscribed_radius(m[x]), inscribed_radius(m[y]), inscribed_radius(m[z])}, tray.size.x(),
                                     tray.size.y()))
            << m[x].name << ", " << m[y].name << " and " << m[z].name << " might fit on the tray";
}

// Stacking: B (small, light) may go on A (big, heavy), not A on B.
TEST(TrayShelf, BMayBeStackedOnAButNotTheOtherWayRound) {
  EXPECT_TRUE(stacking_allowed(object("B"), object("A")));
  EXPECT_FALSE(stacking_allowed(object("A"), object("B")));
  EXPECT_TRUE(tray_shelf().find_region("tray")->stacking);
  // B's footprint fits on A's top.
  EXPECT_LE(object("B").size.x(), object("A").size.x());
  EXPECT_LE(object("B").size.y(), object("A").size.y());
}

// H and I stand so that every grasp of A and of B collides (for the right arm, the only one that reaches
// them): I blocks A, H blocks B. Once I is moved A can be grasped; once H is moved B can.
TEST(TrayShelf, IAndHBlockEveryGraspOfAAndB) {
  CollisionScene scene = fresh_scene();
  const auto a = grasps_of(scene, "A", Arm::Right);
  const auto b = grasps_of(scene, "B", Arm::Right);
  EXPECT_TRUE(any_kinematic(a));
  EXPECT_TRUE(any_kinematic(b));
  EXPECT_FALSE(any_collision_free(a));
  EXPECT_FALSE(any_collision_free(b));
  const auto a_blockers = all_blocking(a), b_blockers = all_blocking(b);
  EXPECT_TRUE(std::count(a_blockers.begin(), a_blockers.end(), "I")) << join(a_blockers);
  EXPECT_TRUE(std::count(b_blockers.begin(), b_blockers.end(), "H")) << join(b_blockers);
  // Removing the other one does not help: each is blocked by its own.
  {
    CollisionScene without_h = fresh_scene();
    without_h.world.remove_object(without_h.id("H"));
    EXPECT_FALSE(any_collision_free(grasps_of(without_h, "A", Arm::Right)));
    CollisionScene without_i = fresh_scene();
    without_i.world.remove_object(without_i.id("I"));
    EXPECT_FALSE(any_collision_free(grasps_of(without_i, "B", Arm::Right)));
    EXPECT_TRUE(any_collision_free(grasps_of(without_i, "A", Arm::Right))) << "A stays blocked without I";
    EXPECT_TRUE(any_collision_free(grasps_of(without_h, "B", Arm::Right))) << "B stays blocked without H";
  }
  // The blockers themselves can be grasped by the right arm.
  EXPECT_TRUE(any_collision_free(grasps_of(scene, "I", Arm::Right)));
  EXPECT_TRUE(any_collision_free(grasps_of(scene, "H", Arm::Right)));
}

// Placements of C in shelf 2 over a grid of positions and yaws, for the left arm (the right one does not
// reach the shelf at all). Returns how many have a collision-free configuration.
int free_shelf2_placements(CollisionScene& scene, int nx, int ny, const std::vector<double>& yaws, bool top_grasps_only = false) {
  const Problem& p = tray_shelf();
  const Region& shelf2 = *p.find_region("shelf2");
  const MovableObject& c = object("C");
  std::vector<Grasp> grasps;
  for (const Grasp& g : object_grasps(p, c))
    if (!top_grasps_only || g.kind == Grasp::Kind::Top) grasps.push_back(g);
  const double margin = 0.5 * c.size.x() + 0.002;  // C's centre stays this far inside the level
  int free = 0;
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      for (double yaw : yaws) {
        const double fx = nx == 1 ? 0.5 : double(ix) / (nx - 1), fy = ny == 1 ? 0.5 : double(iy) / (ny - 1);
        const Eigen::Vector3d o = shelf2.pose.translation();
        const double x = o.x() - 0.5 * shelf2.size.x() + margin + fx * (shelf2.size.x() - 2 * margin);
        const double y = o.y() - 0.5 * shelf2.size.y() + margin + fy * (shelf2.size.y() - 2 * margin);
        const Pose place = standing(c, x, y, o.z(), yaw);
        // Only placements where C itself fits count.
        if (scene.world.check_object_at(scene.id("C"), place, collision::QueryMode::FirstHit).collision) continue;
        if (any_collision_free(check_placements(scene, ik(Arm::Left), c, place, grasps))) ++free;
      }
  return free;
}

Pose on_tray(const MovableObject& o, double fx, double fy) {
  const Region& tray = *tray_shelf().find_region("tray");
  const Eigen::Vector3d c = tray.pose.translation();
  const double hx = 0.5 * (tray.size.x() - o.size.x()) - 0.001, hy = 0.5 * (tray.size.y() - o.size.y()) - 0.001;
  return standing(o, c.x() + fx * hx, c.y() + fy * hy, c.z());
}

// Shelf 2 opens over the tray: with I standing on the tray (at its corners or in the middle), no
// collision-free configuration of the robot places C in shelf 2; with I elsewhere, one does.
TEST(TrayShelf, IOnTheTrayOccludesShelfTwo) {
  const std::vector<double> yaws = {0.0, 0.25 * kPi};
  {
    CollisionScene scene = fresh_scene();
    EXPECT_GT(free_shelf2_placements(scene, 3, 3, yaws), 0) << "C cannot go into shelf 2 even without I on the tray";
  }
  for (auto [fx, fy] : {std::pair{0.0, 1.0}, std::pair{0.0, -1.0}}) {
    CollisionScene scene = fresh_scene();
    move_to(scene, "I", on_tray(object("I"), fx, fy));
    EXPECT_EQ(free_shelf2_placements(scene, 3, 3, yaws), 0) << "I at tray (" << fx << ", " << fy << ")";
  }
}

// The same over a fine grid of C placements and I positions.
TEST(TrayShelfHeavy, IOnTheTrayOccludesShelfTwoFineGrid) {
  const std::vector<double> yaws = {-0.5 * kPi, -0.25 * kPi, -kPi / 12, 0.0, kPi / 12, 0.25 * kPi};
  for (double fx : {-1.0, 0.0, 1.0})
    for (double fy : {-1.0, 0.0, 1.0}) {
      CollisionScene scene = fresh_scene();
      move_to(scene, "I", on_tray(object("I"), fx, fy));
      EXPECT_EQ(free_shelf2_placements(scene, 6, 5, yaws), 0) << "I at tray (" << fx << ", " << fy << ")";
    }
}

// Paper §5: grasped from the top, C cannot be put into shelf 2 (the hand hits the shelf); from the side it can.
TEST(TrayShelf, TopGraspsCannotPutCIntoShelfTwo) {
  CollisionScene scene = fresh_scene();
  EXPECT_EQ(free_shelf2_placements(scene, 3, 3, {0.0, 0.5 * kPi}, /*top_grasps_only=*/true), 0);
}

// The declared reachability areas hold: a probe object (C's size) standing at sample points of Acc_l, at
// two yaws, has a grasp with an IK solution for the left arm and none for the right; Acc_r the other way
// round; Acc_m both. (Kinematics only: the areas say who can reach, not what is in the way.)
TEST(TrayShelf, DeclaredReachabilityAreasHold) {
  const Problem& p = tray_shelf();
  ASSERT_TRUE(p.reach.declared);
  MovableObject probe = object("C");
  probe.name = "probe";
  const std::vector<Grasp> grasps = object_grasps(p, probe);
  auto check_area = [&](const Region& area, bool left, bool right) {
    for (double fx : {-0.4, 0.0, 0.4})
      for (double fy : {-0.4, 0.0, 0.4}) {
        const Eigen::Vector3d c = area.pose * Eigen::Vector3d(fx * area.size.x(), fy * area.size.y(), 0);
        std::vector<GraspReach> l, r;
        for (double yaw : {0.0, 0.25 * kPi}) {
          const Pose at = standing(probe, c.x(), c.y(), p.table.top_z, yaw);
          for (Arm arm : {Arm::Left, Arm::Right}) {
            auto& out = arm == Arm::Left ? l : r;
            if (any_kinematic(out)) continue;
            for (const Grasp& g : grasps) {
              geometry::IkRequest req;
              req.target = grasp_world_tcp(at, g);
              req.max_attempts = 48;
              GraspReach gr;
              gr.kinematic = ik(arm).solve(req).ok();
              out.push_back(gr);
              if (gr.kinematic) break;
            }
          }
        }
        EXPECT_EQ(any_kinematic(l), left) << "left arm, " << area.name << " at (" << c.x() << ", " << c.y() << ")";
        EXPECT_EQ(any_kinematic(r), right) << "right arm, " << area.name << " at (" << c.x() << ", " << c.y() << ")";
      }
  };
  for (const Region& a : p.reach.left) check_area(a, true, false);
  for (const Region& a : p.reach.right) check_area(a, false, true);
  for (const Region& a : p.reach.both) check_area(a, true, true);
}

}  // namespace
}  // namespace htamp::scene
