#include "sim/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>

#include "sim/contact_partner.h"

namespace htamp::sim {
namespace {

using scene::Literal;
using scene::MovableObject;
using scene::Problem;
using scene::Region;

constexpr double kDeg = 180.0 / M_PI;

double tilt_deg(const ObjectPose& p) {
  const Eigen::Vector3d z = p.orientation * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(z.z(), -1.0, 1.0)) * kDeg;
}

// Corner points (boxes) or extreme points along the region's axes (cylinders) of an upright object's
// footprint, in the world frame.
std::vector<Eigen::Vector2d> footprint(const MovableObject& o, const ObjectPose& p, const Eigen::Matrix3d& axes) {
  std::vector<Eigen::Vector2d> pts;
  const Eigen::Vector2d c = p.position.head<2>();
  if (o.shape == scene::ShapeKind::Cylinder) {
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d dir = axes.col(k).head<2>().normalized();
      pts.push_back(c + o.radius() * dir);
      pts.push_back(c - o.radius() * dir);
    }
    return pts;
  }
  const Eigen::Matrix3d R = p.orientation.toRotationMatrix();
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2) {
      const Eigen::Vector3d corner = R * Eigen::Vector3d(sx * 0.5 * o.size.x(), sy * 0.5 * o.size.y(), 0);
      pts.push_back(c + corner.head<2>());
    }
  return pts;
}

class Judge {
 public:
  Judge(const Problem& problem, const mjModel* m, const mjData* d, const SceneIndex& index,
        const ResolvedRobot& robot, const std::vector<ObjectPose>& start, const VerdictThresholds& t)
      : p_(problem), m_(m), d_(d), index_(index), robot_(robot), start_(start), t_(t), now_(object_poses(d, index)) {}

  const std::vector<ObjectPose>& now() const { return now_; }

  LiteralOutcome evaluate(const Literal& lit) const {
    LiteralOutcome out;
    out.literal = lit.to_string();
    std::string why;
    bool holds = false;
    switch (lit.predicate) {
      case Literal::Predicate::OnRegion: holds = on_region(lit.args.at(0), lit.args.at(1), why); break;
      case Literal::Predicate::InRegion: holds = in_region(lit.args.at(0), lit.args.at(1), why, 0); break;
      case Literal::Predicate::On: holds = on(lit.args.at(0), lit.args.at(1), why); break;
      case Literal::Predicate::Holding: holds = holding(lit.args.at(0), lit.args.at(1), why); break;
    }
    out.holds = lit.negated ? !holds : holds;
    if (!out.holds) out.reason = lit.negated ? "it holds" : why;
    return out;
  }

 private:
  int movable_index(const std::string& name) const {
    for (std::size_t i = 0; i < p_.movable.size(); ++i)
      if (p_.movable[i].name == name) return static_cast<int>(i);
    return -1;
  }

