// Forward kinematics against numbers that do not come from the URDF file: the q = 0 joint positions of
// facts §2 (Orebro), the facts-table transforms chained by hand here with joint_3 x = -0.0405 (facts §3),
// and ABB's modified-DH geometry (facts §3, which reproduces RobotStudio's tool0 poses).
#include <gtest/gtest.h>

#include <cmath>
#include "core/random.h"

#include "geometry/kinematics.h"

namespace htamp::geometry {
namespace {

const RobotModel& model() {
  static const RobotModel m = RobotModel::from_urdf_file(RobotModel::default_urdf_path());
  return m;
}

ArmConfig random_config(const ArmChain& c, Random& rng) {
  ArmConfig q;
  for (int k = 0; k < kArmDof; ++k) q[k] = rng.uniform_canonical(c.lower[k], c.upper[k]);
  return q;
}

// R = Rz(yaw) Ry(pitch) Rx(roll), written out by hand rather than through Eigen's Euler helpers.
Eigen::Matrix3d rpy(double r, double p, double y) {
  const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p), cy = std::cos(y),
               sy = std::sin(y);
  Eigen::Matrix3d m;
  m << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return m;
}

Pose xyz_rpy(double x, double y, double z, double r, double p, double yw) {
  Pose t = Pose::Identity();
  t.linear() = rpy(r, p, yw);
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

// The joint frames at q = 0 from the facts tables (§1, §2), joint_3 x corrected to -0.0405 (§3).
std::array<Pose, kArmDof> facts_joint_frames(Arm arm) {
  const double h = M_PI / 2;
  std::array<Pose, kArmDof> rows = {
      arm == Arm::Right ? xyz_rpy(0.05355, -0.07250, 0.41492, -0.9795, -0.5682, -2.3155)
                        : xyz_rpy(0.05355, 0.07250, 0.41492, 0.9781, -0.5716, 2.3180),
      xyz_rpy(0.03, 0, 0.1, h, 0, 0),        xyz_rpy(-0.03, 0.17283, 0, -h, 0, 0),
      xyz_rpy(-0.0405, 0, 0.07873, h, -h, 0), xyz_rpy(0.0405, 0.16461, 0, -h, 0, 0),
      xyz_rpy(-0.027, 0, 0.10039, h, 0, 0),  xyz_rpy(0.027, 0.029, 0, -h, 0, 0)};
  std::array<Pose, kArmDof> out;
  Pose t = xyz_rpy(0, 0, 0.1, 0, 0, 0);  // world -> body (facts §5)
  for (int k = 0; k < kArmDof; ++k) out[k] = t = t * rows[k];
  return out;
}

TEST(Fk, FirstThreeJointsMatchTheOrebroTableAtZero) {
  // facts §2, body frame; world = body + 0.1 m in z. Joints 1, 2, 7 (chain 1..3) precede the -0.0405 change.
  const double right[3][3] = {{0.05355, -0.07250, 0.41492}, {0.11779, -0.12530, 0.47805}, {0.27557, -0.16584, 0.54311}};
  const double left[3][3] = {{0.05355, 0.07250, 0.41492}, {0.11779, 0.12521, 0.47813}, {0.27559, 0.16581, 0.54310}};
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmKinematics kin(model(), arm);
    const auto& table = arm == Arm::Right ? right : left;
    for (int k = 0; k < 3; ++k) {
      const int link = model().joints()[kin.chain().joints[k]].child_link;
      const Eigen::Vector3d p = kin.link(ArmConfig::Zero(), link).translation();
      const Eigen::Vector3d expected(table[k][0], table[k][1], table[k][2] + 0.1);
      EXPECT_LT((p - expected).norm(), 1e-3) << arm_name(arm) << " joint " << k + 1 << " at " << p.transpose();
    }
  }
}

TEST(Fk, CorrectedChainMatchesHandChainedFactsAtZero) {
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmKinematics kin(model(), arm);
    const auto expected = facts_joint_frames(arm);
    for (int k = 0; k < kArmDof; ++k) {
      const int link = model().joints()[kin.chain().joints[k]].child_link;
      const Pose got = kin.link(ArmConfig::Zero(), link);
      EXPECT_LT((got.translation() - expected[k].translation()).norm(), 1e-3) << arm_name(arm) << " joint " << k + 1;
      EXPECT_LT(Eigen::AngleAxisd(got.linear().transpose() * expected[k].linear()).angle(), 1e-3);
    }
    // Flange = link 7 + 7 mm, rotated pi about z (facts §1 row F); tcp 0.1142 m further along z (facts §7).
    const Pose flange = expected[6] * xyz_rpy(0, 0, 0.007, 0, 0, M_PI);
    EXPECT_LT((kin.flange(ArmConfig::Zero()).translation() - flange.translation()).norm(), 1e-6);
    EXPECT_LT((kin.tcp(ArmConfig::Zero()).translation() - (flange * Eigen::Vector3d(0, 0, 0.1142))).norm(), 1e-6);
  }
}

