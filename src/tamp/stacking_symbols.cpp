#include "tamp/stacking_symbols.h"

#include <cctype>

#include "core/error.h"
#include "reasoning/reachability.h"
#include "reasoning/world_view.h"
#include "scene/overlap.h"
#include "scene/stacking.h"
#include "scene/support.h"

namespace htamp::tamp {

namespace {

using ArmSet = std::array<bool, 2>;  // per arm

std::string zone_symbol(const std::string& name) {
  std::string s = "z-";
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    s += std::isalnum(u) || c == '-' || c == '_' ? static_cast<char>(std::tolower(u)) : '_';
  }
  return s;
}

int object_of(const SymbolicTask& t, const std::string& name) {
  for (size_t i = 0; i < t.objects.size(); ++i)
    if (t.objects[i].name == name) return static_cast<int>(i);
  return -1;
}

std::array<bool, 2> both_and(const std::array<bool, 2>& a, const std::array<bool, 2>& b) {
  return {a[0] && b[0], a[1] && b[1]};
}

// May something be stacked on the object standing at this slot (the slot's region allows it)?
bool region_allows_stacking(const scene::Problem& p, const scene::MovableObject& bottom, const Slot& s) {
  if (s.kind == Slot::Kind::Goal) {
    const scene::Region* r = p.find_region(s.region);
    return r && r->stacking;
  }
  for (const scene::Region& r : p.regions)
    if (!r.stacking && scene::rests_on_region(bottom, r)) return false;
  return true;
}

// An OnTop slot to add: `top` on `bottom` standing at its slot `bottom_slot`.
struct PendingStack {
  int top, bottom, bottom_slot;
};

// Objects that start on another movable object: their initial slot is on top of it.
std::string add_stacked_initial_slots(const scene::Problem& p, SymbolicTask& t) {
  std::string init;
  for (int i = 0; i < static_cast<int>(t.objects.size()); ++i) {
    const int b = object_of(t, p.movable[i].support);
    if (b < 0) continue;
    Slot& s = t.objects[i].slots[0];
    s.support = b;
    s.support_slot = 0;
    init += "        (stack-slot " + s.pos + ") (stack-pos " + s.pos + " " + t.objects[b].symbol + " " +
            t.objects[b].slots[0].pos + ") (covered " + t.objects[b].symbol + ")\n";
  }
  return init;
}

// Zones: the shared areas; objects standing in one at the start fill it.
std::string add_zones(const scene::Problem& p, SymbolicTask& t) {
  std::string init;
  for (const scene::Region& area : p.reach.both) t.zones.push_back(zone_symbol(area.name));
  std::vector<bool> full(t.zones.size(), false);
  for (int i = 0; i < static_cast<int>(t.objects.size()); ++i) {
    const int z = zone_at(p, t, p.movable[i].pose.translation().head<2>());
    if (z < 0) continue;
    t.objects[i].slots[0].zone = z;
    init += "        (in-zone " + t.objects[i].slots[0].pos + " " + t.zones[z] + ")";
    if (!full[z]) init += " (zone-full " + t.zones[z] + ")";
    init += "\n";
    full[z] = true;
  }
  return init;
}

// Hand-over scenes: sets each goal slot's arms (those reaching the object in its region) and returns, per
// object, the arms serving its goal slots.
std::vector<ArmSet> set_goal_slot_arms(SymbolicTask& t, const std::vector<ArmSet>& reaches,
                                       const SymbolicOptions& options) {
  std::vector<ArmSet> goal_arms(t.objects.size(), ArmSet{false, false});
  for (int i = 0; i < static_cast<int>(t.objects.size()); ++i)
    for (Slot& s : t.objects[i].slots) {
      if (s.kind != Slot::Kind::Goal) continue;
      auto it = options.region_reach.find({i, s.region});
      s.arms = it == options.region_reach.end() ? reaches[i] : it->second;
      for (int a = 0; a < 2; ++a) goal_arms[i][a] = goal_arms[i][a] || (*s.arms)[a];
    }
  return goal_arms;
}

// The OnTop slots an `on` goal needs: one per reference slot of the bottom object (its goal slots, else its
// start) whose region allows stacking. Throws InputError when there is none or the goal is malformed.
std::vector<PendingStack> stacks_for(const scene::Problem& p, const SymbolicTask& t, const OnGoal& g) {
  const int x = object_of(t, g.top), y = object_of(t, g.bottom);
  if (x < 0 || y < 0) throw InputError(g.where, "htamp: goal names unknown object '" + (x < 0 ? g.top : g.bottom) + "'");
  if (x == y) throw InputError(g.where, "htamp: an object cannot be stacked on itself");
  if (!scene::stacking_allowed(p.movable[x], p.movable[y]))
    throw InputError(g.where, "htamp: " + g.top + " may not be stacked on " + g.bottom +
                                  " (big or heavy objects do not go on small or light ones)");
  std::vector<int> refs;
  for (size_t k = 1; k < t.objects[y].slots.size(); ++k)
    if (t.objects[y].slots[k].kind == Slot::Kind::Goal) refs.push_back(static_cast<int>(k));
  if (refs.empty()) refs.push_back(0);
  std::vector<PendingStack> stacks;
  for (int k : refs)
    if (region_allows_stacking(p, p.movable[y], t.objects[y].slots[k])) stacks.push_back({x, y, k});
  if (stacks.empty())
    throw InputError(g.where, "htamp: nothing may be stacked on " + g.bottom + " where it stands or goes");
  return stacks;
}

// Hand-over slots of object i, one per zone and reachable by both arms, and as many away slots again for the
// arms that get it by the hand-over (to wait on their side); returns their init facts.
std::string add_handover_slots(SymbolicTask& t, int i, const ArmSet& reach, int away_slots) {
  std::string init;
  ObjectSymbols& o = t.objects[i];
  for (size_t z = 0; z < t.zones.size(); ++z) {
    Slot h;
    h.kind = Slot::Kind::Handover;
    h.zone = static_cast<int>(z);
    h.pos = "p-" + o.symbol + "-h" + std::to_string(o.slots.size());
    h.arms = ArmSet{true, true};
    init += "        (in-zone " + h.pos + " " + t.zones[z] + ")\n";
    o.slots.push_back(h);
  }
  const ArmSet others{!reach[0], !reach[1]};
  for (int k = 1; k <= away_slots; ++k) {
    Slot a;
    a.kind = Slot::Kind::Away;
    a.pos = "p-" + o.symbol + "-a" + std::to_string(away_slots + k);
    a.arms = others;
    o.slots.push_back(a);
  }
  return init;
}

// Adds the OnTop slots, their arms being those serving the bottom's slot that may hold the top; returns
// their init facts and appends per top object the goal (the disjunction of its OnTop slots).
std::string add_on_top_slots(SymbolicTask& t, const std::vector<PendingStack>& stacks,
                             const std::vector<ArmSet>& reaches, const std::vector<bool>& handover,
                             std::vector<std::string>& goal_parts) {
  std::string init;
  std::map<int, std::vector<std::string>> alternatives;  // top object -> goal facts
  std::vector<int> order;
  for (const PendingStack& st : stacks) {
    ObjectSymbols& top = t.objects[st.top];
    const ObjectSymbols& bottom = t.objects[st.bottom];
    Slot s;
    s.kind = Slot::Kind::OnTop;
    s.support = st.bottom;
    s.support_slot = st.bottom_slot;
    s.pos = "p-" + top.symbol + "-on-" + bottom.symbol + "-" + std::to_string(st.bottom_slot);
    const ArmSet bottom_arms = bottom.slots[st.bottom_slot].arms.value_or(reaches[st.bottom]);
    const ArmSet holders = handover[st.top] ? ArmSet{true, true} : reaches[st.top];
    s.arms = both_and(bottom_arms, holders);
    init += "        (stack-slot " + s.pos + ") (stack-pos " + s.pos + " " + bottom.symbol + " " +
            bottom.slots[st.bottom_slot].pos + ")\n";
    if (!alternatives.count(st.top)) order.push_back(st.top);
    alternatives[st.top].push_back("(on-surface " + top.symbol + " " + s.pos + ")");
    top.slots.push_back(s);
  }
  for (int x : order) {
    const std::vector<std::string>& alt = alternatives[x];
    if (alt.size() == 1) {
      goal_parts.push_back(alt[0]);
      continue;
    }
    std::string d = "(or";
    for (const std::string& a : alt) d += " " + a;
    goal_parts.push_back(d + ")");
  }
  return init;
}

}  // namespace

