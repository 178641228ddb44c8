// mjcf/yumi.xml against mjcf/yumi.urdf: same kinematics (to 1e-6), same collision primitives, same limits,
// the constants of geometry/yumi_constants.h, and a stable stand-still at the home keyframe.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include "core/random.h"

#include "geometry/kinematics.h"
#include "geometry/model_paths.h"
#include "geometry/yumi_constants.h"
#include "mjcf_load.h"

namespace htamp::geometry {
namespace {

using testing::load_mjcf;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

const RobotModel& urdf() {
  static const RobotModel m = RobotModel::from_urdf_file(default_urdf_path());
  return m;
}

Pose mj_pose(const double* pos, const double* rot9) {
  Pose t = Pose::Identity();
  t.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  t.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rot9);
  return t;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(Mjcf, KinematicsAgreeWithUrdfOverRandomConfigurations) {
  const auto m = load_mjcf(default_mjcf_path());
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  Random rng(5);
  std::vector<Pose> poses;
  double max_pos = 0, max_rot = 0;
  int compared = 0;
  for (int i = 0; i < 1000; ++i) {
    RobotState s;
    for (Arm arm : {Arm::Left, Arm::Right}) {
      const ArmChain& c = urdf().arm(arm);
      for (int k = 0; k < kArmDof; ++k) s.q(arm)[k] = rng.uniform_canonical(c.lower[k], c.upper[k]);
      s.gripper[arm_index(arm)] = rng.uniform_canonical(0, yumi::kFingerStroke);
    }
    link_poses(urdf(), s, poses);
    // Same joint values into MuJoCo, by joint name (mimic fingers get the value the URDF model gives them).
    for (size_t j = 0; j < urdf().joints().size(); ++j) {
      const JointInfo& ji = urdf().joints()[j];
      if (ji.type == JointInfo::Type::Fixed) continue;
      const int id = mj_name2id(m.get(), mjOBJ_JOINT, ji.name.c_str());
      ASSERT_GE(id, 0) << ji.name;
      const Pose rel = poses[ji.parent_link].inverse() * poses[ji.child_link] ;
      double v = 0;
      if (ji.type == JointInfo::Type::Prismatic) v = (ji.origin.inverse() * rel).translation().dot(ji.axis);
      else v = Eigen::AngleAxisd((ji.origin.inverse() * rel).linear()).angle() *
               Eigen::AngleAxisd((ji.origin.inverse() * rel).linear()).axis().dot(ji.axis);
      // Recover the revolute angle from the state itself rather than the pose (no wrap ambiguity).
      for (Arm arm : {Arm::Left, Arm::Right}) {
        for (int k = 0; k < kArmDof; ++k) if (urdf().arm(arm).joints[k] == static_cast<int>(j)) v = s.q(arm)[k];
      }
      d->qpos[m->jnt_qposadr[id]] = v;
    }
    mj_kinematics(m.get(), d.get());
    for (size_t l = 0; l < urdf().links().size(); ++l) {
      const std::string& name = urdf().links()[l].name;
      int id = mj_name2id(m.get(), mjOBJ_BODY, name.c_str());
      Pose got;
      if (id >= 0) {
        got = mj_pose(d->xpos + 3 * id, d->xmat + 9 * id);
      } else if (name == "world") {
        continue;
      } else {
        // Frames that are sites in MuJoCo: yumi_tcp_X -> tcp_X (yumi_flange_X is also a site flange_X).
        ASSERT_EQ(name.rfind("yumi_tcp_", 0), 0u) << "URDF link without MJCF body or site: " << name;
        id = mj_name2id(m.get(), mjOBJ_SITE, ("tcp_" + name.substr(9)).c_str());
        ASSERT_GE(id, 0) << name;
        got = mj_pose(d->site_xpos + 3 * id, d->site_xmat + 9 * id);
      }
      max_pos = std::max(max_pos, (got.translation() - poses[l].translation()).norm());
      max_rot = std::max(max_rot, angle_between(got.linear(), poses[l].linear()));
      ++compared;
    }
    for (const char* side : {"l", "r"}) {
      const int site = mj_name2id(m.get(), mjOBJ_SITE, (std::string("flange_") + side).c_str());
      const int link = urdf().link_index(std::string("yumi_flange_") + side);
      ASSERT_GE(site, 0);
      const Pose got = mj_pose(d->site_xpos + 3 * site, d->site_xmat + 9 * site);
      max_pos = std::max(max_pos, (got.translation() - poses[link].translation()).norm());
      max_rot = std::max(max_rot, angle_between(got.linear(), poses[link].linear()));
    }
  }
  EXPECT_GE(compared, 1000 * 24);
  EXPECT_LE(max_pos, 1e-6);
  EXPECT_LE(max_rot, 1e-6);
  std::cout << "URDF vs MJCF over 1000 configurations: max position error " << max_pos << " m, max rotation error "
            << max_rot << " rad\n";
}

TEST(Mjcf, CollisionPrimitivesAgreeWithUrdf) {
  const auto m = load_mjcf(default_mjcf_path());
  for (const LinkInfo& link : urdf().links()) {
    if (link.name == "world") continue;  // MuJoCo's world body holds the floor and table, not robot geometry
    const int body = mj_name2id(m.get(), mjOBJ_BODY, link.name.c_str());
    if (body < 0) {
      EXPECT_TRUE(link.collision.empty()) << link.name;
      continue;
    }
    ASSERT_EQ(m->body_geomnum[body], static_cast<int>(link.collision.size())) << link.name;
    for (size_t i = 0; i < link.collision.size(); ++i) {
      const int g = m->body_geomadr[body] + static_cast<int>(i);
      const PlacedShape& ps = link.collision[i];
      const double* size = m->geom_size + 3 * g;
      Eigen::Quaterniond q(m->geom_quat[4 * g], m->geom_quat[4 * g + 1], m->geom_quat[4 * g + 2], m->geom_quat[4 * g + 3]);
      const Eigen::Vector3d pos(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
      EXPECT_LT((pos - ps.origin.translation()).norm(), 1e-9) << link.name << " geom " << i;
      switch (ps.shape.kind) {
        case Shape::Kind::Box:
          EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
          for (int k = 0; k < 3; ++k) EXPECT_NEAR(2 * size[k], ps.shape.dims[k], 1e-12);
          EXPECT_LT(angle_between(q.toRotationMatrix(), ps.origin.linear()), 1e-9);
          break;
        case Shape::Kind::Sphere:
          EXPECT_EQ(m->geom_type[g], mjGEOM_SPHERE);
          EXPECT_NEAR(size[0], ps.shape.dims[0], 1e-12);
          break;
        case Shape::Kind::Cylinder:
        case Shape::Kind::Capsule: {
          EXPECT_EQ(m->geom_type[g], ps.shape.kind == Shape::Kind::Capsule ? mjGEOM_CAPSULE : mjGEOM_CYLINDER);
          EXPECT_NEAR(size[0], ps.shape.dims[0], 1e-12);
          EXPECT_NEAR(2 * size[1], ps.shape.dims[1], 1e-9);
          // Round shapes: only the axis matters.
          const Eigen::Vector3d axis = q.toRotationMatrix().col(2), expected = ps.origin.linear().col(2);
          EXPECT_GT(std::abs(axis.dot(expected)), 1 - 1e-12) << link.name << " geom " << i;
          break;
        }
      }
    }
  }
}

// The active joint equality that makes `joint_id` follow `driver` with the URDF mimic's multiplier and offset.
void expect_mimic_coupling(const mjModel* m, int joint_id, const std::string& driver, const JointInfo& j) {
  const int driver_id = mj_name2id(m, mjOBJ_JOINT, driver.c_str());
  int found = 0;
  for (int e = 0; e < m->neq; ++e) {
    if (m->eq_type[e] != mjEQ_JOINT || m->eq_obj1id[e] != joint_id) continue;
    ++found;
    EXPECT_EQ(m->eq_obj2id[e], driver_id) << j.name;
    EXPECT_TRUE(m->eq_active[e]) << j.name;
    const mjtNum* poly = m->eq_data + mjNEQDATA * e;  // obj1 = poly[0] + poly[1] obj2 + ...
    EXPECT_NEAR(poly[0], j.mimic_offset, 1e-12) << j.name;
    EXPECT_NEAR(poly[1], j.mimic_multiplier, 1e-12) << j.name;
    for (int k = 2; k < 5; ++k) EXPECT_EQ(poly[k], 0.0) << j.name;
  }
  EXPECT_EQ(found, 1) << j.name << ": one joint equality expected";
}

TEST(Mjcf, LimitsAndActuatorsAgreeWithUrdf) {
  const auto m = load_mjcf(default_mjcf_path());
  EXPECT_EQ(m->nq, yumi::kRobotQpos);
  EXPECT_EQ(m->nu, yumi::kRobotActuators);
  for (const JointInfo& j : urdf().joints()) {
    if (j.type == JointInfo::Type::Fixed) continue;
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.name.c_str());
    ASSERT_GE(id, 0) << j.name;
    EXPECT_TRUE(m->jnt_limited[id]);
    EXPECT_NEAR(m->jnt_range[2 * id], j.lower, 1e-12);
    EXPECT_NEAR(m->jnt_range[2 * id + 1], j.upper, 1e-12);
    if (j.mimic_of >= 0) {
      // A mimic joint has no servo of its own: an equality couples it as the URDF says.
      EXPECT_LT(mj_name2id(m.get(), mjOBJ_ACTUATOR, j.name.c_str()), 0) << j.name;
      expect_mimic_coupling(m.get(), id, urdf().joints()[j.mimic_of].name, j);
      continue;
    }
    const int act = mj_name2id(m.get(), mjOBJ_ACTUATOR, j.name.c_str());
    ASSERT_GE(act, 0) << j.name;
    EXPECT_EQ(m->actuator_trnid[2 * act], id);
    EXPECT_NEAR(m->actuator_forcerange[2 * act + 1], j.max_effort, 1e-12);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * act], j.lower, 1e-12);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * act + 1], j.upper, 1e-12);
  }
  // Actuator order documented in yumi_constants.h: left arm (chain order), left fingers, right arm, right fingers.
  int next = 0, next_qpos = 0;
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmChain& c = urdf().arm(arm);
    for (int k = 0; k < kArmDof; ++k) {
      EXPECT_EQ(m->actuator_trnid[2 * next], mj_name2id(m.get(), mjOBJ_JOINT, urdf().joints()[c.joints[k]].name.c_str()));
      EXPECT_EQ(m->jnt_qposadr[m->actuator_trnid[2 * next]], next_qpos);
      ++next;
      ++next_qpos;
    }
    next_qpos += 2;  // both fingers
    // One servo per gripper, on the finger joint the other one mimics.
    EXPECT_EQ(m->actuator_trnid[2 * next], mj_name2id(m.get(), mjOBJ_JOINT, urdf().joints()[c.finger_joints[0]].name.c_str()));
    ++next;
  }
}

