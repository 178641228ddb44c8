// Numbers of the YuMi set-up that other layers need without loading a model: the table of mjcf/yumi.xml,
// the reachable workspace on it, gripper and TCP dimensions, and the home configuration.
// They mirror mjcf/yumi.urdf and mjcf/yumi.xml; tests/geometry checks that the files agree with them.
#pragma once

#include <array>

namespace htamp::geometry::yumi {

// ---- world layout (metres, world frame; z = 0 is the floor the robot's feet stand on) ----
constexpr double kBodyHeight = 0.1;  // world -> yumi_body is +0.1 m in z (facts §5)
// The table: a box in front of the robot's feet, its top at body-frame z = 0, where WRS puts the table surface.
constexpr double kTableTopZ = 0.1;
constexpr double kTableMinX = 0.16, kTableMaxX = 0.76;
constexpr double kTableMinY = -0.5, kTableMaxY = 0.5;
// Where objects should go so both arms reach them with top-down grasps at any yaw (TCP z from the table top
// up to 0.3 m above it; IK-checked on a 5 cm grid, ignoring collisions). Each arm alone reaches further
// to its own side (left up to y = +0.45, right down to y = -0.45).
constexpr double kWorkspaceMinX = 0.25, kWorkspaceMaxX = 0.50;
constexpr double kWorkspaceMinY = -0.30, kWorkspaceMaxY = 0.30;

// ---- gripper (facts §7) ----
constexpr double kFlangeOffset = 0.007;     // link_7 -> flange (ABB tool0) along z, then rotated pi about z
constexpr double kTcpOffset = 0.1142;       // flange -> TCP along flange z (ABB tooldata)
constexpr double kFingerStroke = 0.025;     // per finger; opening gap = 2 * finger value
constexpr double kMaxGripperGap = 2 * kFingerStroke;
constexpr double kGripperForce = 20.0;      // N, the one gripper servo's force limit (yumi.xml); 10 N per jaw
constexpr double kFingerStartZ = 0.0837;    // finger span along flange z ...
constexpr double kFingerEndZ = 0.1359;      // ... to the fingertips
constexpr double kFingerThickness = 0.0109, kFingerWidth = 0.0212, kFingerLength = 0.0522;
constexpr double kGripperMass = 0.215;      // kg with fingers (ABB tooldata)

// ---- MuJoCo model layout (mjcf/yumi.xml) ----
// qpos order: left arm (chain order ABB 1, 2, 7, 3, 4, 5, 6), left fingers (gripper_l_joint, gripper_l_joint_m),
// right arm, right fingers; objects a scene adds come after these. Actuators: the same without the mimic
// fingers (one servo per gripper, the second finger coupled to the first by an equality).
constexpr int kRobotQpos = 18;
constexpr int kRobotActuators = 16;

// ---- home configuration (keyframe "home" in yumi.xml): both arms in front, grippers pointing down over
// (0.38, +-0.2, 0.35), elbows out. Chain order, radians. ----
constexpr std::array<double, 7> kHomeLeft = {-0.4097, -0.7202, 0.8294, 0.8249, -1.4927, -0.7577, -1.0216};
constexpr std::array<double, 7> kHomeRight = {0.4075, -0.7209, -0.8301, 0.8248, 1.4920, -0.7591, 1.0218};
constexpr double kHomeGripper = 0.02;       // per finger

}  // namespace htamp::geometry::yumi
