#include "scene/problem_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/file.h"
#include "core/yaml_reader.h"
#include "scene/fixed_objects.h"
#include "scene/goal.h"
#include "scene/overlap.h"
#include "scene/support.h"
#include "scene/validate.h"

namespace htamp::scene {

namespace {

using Reader = YamlReader;

Rgba read_color(const Reader& r, const YAML::Node& node, const std::string& what) {
  std::vector<double> v = r.numbers(node, what, 3, 4);
  for (double c : v)
    if (c < 0 || c > 1) r.fail(node, what + " components must lie in [0, 1]");
  return Rgba{float(v[0]), float(v[1]), float(v[2]), v.size() == 4 ? float(v[3]) : 1.0f};
}

Pose upright_pose(double x, double y, double z, double yaw) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}


void read_table(const Reader& r, const YAML::Node& n, Table& t) {
  r.require_map(n, "table");
  r.check_keys(n, {"center", "size", "top_z", "thickness"}, "table");
  t.where = r.at(n);
  if (n["center"]) { auto v = r.numbers(n["center"], "table center", 2, 2); t.center = {v[0], v[1]}; }
  if (n["size"]) {
    auto v = r.numbers(n["size"], "table size", 2, 2);
    if (v[0] <= 0 || v[1] <= 0) r.fail(n["size"], "table size must be positive");
    t.size = {v[0], v[1]};
  }
  if (n["top_z"]) t.top_z = r.number(n["top_z"], "table top_z");
  if (n["thickness"]) {
    t.thickness = r.number(n["thickness"], "table thickness");
    if (t.thickness <= 0) r.fail(n["thickness"], "table thickness must be positive");
  }
}

GraspPolicy read_grasps(const Reader& r, const YAML::Node& n, GraspPolicy g) {
  r.require_map(n, "grasps");
  r.check_keys(n, {"top", "side", "side_heights", "cylinder_side_directions", "top_offsets"}, "grasps");
  if (n["top"]) g.top = r.boolean(n["top"], "grasps top");
  if (n["side"]) g.side = r.boolean(n["side"], "grasps side");
  if (n["side_heights"]) {
    g.side_heights = r.numbers(n["side_heights"], "grasps side_heights", 1, 32);
    for (double h : g.side_heights)
      if (h < 0 || h > 1) r.fail(n["side_heights"], "grasps side_heights are fractions of the height, in [0, 1]");
  }
  if (n["top_offsets"]) {
    g.top_offsets = r.numbers(n["top_offsets"], "grasps top_offsets", 1, 9);
    for (double f : g.top_offsets)
      if (f < -1 || f > 1) r.fail(n["top_offsets"], "grasps top_offsets are fractions of the largest shift, in [-1, 1]");
  }
  if (n["cylinder_side_directions"]) {
    g.cylinder_side_directions = r.integer(n["cylinder_side_directions"], "grasps cylinder_side_directions");
    if (g.cylinder_side_directions < 1)
      r.fail(n["cylinder_side_directions"], "grasps cylinder_side_directions must be at least 1");
  }
  if (!g.top && !g.side) r.fail(n, "grasps: at least one of top and side must be allowed");
  return g;
}

void read_robot(const Reader& r, const YAML::Node& n, RobotStart& s) {
  r.require_map(n, "robot");
  r.check_keys(n, {"left", "right", "gripper"}, "robot");
  auto arm = [&](const char* key, std::array<double, 7>& q) {
    if (!n[key]) return;
    auto v = r.numbers(n[key], std::string("robot ") + key + " (7 joint angles, chain order 1 2 7 3 4 5 6)", 7, 7);
    std::copy(v.begin(), v.end(), q.begin());
  };
  arm("left", s.left);
  arm("right", s.right);
  if (n["gripper"]) {
    auto v = r.numbers(n["gripper"], "robot gripper (left, right finger opening in m)", 2, 2);
    s.gripper_left = v[0];
    s.gripper_right = v[1];
  }
}

Features read_features(const Reader& r, const YAML::Node& n) {
  if (!n.IsSequence()) r.fail(n, "features must be a list, e.g. [big, heavy]");
  Features f;
  for (const auto& item : n) {
    const std::string name = r.name(item, "feature");
    if (name == "big") f.big = true;
    else if (name == "small") f.small = true;
    else if (name == "heavy") f.heavy = true;
    else if (name == "light") f.light = true;
    else r.fail(item, "unknown feature '" + name + "' (known: big, small, heavy, light)");
  }
  if (f.big && f.small) r.fail(n, "an object cannot be both big and small");
  if (f.heavy && f.light) r.fail(n, "an object cannot be both heavy and light");
  return f;
}

// A position is [x, y] (resting height computed from `on`) or [x, y, z] (z of the centre, given).
struct PlannedPosition {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  bool has_z = false;
  std::string on;          // declared support, "" if none
  YAML::Node on_node;
};

PlannedPosition read_position(const Reader& r, const YAML::Node& n, const std::string& what) {
  PlannedPosition p;
  if (!n["position"]) r.fail(n, what + ": missing 'position' ([x, y] or [x, y, z])");
  auto v = r.numbers(n["position"], what + " position", 2, 3);
  p.xyz = {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
  p.has_z = v.size() == 3;
  if (n["on"]) { p.on = r.name(n["on"], what + " on"); p.on_node = n["on"]; }
  return p;
}

FixedObject read_fixed(const Reader& r, const YAML::Node& n, const Table& table) {
  r.require_map(n, "a fixed object");
  FixedObject o;
  o.where = r.at(n);
  if (!n["name"]) r.fail(n, "fixed object: missing 'name'");
  o.name = r.name(n["name"], "fixed object name");
  const std::string what = "fixed object '" + o.name + "'";
  const std::string type = n["type"] ? r.name(n["type"], what + " type") : "box";
  if (type == "box") {
    o.kind = FixedKind::Box;
    r.check_keys(n, {"name", "type", "position", "yaw", "size", "color"}, what);
  } else if (type == "tray") {
    o.kind = FixedKind::Tray;
    r.check_keys(n, {"name", "type", "position", "yaw", "size", "color", "floor_thickness", "wall_thickness",
                     "wall_height", "capacity", "region"}, what);
  } else if (type == "shelf") {
    o.kind = FixedKind::Shelf;
    r.check_keys(n, {"name", "type", "position", "yaw", "size", "color", "board_thickness", "levels"}, what);
  } else {
    r.fail(n["type"], what + ": unknown type '" + type + "' (known: box, tray, shelf)");
  }
  if (!n["size"]) r.fail(n, what + ": missing 'size'");
  if (o.kind == FixedKind::Tray) {
    TrayParams& t = o.tray;
    if (n["floor_thickness"]) t.floor_thickness = r.number(n["floor_thickness"], what + " floor_thickness");
    if (n["wall_thickness"]) t.wall_thickness = r.number(n["wall_thickness"], what + " wall_thickness");
    if (n["wall_height"]) t.wall_height = r.number(n["wall_height"], what + " wall_height");
    if (n["capacity"]) t.capacity = r.integer(n["capacity"], what + " capacity");
    if (n["region"]) t.region = r.name(n["region"], what + " region");
    auto v = r.numbers(n["size"], what + " size (outer x, y; the height follows from floor and walls)", 2, 2);
    o.size = {v[0], v[1], tray_height(t)};
  } else {
    auto v = r.numbers(n["size"], what + " size", 3, 3);
    o.size = {v[0], v[1], v[2]};
  }
  if (o.kind == FixedKind::Shelf) {
    if (n["board_thickness"]) o.shelf.board_thickness = r.number(n["board_thickness"], what + " board_thickness");
    if (!n["levels"]) r.fail(n, what + ": missing 'levels' (region names, bottom level first)");
    o.shelf.levels = r.names(n["levels"], what + " levels");
  }
  if (!(o.size.x() > 0 && o.size.y() > 0 && o.size.z() > 0)) r.fail(n["size"], what + ": size must be positive");
  if (n["color"]) o.color = read_color(r, n["color"], what + " color");
  PlannedPosition p = read_position(r, n, what);
  if (!p.on.empty() && p.on != "table") r.fail(p.on_node, what + ": fixed objects stand on the table");
  const double z = p.has_z ? p.xyz.z() : table.top_z + 0.5 * o.size.z();
  const double yaw = n["yaw"] ? r.number(n["yaw"], what + " yaw") : 0.0;
  o.pose = upright_pose(p.xyz.x(), p.xyz.y(), z, yaw);
  return o;
}

struct PendingMovable {
  MovableObject object;
  PlannedPosition position;
  double yaw = 0;
};

PendingMovable read_movable(const Reader& r, const YAML::Node& n, const GraspPolicy& default_grasps) {
  r.require_map(n, "a movable object");
  PendingMovable pm;
  MovableObject& o = pm.object;
  o.where = r.at(n);
  if (!n["name"]) r.fail(n, "movable object: missing 'name'");
  o.name = r.name(n["name"], "movable object name");
  const std::string what = "object '" + o.name + "'";
  const std::string shape = n["shape"] ? r.name(n["shape"], what + " shape") : "box";
  if (shape == "box") {
    o.shape = ShapeKind::Box;
    r.check_keys(n, {"name", "shape", "size", "position", "yaw", "on", "mass", "friction", "color", "features", "grasps"}, what);
    if (!n["size"]) r.fail(n, what + ": missing 'size' ([x, y, z], full side lengths)");
    auto v = r.numbers(n["size"], what + " size", 3, 3);
    o.size = {v[0], v[1], v[2]};
    if (!(v[0] > 0 && v[1] > 0 && v[2] > 0)) r.fail(n["size"], what + ": size must be positive");
  } else if (shape == "cylinder") {
    o.shape = ShapeKind::Cylinder;
    r.check_keys(n, {"name", "shape", "radius", "height", "position", "yaw", "on", "mass", "friction", "color", "features", "grasps"}, what);
    if (!n["radius"] || !n["height"]) r.fail(n, what + ": a cylinder needs 'radius' and 'height'");
    const double radius = r.number(n["radius"], what + " radius"), height = r.number(n["height"], what + " height");
    if (radius <= 0) r.fail(n["radius"], what + ": radius must be positive");
    if (height <= 0) r.fail(n["height"], what + ": height must be positive");
    o.size = {2 * radius, 2 * radius, height};
  } else {
    r.fail(n["shape"], what + ": unknown shape '" + shape + "' (known: box, cylinder)");
  }
  if (n["mass"]) {
    o.mass = r.number(n["mass"], what + " mass");
    if (o.mass <= 0) r.fail(n["mass"], what + ": mass must be positive");
  }
  if (n["friction"]) {
    o.friction = r.number(n["friction"], what + " friction");
    if (o.friction <= 0) r.fail(n["friction"], what + ": friction must be positive");
  }
  if (n["color"]) o.color = read_color(r, n["color"], what + " color");
  if (n["features"]) o.features = read_features(r, n["features"]);
  if (n["grasps"]) o.grasps = read_grasps(r, n["grasps"], default_grasps);
  pm.position = read_position(r, n, what);
  pm.yaw = n["yaw"] ? r.number(n["yaw"], what + " yaw") : 0.0;
  return pm;
}

Region read_region(const Reader& r, const YAML::Node& n, const std::string& what, bool placement) {
  r.require_map(n, what);
  Region g;
  g.where = r.at(n);
  if (placement) {
    r.check_keys(n, {"name", "on", "center", "size", "yaw", "capacity", "stacking", "clearance"}, what);
    if (!n["name"]) r.fail(n, what + ": missing 'name'");
    g.name = r.name(n["name"], what + " name");
  } else {
    r.check_keys(n, {"name", "center", "size", "yaw"}, what);
    if (n["name"]) g.name = r.name(n["name"], what + " name");
  }
  const std::string label = g.name.empty() ? what : "region '" + g.name + "'";
  if (!n["center"] || !n["size"]) r.fail(n, label + ": needs 'center' [x, y] and 'size' [x, y]");
  auto c = r.numbers(n["center"], label + " center", 2, 2);
  auto s = r.numbers(n["size"], label + " size", 2, 2);
  if (!(s[0] > 0 && s[1] > 0)) r.fail(n["size"], label + ": size must be positive");
  g.size = {s[0], s[1]};
  const double yaw = n["yaw"] ? r.number(n["yaw"], label + " yaw") : 0.0;
  g.pose = upright_pose(c[0], c[1], 0.0, yaw);  // z set once the support is known
  if (placement) {
    if (n["on"]) g.support = r.name(n["on"], label + " on");
    if (n["capacity"]) {
      g.capacity = r.integer(n["capacity"], label + " capacity");
      if (g.capacity < -1) r.fail(n["capacity"], label + ": capacity must be -1 (unlimited) or >= 0");
    }
    if (n["stacking"]) g.stacking = r.boolean(n["stacking"], label + " stacking");
    if (n["clearance"]) {
      g.clearance = r.number(n["clearance"], label + " clearance");
      if (g.clearance <= 0) r.fail(n["clearance"], label + ": clearance must be positive");
    }
  }
  return g;
}

// Places every movable object whose height must come from its declared support; supports may be other
// movable objects declared in any order.
void resolve_heights(const Reader& r, Problem& p, std::vector<PendingMovable>& pending, const YAML::Node& list) {
  std::vector<bool> done(pending.size(), false);
  for (size_t i = 0; i < pending.size(); ++i) {
    const PendingMovable& pm = pending[i];
    p.movable[i] = pm.object;
    p.movable[i].pose = upright_pose(pm.position.xyz.x(), pm.position.xyz.y(), pm.position.xyz.z(), pm.yaw);
    if (!pm.position.on.empty()) {
      const std::string& on = pm.position.on;
      const Region* region = p.find_region(on);
      const bool known = on == "table" || region || p.find_fixed(on) || p.find_movable(on);
      if (!known) r.fail(pm.position.on_node, "object '" + pm.object.name + "' is on unknown support '" + on + "'");
      if (on == pm.object.name) r.fail(pm.position.on_node, "object '" + on + "' cannot rest on itself");
      p.movable[i].support = region ? region->support : on;
    }
    done[i] = pm.position.has_z || pm.position.on.empty();
    if (pm.position.on.empty() && !pm.position.has_z) {
      p.movable[i].pose.translation().z() = p.table.top_z + 0.5 * pm.object.height();
      p.movable[i].support = "table";
    }
  }
  for (size_t pass = 0; pass <= pending.size(); ++pass) {
    bool progress = false;
    for (size_t i = 0; i < pending.size(); ++i) {
      if (done[i]) continue;
      const std::string& on = pending[i].position.on;
      if (const MovableObject* below = p.find_movable(on)) {
        const size_t j = static_cast<size_t>(below - p.movable.data());
        if (!done[j]) continue;
      }
      const Eigen::Vector3d xyz = p.movable[i].pose.translation();
      const double top = support_top_at(p, on, xyz.x(), xyz.y());
      if (std::isnan(top))
        r.fail(pending[i].position.on_node, "object '" + pending[i].object.name + "' is not above its support '" + on + "'");
      p.movable[i].pose.translation().z() = top + 0.5 * p.movable[i].height();
      done[i] = progress = true;
    }
    if (!progress) break;
  }
  for (size_t i = 0; i < pending.size(); ++i)
    if (!done[i]) r.fail(list[i], "object '" + pending[i].object.name + "': its supports form a cycle");
  // Objects given with a height and no support: find what they rest on ("" fails validation).
  for (size_t i = 0; i < pending.size(); ++i)
    if (pending[i].position.has_z && pending[i].position.on.empty()) p.movable[i].support = find_support(p, p.movable[i]);
}

Problem parse_problem(const YAML::Node& root, const std::string& source) {
  Reader r(source);
  Problem p;
  p.source = source;
  if (!root.IsMap()) r.fail(root, "a problem file must be a YAML mapping (name:, movable:, goal:, ...)");
  r.check_keys(root, {"name", "description", "table", "grasps", "robot", "fixed", "movable", "regions",
                      "reachability", "goal"}, "the problem");
  if (root["name"]) p.name = r.name(root["name"], "name");
  if (root["description"]) p.description = r.text(root["description"], "description");
  if (root["table"]) read_table(r, root["table"], p.table);
  if (root["grasps"]) p.grasps = read_grasps(r, root["grasps"], p.grasps);
  if (root["robot"]) read_robot(r, root["robot"], p.start);

  std::vector<Region> generated;
  if (const YAML::Node list = root["fixed"]) {
    r.require_sequence(list, "fixed");
    for (const auto& item : list) {
      p.fixed.push_back(read_fixed(r, item, p.table));
      expand_fixed_object(p.fixed.back(), generated);
    }
  }
  if (const YAML::Node list = root["regions"]) {
    r.require_sequence(list, "regions");
    for (const auto& item : list) {
      Region g = read_region(r, item, "a region", true);
      const double top = support_top_at(p, g.support, g.pose.translation().x(), g.pose.translation().y());
      if (g.support != "table" && !p.find_fixed(g.support))
        r.fail(item["on"], "region '" + g.name + "' is on unknown support '" + g.support + "' (the table or a fixed object)");
      if (std::isnan(top))
        r.fail(item, g.support == "table" ? "region '" + g.name + "' is off the table"
                                          : "region '" + g.name + "' is not over its support '" + g.support + "'");
      g.pose.translation().z() = top;
      p.regions.push_back(g);
    }
  }
  p.regions.insert(p.regions.end(), generated.begin(), generated.end());

  if (const YAML::Node reach = root["reachability"]) {
    r.require_map(reach, "reachability");
    r.check_keys(reach, {"left", "right", "both"}, "reachability");
    p.reach.declared = true;
    auto areas = [&](const char* key, std::vector<Region>& out, const char* label) {
      if (!reach[key]) return;
      r.require_sequence(reach[key], std::string("reachability ") + key);
      for (const auto& item : reach[key]) {
        Region g = read_region(r, item, std::string("a reachability area (") + label + ")", false);
        if (g.name.empty()) g.name = std::string(label) + "_" + std::to_string(out.size());
        g.pose.translation().z() = p.table.top_z;
        out.push_back(g);
      }
    };
    areas("left", p.reach.left, "acc_l");
    areas("right", p.reach.right, "acc_r");
    areas("both", p.reach.both, "acc_m");
  }

  if (const YAML::Node list = root["movable"]) {
    r.require_sequence(list, "movable");
    std::vector<PendingMovable> pending;
    for (const auto& item : list) pending.push_back(read_movable(r, item, p.grasps));
    p.movable.resize(pending.size());
    resolve_heights(r, p, pending, list);
  }

  if (const YAML::Node goal = root["goal"]) {
    if (goal.IsScalar()) {
      p.goal = parse_goal(goal.Scalar(), r.at(goal));
    } else {
      r.require_sequence(goal, "goal");
      for (const auto& item : goal) {
        auto lits = parse_goal(r.text(item, "goal literal"), r.at(item));
        p.goal.insert(p.goal.end(), lits.begin(), lits.end());
      }
    }
    p.goal = without_repeats(p.goal);
  }
  validate_problem(p);
  return p;
}

// --- writing ---------------------------------------------------------------------------------------------

// Adding 0.0 turns -0 into 0, so files do not show "-0".
double tidy(double v) { return v + 0.0; }

void flow_numbers(YAML::Emitter& out, std::initializer_list<double> values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << tidy(v);
  out << YAML::EndSeq;
}

// Colours are floats; print them with the few digits they were written with.
double tidy_color(float c) { return std::round(static_cast<double>(c) * 1e4) / 1e4; }

void write_color(YAML::Emitter& out, const Rgba& c) {
  out << YAML::Key << "color";
  flow_numbers(out, {tidy_color(c[0]), tidy_color(c[1]), tidy_color(c[2]), tidy_color(c[3])});
}

void write_grasps(YAML::Emitter& out, const GraspPolicy& g) {
  out << YAML::BeginMap;
  out << YAML::Key << "top" << YAML::Value << g.top;
  out << YAML::Key << "side" << YAML::Value << g.side;
  out << YAML::Key << "side_heights" << YAML::Value << YAML::Flow << g.side_heights;
  out << YAML::Key << "cylinder_side_directions" << YAML::Value << g.cylinder_side_directions;
  if (g.top_offsets != std::vector<double>{0.0}) out << YAML::Key << "top_offsets" << YAML::Value << YAML::Flow << g.top_offsets;
  out << YAML::EndMap;
}

void write_placement(YAML::Emitter& out, const Pose& pose) {
  const Eigen::Vector3d t = pose.translation();
  out << YAML::Key << "position";
  flow_numbers(out, {t.x(), t.y(), t.z()});
  out << YAML::Key << "yaw" << YAML::Value << tidy(yaw_of(pose));
}

void write_rect(YAML::Emitter& out, const Region& g) {
  out << YAML::Key << "center";
  flow_numbers(out, {g.pose.translation().x(), g.pose.translation().y()});
  out << YAML::Key << "size";
  flow_numbers(out, {g.size.x(), g.size.y()});
  const double yaw = yaw_of(g.pose);
  if (yaw != 0.0) out << YAML::Key << "yaw" << YAML::Value << yaw;
}

}  // namespace

Problem load_problem_string(const std::string& yaml, const std::string& source_name) {
  return parse_problem(parse_yaml(yaml, source_name), source_name);
}

Problem load_problem_file(const std::string& path) {
  return load_problem_string(read_text_file(path), path);
}

std::string write_problem_yaml(const Problem& p) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap;
  if (!p.name.empty()) out << YAML::Key << "name" << YAML::Value << p.name;
  if (!p.description.empty()) out << YAML::Key << "description" << YAML::Value << p.description;