TEST(Mjcf, TableAndHomeMatchTheConstants) {
  const auto m = load_mjcf(default_mjcf_path());
  const int table = mj_name2id(m.get(), mjOBJ_GEOM, "table");
  ASSERT_GE(table, 0);
  const double* p = m->geom_pos + 3 * table;
  const double* s = m->geom_size + 3 * table;
  EXPECT_NEAR(p[2] + s[2], yumi::kTableTopZ, 1e-12);
  EXPECT_NEAR(p[0] - s[0], yumi::kTableMinX, 1e-12);
  EXPECT_NEAR(p[0] + s[0], yumi::kTableMaxX, 1e-12);
  EXPECT_NEAR(p[1] - s[1], yumi::kTableMinY, 1e-12);
  EXPECT_NEAR(p[1] + s[1], yumi::kTableMaxY, 1e-12);
  const int key = mj_name2id(m.get(), mjOBJ_KEY, "home");
  ASSERT_GE(key, 0);
  const double* q = m->key_qpos + key * m->nq;
  for (int k = 0; k < kArmDof; ++k) {
    EXPECT_DOUBLE_EQ(q[k], yumi::kHomeLeft[k]);
    EXPECT_DOUBLE_EQ(q[9 + k], yumi::kHomeRight[k]);
  }
  for (int f : {7, 8, 16, 17}) EXPECT_DOUBLE_EQ(q[f], yumi::kHomeGripper);
  // The URDF agrees on the gripper numbers.
  const ArmKinematics kin(urdf(), Arm::Left);
  const Pose flange_T_tcp = kin.flange(ArmConfig::Zero()).inverse() * kin.tcp(ArmConfig::Zero());
  EXPECT_NEAR(flange_T_tcp.translation().z(), yumi::kTcpOffset, 1e-12);
  EXPECT_DOUBLE_EQ(urdf().joints()[kin.chain().finger_joints[0]].upper, yumi::kFingerStroke);
}

