#include "geometry/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>

#include "core/error.h"
#include "geometry/model_paths.h"

namespace htamp::geometry {
namespace {

// urdfdom reports why a document is rejected only through console_bridge's log. To put that reason into
// the InputError (instead of letting it scroll past on stderr), the log is redirected while parsing.
// console_bridge's handler is process-wide, so parses are serialized.
class LogCapture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

urdf::ModelInterfaceSharedPtr parse_capturing(const std::string& xml, std::string& messages) {
  static std::mutex console_mutex;
  std::lock_guard<std::mutex> lock(console_mutex);
  LogCapture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    console_bridge::restorePreviousOutputHandler();
    messages = e.what();
    return nullptr;
  }
  console_bridge::restorePreviousOutputHandler();
  messages = capture.text();
  return model;
}

Pose to_pose(const urdf::Pose& p) {
  Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  Pose out = Pose::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return out;
}

bool starts_with(const std::string& s, std::string_view prefix) { return s.compare(0, prefix.size(), prefix) == 0; }
bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Collision primitives of one link. See mjcf/yumi.urdf for the capsule convention ("capsule:NAME" cylinder
// plus "capsule:NAME:cap" spheres that only exist for URDF tools without capsules).
std::vector<PlacedShape> read_collision(const urdf::Link& link, const std::string& source) {
  std::vector<PlacedShape> shapes;
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) continue;
    const bool capsule = starts_with(c->name, "capsule:");
    if (capsule && ends_with(c->name, ":cap")) continue;
    PlacedShape ps;
    ps.origin = to_pose(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        ps.shape.kind = Shape::Kind::Box;
        ps.shape.dims = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        ps.shape.kind = capsule ? Shape::Kind::Capsule : Shape::Kind::Cylinder;
        ps.shape.dims = Eigen::Vector3d(cy.radius, cy.length, 0.0);
        break;
      }
      case urdf::Geometry::SPHERE: {
        if (capsule) throw InputError(SourceLocation{source}, "link '" + link.name + "': collision '" + c->name +
                                                                  "' must be a cylinder (capsule convention)");
        const auto& sp = static_cast<const urdf::Sphere&>(*c->geometry);
        ps.shape.kind = Shape::Kind::Sphere;
        ps.shape.dims = Eigen::Vector3d(sp.radius, 0.0, 0.0);
        break;
      }
      default:
        throw InputError(SourceLocation{source}, "link '" + link.name +
                                                     "': only box, cylinder, sphere and capsule collision shapes "
                                                     "are supported (meshes are not)");
    }
    shapes.push_back(ps);
  }
  return shapes;
}

JointInfo::Type joint_type(const urdf::Joint& j, const std::string& source) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE: return JointInfo::Type::Revolute;
    case urdf::Joint::PRISMATIC: return JointInfo::Type::Prismatic;
    case urdf::Joint::FIXED: return JointInfo::Type::Fixed;
    default:
      throw InputError(SourceLocation{source}, "joint '" + j.name +
                                                   "': only revolute, prismatic and fixed joints are supported");
  }
}

}  // namespace

