// Exact interpenetration tests for the scene's solids. Every solid in a problem is an upright prism: a
// footprint (a yawed rectangle or a disc) extruded over a z interval — movable boxes and cylinders stand
// upright and fixed objects only yaw — so two solids interpenetrate exactly when their z intervals and
// their footprints both overlap. Touching (resting contact, walls flush) is not overlap: each test demands
// more than `tolerance` of penetration.
#pragma once

#include <Eigen/Core>

#include "scene/problem.h"

namespace htamp::scene {

struct UprightSolid {
  bool disc = false;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double yaw = 0;                                   // rectangle only
  Eigen::Vector2d half = Eigen::Vector2d::Zero();   // rectangle half extents
  double radius = 0;                                // disc only
  double z_min = 0, z_max = 0;
};

UprightSolid solid_of(const MovableObject& object);
UprightSolid solid_of(const FixedObject& object, const BoxPart& part);
// A movable object's solid if it stood at `world_T_object` instead (e.g. a candidate placement).
UprightSolid solid_at(const MovableObject& object, const Pose& world_T_object);

// True when the two footprints' interiors intersect by more than `tolerance`.
bool footprints_overlap(const UprightSolid& a, const UprightSolid& b, double tolerance);
// True when the two solids interpenetrate by more than `tolerance` (in z and in the footprint).
bool solids_overlap(const UprightSolid& a, const UprightSolid& b, double tolerance);
// True when the footprint of `solid` lies inside the rectangle `world_T_rect` of full size `size`, with
// `tolerance` of slack.
bool footprint_inside(const UprightSolid& solid, const Pose& world_T_rect, const Eigen::Vector2d& size,
                      double tolerance);
// True when the point (x, y) lies inside the rectangle.
bool point_inside(const Eigen::Vector2d& xy, const Pose& world_T_rect, const Eigen::Vector2d& size, double tolerance);

// Yaw of an upright pose (rotation about world z).
double yaw_of(const Pose& pose);
// True when the pose's z axis is the world's (upright), within `tolerance` radians.
bool is_upright(const Pose& pose, double tolerance = 1e-6);

}  // namespace htamp::scene
