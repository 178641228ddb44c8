// Loading the YuMi URDF: structure of the flattened model, and clear errors for bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "core/error.h"
#include "geometry/model_paths.h"
#include "geometry/robot_model.h"

namespace htamp::geometry {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Expect an InputError whose text contains every given fragment.
template <typename F>
void expect_input_error(F&& f, std::initializer_list<std::string> fragments) {
  try {
    f();
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    for (const auto& frag : fragments) EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what();
  }
}

TEST(RobotModel, LoadsTheRepositoryModel) {
  const RobotModel m = RobotModel::from_urdf_file(RobotModel::default_urdf_path());
  EXPECT_EQ(m.links()[m.root_link()].name, "world");
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmChain& c = m.arm(arm);
    const std::string s = arm == Arm::Left ? "_l" : "_r";
    const char* abb[] = {"1", "2", "7", "3", "4", "5", "6"};
    for (int k = 0; k < kArmDof; ++k) EXPECT_EQ(m.joints()[c.joints[k]].name, std::string("yumi_joint_") + abb[k] + s);
    EXPECT_EQ(m.links()[c.flange_link].name, "yumi_flange" + s);
    EXPECT_EQ(m.links()[c.tcp_link].name, "yumi_tcp" + s);
    ASSERT_GE(c.finger_joints[0], 0);
    ASSERT_GE(c.finger_joints[1], 0);
    EXPECT_EQ(m.joints()[c.finger_joints[1]].mimic_of, c.finger_joints[0]);
    EXPECT_DOUBLE_EQ(m.joints()[c.finger_joints[0]].upper, 0.025);
    // 7 arm links, flange, tcp, two fingers.
    EXPECT_EQ(c.links.size(), 11u);
    EXPECT_NEAR(c.world_T_base.translation().z(), 0.1, 1e-12);
    // Limits of facts §4 in chain order.
    EXPECT_NEAR(c.lower[1], -2.504547, 1e-9);
    EXPECT_NEAR(c.upper[3], 1.396263, 1e-9);
    EXPECT_NEAR(c.max_velocity[6], 6.981317, 1e-9);
  }
  // Topological order: each parent before its children.
  std::vector<int> pos(m.links().size());
  for (size_t i = 0; i < m.topological_links().size(); ++i) pos[m.topological_links()[i]] = static_cast<int>(i);
  for (const JointInfo& j : m.joints()) EXPECT_LT(pos[j.parent_link], pos[j.child_link]);
}

TEST(RobotModel, CapsuleConventionGivesOneCapsule) {
  const RobotModel m = RobotModel::from_urdf_file(RobotModel::default_urdf_path());
  const LinkInfo& l2 = m.links()[m.link_index("yumi_link_2_r")];
  int capsules = 0, spheres = 0;
  for (const PlacedShape& s : l2.collision) {
    capsules += s.shape.kind == Shape::Kind::Capsule;
    spheres += s.shape.kind == Shape::Kind::Sphere;
  }
  EXPECT_EQ(capsules, 1);
  EXPECT_EQ(spheres, 0);  // the ":cap" spheres are for URDF tools only
}

TEST(RobotModel, MissingFileIsAnInputError) {
  expect_input_error([] { RobotModel::from_urdf_file("/nonexistent/yumi.urdf"); },
                     {"/nonexistent/yumi.urdf", "cannot open URDF file"});
}

TEST(RobotModel, MalformedXmlIsAnInputError) {
  expect_input_error([] { RobotModel::from_urdf_string("<robot name='x'><link name='a'></robot", "bad.urdf"); },
                     {"bad.urdf", "not a valid URDF"});
  expect_input_error([] { RobotModel::from_urdf_string("", "empty.urdf"); }, {"empty.urdf", "not a valid URDF"});
}

TEST(RobotModel, MissingArmJointIsAnInputError) {
  std::string xml = read(RobotModel::default_urdf_path());
  // Rename one joint: the chain can no longer be found.
  const std::string from = "name=\"yumi_joint_7_l\"";
  const size_t at = xml.find(from);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, from.size(), "name=\"some_other_joint\"");
  expect_input_error([&] { RobotModel::from_urdf_string(xml, "renamed.urdf"); },
                     {"renamed.urdf", "missing arm joint 'yumi_joint_7_l'"});
  expect_input_error([] { RobotModel::from_urdf_string("<robot name='x'><link name='a'/></robot>", "tiny.urdf"); },
                     {"tiny.urdf", "missing arm joint"});
}

TEST(RobotModel, ModelDirCanBePointedElsewhere) {
  set_model_dir("/some/where");
  EXPECT_EQ(RobotModel::default_urdf_path(), "/some/where/yumi.urdf");
  set_model_dir("");
  EXPECT_EQ(RobotModel::default_urdf_path(), std::string(HTAMP_SOURCE_DIR "/mjcf/yumi.urdf"));
}

}  // namespace
}  // namespace htamp::geometry
