#include "tamp/task_geometry.h"

#include <map>

#include "core/error.h"

namespace htamp::tamp {

namespace {

const char* kArm[2] = {"larm", "rarm"};

// What each object, position and configuration symbol of the symbolic task stands for.
struct SymbolMeanings {
  std::map<std::string, ConfRef> confs;
  std::map<std::string, std::pair<int, int>> positions;  // (object, slot)
  std::map<std::string, int> objects;
};

SymbolMeanings symbol_meanings(const SymbolicTask& sym) {
  SymbolMeanings m;
  for (int o = 0; o < static_cast<int>(sym.objects.size()); ++o) {
    m.objects[sym.objects[o].symbol] = o;
    const auto& slots = sym.objects[o].slots;
    for (int s = 0; s < static_cast<int>(slots.size()); ++s) {
      m.positions[slots[s].pos] = {o, s};
      for (int a = 0; a < 2; ++a)
        if (!slots[s].conf[a].empty()) m.confs[slots[s].conf[a]] = ConfRef{o, s, a, false};
    }
  }
  m.confs["home-l"] = ConfRef{-1, -1, 0, true};
  m.confs["home-r"] = ConfRef{-1, -1, 1, true};
  return m;
}

// The meaning of a ground action of the domain's schemas, read from its arguments.
ActionRef action_ref(const task::Task& t, const task::GroundAction& ga, const SymbolMeanings& m) {
  auto name = [&](int id) -> const std::string& { return t.object_names[id]; };
  auto arm_of = [&](int id) { return name(id) == "larm" ? 0 : 1; };
  auto slot_of = [&](int id) { return m.positions.at(name(id)).second; };
  const std::string& schema = t.schema_names[ga.schema];
  const auto& args = ga.args;
  ActionRef r;
  if (schema == "move") {
    r.kind = ActionRef::Kind::Move;
    r.arm = arm_of(args[0]);
    const ConfRef c = m.confs.at(name(args[2]));
    r.object = c.object;
    r.to_slot = c.slot;
  } else if (schema == "retreat") {
    r.kind = ActionRef::Kind::Retreat;
    r.arm = arm_of(args[0]);
  } else if (schema == "pickup" || schema == "unstack") {  // unstack: pickup's parameters first
    r.kind = ActionRef::Kind::Pickup;
    r.arm = arm_of(args[0]);
    r.object = m.objects.at(name(args[1]));
    r.from_slot = slot_of(args[3]);
  } else if (schema == "moveholding") {
    r.kind = ActionRef::Kind::MoveHolding;
    r.arm = arm_of(args[0]);
    r.object = m.objects.at(name(args[1]));
    r.from_slot = slot_of(args[4]);
    r.to_slot = slot_of(args[5]);
  } else if (schema == "putdown" || schema == "stack") {  // stack: putdown's parameters first
    r.kind = ActionRef::Kind::PutDown;
    r.arm = arm_of(args[0]);
    r.object = m.objects.at(name(args[1]));
    r.to_slot = slot_of(args[4]);
  }
  return r;
}

// One bit per fact, cleared for the dynamic (learned) facts and their complements.
std::vector<uint64_t> static_fact_mask(const task::Task& t) {
  std::vector<uint64_t> mask((t.num_facts() + 63) / 64, ~uint64_t{0});
  for (task::FactId f = 0; f < t.num_facts(); ++f) {
    const task::Fact& fact = t.facts[f];
    const bool dyn = fact.dynamic || (fact.is_complement && fact.complement >= 0 && t.facts[fact.complement].dynamic);
    if (dyn) mask[f >> 6] &= ~(uint64_t{1} << (f & 63));
  }
  return mask;
}

}  // namespace

std::optional<task::FactId> TaskGeometry::find(const std::string& predicate, const std::vector<std::string>& args) const {
  return facts_.find(predicate, args);
}

TaskGeometry::TaskGeometry(const SymbolicTask& symbolic) : sym_(symbolic), facts_(symbolic.task) {
  const task::Task& t = sym_.task;
  const SymbolMeanings meanings = symbol_meanings(sym_);
  actions_.resize(t.actions.size());
  for (task::ActionId a = 0; a < t.num_actions(); ++a)
    if (t.actions[a].schema >= 0) actions_[a] = action_ref(t, t.actions[a], meanings);
  index_slot_facts();
  at_home_ = {find("at", {"larm", "home-l"}).value_or(-1), find("at", {"rarm", "home-r"}).value_or(-1)};
  mask_ = static_fact_mask(t);
}

void TaskGeometry::index_slot_facts() {
  on_surface_.resize(num_objects());
  holding_.resize(num_objects());
  at_.resize(num_objects());
  crit_.resize(num_objects());
  for (int o = 0; o < num_objects(); ++o) {
    const auto& obj = sym_.objects[o];
    for (const Slot& s : obj.slots) {
      on_surface_[o].push_back(find("on-surface", {obj.symbol, s.pos}).value_or(-1));
      std::array<task::FactId, 2> h{-1, -1}, at{-1, -1};
      std::array<std::vector<task::FactId>, 2> crit;
      for (int a = 0; a < 2; ++a) {
        if (s.conf[a].empty()) continue;
        h[a] = find("holding", {kArm[a], obj.symbol, s.conf[a], s.pos}).value_or(-1);
        at[a] = find("at", {kArm[a], s.conf[a]}).value_or(-1);
        for (int b = 0; b < num_objects(); ++b)
          crit[a].push_back(find("iscrit", {sym_.objects[b].symbol, s.conf[a]}).value_or(-1));
      }
      holding_[o].push_back(h);
      at_[o].push_back(at);
      crit_[o].push_back(crit);
    }
  }
}

DecodedState TaskGeometry::decode(const task::State& s) const {
  DecodedState d;
  d.slot.assign(num_objects(), -1);
  for (int o = 0; o < num_objects(); ++o)
    for (size_t k = 0; k < on_surface_[o].size(); ++k) {
      if (on_surface_[o][k] >= 0 && s.test(on_surface_[o][k])) d.slot[o] = static_cast<int>(k);
      for (int a = 0; a < 2; ++a) {
        if (holding_[o][k][a] >= 0 && s.test(holding_[o][k][a])) {
          d.held[a] = o;
          d.held_slot[a] = static_cast<int>(k);
        }
        if (at_[o][k][a] >= 0 && s.test(at_[o][k][a])) d.at[a] = ConfRef{o, static_cast<int>(k), a, false};
      }
    }
  for (int a = 0; a < 2; ++a)
    if (at_home_[a] >= 0 && s.test(at_home_[a])) d.at[a] = ConfRef{-1, -1, a, true};
  return d;
}

std::vector<uint64_t> TaskGeometry::key(const task::State& s) const {
  std::vector<uint64_t> w = s.words();
  for (size_t i = 0; i < w.size() && i < mask_.size(); ++i) w[i] &= mask_[i];
  return w;
}

std::optional<task::FactId> TaskGeometry::iscrit(int blocker, int object, int slot, int arm) const {
  const auto& v = crit_[object][slot][arm];
  if (blocker < 0 || blocker >= static_cast<int>(v.size()) || v[blocker] < 0) return std::nullopt;
  return v[blocker];
}

std::optional<task::FactId> TaskGeometry::unreach(int arm, int object, int slot) const {
  const Slot& s = sym_.objects[object].slots[slot];
  if (s.conf[arm].empty()) return std::nullopt;
  return find("unreach", {kArm[arm], s.conf[arm]});
}

std::optional<task::FactId> TaskGeometry::infeas(int object, int slot) const {
  return find("infeas", {sym_.objects[object].slots[slot].pos, sym_.objects[object].symbol});
}

std::vector<int> TaskGeometry::known_critical(const task::State& s, int object, int slot, int arm) const {
  std::vector<int> out;
  const auto& v = crit_[object][slot][arm];
  for (size_t b = 0; b < v.size(); ++b)
    if (v[b] >= 0 && s.test(v[b])) out.push_back(static_cast<int>(b));
  return out;
}

}  // namespace htamp::tamp