  out << YAML::Key << "table" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "center";
  flow_numbers(out, {p.table.center.x(), p.table.center.y()});
  out << YAML::Key << "size";
  flow_numbers(out, {p.table.size.x(), p.table.size.y()});
  out << YAML::Key << "top_z" << YAML::Value << p.table.top_z;
  out << YAML::Key << "thickness" << YAML::Value << p.table.thickness;
  out << YAML::EndMap;

  out << YAML::Key << "grasps" << YAML::Value;
  write_grasps(out, p.grasps);

  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "left" << YAML::Value << YAML::Flow << std::vector<double>(p.start.left.begin(), p.start.left.end());
  out << YAML::Key << "right" << YAML::Value << YAML::Flow << std::vector<double>(p.start.right.begin(), p.start.right.end());
  out << YAML::Key << "gripper";
  flow_numbers(out, {p.start.gripper_left, p.start.gripper_right});
  out << YAML::EndMap;

  if (!p.fixed.empty()) {
    out << YAML::Key << "fixed" << YAML::Value << YAML::BeginSeq;
    for (const FixedObject& o : p.fixed) {
      out << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << o.name;
      out << YAML::Key << "type" << YAML::Value << fixed_kind_name(o.kind);
      write_placement(out, o.pose);
      out << YAML::Key << "size";
      if (o.kind == FixedKind::Tray) flow_numbers(out, {o.size.x(), o.size.y()});
      else flow_numbers(out, {o.size.x(), o.size.y(), o.size.z()});
      write_color(out, o.color);
      if (o.kind == FixedKind::Tray) {
        out << YAML::Key << "floor_thickness" << YAML::Value << o.tray.floor_thickness;
        out << YAML::Key << "wall_thickness" << YAML::Value << o.tray.wall_thickness;
        out << YAML::Key << "wall_height" << YAML::Value << o.tray.wall_height;
        out << YAML::Key << "capacity" << YAML::Value << o.tray.capacity;
        if (!o.tray.region.empty()) out << YAML::Key << "region" << YAML::Value << o.tray.region;
      } else if (o.kind == FixedKind::Shelf) {
        out << YAML::Key << "board_thickness" << YAML::Value << o.shelf.board_thickness;
        out << YAML::Key << "levels" << YAML::Value << YAML::Flow << o.shelf.levels;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }

  bool any_declared = false;
  for (const Region& g : p.regions) any_declared = any_declared || !g.generated;
  if (any_declared) {
    out << YAML::Key << "regions" << YAML::Value << YAML::BeginSeq;
    for (const Region& g : p.regions) {
      if (g.generated) continue;
      out << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << g.name;
      out << YAML::Key << "on" << YAML::Value << g.support;
      write_rect(out, g);
      if (g.capacity >= 0) out << YAML::Key << "capacity" << YAML::Value << g.capacity;
      if (!g.stacking) out << YAML::Key << "stacking" << YAML::Value << false;
      if (std::isfinite(g.clearance)) out << YAML::Key << "clearance" << YAML::Value << g.clearance;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }

  if (p.reach.declared) {
    out << YAML::Key << "reachability" << YAML::Value << YAML::BeginMap;
    auto areas = [&](const char* key, const std::vector<Region>& list) {
      out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
      for (const Region& g : list) {
        out << YAML::BeginMap;
        out << YAML::Key << "name" << YAML::Value << g.name;
        write_rect(out, g);
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    };
    areas("left", p.reach.left);
    areas("right", p.reach.right);
    areas("both", p.reach.both);
    out << YAML::EndMap;
  }

  if (!p.movable.empty()) {
    out << YAML::Key << "movable" << YAML::Value << YAML::BeginSeq;
    for (const MovableObject& o : p.movable) {
      out << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << o.name;
      out << YAML::Key << "shape" << YAML::Value << shape_kind_name(o.shape);
      if (o.shape == ShapeKind::Box) {
        out << YAML::Key << "size";
        flow_numbers(out, {o.size.x(), o.size.y(), o.size.z()});
      } else {
        out << YAML::Key << "radius" << YAML::Value << o.radius();
        out << YAML::Key << "height" << YAML::Value << o.height();
      }
      write_placement(out, o.pose);
      out << YAML::Key << "on" << YAML::Value << o.support;
      out << YAML::Key << "mass" << YAML::Value << o.mass;
      if (o.friction != 1.0) out << YAML::Key << "friction" << YAML::Value << o.friction;
      write_color(out, o.color);
      std::vector<std::string> features;
      if (o.features.big) features.push_back("big");
      if (o.features.small) features.push_back("small");
      if (o.features.heavy) features.push_back("heavy");
      if (o.features.light) features.push_back("light");
      if (!features.empty()) out << YAML::Key << "features" << YAML::Value << YAML::Flow << features;
      if (o.grasps) {
        out << YAML::Key << "grasps" << YAML::Value;
        write_grasps(out, *o.grasps);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }

  if (!p.goal.empty()) {
    out << YAML::Key << "goal" << YAML::Value << YAML::BeginSeq;
    for (const Literal& l : p.goal) out << l.to_string();
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace htamp::scene
