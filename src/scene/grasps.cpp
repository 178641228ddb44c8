#include "scene/grasps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace htamp::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A TCP frame from its approach (z) and closing (x) directions, both unit and orthogonal.
Pose tcp_frame(const Eigen::Vector3d& position, const Eigen::Vector3d& approach, const Eigen::Vector3d& closing) {
  Pose p = Pose::Identity();
  p.linear().col(0) = closing;
  p.linear().col(1) = approach.cross(closing);
  p.linear().col(2) = approach;
  p.translation() = position;
  return p;
}

std::string grasp_name(const char* kind, double fraction, double yaw, int roll) {
  char buf[64];
  const int deg = static_cast<int>(std::lround(std::fmod(yaw * 180.0 / kPi + 360.0, 360.0))) % 360;
  if (fraction < 0) std::snprintf(buf, sizeof buf, "%s_a%03d_r%d", kind, deg, roll);
  else std::snprintf(buf, sizeof buf, "%s_h%.2f_a%03d_r%d", kind, fraction, deg, roll);
  return buf;
}

// How far behind the near face the TCP goes, given the object's depth along the approach.
double tcp_depth(double depth, const GripperGeometry& g) { return std::min(0.5 * depth, g.tcp_depth); }

// Object widths/depths across a horizontal direction at yaw `a` (object frame): for a box only the face
// normals are used, so the width is the other side; for a cylinder the diameter.
struct Direction {
  double yaw;     // approach direction's yaw in the object frame (the approach points from the gripper in)
  double depth;   // object extent along the approach
  double width;   // object extent along the closing direction
};

std::vector<Direction> side_directions(const MovableObject& o, const GraspPolicy& policy) {
  std::vector<Direction> out;
  if (o.shape == ShapeKind::Box) {
    // Approach along +x, +y, -x, -y of the object (approach yaw 0, 90, 180, 270 degrees).
    for (int k = 0; k < 4; ++k) {
      const bool along_x = k % 2 == 0;
      out.push_back({k * 0.5 * kPi, along_x ? o.size.x() : o.size.y(), along_x ? o.size.y() : o.size.x()});
    }
  } else {
    const int n = std::max(1, policy.cylinder_side_directions);
    for (int k = 0; k < n; ++k) out.push_back({2 * kPi * k / n, o.size.x(), o.size.x()});
  }
  return out;
}

}  // namespace

Pose Grasp::object_T_pregrasp() const {
  return object_T_tcp * Eigen::Translation3d(0, 0, -pregrasp_distance);
}

bool graspable_width(double width, const GripperGeometry& g) {
  return width >= g.min_width && width <= 2 * g.max_opening - g.width_margin;
}

std::vector<Grasp> object_grasps(const MovableObject& o, const GraspPolicy& policy, const GripperGeometry& g) {
  std::vector<Grasp> out;
  const double h = o.height();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  auto make = [&](Grasp::Kind kind, const std::string& name, const Pose& tcp, double width, double height) {
    Grasp grasp;
    grasp.kind = kind;
    grasp.name = name;
    grasp.object_T_tcp = tcp;
    grasp.width = width;
    grasp.opening = std::min(g.max_opening, 0.5 * width + g.opening_slack);
    grasp.height = height;
    grasp.pregrasp_distance = g.pregrasp_distance;
    out.push_back(grasp);
  };

  if (policy.top) {
    // Straight down; fingers close along the object's x (yaw 0) or y (yaw 90); both rolls of the hand.
    const int n = o.shape == ShapeKind::Box ? 2 : 4;
    for (int k = 0; k < n; ++k) {
      const double yaw = k * kPi / n;
      const Eigen::Vector3d closing(std::cos(yaw), std::sin(yaw), 0);
      const double width = o.shape == ShapeKind::Box ? (k % 2 == 0 ? o.size.x() : o.size.y()) : o.size.x();
      if (!graspable_width(width, g)) continue;
      // Across the fingers' plane: the top face's half extent less the fingers' half width.
      const Eigen::Vector3d across(-std::sin(yaw), std::cos(yaw), 0);
      const double across_half = 0.5 * (o.shape == ShapeKind::Box ? (k % 2 == 0 ? o.size.y() : o.size.x()) : 0.0);
      const double max_shift = std::max(0.0, across_half - g.finger_half_width);
      std::vector<double> shifts;
      for (double f : policy.top_offsets) {
        const double d = f * max_shift;
        if (std::none_of(shifts.begin(), shifts.end(), [&](double u) { return std::abs(u - d) < 1e-6; })) shifts.push_back(d);
      }
      for (double d : shifts) {
        const Eigen::Vector3d position = Eigen::Vector3d(0, 0, 0.5 * h - tcp_depth(h, g)) + d * across;
        for (int roll = 0; roll < 2; ++roll) {
          const Eigen::Vector3d x = roll == 0 ? closing : Eigen::Vector3d(-closing);
          std::string name = grasp_name("top", -1, yaw, roll);
          if (d != 0) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "_s%+.0fmm", 1000 * d);
            name += buf;
          }
          make(Grasp::Kind::Top, name, tcp_frame(position, -up, x), width, position.z() + 0.5 * h);
          out.back().shift = d;
        }
      }
    }
  }

  if (policy.side) {
    // The TCP height must keep the gripper body off the support surface and the fingers on the object.
    const double lowest = g.body_half_height + g.clearance;
    const double highest = h - g.finger_half_width;
    std::vector<double> used_heights;
    for (double fraction : policy.side_heights) {
      // Heights outside the band are moved into it (a short object is held as low as the body allows);
      // a band that is empty means the object is too short for any side grasp.
      if (lowest > highest) break;
      const double height = std::clamp(fraction * h, lowest, highest);
      if (std::any_of(used_heights.begin(), used_heights.end(), [&](double u) { return std::abs(u - height) < 1e-9; }))
        continue;
      used_heights.push_back(height);
      for (const Direction& d : side_directions(o, policy)) {
        if (!graspable_width(d.width, g)) continue;
        const Eigen::Vector3d approach(std::cos(d.yaw), std::sin(d.yaw), 0);
        // The near face is at -depth/2 along the approach; the TCP goes tcp_depth past it.
        const Eigen::Vector3d position = approach * (-0.5 * d.depth + tcp_depth(d.depth, g)) +
                                         Eigen::Vector3d(0, 0, height - 0.5 * h);
        // Roll 0: tcp y points down (x = down × approach); roll 1: the hand turned over about the approach.
        const Eigen::Vector3d closing0 = (-up).cross(approach);
        for (int roll = 0; roll < 2; ++roll) {
          const Eigen::Vector3d x = roll == 0 ? closing0 : Eigen::Vector3d(-closing0);
          make(Grasp::Kind::Side, grasp_name("side", height / h, d.yaw, roll), tcp_frame(position, approach, x), d.width,
               height);
        }
      }
    }
  }
  return out;
}

std::vector<Grasp> object_grasps(const Problem& p, const MovableObject& o, const GripperGeometry& g) {
  return object_grasps(o, p.grasp_policy(o), g);
}

}  // namespace htamp::scene
