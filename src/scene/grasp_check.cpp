#include "scene/grasp_check.h"

#include <algorithm>
#include <set>

namespace htamp::scene {

namespace {

using geometry::Arm;
using geometry::ArmConfig;

// Names of what the arm touches at q, "robot" standing for robot-robot contact.
std::vector<std::string> touching(CollisionScene& scene, Arm arm, const ArmConfig& q, double opening, bool with_held) {
  scene.world.set_arm(arm, q, opening);
  const collision::CollisionReport report = scene.world.check_arm(arm, collision::QueryMode::AllObjects, with_held);
  std::vector<std::string> names = scene.world.names(report);
  if (report.robot) names.push_back("robot");
  return names;
}

GraspReach reach_pose(CollisionScene& scene, const geometry::IkSolver& ik, const Pose& world_T_tcp, double opening,
                      bool with_held, const std::string& name, const ReachOptions& options, uint64_t seed) {
  const Arm arm = ik.kinematics().arm();
  const geometry::RobotState saved = scene.world.robot_state();
  GraspReach out;
  out.grasp = name;
  geometry::IkRequest request;
  request.target = world_T_tcp;
  request.max_attempts = options.max_attempts;
  request.seed = seed;
  request.max_solutions = 4;  // a few distinct postures, to say what blocks them
  const geometry::IkResult kinematic = ik.solve(request);
  out.kinematic = kinematic.ok();
  if (out.kinematic) {
    std::set<std::string> blocking;
    for (const ArmConfig& q : kinematic.solutions) {
      const std::vector<std::string> hit = touching(scene, arm, q, opening, with_held);
      if (hit.empty()) {
        out.collision_free = true;
        out.q = q;
        break;
      }
      blocking.insert(hit.begin(), hit.end());
    }
    if (!out.collision_free) {
      out.q = kinematic.solutions.front();
      // The few postures all touch something: search the whole solution set for a free one.
      geometry::IkRequest free_request = request;
      free_request.max_solutions = 1;
      free_request.seed = seed ^ 0x5bd1e995ULL;
      free_request.accept = [&](const ArmConfig& q) { return touching(scene, arm, q, opening, with_held).empty(); };
      const geometry::IkResult free = ik.solve(free_request);
      if (free.ok()) {
        out.collision_free = true;
        out.q = free.solutions.front();
      } else {
        out.blocking.assign(blocking.begin(), blocking.end());
      }
    }
  }
  scene.world.set_robot_state(saved);
  return out;
}

}  // namespace

std::vector<GraspReach> check_grasps(CollisionScene& scene, const geometry::IkSolver& ik, const MovableObject& object,
                                     const std::vector<Grasp>& grasps, const ReachOptions& options) {
  const Pose world_T_object = scene.world.object_pose(scene.id(object.name));
  std::vector<GraspReach> out;
  for (size_t i = 0; i < grasps.size(); ++i)
    out.push_back(reach_pose(scene, ik, grasp_world_tcp(world_T_object, grasps[i]), grasps[i].opening, false,
                             grasps[i].name, options, options.seed + i));
  return out;
}

std::vector<GraspReach> check_placements(CollisionScene& scene, const geometry::IkSolver& ik,
                                         const MovableObject& object, const Pose& world_T_object,
                                         const std::vector<Grasp>& grasps, const ReachOptions& options) {
  const collision::ObjectId id = scene.id(object.name);
  const Pose original = scene.world.object_pose(id);
  const Arm arm = ik.kinematics().arm();
  std::vector<GraspReach> out;
  for (size_t i = 0; i < grasps.size(); ++i) {
    scene.world.set_object_pose(id, world_T_object);
    scene.world.attach(id, arm, grasps[i].object_T_tcp.inverse());
    // Fingers closed on the object: half its width each.
    out.push_back(reach_pose(scene, ik, grasp_world_tcp(world_T_object, grasps[i]), 0.5 * grasps[i].width, true,
                             grasps[i].name, options, options.seed + i));
    scene.world.detach(id);
  }
  scene.world.set_object_pose(id, original);
  return out;
}

bool any_kinematic(const std::vector<GraspReach>& reach) {
  return std::any_of(reach.begin(), reach.end(), [](const GraspReach& r) { return r.kinematic; });
}

bool any_collision_free(const std::vector<GraspReach>& reach) {
  return std::any_of(reach.begin(), reach.end(), [](const GraspReach& r) { return r.collision_free; });
}

std::vector<std::string> all_blocking(const std::vector<GraspReach>& reach) {
  std::set<std::string> names;
  for (const GraspReach& r : reach) names.insert(r.blocking.begin(), r.blocking.end());
  return {names.begin(), names.end()};
}

}  // namespace htamp::scene
