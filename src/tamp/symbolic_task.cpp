#include "tamp/symbolic_task.h"

#include <cctype>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/stopwatch.h"
#include "pddl/parser.h"
#include "task/grounding.h"
#include "tamp/stacking_symbols.h"

namespace htamp::tamp {

namespace {

const char* kArmSymbol[2] = {"larm", "rarm"};
const char* kArmSuffix[2] = {"l", "r"};

// A PDDL identifier for a scene name: lower case letters, digits, '-' and '_', starting with a letter.
std::string identifier(const std::string& name, int index, std::set<std::string>& used) {
  std::string s;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    s += std::isalnum(u) || c == '-' || c == '_' ? static_cast<char>(std::tolower(u)) : '_';
  }
  static const std::set<std::string> reserved = {"larm", "rarm", "home-l", "home-r", "either", "object", "and", "or", "not"};
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0])) || reserved.count(s) || used.count(s))
    s = "obj-" + std::to_string(index);
  used.insert(s);
  return s;
}

// The goal as read from the scene; region literals have added goal slots to the objects.
struct GoalSymbols {
  std::vector<std::string> parts;                          // conjuncts: region goals, then `on` goals
  std::vector<std::pair<std::string, std::string>> holds;  // (arm symbol or "", object symbol)
  std::vector<OnGoal> on_goals;                            // left to add_stacking_symbols
};

// One object per movable object, each with only its initial slot.
std::vector<ObjectSymbols> initial_objects(const scene::Problem& p, std::set<std::string>& used) {
  std::vector<ObjectSymbols> objects;
  for (size_t i = 0; i < p.movable.size(); ++i) {
    ObjectSymbols o;
    o.name = p.movable[i].name;
    o.symbol = identifier(o.name, static_cast<int>(i), used);
    Slot initial;
    initial.pos = "p-" + o.symbol;
    o.slots.push_back(initial);
    objects.push_back(o);
  }
  return objects;
}

ObjectSymbols& goal_object(SymbolicTask& t, const std::string& name) {
  for (ObjectSymbols& o : t.objects)
    if (o.name == name) return o;
  throw InputError("htamp: goal names unknown object '" + name + "'");
}

// The arm symbol of a holding literal: "" when it names a variable (any arm).
std::string holding_arm(const scene::Literal& lit) {
  const std::string& arm = lit.args.at(0);
  if (arm == "left") return "larm";
  if (arm == "right") return "rarm";
  if (arm.empty() || arm[0] != '?') throw InputError(lit.where, "htamp: unknown arm '" + arm + "'");
  return "";
}

// Holding literals need no new slot; region literals get a goal slot; `on` literals wait for the stacking.
GoalSymbols read_goal(const scene::Problem& p, SymbolicTask& t) {
  GoalSymbols goal;
  for (const scene::Literal& lit : p.goal) {
    if (lit.negated) throw InputError(lit.where, "htamp: negated goal literals are not supported");
    switch (lit.predicate) {
      case scene::Literal::Predicate::Holding: {
        ObjectSymbols& o = goal_object(t, lit.args.at(1));
        goal.holds.emplace_back(holding_arm(lit), o.symbol);
        break;
      }
      case scene::Literal::Predicate::OnRegion:
      case scene::Literal::Predicate::InRegion: {
        ObjectSymbols& o = goal_object(t, lit.args.at(0));
        if (!p.find_region(lit.args.at(1))) throw InputError(lit.where, "htamp: unknown region '" + lit.args.at(1) + "'");
        Slot g;
        g.kind = Slot::Kind::Goal;
        g.region = lit.args.at(1);
        g.pos = "p-" + o.symbol + "-g" + std::to_string(o.slots.size());
        o.slots.push_back(g);
        goal.parts.push_back("(on-surface " + o.symbol + " " + g.pos + ")");
        break;
      }
      case scene::Literal::Predicate::On:
        goal.on_goals.push_back({lit.args.at(0), lit.args.at(1), lit.where});
        break;
    }
  }
  return goal;
}

void add_away_slots(SymbolicTask& t, int away_slots) {
  for (ObjectSymbols& o : t.objects)
    for (int k = 1; k <= away_slots; ++k) {
      Slot a;
      a.kind = Slot::Kind::Away;
      a.pos = "p-" + o.symbol + "-a" + std::to_string(k);
      o.slots.push_back(a);
    }
}

// The configuration symbol of position p-X for an arm: q-X-l / q-X-r. Appended piecewise: inlined,
// "q" + std::string&& trips a false -Wrestrict of GCC 12.
std::string conf_symbol(const std::string& pos, int arm) {
  std::string q = "q";
  q.append(pos, 1);
  q += "-";
  q += kArmSuffix[arm];
  return q;
}

// A configuration symbol per slot and arm that may hold the object there (the slot's arms, else its reach).
void add_conf_symbols(SymbolicTask& t, const std::vector<std::array<bool, 2>>& reaches) {
  for (size_t i = 0; i < t.objects.size(); ++i)
    for (Slot& s : t.objects[i].slots)
      for (int arm = 0; arm < 2; ++arm)
        if (s.arms ? (*s.arms)[arm] : reaches[i][arm]) s.conf[arm] = conf_symbol(s.pos, arm);
}