TEST(Mjcf, StandsStillAtHome) {
  const auto m = load_mjcf(default_mjcf_path());
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  const int key = mj_name2id(m.get(), mjOBJ_KEY, "home");
  mj_resetDataKeyframe(m.get(), d.get(), key);
  EXPECT_GT(std::abs(m->opt.gravity[2]), 9.0);
  for (int i = 0; i < 1500; ++i) mj_step(m.get(), d.get());  // 3 s
  double drift = 0, speed = 0;
  for (int i = 0; i < m->nq; ++i) drift = std::max(drift, std::abs(d->qpos[i] - m->key_qpos[key * m->nq + i]));
  for (int i = 0; i < m->nv; ++i) speed = std::max(speed, std::abs(d->qvel[i]));
  EXPECT_LT(drift, 0.01);   // gravity sag of the position servos only
  EXPECT_LT(speed, 1e-3);   // settled
  EXPECT_EQ(d->ncon, 0);    // touching neither the table nor the floor
}

TEST(Mjcf, BadFilesGiveAClearInputError) {
  try {
    load_mjcf("/nonexistent/yumi.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/yumi.xml: cannot load MJCF"), std::string::npos) << e.what();
  }
  const std::string path = ::testing::TempDir() + "htamp_bad_yumi.xml";
  std::ofstream(path) << "<mujoco><worldbody><body name='a'></worldbody></mujoco>";
  try {
    load_mjcf(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot load MJCF"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("XML"), std::string::npos) << e.what();
  }
}

TEST(Mjcf, ObjectsCanBeInsertedAtTheMarker) {
  std::ifstream in(default_mjcf_path());
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string marker = "<!-- htamp:objects";
  const size_t at = xml.find(marker);
  ASSERT_NE(at, std::string::npos);
  ASSERT_LT(at, xml.rfind("</worldbody>"));
  xml.insert(at, "<body name='cube' pos='0.4 0 0.121'><geom type='box' size='0.02 0.02 0.02' mass='0.1'/></body>\n");
  const std::string path = ::testing::TempDir() + "htamp_composed_yumi.xml";
  std::ofstream(path) << xml;
  const auto m = load_mjcf(path);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "cube"), 0);
}

}  // namespace
}  // namespace htamp::geometry