  bool touching(int geom_a, int geom_b) const {
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& c = d_->contact[i];
      if (c.dist > 1e-3) continue;
      if (contact_partner(c, geom_a) == geom_b) return true;
    }
    return false;
  }
  bool touching_any(int geom, const std::vector<int>& others) const {
    return std::any_of(others.begin(), others.end(), [&](int g) { return touching(geom, g); });
  }
  bool touching_body(int geom, int body) const {
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& c = d_->contact[i];
      if (c.dist > 1e-3) continue;
      const int other = contact_partner(c, geom);
      if (other >= 0 && m_->geom_bodyid[other] == body) return true;
    }
    return false;
  }
  bool touching_robot(int geom) const {
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& c = d_->contact[i];
      if (c.dist > 1e-3) continue;
      const int other = contact_partner(c, geom);
      if (other >= 0 && robot_.is_robot_body[m_->geom_bodyid[other]]) return true;
    }
    return false;
  }

  double bottom(int i) const { return now_[i].position.z() - 0.5 * p_.movable[i].height(); }

  bool upright(int i, std::string& why) const {
    const double tilt = tilt_deg(now_[i]);
    if (tilt <= t_.upright_tilt_deg) return true;
    why = p_.movable[i].name + " is tilted " + fmt(tilt) + " deg";
    return false;
  }

  bool footprint_inside(int i, const Region& r, std::string& why) const {
    const Eigen::Isometry3d inv = r.pose.inverse();
    for (const Eigen::Vector2d& q : footprint(p_.movable[i], now_[i], r.pose.linear())) {
      const Eigen::Vector3d local = inv * Eigen::Vector3d(q.x(), q.y(), r.pose.translation().z());
      if (std::abs(local.x()) > 0.5 * r.size.x() + t_.footprint_margin ||
          std::abs(local.y()) > 0.5 * r.size.y() + t_.footprint_margin) {
        why = p_.movable[i].name + " is not inside region " + r.name;
        return false;
      }
    }
    return true;
  }

  const std::vector<int>* support_geoms(const std::string& support) const {
    if (support == "table") return &index_.table_geoms;
    for (std::size_t f = 0; f < p_.fixed.size(); ++f)
      if (p_.fixed[f].name == support) return &index_.fixed_geoms[f];
    return nullptr;
  }

  bool rests_on_surface(int i, const Region& r, std::string& why) const {
    const double surface = r.pose.translation().z();
    if (std::abs(bottom(i) - surface) > t_.rest_height) {
      why = p_.movable[i].name + "'s bottom is at z=" + fmt(bottom(i)) + ", region " + r.name + "'s surface at z=" +
            fmt(surface);
      return false;
    }
    const std::vector<int>* geoms = support_geoms(r.support);
    if (geoms && !touching_any(index_.movable_geom[i], *geoms)) {
      why = p_.movable[i].name + " does not touch " + r.support;
      return false;
    }
    if (touching_robot(index_.movable_geom[i])) {
      why = p_.movable[i].name + " is still touched by the robot";
      return false;
    }
    return true;
  }

  bool on_region(const std::string& x, const std::string& region, std::string& why) const {
    const int i = movable_index(x);
    const Region* r = p_.find_region(region);
    if (i < 0 || !r) {
      why = "unknown object or region";
      return false;
    }
    return upright(i, why) && footprint_inside(i, *r, why) && rests_on_surface(i, *r, why);
  }

  bool on(const std::string& x, const std::string& y, std::string& why) const {
    const int i = movable_index(x), j = movable_index(y);
    if (i < 0 || j < 0) {
      why = "unknown object";
      return false;
    }
    if (!upright(i, why)) return false;
    const double top_j = now_[j].position.z() + 0.5 * p_.movable[j].height();
    if (std::abs(bottom(i) - top_j) > t_.rest_height) {
      why = x + "'s bottom is at z=" + fmt(bottom(i)) + ", " + y + "'s top at z=" + fmt(top_j);
      return false;
    }
    // x's centre must lie over y's top face.
    const Eigen::Vector3d rel = now_[j].orientation.inverse() * (now_[i].position - now_[j].position);
    const MovableObject& oy = p_.movable[j];
    const bool over = oy.shape == scene::ShapeKind::Cylinder
                          ? rel.head<2>().norm() <= oy.radius()
                          : std::abs(rel.x()) <= 0.5 * oy.size.x() && std::abs(rel.y()) <= 0.5 * oy.size.y();
    if (!over) {
      why = x + "'s centre is not over " + y;
      return false;
    }
    if (!touching(index_.movable_geom[i], index_.movable_geom[j])) {
      why = x + " does not touch " + y;
      return false;
    }
    if (touching_robot(index_.movable_geom[i])) {
      why = x + " is still touched by the robot";
      return false;
    }
    return true;
  }

  bool in_region(const std::string& x, const std::string& region, std::string& why, int depth) const {
    const int i = movable_index(x);
    const Region* r = p_.find_region(region);
    if (i < 0 || !r) {
      why = "unknown object or region";
      return false;
    }
    if (!footprint_inside(i, *r, why)) return false;
    std::string direct_why;
    if (on_region(x, region, direct_why)) return true;
    // Or it rests on an object that is itself in the region (a stack inside the region).
    if (depth < static_cast<int>(p_.movable.size())) {
      for (std::size_t j = 0; j < p_.movable.size(); ++j) {
        if (static_cast<int>(j) == i) continue;
        std::string w;
        if (on(x, p_.movable[j].name, w) && in_region(p_.movable[j].name, region, w, depth + 1)) return true;
      }
    }
    why = direct_why;
    return false;
  }

  bool holding_with(int arm, int i, std::string& why) const {
    const ResolvedArm& ra = robot_.arm[arm];
    for (int body : ra.finger_body)
      if (!touching_body(index_.movable_geom[i], body)) {
        why = std::string("the ") + (arm == 0 ? "left" : "right") + " fingers do not both touch " + p_.movable[i].name;
        return false;
      }
    const double lift = now_[i].position.z() - start_[i].position.z();
    if (lift < t_.lifted) {
      why = p_.movable[i].name + " is lifted only " + fmt(lift) + " m";
      return false;
    }
    return true;
  }

  bool holding(const std::string& arm, const std::string& x, std::string& why) const {
    const int i = movable_index(x);
    if (i < 0) {
      why = "unknown object";
      return false;
    }
    if (arm == "left") return holding_with(0, i, why);
    if (arm == "right") return holding_with(1, i, why);
    // A ?variable: either arm.
    std::string why_left;
    if (holding_with(0, i, why_left)) return true;
    if (holding_with(1, i, why)) return true;
    why = why_left + "; " + why;
    return false;
  }

  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof(b), "%.3f", v);
    return b;
  }

  const Problem& p_;
  const mjModel* m_;
  const mjData* d_;
  const SceneIndex& index_;
  const ResolvedRobot& robot_;
  const std::vector<ObjectPose>& start_;
  const VerdictThresholds& t_;
  std::vector<ObjectPose> now_;
};

}  // namespace

