// A manipulation problem for the bimanual YuMi: the table, fixed and movable objects, named regions, the
// arms' reachability regions, the robot's start configuration, the allowed grasps and the goal.
//
// Plain data (MuJoCo style): every field is public, filled by the YAML loader (scene/problem_yaml.h) or by a
// generator (scene/clutter.h), checked by validate_problem() (scene/validate.h), and read by the layers after
// this one (sim builds a MuJoCo model from it, tamp plans on it). The file format is documented in
// docs/problem-format.md. Stability promise: fields are only ever added, never renamed or re-typed.
//
// Conventions
//  - Units: metres, kilograms, radians. Frames: the world frame is the MuJoCo world of mjcf/yumi.xml
//    (x forward from the robot, y to the robot's left, z up); the robot's pose in it is the model's.
//  - Every object's frame is at the centre of its bounding box, z up (MuJoCo's geom convention for
//    boxes and cylinders). Movable objects stand upright; their pose is therefore position + yaw.
//  - A box's size is its full side lengths (x, y, z); a cylinder's size is (diameter, diameter, height).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "geometry/yumi_constants.h"

namespace htamp::scene {

using Pose = Eigen::Isometry3d;  // "a_T_b": pose of b in frame a
using Rgba = std::array<float, 4>;

// The support surface everything starts on. The defaults are the robot model's table (mjcf/yumi.xml, via
// geometry/yumi_constants.h) so the MuJoCo scene and the planner agree; a problem file may restate them.
struct Table {
  Eigen::Vector2d center = Eigen::Vector2d(0.5 * (geometry::yumi::kTableMinX + geometry::yumi::kTableMaxX),
                                           0.5 * (geometry::yumi::kTableMinY + geometry::yumi::kTableMaxY));
  Eigen::Vector2d size = Eigen::Vector2d(geometry::yumi::kTableMaxX - geometry::yumi::kTableMinX,
                                         geometry::yumi::kTableMaxY - geometry::yumi::kTableMinY);
  double top_z = geometry::yumi::kTableTopZ;  // world height of the top surface
  double thickness = geometry::yumi::kTableTopZ;  // the table stands on the floor (z = 0)
  SourceLocation where;                            // where a problem file restated it (for messages)
};

enum class ShapeKind { Box, Cylinder };

// One solid box of a fixed object (a tray wall, a shelf board), in the owning object's frame.
struct BoxPart {
  std::string name;                          // e.g. "floor", "wall_front", "board_1"
  Pose pose = Pose::Identity();              // object_T_part (centre of the box)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full side lengths
};

// Obstacles that never move. Composite kinds (tray, shelf) are expanded by the loader into box parts and
// into the regions they carry (the tray's surface, one region per shelf level), so consumers only need
// `parts`; the kind-specific parameters are kept for writing the file back and for explanations.
enum class FixedKind { Box, Tray, Shelf };

struct TrayParams {
  double floor_thickness = 0.01;
  double wall_thickness = 0.01;
  double wall_height = 0.03;   // above the floor's top surface
  std::string region;          // name of the surface region (default: the object's name)
  int capacity = -1;           // objects allowed directly on the surface, -1 = unlimited
};

struct ShelfParams {
  double board_thickness = 0.012;            // floor, boards, top, sides and back
  std::vector<std::string> levels;           // region names, bottom level first (at least 1)
  // The open side (the entrance) faces the object's -x axis; yaw the shelf to turn it.
};

struct FixedObject {
  std::string name;
  FixedKind kind = FixedKind::Box;
  Pose pose = Pose::Identity();                   // world_T_object, centre of the outer bounding box
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // outer bounding box, full side lengths
  Rgba color{0.6f, 0.6f, 0.6f, 1.0f};
  TrayParams tray;                                // meaningful when kind == Tray
  ShelfParams shelf;                              // meaningful when kind == Shelf
  std::vector<BoxPart> parts;                     // solid geometry, filled by expand_fixed_object()
  SourceLocation where;                           // where it was declared (for messages)
};

// Features used by the stacking rule of the paper's spatial reasoning (§5): nothing big or heavy may be put
// on top of something small or light (see scene/stacking.h).
struct Features {
  bool big = false;
  bool small = false;
  bool heavy = false;
  bool light = false;
};

// Which grasps may be used (paper §5: predefined top grasps and side grasps at heights). The grasp frames
// themselves are computed from this by scene/grasps.h.
struct GraspPolicy {
  bool top = true;
  bool side = true;
  // Side-grasp heights as fractions of the object's height, measured from its bottom (0 bottom, 1 top).
  std::vector<double> side_heights{0.5};
  // Approach directions sampled around the vertical axis for a cylinder's side grasp (a box always uses
  // its four faces).
  int cylinder_side_directions = 8;
  // Top grasps also shifted across the fingers' plane, as fractions of the largest shift that keeps the
  // fingers on the top face (-1 .. 1; 0 the centred grasp): a hand lowering a box beside a taller
  // neighbour then overhangs the other side (a packed tray), not the neighbour.
  std::vector<double> top_offsets{0.0};
};

struct MovableObject {
  std::string name;
  ShapeKind shape = ShapeKind::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full sides; cylinder: (diameter, diameter, height)
  Pose pose = Pose::Identity();                    // world_T_object, centre; upright (rotation about z only)
  double mass = 0.1;                               // kg
  double friction = 1.0;                           // sliding friction coefficient (MuJoCo geom friction[0])
  Rgba color{0.8f, 0.8f, 0.8f, 1.0f};
  Features features;
  std::optional<GraspPolicy> grasps;  // overrides Problem::grasps for this object
  // What it initially rests on: "table", a fixed object's name, or a movable object's name. The loader
  // computes it from the geometry when the file does not say; validation checks it.
  std::string support = "table";
  SourceLocation where;