// ABB modified DH (Craig): T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i + offset_i) Tz(d_i), metres.
Pose abb_dh_tool0(const ArmConfig& q) {
  const double h = M_PI / 2;
  const double dh[kArmDof][4] = {{0, 0, 0.306, 0},          {-h, -0.030, 0, 0},    {h, 0.030, 0.2515, 0},
                                 {-h, 0.0405, 0, h},        {h, -0.0405, 0.265, 0}, {-h, 0.027, 0, 0},
                                 {h, -0.027, 0.036, 0}};
  Pose t = Pose::Identity();
  for (int i = 0; i < kArmDof; ++i) {
    t = t * Eigen::AngleAxisd(dh[i][0], Eigen::Vector3d::UnitX()) * Eigen::Translation3d(dh[i][1], 0, 0) *
        Eigen::AngleAxisd(q[i] + dh[i][3], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, dh[i][2]);
  }
  return t;
}

TEST(Fk, FlangeMatchesAbbDhOverRandomConfigurations) {
  Random rng(7);
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmKinematics kin(model(), arm);
    // The DH base sits on axis 1, 0.206 m before joint 1's frame, turned by pi about it (facts §3).
    const Pose world_T_dh = facts_joint_frames(arm)[0] * Eigen::Translation3d(0, 0, -0.206) *
                            Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ());
    for (int i = 0; i < 200; ++i) {
      const ArmConfig q = random_config(kin.chain(), rng);
      const Pose expected = world_T_dh * abb_dh_tool0(q);
      const Pose got = kin.flange(q);
      EXPECT_LT((got.translation() - expected.translation()).norm(), 1e-3);
      EXPECT_LT(Eigen::AngleAxisd(got.linear().transpose() * expected.linear()).angle(), 1e-3);
    }
  }
}

TEST(Fk, ArmHelpersAgreeWithWholeRobotLinkPoses) {
  Random rng(11);
  std::vector<Pose> all, arm_links;
  for (int i = 0; i < 50; ++i) {
    RobotState s;
    for (Arm arm : {Arm::Left, Arm::Right}) {
      s.q(arm) = random_config(model().arm(arm), rng);
      s.gripper[arm_index(arm)] = rng.uniform_canonical(0, 0.025);
    }
    link_poses(model(), s, all);
    ASSERT_EQ(all.size(), model().links().size());
    for (Arm arm : {Arm::Left, Arm::Right}) {
      const ArmKinematics kin(model(), arm);
      const double g = s.gripper[arm_index(arm)];
      kin.arm_link_poses(s.q(arm), g, arm_links);
      ASSERT_EQ(arm_links.size(), kin.chain().links.size());
      for (size_t j = 0; j < arm_links.size(); ++j) {
        const int l = kin.chain().links[j];
        EXPECT_TRUE(arm_links[j].isApprox(all[l], 1e-12)) << model().links()[l].name;
        EXPECT_TRUE(kin.link(s.q(arm), l, g).isApprox(all[l], 1e-12)) << model().links()[l].name;
      }
      EXPECT_TRUE(kin.tcp(s.q(arm)).isApprox(all[kin.chain().tcp_link], 1e-12));
      EXPECT_TRUE(kin.flange(s.q(arm)).isApprox(all[kin.chain().flange_link], 1e-12));
      // Body links come back fixed; the other arm's links are refused.
      const int body = model().link_index("yumi_body");
      EXPECT_TRUE(kin.link(s.q(arm), body).isApprox(all[body], 1e-12));
      EXPECT_THROW(kin.link(s.q(arm), model().arm(other_arm(arm)).tcp_link), std::invalid_argument);
    }
  }
}

