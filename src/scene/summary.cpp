#include "scene/summary.h"

#include <cmath>

#include "scene/grasps.h"
#include "scene/support.h"

namespace htamp::scene {

namespace {
nlohmann::json xyz(const Eigen::Vector3d& v) {
  auto r = [](double x) { return std::round(x * 1e6) / 1e6; };
  return {r(v.x()), r(v.y()), r(v.z())};
}
}  // namespace

nlohmann::json problem_summary(const Problem& p) {
  nlohmann::json j;
  j["name"] = p.name;
  j["source"] = p.source;
  j["table"] = {{"center", {p.table.center.x(), p.table.center.y()}},
                {"size", {p.table.size.x(), p.table.size.y()}},
                {"top_z", p.table.top_z}};
  j["counts"] = {{"movable", p.movable.size()}, {"fixed", p.fixed.size()}, {"regions", p.regions.size()},
                 {"goal_literals", p.goal.size()}};
  nlohmann::json movable = nlohmann::json::array();
  for (const MovableObject& m : p.movable) {
    movable.push_back({{"name", m.name},
                       {"shape", shape_kind_name(m.shape)},
                       {"size", xyz(m.size)},
                       {"position", xyz(m.pose.translation())},
                       {"on", m.support},
                       {"mass", m.mass},
                       {"grasps", object_grasps(p, m).size()}});
  }
  j["movable"] = movable;
  nlohmann::json fixed = nlohmann::json::array();
  for (const FixedObject& f : p.fixed)
    fixed.push_back({{"name", f.name}, {"type", fixed_kind_name(f.kind)}, {"position", xyz(f.pose.translation())},
                     {"parts", f.parts.size()}});
  j["fixed"] = fixed;
  nlohmann::json regions = nlohmann::json::array();
  for (const Region& g : p.regions) {
    nlohmann::json occupants = nlohmann::json::array();
    for (const MovableObject* m : objects_on_region(p, g)) occupants.push_back(m->name);
    nlohmann::json r = {{"name", g.name}, {"on", g.support}, {"center", xyz(g.pose.translation())},
                        {"size", {g.size.x(), g.size.y()}}, {"stacking", g.stacking}, {"objects", occupants}};
    r["capacity"] = g.capacity >= 0 ? nlohmann::json(g.capacity) : nlohmann::json("unlimited");
    if (std::isfinite(g.clearance)) r["clearance"] = g.clearance;
    regions.push_back(r);
  }
  j["regions"] = regions;
  auto areas = [](const std::vector<Region>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const Region& g : list) a.push_back(g.name);
    return a;
  };
  j["reachability"] = {{"declared", p.reach.declared}, {"left", areas(p.reach.left)},
                       {"right", areas(p.reach.right)}, {"both", areas(p.reach.both)}};
  nlohmann::json goal = nlohmann::json::array();
  for (const Literal& l : p.goal) goal.push_back(l.to_string());
  j["goal"] = goal;
  j["valid"] = true;
  return j;
}

}  // namespace htamp::scene
