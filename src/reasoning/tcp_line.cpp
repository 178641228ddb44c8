#include "reasoning/tcp_line.h"

#include <algorithm>
#include <cmath>

namespace htamp::reasoning {

TcpLine tcp_line(const geometry::IkSolver& ik, scene::CollisionScene& scene, const TcpLineRequest& r) {
  TcpLine out = tcp_chain(ik, r);
  out.contacts = line_contacts(scene, r, out.path);
  return out;
}

Contacts line_contacts(scene::CollisionScene& scene, const TcpLineRequest& r, const std::vector<ArmConfig>& path) {
  Contacts c;
  for (size_t i = 1; i < path.size(); ++i) c.merge(arm_contacts(scene, r.arm, path[i], r.opening, r.with_held, r.ignore));
  return c;
}

TcpLine tcp_chain(const geometry::IkSolver& ik, const TcpLineRequest& r) {
  TcpLine out;
  const double length = (r.to.translation() - r.from.translation()).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / r.step - 1e-9)));
  const Eigen::Quaterniond qa(r.from.linear()), qb(r.to.linear());
  out.path.push_back(r.start);
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    geometry::IkRequest req;
    req.target = Pose::Identity();
    req.target.linear() = qa.slerp(s, qb).toRotationMatrix();
    req.target.translation() = (1 - s) * r.from.translation() + s * r.to.translation();
    req.preferred = out.path.back();
    req.max_attempts = 1;  // continuation only: a restart elsewhere would leave the line's branch
    req.seed = r.seed + static_cast<uint64_t>(i);
    const geometry::IkResult res = ik.solve(req);
    if (!res.ok()) return out;
    const ArmConfig& q = res.solutions.front();
    if ((q - out.path.back()).cwiseAbs().maxCoeff() > 0.25) return out;  // jumped to another branch
    out.path.push_back(q);
  }
  out.kinematic = true;
  return out;
}

}  // namespace htamp::reasoning