TEST(Fk, FingersOpenSymmetrically) {
  const ArmKinematics kin(model(), Arm::Left);
  const auto& c = kin.chain();
  const int fr = model().joints()[c.finger_joints[0]].child_link;
  const int fl = model().joints()[c.finger_joints[1]].child_link;
  const ArmConfig q = ArmConfig::Zero();
  for (double open : {0.0, 0.01, 0.025}) {
    const Pose flange_T_r = kin.flange(q).inverse() * kin.link(q, fr, open);
    const Pose flange_T_l = kin.flange(q).inverse() * kin.link(q, fl, open);
    // Inner faces at x = -open and +open: the gap is 2 * open (facts §7).
    EXPECT_NEAR(flange_T_r.translation().x(), -open, 1e-12);
    EXPECT_NEAR(flange_T_l.translation().x(), open, 1e-12);
    EXPECT_NEAR(flange_T_r.translation().z(), 0.0837, 1e-12);
  }
}

// Orientation error as a rotation vector, world frame.
Eigen::Vector3d rotation_delta(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to) {
  const Eigen::AngleAxisd aa(to * from.transpose());
  return aa.angle() * aa.axis();
}

TEST(Jacobian, MatchesFiniteDifferences) {
  Random rng(3);
  const double eps = 1e-6;
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmKinematics kin(model(), arm);
    const auto& c = kin.chain();
    const int link4 = model().joints()[c.joints[3]].child_link;
    for (int i = 0; i < 100; ++i) {
      const ArmConfig q = random_config(c, rng);
      const auto jac = kin.jacobian(q);
      const auto jac4 = kin.jacobian(q, link4);
      for (int k = 0; k < kArmDof; ++k) {
        ArmConfig qp = q, qm = q;
        qp[k] += eps;
        qm[k] -= eps;
        const Pose tp = kin.tcp(qp), tm = kin.tcp(qm);
        const Eigen::Vector3d v = (tp.translation() - tm.translation()) / (2 * eps);
        const Eigen::Vector3d w = rotation_delta(tm.linear(), tp.linear()) / (2 * eps);
        EXPECT_LT((jac.block<3, 1>(0, k) - v).norm(), 1e-6);
        EXPECT_LT((jac.block<3, 1>(3, k) - w).norm(), 1e-6);
        const Pose lp = kin.link(qp, link4), lm = kin.link(qm, link4);
        EXPECT_LT((jac4.block<3, 1>(0, k) - (lp.translation() - lm.translation()) / (2 * eps)).norm(), 1e-6);
        EXPECT_LT((jac4.block<3, 1>(3, k) - rotation_delta(lm.linear(), lp.linear()) / (2 * eps)).norm(), 1e-6);
      }
    }
  }
}

TEST(Limits, WithinLimits) {
  const ArmKinematics kin(model(), Arm::Right);
  EXPECT_TRUE(kin.within_limits(ArmConfig::Zero()));
  ArmConfig q = ArmConfig::Zero();
  q[1] = 0.8;  // joint 2 (ABB 2) upper is 0.759218
  EXPECT_FALSE(kin.within_limits(q));
  q[1] = std::nan("");
  EXPECT_FALSE(kin.within_limits(q));
}

}  // namespace
}  // namespace htamp::geometry