bool arm_reaches_pose(const geometry::IkSolver& ik, geometry::Arm arm, const scene::Pose& at,
                      const std::vector<scene::Grasp>& grasps) {
  for (int gi : reasoning::candidate_grasps(arm, at, grasps, 8)) {
    geometry::IkRequest req;
    req.target = at * grasps[gi].object_T_tcp;
    req.preferred = reasoning::home_config(arm);
    req.max_attempts = 6;
    req.seed = 17 + static_cast<uint64_t>(gi);
    if (ik.solve(req).ok()) return true;
  }
  return false;
}

std::map<std::pair<int, std::string>, std::array<bool, 2>> goal_region_reach(const scene::Problem& p,
                                                                             const geometry::RobotModel& robot) {
  std::map<std::pair<int, std::string>, std::array<bool, 2>> out;
  if (p.reach.both.empty()) return out;
  const geometry::IkSolver ik[2] = {geometry::IkSolver(robot, geometry::Arm::Left),
                                    geometry::IkSolver(robot, geometry::Arm::Right)};
  for (const scene::Literal& lit : p.goal) {
    if (lit.predicate != scene::Literal::Predicate::OnRegion && lit.predicate != scene::Literal::Predicate::InRegion) continue;
    const scene::MovableObject* m = p.find_movable(lit.args.at(0));
    const scene::Region* r = p.find_region(lit.args.at(1));
    if (!m || !r) continue;
    scene::Pose at = m->pose;
    at.translation() = r->pose.translation() + Eigen::Vector3d(0, 0, 0.5 * m->height());
    const std::vector<scene::Grasp> grasps = scene::object_grasps(p, *m);
    std::array<bool, 2> reach{};
    for (int a = 0; a < 2; ++a)
      reach[a] = arm_reaches_pose(ik[a], geometry::arm_of(a), at, grasps);
    out[{static_cast<int>(m - p.movable.data()), r->name}] = reach;
  }
  return out;
}