RobotModel RobotModel::from_urdf_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(SourceLocation{path}, std::string("cannot open URDF file: ") + std::strerror(errno));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return from_urdf_string(buffer.str(), path);
}

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::string& source_name) {
  const SourceLocation where{source_name};
  std::string messages;
  const urdf::ModelInterfaceSharedPtr urdf = parse_capturing(xml, messages);
  if (!urdf || !urdf->getRoot()) {
    throw InputError(where, "not a valid URDF" + (messages.empty() ? std::string() : ": " + messages));
  }

  RobotModel m;
  // Breadth-first from the root, so link indices are already a topological order (parents first).
  std::vector<urdf::LinkConstSharedPtr> queue{urdf->getRoot()};
  for (size_t head = 0; head < queue.size(); ++head) {
    const urdf::Link& ul = *queue[head];
    LinkInfo link;
    link.name = ul.name;
    link.collision = read_collision(ul, source_name);
    const int link_idx = static_cast<int>(m.links_.size());
    if (ul.parent_joint) {
      const urdf::Joint& uj = *ul.parent_joint;
      JointInfo j;
      j.name = uj.name;
      j.type = joint_type(uj, source_name);
      j.parent_link = m.link_index(uj.parent_link_name);
      j.child_link = link_idx;
      j.origin = to_pose(uj.parent_to_joint_origin_transform);
      if (j.type != JointInfo::Type::Fixed) {
        const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
        if (axis.norm() < 1e-9) throw InputError(where, "joint '" + uj.name + "' has a zero axis");
        j.axis = axis.normalized();
        if (!uj.limits) throw InputError(where, "joint '" + uj.name + "' has no <limit>");
        j.lower = uj.limits->lower;
        j.upper = uj.limits->upper;
        j.max_velocity = uj.limits->velocity;
        j.max_effort = uj.limits->effort;
        if (!(j.lower <= j.upper)) throw InputError(where, "joint '" + uj.name + "' has lower > upper");
      }
      link.parent_joint = static_cast<int>(m.joints_.size());
      m.joints_.push_back(std::move(j));
    }
    m.links_.push_back(std::move(link));
    for (const auto& child : ul.child_links) queue.push_back(child);
  }
  m.root_link_ = 0;
  m.topo_links_.resize(m.links_.size());
  for (size_t i = 0; i < m.links_.size(); ++i) m.topo_links_[i] = static_cast<int>(i);

  // Mimic joints refer to others by name; resolve once every joint has its index.
  for (const auto& [name, uj] : urdf->joints_) {
    if (!uj->mimic) continue;
    const int j = m.joint_index(name);
    const int of = m.joint_index(uj->mimic->joint_name);
    if (j < 0) continue;  // not reachable from the root: not part of the model
    if (of < 0) throw InputError(where, "joint '" + name + "' mimics unknown joint '" + uj->mimic->joint_name + "'");
    m.joints_[j].mimic_of = of;
    m.joints_[j].mimic_multiplier = uj->mimic->multiplier;
    m.joints_[j].mimic_offset = uj->mimic->offset;
  }

  for (Arm arm : {Arm::Left, Arm::Right}) {
    const std::string sfx = arm == Arm::Left ? "_l" : "_r";
    ArmChain& chain = m.arms_[arm_index(arm)];
    chain.arm = arm;
    // Chain order is ABB 1, 2, 7, 3, 4, 5, 6 (facts §0).
    static constexpr const char* kAbbAxes[kArmDof] = {"1", "2", "7", "3", "4", "5", "6"};
    for (int k = 0; k < kArmDof; ++k) {
      const std::string name = std::string("yumi_joint_") + kAbbAxes[k] + sfx;
      const int j = m.joint_index(name);
      if (j < 0) throw InputError(where, "missing arm joint '" + name + "' (" + arm_name(arm) + " arm)");
      const JointInfo& ji = m.joints_[j];
      if (ji.type != JointInfo::Type::Revolute) throw InputError(where, "arm joint '" + name + "' must be revolute");
      if (k > 0 && ji.parent_link != m.joints_[chain.joints[k - 1]].child_link) {
        throw InputError(where, "arm joint '" + name + "' does not follow '" + m.joints_[chain.joints[k - 1]].name +
                                    "' in the chain (expected order ABB 1, 2, 7, 3, 4, 5, 6)");
      }
      chain.joints[k] = j;
      chain.lower[k] = ji.lower;
      chain.upper[k] = ji.upper;
      chain.max_velocity[k] = ji.max_velocity;
    }
    const int last = m.joints_[chain.joints[kArmDof - 1]].child_link;
    // A frame (flange, tcp) must hang off link 7 through fixed joints only.
    auto fixed_below_last = [&](const std::string& name) {
      const int l = m.link_index(name);
      if (l < 0) throw InputError(where, "missing frame '" + name + "' (" + arm_name(arm) + " arm)");
      for (int cur = l; cur != last;) {
        const int pj = m.links_[cur].parent_joint;
        if (pj < 0) throw InputError(where, "frame '" + name + "' is not below link '" + m.links_[last].name + "'");
        if (m.joints_[pj].type != JointInfo::Type::Fixed) {
          throw InputError(where, "frame '" + name + "' must be attached to '" + m.links_[last].name +
                                      "' by fixed joints only");
        }
        cur = m.joints_[pj].parent_link;
      }
      return l;
    };
    chain.flange_link = fixed_below_last("yumi_flange" + sfx);
    chain.tcp_link = fixed_below_last("yumi_tcp" + sfx);

    // Fingers are optional (a model without a gripper still has an arm), but if present must be prismatic.
    const std::string side = arm == Arm::Left ? "l" : "r";
    const int f0 = m.joint_index("gripper_" + side + "_joint");
    const int f1 = m.joint_index("gripper_" + side + "_joint_m");
    for (int f : {f0, f1}) {
      if (f >= 0 && m.joints_[f].type != JointInfo::Type::Prismatic) {
        throw InputError(where, "finger joint '" + m.joints_[f].name + "' must be prismatic");
      }
    }
    if (f1 >= 0 && (f0 < 0 || m.joints_[f1].mimic_of != f0)) {
      throw InputError(where, "finger joint 'gripper_" + side + "_joint_m' must mimic 'gripper_" + side + "_joint'");
    }
    chain.finger_joints = {f0, f1};

    // Every link below joint 1 moves with this arm; indices ascend, so the list is topological.
    const int first = m.joints_[chain.joints[0]].child_link;
    chain.links.clear();
    for (int l = 0; l < static_cast<int>(m.links_.size()); ++l) {
      for (int cur = l; cur >= 0;) {
        if (cur == first) {
          chain.links.push_back(l);
          break;
        }
        const int pj = m.links_[cur].parent_joint;
        cur = pj < 0 ? -1 : m.joints_[pj].parent_link;
      }
    }

    // The arm base (joint 1's parent, the body) must be fixed to the world: FK starts from a constant.
    Pose world_T_base = Pose::Identity();
    for (int cur = m.joints_[chain.joints[0]].parent_link; m.links_[cur].parent_joint >= 0;) {
      const JointInfo& pj = m.joints_[m.links_[cur].parent_joint];
      if (pj.type != JointInfo::Type::Fixed) {
        throw InputError(where, "the " + std::string(arm_name(arm)) + " arm's base must be fixed to the root, but '" +
                                    pj.name + "' moves");
      }
      world_T_base = pj.origin * world_T_base;
      cur = pj.parent_link;
    }
    chain.world_T_base = world_T_base;
  }
  return m;
}

std::string RobotModel::default_urdf_path() { return geometry::default_urdf_path(); }

int RobotModel::link_index(std::string_view name) const {
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::joint_index(std::string_view name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace htamp::geometry