// The :objects section: objects, positions, configurations, zones.
void write_objects(std::ostream& pr, const SymbolicTask& t) {
  pr << "  (:objects";
  for (const ObjectSymbols& o : t.objects) pr << " " << o.symbol;
  pr << " - obj\n   ";
  for (const ObjectSymbols& o : t.objects)
    for (const Slot& s : o.slots) pr << " " << s.pos;
  pr << " - pos\n   ";
  for (const ObjectSymbols& o : t.objects)
    for (const Slot& s : o.slots)
      for (int arm = 0; arm < 2; ++arm)
        if (!s.conf[arm].empty()) pr << " " << s.conf[arm];
  pr << " - conf";
  if (!t.zones.empty()) {
    pr << "\n   ";
    for (const std::string& z : t.zones) pr << " " << z;
    pr << " - zone";
  }
  pr << ")\n";
}

// The :init section: arms at home, one line per object (where it stands, its grasps), then the stacking facts.
void write_init(std::ostream& pr, const SymbolicTask& t, const std::string& stacking_init) {
  pr << "  (:init (at larm home-l) (at rarm home-r) (handempty larm) (handempty rarm)\n"
     << "         (home larm home-l) (home rarm home-r)\n";
  for (const ObjectSymbols& o : t.objects) {
    pr << "        (on-surface " << o.symbol << " " << o.slots[0].pos << ")";
    for (const Slot& s : o.slots)
      for (int arm = 0; arm < 2; ++arm)
        if (!s.conf[arm].empty())
          pr << " (arm-conf " << kArmSymbol[arm] << " " << s.conf[arm] << ") (grasp-conf " << kArmSymbol[arm] << " "
             << s.conf[arm] << " " << o.symbol << " " << s.pos << ")";
    pr << "\n";
  }
  pr << stacking_init;
  pr << "  )\n";
}

// A holding goal: the disjunction over the slots and arms (`arm`, or any when "") that may hold the object.
std::string holding_goal(const SymbolicTask& t, const std::string& arm, const std::string& sym) {
  const ObjectSymbols* o = nullptr;
  for (const ObjectSymbols& x : t.objects)
    if (x.symbol == sym) o = &x;
  std::vector<std::string> alternatives;
  for (const Slot& s : o->slots)
    for (int a = 0; a < 2; ++a)
      if (!s.conf[a].empty() && (arm.empty() || arm == kArmSymbol[a]))
        alternatives.push_back("(holding " + std::string(kArmSymbol[a]) + " " + sym + " " + s.conf[a] + " " + s.pos + ")");
  if (alternatives.empty()) throw InputError("htamp: no arm reaches '" + o->name + "' to hold it");
  if (alternatives.size() == 1) return alternatives[0];
  std::string d = "(or";
  for (const std::string& a : alternatives) d += " " + a;
  return d + ")";
}

void write_goal(std::ostream& pr, const SymbolicTask& t, const GoalSymbols& goal) {
  pr << "  (:goal (and";
  for (const std::string& g : goal.parts) pr << " " << g;
  for (const auto& [arm, sym] : goal.holds) pr << " " << holding_goal(t, arm, sym);
  pr << "))";
}

std::string problem_text(const std::string& name, const SymbolicTask& t, const std::string& stacking_init,
                         const GoalSymbols& goal) {
  std::ostringstream pr;
  pr << "(define (problem " << name << ")\n  (:domain tabletop-htamp)\n";
  write_objects(pr, t);
  write_init(pr, t, stacking_init);
  write_goal(pr, t, goal);
  pr << ")\n";
  return pr.str();
}

// Parses the domain and t.problem_text, and grounds them (timed: SymbolicTask::ground_seconds).
void parse_and_ground(const scene::Problem& p, const SymbolicOptions& options, SymbolicTask& t) {
  const std::string domain_file = options.domain_file.empty() ? default_domain_file() : options.domain_file;
  t.domain = pddl::read_domain_file(domain_file);
  t.problem = pddl::parse_problem(t.problem_text, p.name + ".pddl", t.domain);
  const Stopwatch grounding;
  task::GroundingOptions g;
  g.dynamic_predicates = {"iscrit", "unreach", "infeas"};
  t.task = task::ground(t.domain, t.problem, g);
  t.ground_seconds = grounding.seconds();
}

}  // namespace

std::string default_domain_file() { return std::string(HTAMP_SOURCE_DIR) + "/domains/tabletop/htamp-domain.pddl"; }

SymbolicTask build_symbolic_task(const scene::Problem& p, const std::vector<std::array<bool, 2>>& reaches,
                                 const SymbolicOptions& options) {
  SymbolicTask t;
  std::set<std::string> used;  // PDDL names taken, the problem's own name last
  t.objects = initial_objects(p, used);
  GoalSymbols goal = read_goal(p, t);
  add_away_slots(t, options.away_slots);
  const std::string stacking_init = add_stacking_symbols(p, t, goal.on_goals, reaches, options, goal.parts);
  add_conf_symbols(t, reaches);
  t.problem_text = problem_text(identifier(p.name.empty() ? "htamp" : p.name, 0, used), t, stacking_init, goal);
  parse_and_ground(p, options, t);
  return t;
}

}  // namespace htamp::tamp
