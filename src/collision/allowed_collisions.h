// Which pairs of robot links are never checked against each other: the allowed-collision matrix.
//
// A pair is allowed when checking it could only ever report contact that exists by construction:
//   - links joined by a joint, or rigidly fixed to each other (through fixed joints), and their direct
//     neighbours across one moving joint;
//   - links of the same gripper (hand and fingers touch each other when the gripper closes);
//   - pairs in contact at a reference state (the home postures), where the model's primitives overlap;
//   - pairs in contact in nearly every random sample (overlapping by construction, whatever the joints do).
// Everything else (arm–arm, arm–body, and links of one arm two or more joints apart) is checked.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/robot_model.h"

namespace htamp::collision {

// Symmetric link-by-link boolean matrix over RobotModel::links() indices.
class AllowedCollisions {
 public:
  AllowedCollisions() = default;
  explicit AllowedCollisions(int num_links) : n_(num_links), bits_(static_cast<size_t>(num_links) * num_links, 0) {}

  int size() const { return n_; }
  void allow(int a, int b) {
    bits_[static_cast<size_t>(a) * n_ + b] = 1;
    bits_[static_cast<size_t>(b) * n_ + a] = 1;
  }
  bool allowed(int a, int b) const { return a == b || bits_[static_cast<size_t>(a) * n_ + b] != 0; }
  int allowed_pair_count() const;  // unordered pairs a < b that are allowed

 private:
  int n_ = 0;
  std::vector<uint8_t> bits_;
};

// The model's home (keyframe "home" of mjcf/yumi.xml, geometry/yumi_constants.h): both grippers pointing down
// over the table, fingers at kHomeGripper.
geometry::RobotState yumi_home_state();
// ABB's folded posture, hands tucked in front of the body, grippers open: axes 1..7 = 0, -130, 30, 0, 40, 0,
// +-135 degrees (scene::RobotStart's default start).
geometry::RobotState abb_folded_state();

// The links an arm's gripper consists of: the flange link and everything below it (hand, fingers).
std::vector<int> gripper_links(const geometry::RobotModel& model, geometry::Arm arm);

// Pairs allowed by the kinematic structure alone (joints, fixed groups, gripper-internal pairs).
AllowedCollisions structural_allowed_collisions(const geometry::RobotModel& model);

struct AllowedCollisionOptions {
  int samples = 1000;              // random whole-robot states (uniform within joint limits)
  double always_fraction = 0.95;   // a pair colliding in at least this fraction of samples is allowed
  uint64_t seed = 1;
  double robot_padding = 0.0;      // must equal the CollisionWorld's padding the matrix is used with
  // States whose contacts are accepted as by construction; empty means {yumi_home_state(), abb_folded_state()}.
  // (In the folded posture the model's primitives of yumi_link_3_l and yumi_link_4_r touch the body.)
  std::vector<geometry::RobotState> reference_states;
};

// Structural pairs plus pairs in contact at the reference states or in almost every sample.
AllowedCollisions compute_allowed_collisions(const geometry::RobotModel& model,
                                             const AllowedCollisionOptions& options = {});

}  // namespace htamp::collision
