// The collision world: the robot's link primitives, fixed obstacles and named movable objects, with the
// queries the planners need (robot vs world, one arm vs world, object placement vs world).
//
// Ownership: the world references the RobotModel (which must outlive it) and owns copies of all object
// geometry. Updating the robot or moving, adding, removing, attaching one object is O(that object's shapes):
// nothing is rebuilt, so the heuristic can try thousands of hypothetical poses per problem. Queries are
// const and do not allocate unless they report; a world is not safe to update from several threads.
//
// Broad phase: every shape keeps an exact world AABB; a query first filters objects by the checked arm's
// overall box, then link by link, and only overlapping shape pairs reach FCL's narrow phase.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "collision/aabb.h"
#include "collision/allowed_collisions.h"
#include "collision/collision_report.h"
#include "geometry/robot_model.h"

namespace htamp::collision {

enum class ObjectKind { Movable, Obstacle };

struct CollisionWorldOptions {
  // Robot links (not objects) are grown by this margin on every face: a conservative safety distance.
  double robot_padding = 0.0;
  // Movable objects are shrunk by this much on every face, so that an object resting on a surface, or two
  // objects placed side by side touching, are not in collision (FCL reports exact touching erratically).
  double object_shrink = 0.001;
  // Robot links stay this far from free movable objects: arm queries check them against each such object
  // grown by this much (after the shrink). Held objects, obstacles and the robot itself are unaffected.
  // A clearance for straight tool motions near neighbours (HTAMP's reasoning scene).
  double robot_clearance = 0.0;
  // Allowed robot link pairs; null means computed from the model (compute_allowed_collisions with this
  // padding; about a tenth of a second). Share one matrix between worlds of the same model and padding.
  std::shared_ptr<const AllowedCollisions> allowed;
};

// Which robot parts a robot query checks.
struct RobotQuery {
  bool arm[2] = {true, true};  // check these arms' links (indexed by geometry::arm_index)
  bool robot = true;           // against the rest of the robot (other arm, body, own non-adjacent links)
  bool environment = true;     // against obstacles and free movable objects
  // Checked parts (and what they hold) closer than this to an obstacle, a free object or the other arm count
  // as colliding: a clearance for discretely checked motions. Pairs within one arm and against the body are
  // plain contact checks (some sit closer than any margin by construction). 0: contact only (cheapest).
  double margin = 0.0;
  bool held = true;            // also check the objects the checked arms hold (against everything but their
                               // own gripper); false: "regardless of any attached object" (reachability)
  QueryMode mode = QueryMode::FirstHit;

  static RobotQuery whole_robot(QueryMode m = QueryMode::FirstHit) {
    RobotQuery q;
    q.mode = m;
    return q;
  }
  // One arm (with what it holds) against everything else, the other arm included as an obstacle.
  static RobotQuery only_arm(geometry::Arm a, QueryMode m = QueryMode::FirstHit) {
    RobotQuery q;
    q.arm[0] = a == geometry::Arm::Left;
    q.arm[1] = a == geometry::Arm::Right;
    q.mode = m;
    return q;
  }
};

class CollisionWorld {
 public:
  explicit CollisionWorld(const geometry::RobotModel& model, CollisionWorldOptions options = {});
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&);  // deep copy (shares the immutable FCL geometry)
  CollisionWorld& operator=(const CollisionWorld&);

  const geometry::RobotModel& model() const;
  const AllowedCollisions& allowed_collisions() const;

  // --- robot ---------------------------------------------------------------------------------------------
  // Moves every link (and held objects) to the state's forward kinematics.
  void set_robot_state(const geometry::RobotState& state);
  // Moves only one arm's links and what it holds: the cheap update inside motion planning.
  void set_arm(geometry::Arm arm, const geometry::ArmConfig& q, double gripper_opening);
  void set_arm(geometry::Arm arm, const geometry::ArmConfig& q);  // keeps the current gripper opening
  const geometry::RobotState& robot_state() const;
  geometry::Pose tcp_pose(geometry::Arm arm) const;  // at the current state

  // --- objects -------------------------------------------------------------------------------------------
  // Throws htamp::InputError for an empty or duplicate name or an empty shape list.
  ObjectId add_object(const std::string& name, ObjectKind kind, const std::vector<geometry::PlacedShape>& shapes,
                      const geometry::Pose& world_T_object);
  void remove_object(ObjectId id);  // also releases it if held
  // For a held object this changes where it is in the gripper (the grasp), not where the gripper is.
  void set_object_pose(ObjectId id, const geometry::Pose& world_T_object);
  geometry::Pose object_pose(ObjectId id) const;
  bool contains(ObjectId id) const;
  ObjectId find_object(std::string_view name) const;  // kNoObject if absent
  const std::string& object_name(ObjectId id) const;
  ObjectKind object_kind(ObjectId id) const;
  std::vector<ObjectId> objects() const;  // every live object, ascending id
  int object_count() const;

  // Attach an object to an arm's gripper: it then moves with the TCP and is checked as part of that arm
  // (against everything except that gripper's hand and fingers). The first overload keeps the current
  // relative pose (grasp where it is now).
  void attach(ObjectId id, geometry::Arm arm);
  void attach(ObjectId id, geometry::Arm arm, const geometry::Pose& tcp_T_object);
  void detach(ObjectId id);  // stays at its current world pose, a free object again
  std::optional<geometry::Arm> holder(ObjectId id) const;
  std::vector<ObjectId> held_objects(geometry::Arm arm) const;

  // --- queries -------------------------------------------------------------------------------------------
  CollisionReport check_robot(const RobotQuery& query = {}) const;
  bool robot_in_collision(const RobotQuery& query = {}) const { return check_robot(query).collision; }
  // One arm at its current configuration against the world and the rest of the robot (IK acceptance).
  CollisionReport check_arm(geometry::Arm arm, QueryMode mode = QueryMode::FirstHit, bool with_held = true,
                            double margin = 0.0) const;

  // An object at its current pose against the other objects and obstacles (and, if with_robot, the robot,
  // except the gripper holding it). A held object is checked where the gripper holds it.
  CollisionReport check_object(ObjectId id, QueryMode mode = QueryMode::AllObjects, bool with_robot = false) const;
  // The same at a hypothetical pose; the object is left where it was.
  CollisionReport check_object_at(ObjectId id, const geometry::Pose& world_T_object,
                                  QueryMode mode = QueryMode::AllObjects, bool with_robot = false);

  // Clearance: the smallest distance between the parts a robot query selects and the obstacles, free objects
  // and the other arm (what it holds included) — the pairs RobotQuery::margin applies to; pairs within one
  // arm and against the body are not measured. Capped at max_distance (returned when nothing is closer); 0
  // when touching. Uses fcl::distance on pairs whose boxes are closer than the best so far.
  double min_distance(const RobotQuery& query, double max_distance = 0.1) const;
  // The world boxes of one arm's links (gripper and fingers included) at the current state: what a query's
  // broad phase sees, for callers that precompute which objects a posture could touch.
  std::vector<Aabb> arm_link_boxes(geometry::Arm arm) const;

  // Names for HTAMP's feedback: colliding movable objects first, then obstacles (ascending ids within each).
  std::vector<std::string> names(const CollisionReport& report) const;
  // One line for logs: "movable: a, b; obstacles: table; robot: yumi_link_3_l–yumi_body".
  std::string describe(const CollisionReport& report) const;

  // Every pair of robot links (a < b) in contact at the current state whose pair is not allowed
  // (used to compute the allowed-collision matrix; also handy for model debugging).
  std::vector<std::pair<int, int>> robot_contacts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace htamp::collision
