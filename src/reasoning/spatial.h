// Spatial reasoning (R_sp, paper section 5): a placement for an object inside a region of a support surface,
// its stable posture kept (upright, same yaw), not overlapping what is already there. The robot is not
// considered (manipulation reasoning does that).
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scene/overlap.h"
#include "scene/problem.h"

namespace htamp::reasoning {

struct Occupant {
  std::string name;
  scene::UprightSolid solid;
};

struct PlacementRequest {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // the region rectangle on the surface, world x-y
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  double surface_z = 0;                               // height of the support surface
  std::vector<Occupant> occupied;                     // footprints to stay clear of
  double gap = 0.02;                                  // at least this far from every occupant (m)
  std::vector<std::pair<Eigen::Vector2d, double>> keep_out;  // discs (centre, radius) the centre avoids
  int samples = 20;                                   // the paper's 20 sample poses
  uint64_t seed = 0;
  // When set, the object's yaw turns with its bearing from this point (an arm's shoulder): a grasp held
  // at the object keeps its direction relative to the arm wherever the object goes, so the hand comes
  // at every sample as naturally as it came at the pick.
  std::optional<Eigen::Vector2d> yaw_pivot;
  // With yaw_pivot: the turn rounded to a multiple of this (pi/2 keeps a box's footprint axes, for tight
  // regions and stacking); 0: the exact turn.
  double turn_step = 0;
  // When set, the way the hand comes from (towards this point, the arm's shoulder) must be clear of every
  // occupant: discs of hand_radius at hand_stations (m from the placement) along it. A side grasp's hand
  // and fingers stand there while placing and retreating.
  std::optional<Eigen::Vector2d> hand_from;
  double hand_radius = 0.04;
  std::vector<double> hand_stations = {0.06, 0.10, 0.14};
  // Keep the clear sample farthest from the occupants (centre distance less both bounding radii), not the
  // first, stopping at one with enough_clearance: places with room left for the objects still to come,
  // without driving every object to the region's far corners.
  bool most_clearance = false;
  double enough_clearance = 0.06;  // m
  // When set, sample centres are drawn over a rectangle of this size around `center` instead of over the
  // whole rectangle, which still bounds the footprint (a packed region: centred across its cells).
  std::optional<Eigen::Vector2d> sample_size;
};

struct PlacementResult {
  bool ok = false;
  scene::Pose pose = scene::Pose::Identity();
  std::set<std::string> colliders;  // occupants the rejected samples overlapped (when !ok)
};

// `current` is where the object stands now (its yaw is kept, or turned by yaw_pivot).
PlacementResult sample_placement(const scene::MovableObject& object, const scene::Pose& current,
                                 const PlacementRequest& request);

}  // namespace htamp::reasoning
