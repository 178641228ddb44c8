// Basic geometric vocabulary shared by every layer that reasons about the robot or the scene.
#pragma once

#include <Eigen/Geometry>
#include <string_view>

namespace htamp::geometry {

// A rigid transform; "a_T_b" style names read "pose of b in frame a".
using Pose = Eigen::Isometry3d;

enum class Arm : int { Left = 0, Right = 1 };
constexpr int kArmDof = 7;                     // joints per arm, chain order ABB 1, 2, 7, 3, 4, 5, 6
using ArmConfig = Eigen::Matrix<double, kArmDof, 1>;  // radians, chain order

const char* arm_name(Arm arm);            // "left" / "right"
Arm parse_arm(std::string_view name);     // "left"/"l"/"right"/"r"; throws htamp::InputError otherwise
constexpr Arm other_arm(Arm arm) { return arm == Arm::Left ? Arm::Right : Arm::Left; }
constexpr int arm_index(Arm arm) { return static_cast<int>(arm); }
constexpr Arm arm_of(int index) { return index == 0 ? Arm::Left : Arm::Right; }  // arm_index's inverse

// A collision/visual primitive in its own frame (z is the axis of cylinders and capsules).
struct Shape {
  enum class Kind { Box, Cylinder, Capsule, Sphere };
  Kind kind = Kind::Box;
  // Box: full side lengths (x, y, z). Cylinder, Capsule: (radius, length along z of the straight part, 0).
  // Sphere: (radius, 0, 0). Metres.
  Eigen::Vector3d dims = Eigen::Vector3d::Zero();
};

// A shape placed in some owning frame (a link, an object, the world).
struct PlacedShape {
  Shape shape;
  Pose origin = Pose::Identity();  // owner_T_shape
};

// Joint values of the whole robot: both arms and both grippers.
struct RobotState {
  ArmConfig arm[2] = {ArmConfig::Zero(), ArmConfig::Zero()};  // indexed by arm_index()
  double gripper[2] = {0.0, 0.0};  // opening per finger, metres, 0 (closed) .. 0.025 (open)

  ArmConfig& q(Arm a) { return arm[arm_index(a)]; }
  const ArmConfig& q(Arm a) const { return arm[arm_index(a)]; }
};

}  // namespace htamp::geometry
