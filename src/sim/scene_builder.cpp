#include "sim/scene_builder.h"

#include <sstream>

#include "core/error.h"
#include "geometry/model_paths.h"
#include "sim/executor.h"
#include "sim/model_loader.h"

namespace htamp::sim {
namespace {

using scene::FixedObject;
using scene::MovableObject;
using scene::Pose;
using scene::Problem;

// Contact parameters of the objects. Stiffer than MuJoCo's default (solref 0.02) so that stacks do not sink
// and a squeezed object does not creep out of the fingers; the time constant stays >= 2 timesteps, which
// MuJoCo needs for a stable constraint. condim 3: a contact takes the larger condim of its two geoms, so
// contacts with the finger pads (condim 4 in the robot file) keep the torsional friction that stops a
// grasped object swinging about the fingers' axis, while the many resting contacts stay cheaper.
constexpr const char* kObjectContact = R"(condim="3" solref="0.005 1" solimp="0.95 0.99 0.001")";

std::string xyz(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(9);
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

std::string quat(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  std::ostringstream s;
  s.precision(12);
  s << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  return s.str();
}

std::string rgba(const scene::Rgba& c) {
  std::ostringstream s;
  s << c[0] << " " << c[1] << " " << c[2] << " " << c[3];
  return s.str();
}

std::string xml_escape(const std::string& in) {
  std::string out;
  for (char c : in) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void write_fixed(std::ostream& x, const FixedObject& f) {
  x << "    <body name=\"" << xml_escape(f.name) << "\" pos=\"" << xyz(f.pose.translation()) << "\" quat=\""
    << quat(f.pose.linear()) << "\">\n";
  for (const scene::BoxPart& part : f.parts) {
    x << "      <geom name=\"" << xml_escape(f.name + "/" + part.name) << "\" type=\"box\" size=\""
      << xyz(0.5 * part.size) << "\" pos=\"" << xyz(part.pose.translation()) << "\" quat=\""
      << quat(part.pose.linear()) << "\" rgba=\"" << rgba(f.color) << "\" friction=\"0.8 0.005 0.0001\" "
      << kObjectContact << "/>\n";
  }
  x << "    </body>\n";
}

// MuJoCo 2.2's box-box collider can return a bogus deep contact (measured: -0.12 m) for two boxes whose faces
// touch at exactly zero distance at some yaws, which launches the object. So each object starts a little
// above its support (more for each level of a stack) and settles onto it in the first milliseconds.
constexpr double kDropClearance = 2e-4;  // m per stack level

int stack_level(const Problem& problem, const MovableObject& o) {
  int level = 1;
  const MovableObject* below = problem.find_movable(o.support);
  while (below && level <= static_cast<int>(problem.movable.size())) {
    ++level;
    below = problem.find_movable(below->support);
  }
  return level;
}

void write_movable(std::ostream& x, const Problem& problem, const MovableObject& o) {
  const std::string name = xml_escape(o.name);
  const Eigen::Vector3d pos = o.pose.translation() + Eigen::Vector3d(0, 0, kDropClearance * stack_level(problem, o));
  x << "    <body name=\"" << name << "\" pos=\"" << xyz(pos) << "\" quat=\""
    << quat(o.pose.linear()) << "\">\n";
  x << "      <freejoint name=\"" << name << "\"/>\n";
  x << "      <geom name=\"" << name << "\" ";
  if (o.shape == scene::ShapeKind::Box) {
    x << "type=\"box\" size=\"" << xyz(0.5 * o.size) << "\"";
  } else {
    x << "type=\"cylinder\" size=\"" << o.radius() << " " << 0.5 * o.height() << "\"";
  }
  x << " mass=\"" << o.mass << "\" friction=\"" << o.friction << " 0.005 0.0001\" rgba=\"" << rgba(o.color)
    << "\" " << kObjectContact << "/>\n";
  x << "    </body>\n";
}

}  // namespace

std::string default_robot_mjcf_path() { return geometry::default_mjcf_path(); }

std::string compose_scene_mjcf(const Problem& problem, const std::string& robot_xml, const std::string& robot_source,
                               const SceneBuildOptions& options) {
  std::string xml = robot_xml;
  // The robot file's keyframe lists only the robot's qpos; with free objects added it would not compile.
  const std::size_t key_begin = xml.find("<keyframe>");
  if (key_begin != std::string::npos) {
    const std::size_t key_end = xml.find("</keyframe>", key_begin);
    if (key_end == std::string::npos) throw InputError(SourceLocation{robot_source, 0, 0}, "<keyframe> is not closed");
    xml.erase(key_begin, key_end + std::string("</keyframe>").size() - key_begin);
  }
  const std::size_t marker = xml.find("<!-- htamp:objects");
  if (marker == std::string::npos)
    throw InputError(SourceLocation{robot_source, 0, 0}, "the robot model has no \"htamp:objects\" marker");
  const std::size_t marker_end = xml.find("-->", marker);
  const std::size_t worldbody_end = xml.find("</worldbody>", marker);
  const std::size_t mujoco_end = xml.rfind("</mujoco>");
  if (marker_end == std::string::npos || worldbody_end == std::string::npos || mujoco_end == std::string::npos ||
      mujoco_end < worldbody_end)
    throw InputError(SourceLocation{robot_source, 0, 0}, "the robot model's objects marker is not inside <worldbody>");

  std::ostringstream objects;
  for (const FixedObject& f : problem.fixed) write_fixed(objects, f);
  for (const MovableObject& o : problem.movable) write_movable(objects, problem, o);

  std::ostringstream tail;
  // Friction grasps need the elliptic cone and a high impratio (measured: 14 mm slip with the default
  // pyramidal cone against 1 mm). Euler integration because the executor splits mj_step into
  // mj_step1/mj_step2 to feed the controller's bias forces, which RK4 does not allow.
  // multiccd: MuJoCo's general convex collider gives a cylinder standing on the table one contact point, and
  // the cylinders rocked and walked off the table while nothing touched them (every physics failure of the
  // clutter sweep before it was a cylinder); with several points they stand.
  tail << "  <option timestep=\"" << options.timestep
       << "\" cone=\"elliptic\" impratio=\"10\" noslip_iterations=\"" << options.noslip_iterations
       << "\" integrator=\"Euler\"><flag multiccd=\"enable\"/></option>\n";
  tail << "  <visual><global offwidth=\"" << options.offscreen_width << "\" offheight=\"" << options.offscreen_height
       << "\"/></visual>\n";
  if (options.grasp_welds && !problem.movable.empty()) {
    const RobotBinding binding = yumi_binding();
    tail << "  <equality>\n";
    for (int a = 0; a < 2; ++a)
      for (const MovableObject& o : problem.movable)
        tail << "    <weld name=\"" << xml_escape(grasp_weld_name(a, o.name)) << "\" body1=\""
             << binding.arm[a].hand_body << "\" body2=\"" << xml_escape(o.name) << "\" active=\"false\"/>\n";
    tail << "  </equality>\n";
  }
  // Insert from the back so the earlier offsets stay valid.
  xml.insert(mujoco_end, tail.str());
  xml.replace(marker, marker_end + 3 - marker, "<!-- objects of problem " + xml_escape(problem.name) + " -->\n" + objects.str());
  return xml;
}

SceneIndex index_scene(const mjModel* m, const Problem& problem) {
  SceneIndex index;
  for (const MovableObject& o : problem.movable) {
    const int body = mj_name2id(m, mjOBJ_BODY, o.name.c_str());
    const int geom = mj_name2id(m, mjOBJ_GEOM, o.name.c_str());
    if (body < 0 || geom < 0) throw InputError("the MuJoCo scene has no object '" + o.name + "'");
    index.movable_body.push_back(body);
    index.movable_geom.push_back(geom);
  }
  for (const FixedObject& f : problem.fixed) {
    const int body = mj_name2id(m, mjOBJ_BODY, f.name.c_str());
    if (body < 0) throw InputError("the MuJoCo scene has no fixed object '" + f.name + "'");
    std::vector<int> geoms;
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] == body) geoms.push_back(g);
    index.fixed_geoms.push_back(geoms);
  }
  // The robot file names its table top "table" (a geom, or a body whose geoms form the table) and its
  // floor "floor".
  auto named_geoms = [&](const char* name) {
    std::vector<int> geoms;
    const int g = mj_name2id(m, mjOBJ_GEOM, name);
    if (g >= 0) geoms.push_back(g);
    const int body = mj_name2id(m, mjOBJ_BODY, name);
    for (int k = 0; body >= 0 && k < m->ngeom; ++k)
      if (m->geom_bodyid[k] == body && k != g) geoms.push_back(k);
    return geoms;
  };
  index.table_geoms = named_geoms("table");
  index.floor_geoms = named_geoms("floor");
  if (index.table_geoms.empty()) throw InputError("the robot model has no geom or body named 'table'");
  return index;
}

BuiltScene build_scene(const Problem& problem, const SceneBuildOptions& options) {
  const std::string robot_path = options.robot_mjcf_path.empty() ? default_robot_mjcf_path() : options.robot_mjcf_path;
  BuiltScene built;
  built.xml = compose_scene_mjcf(problem, read_text_file(robot_path), robot_path, options);
  built.model = compile_mjcf({"htamp_scene.xml", built.xml}, {},
                             problem.source.empty() ? "scene of problem '" + problem.name + "'" : problem.source);
  built.index = index_scene(built.model.get(), problem);
  return built;
}

void apply_robot_start(const mjModel* m, mjData* d, const Problem& problem, const RobotBinding& binding) {
  const ResolvedRobot robot = resolve_robot(m, binding);
  const std::array<double, 7>* arms[2] = {&problem.start.left, &problem.start.right};
  const double grippers[2] = {problem.start.gripper_left, problem.start.gripper_right};
  for (int a = 0; a < 2; ++a) {
    const ResolvedArm& ra = robot.arm[a];
    for (std::size_t j = 0; j < ra.qpos.size() && j < 7; ++j) d->qpos[ra.qpos[j]] = (*arms[a])[j];
    for (int q : ra.finger_qpos) d->qpos[q] = grippers[a];
    for (std::size_t j = 0; j < ra.joint.size(); ++j) d->ctrl[ra.actuator[j]] = d->qpos[ra.qpos[j]];
    for (int act : ra.finger_actuator) d->ctrl[act] = grippers[a];
  }
  mj_forward(m, d);
}

}  // namespace htamp::sim