std::vector<ObjectPose> object_poses(const mjData* d, const SceneIndex& index) {
  std::vector<ObjectPose> out;
  for (int body : index.movable_body) {
    ObjectPose p;
    p.position = Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
    const mjtNum* q = d->xquat + 4 * body;
    p.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
    out.push_back(p);
  }
  return out;
}

Verdict judge(const Problem& problem, const mjModel* m, const mjData* d, const SceneIndex& index,
              const ResolvedRobot& robot, const std::vector<ObjectPose>& start,
              const std::set<std::string>& manipulated, const VerdictThresholds& thresholds) {
  Judge judge(problem, m, d, index, robot, start, thresholds);
  Verdict v;
  v.sim_time = d->time;
  v.goal_met = true;
  for (const Literal& lit : problem.goal) {
    v.literals.push_back(judge.evaluate(lit));
    v.goal_met = v.goal_met && v.literals.back().holds;
  }
  const std::vector<ObjectPose>& now = judge.now();
  for (std::size_t i = 0; i < problem.movable.size(); ++i) {
    ObjectOutcome o;
    o.name = problem.movable[i].name;
    o.start = start[i].position;
    o.end = now[i].position;
    o.displacement = (o.end - o.start).norm();
    o.tilt_deg = tilt_deg(now[i]);
    o.manipulated = manipulated.count(o.name) > 0;
    o.fell_off = !std::isfinite(o.end.z()) || o.end.z() < problem.table.top_z;
    o.tipped = !o.fell_off && o.tilt_deg > thresholds.tipped_tilt_deg;
    o.moved_unmanipulated = !o.manipulated && o.displacement > thresholds.moved;
    char line[160];
    if (o.fell_off) {
      std::snprintf(line, sizeof(line), "%s fell off the table", o.name.c_str());
      v.damage.push_back(line);
    } else if (o.tipped) {
      std::snprintf(line, sizeof(line), "%s tipped over (tilted %.0f deg)", o.name.c_str(), o.tilt_deg);
      v.damage.push_back(line);
    }
    if (o.moved_unmanipulated && !o.fell_off) {
      std::snprintf(line, sizeof(line), "%s moved %.1f cm without being manipulated", o.name.c_str(),
                    100 * o.displacement);
      v.damage.push_back(line);
    }
    v.objects.push_back(o);
  }
  return v;
}

std::string verdict_to_json(const Verdict& v) {
  using nlohmann::json;
  json j;
  j["success"] = v.success();
  j["goal_met"] = v.goal_met;
  j["diverged"] = v.diverged;
  j["sim_time"] = v.sim_time;
  json lits = json::array();
  for (const LiteralOutcome& l : v.literals) {
    json x = {{"literal", l.literal}, {"holds", l.holds}};
    if (!l.reason.empty()) x["reason"] = l.reason;
    lits.push_back(x);
  }
  j["literals"] = lits;
  j["collateral_damage"] = v.damage;
  json objs = json::array();
  for (const ObjectOutcome& o : v.objects) {
    objs.push_back({{"name", o.name},
                    {"start", {o.start.x(), o.start.y(), o.start.z()}},
                    {"end", {o.end.x(), o.end.y(), o.end.z()}},
                    {"displacement", o.displacement},
                    {"tilt_deg", o.tilt_deg},
                    {"manipulated", o.manipulated},
                    {"fell_off", o.fell_off},
                    {"tipped", o.tipped},
                    {"moved_unmanipulated", o.moved_unmanipulated}});
  }
  j["objects"] = objs;
  return j.dump(2) + "\n";
}

}  // namespace htamp::sim
