#include "scene/validate.h"

#include <cmath>
#include <map>
#include <sstream>

#include "scene/fixed_objects.h"
#include "scene/overlap.h"
#include "scene/stacking.h"
#include "scene/support.h"

namespace htamp::scene {

namespace {

[[noreturn]] void fail(const SourceLocation& where, const std::string& what) { throw InputError(where, what); }

constexpr double kMaxObjectSize = 1.0;   // m, any side of a movable object
constexpr double kMaxObjectMass = 50.0;  // kg
constexpr double kMaxFriction = 10.0;
constexpr double kMaxFixedHeight = 3.0;  // m

std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Names appear in s-expression goals, so they must be plain symbols.
void check_name(const std::string& name, const SourceLocation& where, const std::string& what) {
  if (name.empty()) fail(where, what + ": empty name");
  if (name[0] == '?') fail(where, what + " '" + name + "': names may not start with '?' (that marks a variable)");
  for (char c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    if (!ok) fail(where, what + " '" + name + "': names may only use letters, digits, '_', '-' and '.'");
  }
}

UprightSolid footprint_of(const Region& g) {
  UprightSolid rect;
  rect.center = g.pose.translation().head<2>();
  rect.yaw = yaw_of(g.pose);
  rect.half = 0.5 * g.size;
  return rect;
}

Pose table_pose(const Table& t) {
  Pose w = Pose::Identity();
  w.translation() = Eigen::Vector3d(t.center.x(), t.center.y(), t.top_z);
  return w;
}

std::string list_names(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

void check_names(const Problem& p) {
  std::map<std::string, SourceLocation> objects;
  auto add_object = [&](const std::string& name, const SourceLocation& where, const std::string& what) {
    check_name(name, where, what);
    if (name == "table") fail(where, what + " 'table': the name is reserved for the table");
    auto [it, inserted] = objects.emplace(name, where);
    if (!inserted) fail(where, "duplicate object name '" + name + "' (first declared at " + it->second.to_string() + ")");
  };
  for (const FixedObject& f : p.fixed) add_object(f.name, f.where, "fixed object");
  for (const MovableObject& m : p.movable) add_object(m.name, m.where, "object");
  std::map<std::string, SourceLocation> regions;
  auto add_region = [&](const Region& g, const std::string& what) {
    check_name(g.name, g.where, what);
    auto [it, inserted] = regions.emplace(g.name, g.where);
    if (!inserted) fail(g.where, "duplicate region name '" + g.name + "' (first declared at " + it->second.to_string() + ")");
  };
  for (const Region& g : p.regions) add_region(g, "region");
  for (const auto* list : {&p.reach.left, &p.reach.right, &p.reach.both})
    for (const Region& g : *list) add_region(g, "reachability area");
}

void check_table(const Problem& p) {
  const Table& t = p.table;
  const SourceLocation where = t.where.file.empty() ? SourceLocation{p.source} : t.where;
  if (!(t.size.x() > 0 && t.size.y() > 0 && t.thickness > 0)) fail(where, "table size and thickness must be positive");
  // The MuJoCo scene takes its table from the robot model; a problem with another table would be planned
  // on a surface the physics does not have.
  const Table model;
  constexpr double kTol = 1e-6;
  if ((t.center - model.center).norm() > kTol || (t.size - model.size).norm() > kTol ||
      std::abs(t.top_z - model.top_z) > kTol || std::abs(t.thickness - model.thickness) > kTol)
    fail(where, "the table differs from the robot model's (mjcf/yumi.xml: center [" + std::to_string(model.center.x()) +
                         ", " + std::to_string(model.center.y()) + "], size [" + std::to_string(model.size.x()) + ", " +
                         std::to_string(model.size.y()) + "], top_z " + std::to_string(model.top_z) +
                         "); leave 'table' out to use it");
}

void check_fixed(const Problem& p) {
  for (const FixedObject& f : p.fixed) {
    validate_fixed_parameters(f);
    if (!is_upright(f.pose)) fail(f.where, "fixed object '" + f.name + "' must stand upright (only yaw is allowed)");
    if (!f.pose.translation().allFinite()) fail(f.where, "fixed object '" + f.name + "': position is not finite");
    if (!(f.size.z() <= kMaxFixedHeight))
      fail(f.where, "fixed object '" + f.name + "': height above " + shortest(kMaxFixedHeight) + " m");
    if (f.parts.empty()) fail(f.where, "fixed object '" + f.name + "' has no geometry (not expanded)");
    const double bottom = f.pose.translation().z() - 0.5 * f.size.z();
    if (std::abs(bottom - p.table.top_z) > kRestTolerance)
      fail(f.where, "fixed object '" + f.name + "' does not stand on the table (bottom at z = " + std::to_string(bottom) +
                        ", table top at z = " + std::to_string(p.table.top_z) + ")");
    for (const BoxPart& part : f.parts)
      if (!footprint_inside(solid_of(f, part), table_pose(p.table), p.table.size, kRestTolerance))
        fail(f.where, "fixed object '" + f.name + "' is (partly) off the table");
  }
}

void check_movable(const Problem& p) {
  for (const MovableObject& m : p.movable) {
    const std::string what = "object '" + m.name + "'";
    if (!(m.size.x() > 0 && m.size.y() > 0 && m.size.z() > 0)) fail(m.where, what + ": size must be positive");
    if (m.shape == ShapeKind::Cylinder && std::abs(m.size.x() - m.size.y()) > 1e-12)
      fail(m.where, what + ": a cylinder's size must be (diameter, diameter, height)");
    if (!(m.mass > 0)) fail(m.where, what + ": mass must be positive");
    if (!(m.friction > 0)) fail(m.where, what + ": friction must be positive");
    // Beyond these the physics diverges or the object is no thing a YuMi hand picks up.
    if (!(m.size.maxCoeff() <= kMaxObjectSize))
      fail(m.where, what + ": size above " + shortest(kMaxObjectSize) + " m");
    if (!(m.mass <= kMaxObjectMass)) fail(m.where, what + ": mass above " + shortest(kMaxObjectMass) + " kg");
    if (!(m.friction <= kMaxFriction)) fail(m.where, what + ": friction above " + shortest(kMaxFriction));
    if (!is_upright(m.pose)) fail(m.where, what + " must stand upright (only yaw is allowed)");
    if (!m.pose.translation().allFinite()) fail(m.where, what + ": position is not finite");
    const GraspPolicy& g = p.grasp_policy(m);
    if (!g.top && !g.side) fail(m.where, what + ": no grasp allowed (neither top nor side)");
    if (m.support.empty()) {
      fail(m.where, what + " does not rest on anything (its bottom at z = " +
                        std::to_string(m.pose.translation().z() - 0.5 * m.height()) + " touches no surface under its centre)");
    }
    const double bottom = m.pose.translation().z() - 0.5 * m.height();
    const Eigen::Vector3d c = m.pose.translation();
    if (m.support == "table") {
      if (std::abs(bottom - p.table.top_z) > kRestTolerance)
        fail(m.where, what + " is said to rest on the table but its bottom is at z = " + std::to_string(bottom));
      if (!footprint_inside(solid_of(m), table_pose(p.table), p.table.size, kRestTolerance))
        fail(m.where, what + " is (partly) off the table");
      continue;
    }
    if (const MovableObject* below = p.find_movable(m.support)) {
      if (below == &m) fail(m.where, what + " cannot rest on itself");
      const double top = support_top_at(p, below->name, c.x(), c.y());
      if (std::isnan(top) || std::abs(top - bottom) > kRestTolerance)
        fail(m.where, what + " does not rest on '" + below->name + "'");
      if (!stacking_allowed(m, *below))
        fail(m.where, what + " is big or heavy and stacked on '" + below->name + "', which is small or light");
      continue;
    }
    if (const FixedObject* f = p.find_fixed(m.support)) {
      if (find_support(p, m) != f->name) fail(m.where, what + " does not rest on '" + f->name + "'");
      continue;
    }
    fail(m.where, what + " rests on unknown support '" + m.support + "'");
  }
}

void check_overlaps(const Problem& p) {
  const double tol = kOverlapTolerance;
  for (size_t i = 0; i < p.movable.size(); ++i) {
    const UprightSolid a = solid_of(p.movable[i]);
    for (size_t j = i + 1; j < p.movable.size(); ++j)
      if (solids_overlap(a, solid_of(p.movable[j]), tol))
        fail(p.movable[j].where, "objects '" + p.movable[i].name + "' and '" + p.movable[j].name + "' overlap");
    for (const FixedObject& f : p.fixed)
      for (const BoxPart& part : f.parts)
        if (solids_overlap(a, solid_of(f, part), tol))
          fail(p.movable[i].where, "object '" + p.movable[i].name + "' overlaps fixed object '" + f.name + "' (" + part.name + ")");
  }
  for (size_t i = 0; i < p.fixed.size(); ++i)
    for (size_t j = i + 1; j < p.fixed.size(); ++j)
      for (const BoxPart& a : p.fixed[i].parts)
        for (const BoxPart& b : p.fixed[j].parts)
          if (solids_overlap(solid_of(p.fixed[i], a), solid_of(p.fixed[j], b), tol))
            fail(p.fixed[j].where, "fixed objects '" + p.fixed[i].name + "' and '" + p.fixed[j].name + "' overlap");
}

void check_regions(const Problem& p) {
  for (const Region& g : p.regions) {
    const std::string what = "region '" + g.name + "'";
    if (!(g.size.x() > 0 && g.size.y() > 0)) fail(g.where, what + ": size must be positive");
    if (!(g.clearance > 0)) fail(g.where, what + ": clearance must be positive");
    if (!is_upright(g.pose)) fail(g.where, what + " must be horizontal");
    if (g.support == "table") {
      if (!footprint_inside(footprint_of(g), table_pose(p.table), p.table.size, kRestTolerance))
        fail(g.where, what + " is (partly) off the table");
      if (std::abs(g.pose.translation().z() - p.table.top_z) > kRestTolerance) fail(g.where, what + " is not on the table's surface");
    } else if (!p.find_fixed(g.support)) {
      fail(g.where, what + " lies on unknown support '" + g.support + "'");
    }
    const auto on = objects_on_region(p, g);
    if (g.capacity >= 0 && static_cast<int>(on.size()) > g.capacity)
      fail(g.where, what + " holds " + std::to_string(on.size()) + " objects at the start, more than its capacity " +
                        std::to_string(g.capacity));
    for (const MovableObject* base : on) {
      for (const MovableObject& m : p.movable) {
        if (m.support != base->name) continue;
        if (!g.stacking) fail(m.where, "object '" + m.name + "' is stacked in region '" + g.name + "', which forbids stacking");
        const double top = m.pose.translation().z() + 0.5 * m.height();
        if (top > g.pose.translation().z() + g.clearance + kRestTolerance)
          fail(m.where, "object '" + m.name + "' does not fit under region '" + g.name + "''s clearance");
      }
      const double top = base->pose.translation().z() + 0.5 * base->height();
      if (top > g.pose.translation().z() + g.clearance + kRestTolerance)
        fail(base->where, "object '" + base->name + "' does not fit under region '" + g.name + "''s clearance");
    }
  }
  for (const auto* list : {&p.reach.left, &p.reach.right, &p.reach.both}) {
    for (const Region& g : *list) {
      if (!(g.size.x() > 0 && g.size.y() > 0)) fail(g.where, "reachability area '" + g.name + "': size must be positive");
      if (!footprint_inside(footprint_of(g), table_pose(p.table), p.table.size, kRestTolerance))
        fail(g.where, "reachability area '" + g.name + "' is (partly) off the table");
    }
  }
}

void check_goal(const Problem& p) {
  std::vector<std::string> objects, regions;
  for (const MovableObject& m : p.movable) objects.push_back(m.name);
  for (const Region& g : p.regions) regions.push_back(g.name);
  for (const Literal& lit : p.goal) {
    for (const std::string& arg : lit.args)
      if (arg.size() > kQuoteLimit && !p.find_movable(arg) && !p.find_region(arg) && !p.find_fixed(arg))
        fail(lit.where, "goal: unknown name " + htamp::quoted(arg));
    const std::string what = "goal " + lit.to_string();
    auto object = [&](const std::string& name) {
      if (p.find_movable(name)) return;
      if (p.find_fixed(name)) fail(lit.where, what + ": " + htamp::quoted(name) + " is a fixed object; goals are about movable objects");
      fail(lit.where, what + ": unknown object " + htamp::quoted(name) + " (objects: " + list_names(objects) + ")");
    };
    auto region = [&](const std::string& name) {
      if (!p.find_region(name)) fail(lit.where, what + ": unknown region " + htamp::quoted(name) + " (regions: " + list_names(regions) + ")");
    };
    switch (lit.predicate) {
      case Literal::Predicate::OnRegion:
      case Literal::Predicate::InRegion:
        object(lit.args[0]);
        region(lit.args[1]);
        break;
      case Literal::Predicate::On:
        object(lit.args[0]);
        object(lit.args[1]);
        if (lit.args[0] == lit.args[1]) fail(lit.where, what + ": an object cannot be on itself");
        break;
      case Literal::Predicate::Holding: {
        const std::string& arm = lit.args[0];
        if (arm != "left" && arm != "right" && (arm.size() < 2 || arm[0] != '?'))
          fail(lit.where, what + ": the arm must be left, right or a ?variable, got " + htamp::quoted(arm));
        object(lit.args[1]);
        break;
      }
    }
  }
}

// Why literals `a` and `b` (names checked) cannot hold at once, or "" when they can.
std::string conflict(const Problem& p, const Literal& a, const Literal& b) {
  using P = Literal::Predicate;
  const bool region_a = a.predicate == P::OnRegion || a.predicate == P::InRegion;
  const bool region_b = b.predicate == P::OnRegion || b.predicate == P::InRegion;
  if (a.predicate == b.predicate && a.args == b.args) return a.negated != b.negated ? "a literal and its negation" : "";
  if (a.negated || b.negated) return "";
  const std::string& xa = a.predicate == P::Holding ? a.args[1] : a.args[0];
  const std::string& xb = b.predicate == P::Holding ? b.args[1] : b.args[0];
  if (region_a && region_b && xa == xb &&
      !footprints_overlap(footprint_of(*p.find_region(a.args[1])), footprint_of(*p.find_region(b.args[1])), 0.0))
    return "one object in two regions that do not overlap";
  if (a.predicate == P::On && b.predicate == P::On) {
    if (xa == xb) return "one object directly on two objects";
    if (a.args[0] == b.args[1] && a.args[1] == b.args[0]) return "two objects each on the other";
  }
  if ((a.predicate == P::On && b.predicate == P::OnRegion) || (a.predicate == P::OnRegion && b.predicate == P::On))
    if (xa == xb) return "one object directly on an object and directly on a region's surface";
  if (a.predicate == P::Holding && b.predicate == P::Holding) {
    const bool named = a.args[0][0] != '?' && b.args[0][0] != '?';
    if (xa == xb && named) return "one object held by both arms";
    if (xa != xb && named && a.args[0] == b.args[0]) return "one arm holding two objects";
  }
  if ((a.predicate == P::Holding) != (b.predicate == P::Holding) && xa == xb)
    return "an object held in the hand and resting somewhere";
  return "";
}

// Contradictory goals are refused here rather than searched for until the time limit.
void check_goal_consistency(const Problem& p) {
  int held = 0;
  for (size_t j = 0; j < p.goal.size(); ++j) {
    const Literal& b = p.goal[j];
    if (b.predicate == Literal::Predicate::Holding && !b.negated && ++held > 2)
      fail(b.where, "goal " + b.to_string() + ": more than two objects held by two arms");
    for (size_t i = 0; i < j; ++i) {
      const Literal& a = p.goal[i];
      const std::string why = conflict(p, a, b);
      if (!why.empty())
        fail(b.where, "goal " + b.to_string() + " contradicts " + a.to_string() + " (" + a.where.to_string() + "): " + why);
    }
  }
}

void check_robot(const Problem& p) {
  const RobotStart& s = p.start;
  for (const auto* q : {&s.left, &s.right})
    for (double v : *q)
      if (!std::isfinite(v)) fail({p.source}, "robot start: joint angles must be finite");
  for (double g : {s.gripper_left, s.gripper_right})
    if (!(g >= 0 && g <= 0.025)) fail({p.source}, "robot start: gripper opening must lie in [0, 0.025] m per finger");
}

}  // namespace

void validate_problem(const Problem& p) {
  check_table(p);
  check_names(p);
  check_fixed(p);
  check_movable(p);
  check_overlaps(p);
  check_regions(p);
  check_goal(p);
  check_goal_consistency(p);
  check_robot(p);
}

}  // namespace htamp::scene
