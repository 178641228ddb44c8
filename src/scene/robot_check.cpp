#include "scene/robot_check.h"

#include "geometry/ik.h"
#include "scene/collision_scene.h"
#include "scene/grasps.h"

namespace htamp::scene {

void validate_robot_start(const geometry::RobotModel& model, const Problem& problem) {
  const geometry::RobotState start = start_state(problem);
  for (geometry::Arm arm : {geometry::Arm::Left, geometry::Arm::Right}) {
    const geometry::ArmChain& chain = model.arm(arm);
    for (int i = 0; i < geometry::kArmDof; ++i) {
      const double q = start.q(arm)[i];
      if (q < chain.lower[i] - 1e-9 || q > chain.upper[i] + 1e-9)
        throw InputError(SourceLocation{problem.source}, std::string("robot start: ") + geometry::arm_name(arm) + " joint " +
                                                             std::to_string(i + 1) + " (chain order) = " + std::to_string(q) +
                                                             " is outside its limits [" + std::to_string(chain.lower[i]) +
                                                             ", " + std::to_string(chain.upper[i]) + "]");
    }
  }
  CollisionScene scene = make_collision_scene(model, problem);
  const collision::CollisionReport report =
      scene.world.check_robot(collision::RobotQuery::whole_robot(collision::QueryMode::AllObjects));
  if (report.collision)
    throw InputError(SourceLocation{problem.source}, "robot start is in collision: " + scene.world.describe(report));
}

std::vector<ObjectReach> object_reach(const geometry::RobotModel& model, const Problem& problem, int ik_attempts) {
  const geometry::IkSolver left(model, geometry::Arm::Left), right(model, geometry::Arm::Right);
  std::vector<ObjectReach> out;
  uint64_t seed = 1;
  for (const MovableObject& o : problem.movable) {
    ObjectReach r;
    r.object = o.name;
    for (const Grasp& g : object_grasps(problem, o)) {
      for (const geometry::IkSolver* ik : {&left, &right}) {
        bool& reached = ik == &left ? r.left : r.right;
        if (reached) continue;
        geometry::IkRequest request;
        request.target = grasp_world_tcp(o.pose, g);
        request.max_attempts = ik_attempts;
        request.seed = seed++;
        reached = ik->solve(request).ok();
      }
      if (r.left && r.right) break;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace htamp::scene