  double height() const { return size.z(); }
  double radius() const { return 0.5 * size.x(); }  // cylinders
};

// A named rectangle on a support surface where objects may be placed (table areas, the transfer region,
// the tray's surface, a shelf level).
struct Region {
  std::string name;
  std::string support = "table";    // "table" or the fixed object whose surface it lies on
  Pose pose = Pose::Identity();     // world_T_region: centre of the rectangle on the surface, z up
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // extent along the region's x, y
  // Free height above the surface (a shelf level's opening); objects placed here must fit under it.
  double clearance = std::numeric_limits<double>::infinity();
  int capacity = -1;                // objects allowed directly on the surface, -1 = unlimited
  bool stacking = true;             // may objects be stacked on objects resting in this region
  bool generated = false;           // created by a tray/shelf rather than declared (not written back)
  SourceLocation where;
};

// The paper's Acc = {Acc_l, Acc_r, Acc_m} (§4.1): table areas reachable by the left arm only, by the right
// arm only, and by both (the transfer zone). Each is a union of rectangles on the table.
struct Reachability {
  std::vector<Region> left;    // Acc_l
  std::vector<Region> right;   // Acc_r
  std::vector<Region> both;    // Acc_m
  bool declared = false;       // true: read from the file (and checked by tests); false: not given
};

// Joint values, chain order ABB 1, 2, 7, 3, 4, 5, 6 (as geometry::ArmConfig); fingers 0 (closed) .. 0.025 m.
// The default is the model's "home" keyframe (mjcf/yumi.xml, geometry/yumi_constants.h): both hands above
// the table, pointing down, clear of the objects.
struct RobotStart {
  std::array<double, 7> left = geometry::yumi::kHomeLeft;
  std::array<double, 7> right = geometry::yumi::kHomeRight;
  double gripper_left = geometry::yumi::kHomeGripper;
  double gripper_right = geometry::yumi::kHomeGripper;
};

// A goal literal, e.g. (on-region A tray), (on B A), (in-region C shelf2), (holding ?arm red).
//  on-region X R : X rests directly on region R's surface, its footprint inside R
//  in-region X R : X's footprint is inside R and it rests on R's surface or on objects resting in R
//  on X Y        : X rests directly on top of movable object Y
//  holding ARM X : ARM ("left", "right" or a ?variable = either arm) holds X
struct Literal {
  enum class Predicate { OnRegion, InRegion, On, Holding };
  Predicate predicate = Predicate::OnRegion;
  std::vector<std::string> args;   // in the order written
  bool negated = false;            // (not (...))
  SourceLocation where;

  std::string to_string() const;   // "(on-region A tray)"
};

struct Problem {
  std::string name;
  std::string description;
  std::string source;                 // file it was read from, "" if generated
  Table table;
  std::vector<FixedObject> fixed;
  std::vector<MovableObject> movable;
  std::vector<Region> regions;        // declared and generated (tray surface, shelf levels)
  Reachability reach;
  RobotStart start;
  GraspPolicy grasps;                 // default for every movable object
  std::vector<Literal> goal;          // conjunction

  // Lookups by name; nullptr if absent.
  const MovableObject* find_movable(const std::string& name) const;
  const FixedObject* find_fixed(const std::string& name) const;
  const Region* find_region(const std::string& name) const;
  MovableObject* find_movable(const std::string& name);
  // The grasp policy in force for one object (its override or the problem's default).
  const GraspPolicy& grasp_policy(const MovableObject& object) const;
};

const char* shape_kind_name(ShapeKind kind);        // "box" / "cylinder"
const char* fixed_kind_name(FixedKind kind);        // "box" / "tray" / "shelf"
const char* predicate_name(Literal::Predicate p);   // "on-region" / "in-region" / "on" / "holding"

}  // namespace htamp::scene
