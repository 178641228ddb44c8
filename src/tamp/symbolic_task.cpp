#include "tamp/symbolic_task.h"

#include <cctype>
#include <chrono>
#include <set>
#include <sstream>

#include "core/error.h"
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

}  // namespace

std::string default_domain_file() { return std::string(HTAMP_SOURCE_DIR) + "/domains/tabletop/htamp-domain.pddl"; }

SymbolicTask build_symbolic_task(const scene::Problem& p, const std::vector<std::array<bool, 2>>& reaches,
                                 const SymbolicOptions& options) {
  SymbolicTask t;
  std::set<std::string> used;
  for (size_t i = 0; i < p.movable.size(); ++i) {
    ObjectSymbols o;
    o.name = p.movable[i].name;
    o.symbol = identifier(o.name, static_cast<int>(i), used);
    Slot initial;
    initial.pos = "p-" + o.symbol;
    o.slots.push_back(initial);
    t.objects.push_back(o);
  }
  auto object_of = [&](const std::string& name) -> ObjectSymbols& {
    for (ObjectSymbols& o : t.objects)
      if (o.name == name) return o;
    throw InputError("htamp: goal names unknown object '" + name + "'");
  };

  // The goal: holding literals need no new slot; region literals get a goal slot.
  std::vector<std::string> goal_parts;
  std::vector<std::pair<std::string, std::string>> holds;  // (arm symbol or "", object symbol)
  std::vector<OnGoal> on_goals;
  for (const scene::Literal& lit : p.goal) {
    if (lit.negated) throw InputError(lit.where, "htamp: negated goal literals are not supported");
    switch (lit.predicate) {
      case scene::Literal::Predicate::Holding: {
        ObjectSymbols& o = object_of(lit.args.at(1));
        const std::string& arm = lit.args.at(0);
        std::string a;
        if (arm == "left") a = "larm";
        else if (arm == "right") a = "rarm";
        else if (arm.empty() || arm[0] != '?') throw InputError(lit.where, "htamp: unknown arm '" + arm + "'");
        holds.emplace_back(a, o.symbol);
        break;
      }
      case scene::Literal::Predicate::OnRegion:
      case scene::Literal::Predicate::InRegion: {
        ObjectSymbols& o = object_of(lit.args.at(0));
        if (!p.find_region(lit.args.at(1))) throw InputError(lit.where, "htamp: unknown region '" + lit.args.at(1) + "'");
        Slot g;
        g.kind = Slot::Kind::Goal;
        g.region = lit.args.at(1);
        g.pos = "p-" + o.symbol + "-g" + std::to_string(o.slots.size());
        o.slots.push_back(g);
        goal_parts.push_back("(on-surface " + o.symbol + " " + g.pos + ")");
        break;
      }
      case scene::Literal::Predicate::On:
        on_goals.push_back({lit.args.at(0), lit.args.at(1), lit.where});
        break;
    }
  }
  for (ObjectSymbols& o : t.objects)
    for (int k = 1; k <= options.away_slots; ++k) {
      Slot a;
      a.kind = Slot::Kind::Away;
      a.pos = "p-" + o.symbol + "-a" + std::to_string(k);
      o.slots.push_back(a);
    }
  const std::string stacking_init = add_stacking_symbols(p, t, on_goals, reaches, options, goal_parts);
  for (size_t i = 0; i < t.objects.size(); ++i)
    for (Slot& s : t.objects[i].slots)
      for (int arm = 0; arm < 2; ++arm)
        if (s.arms ? (*s.arms)[arm] : reaches[i][arm]) s.conf[arm] = "q" + s.pos.substr(1) + "-" + kArmSuffix[arm];

  std::ostringstream pr;
  pr << "(define (problem " << identifier(p.name.empty() ? "htamp" : p.name, 0, used) << ")\n  (:domain tabletop-htamp)\n  (:objects";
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
  pr << ")\n  (:init (at larm home-l) (at rarm home-r) (handempty larm) (handempty rarm)\n"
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
  pr << "  )\n  (:goal (and";
  for (const std::string& g : goal_parts) pr << " " << g;
  for (const auto& [arm, sym] : holds) {
    const ObjectSymbols* o = nullptr;
    for (const ObjectSymbols& x : t.objects)
      if (x.symbol == sym) o = &x;
    std::vector<std::string> alternatives;
    for (const Slot& s : o->slots)
      for (int a = 0; a < 2; ++a)
        if (!s.conf[a].empty() && (arm.empty() || arm == kArmSymbol[a]))
          alternatives.push_back("(holding " + std::string(kArmSymbol[a]) + " " + sym + " " + s.conf[a] + " " + s.pos + ")");
    if (alternatives.empty()) throw InputError("htamp: no arm reaches '" + o->name + "' to hold it");
    if (alternatives.size() == 1) {
      pr << " " << alternatives[0];
    } else {
      pr << " (or";
      for (const std::string& a : alternatives) pr << " " << a;
      pr << ")";
    }
  }
  pr << ")))\n";
  t.problem_text = pr.str();

  const std::string domain_file = options.domain_file.empty() ? default_domain_file() : options.domain_file;
  t.domain = pddl::read_domain_file(domain_file);
  t.problem = pddl::parse_problem(t.problem_text, p.name + ".pddl", t.domain);
  const auto t0 = std::chrono::steady_clock::now();
  task::GroundingOptions g;
  g.dynamic_predicates = {"iscrit", "unreach", "infeas"};
  t.task = task::ground(t.domain, t.problem, g);
  t.ground_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

}  // namespace htamp::tamp