int zone_at(const scene::Problem& p, const SymbolicTask& t, const Eigen::Vector2d& xy) {
  for (size_t z = 0; z < t.zones.size() && z < p.reach.both.size(); ++z) {
    const scene::Region& area = p.reach.both[z];
    if (scene::point_inside(xy, area.pose, area.size, 1e-9)) return static_cast<int>(z);
  }
  return -1;
}

std::string add_stacking_symbols(const scene::Problem& p, SymbolicTask& t, const std::vector<OnGoal>& on_goals,
                                 const std::vector<std::array<bool, 2>>& reaches, const SymbolicOptions& options,
                                 std::vector<std::string>& goal_parts) {
  const int n = static_cast<int>(t.objects.size());
  std::string init = add_stacked_initial_slots(p, t);
  init += add_zones(p, t);

  // Which arms may ever hold each object: those reaching it, and both when it can be handed over.
  const bool handover_scene = !t.zones.empty();
  std::vector<ArmSet> goal_arms =
      handover_scene ? set_goal_slot_arms(t, reaches, options) : std::vector<ArmSet>(n, ArmSet{false, false});
  std::vector<PendingStack> stacks;
  for (const OnGoal& g : on_goals)
    for (const PendingStack& st : stacks_for(p, t, g)) {
      stacks.push_back(st);
      const ArmSet bottom_arms = t.objects[st.bottom].slots[st.bottom_slot].arms.value_or(reaches[st.bottom]);
      for (int a = 0; a < 2; ++a) goal_arms[st.top][a] = goal_arms[st.top][a] || bottom_arms[a];
    }

  // Hand-over slots for objects that the arms serving their goals do not reach at the start; the goal slots
  // of the others keep only the arms that also reach the object at the start.
  std::vector<bool> handover(n, false);
  for (int i = 0; i < n && handover_scene; ++i) {
    const bool needed = (goal_arms[i][0] && !reaches[i][0]) || (goal_arms[i][1] && !reaches[i][1]);
    if (!needed || !(reaches[i][0] || reaches[i][1])) continue;
    handover[i] = true;
    init += add_handover_slots(t, i, reaches[i], options.away_slots);
  }
  if (handover_scene)
    for (int i = 0; i < n; ++i)
      for (Slot& s : t.objects[i].slots)
        if (s.kind == Slot::Kind::Goal && !handover[i]) s.arms = both_and(*s.arms, reaches[i]);

  init += add_on_top_slots(t, stacks, reaches, handover, goal_parts);
  return init;
}

}  // namespace htamp::tamp
