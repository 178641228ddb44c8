// A straight TCP line (approach, lift, descend, retreat) as a chain of IK solutions, each seeded by the
// previous one so the arm follows the line on one branch, with what every waypoint touches.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/ik.h"
#include "reasoning/contacts.h"

namespace htamp::reasoning {

struct TcpLineRequest {
  Arm arm = Arm::Left;
  ArmConfig start = ArmConfig::Zero();  // the arm at `from`
  Pose from = Pose::Identity(), to = Pose::Identity();
  double step = 0.01;                   // m between waypoints
  double opening = 0.0;                 // fingers during the line
  bool with_held = false;               // check what the arm holds
  std::string ignore;                   // object whose contacts do not count
  uint64_t seed = 0;
};

struct TcpLine {
  bool kinematic = false;          // IK followed the whole line continuously
  std::vector<ArmConfig> path;     // start .. end (complete only when kinematic)
  Contacts contacts;               // union over the waypoints after the start
};

TcpLine tcp_line(const geometry::IkSolver& ik, scene::CollisionScene& scene, const TcpLineRequest& request);
// The same line in two parts: the IK chain alone (no contacts: it depends on no object), and what the
// chain's waypoints after the start touch in the scene as it stands.
TcpLine tcp_chain(const geometry::IkSolver& ik, const TcpLineRequest& request);
Contacts line_contacts(scene::CollisionScene& scene, const TcpLineRequest& request, const std::vector<ArmConfig>& path);

}  // namespace htamp::reasoning
