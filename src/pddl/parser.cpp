#include "pddl/parser.h"

#include <fstream>
#include <functional>
#include <sstream>

#include "core/file.h"
#include "pddl/sexpr.h"

namespace htamp::pddl {

namespace {

[[noreturn]] void fail(const SourceLocation& where, const std::string& message) { throw InputError(where, message); }
[[noreturn]] void fail(const SExpr& at, const std::string& message) { fail(at.where, message); }

// Requirements this parser understands.
const std::set<std::string> kSupportedRequirements = {
    ":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions",
    ":conditional-effects", ":adl"};

// Requirements we know but do not plan with: refused by name, so that a domain that needs them is
// never silently misread.
const std::map<std::string, std::string> kRefusedRequirements = {
    {":fluents", "numeric fluents"},
    {":numeric-fluents", "numeric fluents"},
    {":object-fluents", "object fluents"},
    {":action-costs", "action costs (numeric fluents)"},
    {":durative-actions", "durative actions"},
    {":duration-inequalities", "durative actions"},
    {":continuous-effects", "continuous effects"},
    {":derived-predicates", "derived predicates"},
    {":timed-initial-literals", "timed initial literals"},
    {":preferences", "preferences"},
    {":constraints", "state trajectory constraints"}};

bool is_keyword(const SExpr& e) { return e.is_symbol() && !e.symbol.empty() && e.symbol[0] == ':'; }
bool is_variable_name(const std::string& s) { return s.size() > 1 && s[0] == '?'; }
bool is_plain_name(const std::string& s) {
  return !s.empty() && s[0] != '?' && s[0] != ':' && s[0] != '-' && s != "(" && s != ")";
}

const SExpr& expect_list(const SExpr& e, const std::string& what) {
  if (!e.is_list) fail(e, "expected " + what + ", found " + e.describe());
  return e;
}

const std::string& expect_name(const SExpr& e, const std::string& what) {
  if (e.is_list || !is_plain_name(e.symbol)) fail(e, "expected " + what + ", found " + e.describe());
  return e.symbol;
}

// "(head ...)": the head symbol of a list, or "" when the list is empty or starts with a list.
const std::string& head_of(const SExpr& e) {
  static const std::string kNone;
  if (!e.is_list || e.children.empty() || e.children.front().is_list) return kNone;
  return e.children.front().symbol;
}

void check_requirements(const SExpr& section, std::set<std::string>& into) {
  for (size_t i = 1; i < section.children.size(); ++i) {
    const SExpr& r = section.children[i];
    if (!is_keyword(r)) fail(r, "expected a requirement such as ':strips', found " + r.describe());
    if (auto refused = kRefusedRequirements.find(r.symbol); refused != kRefusedRequirements.end()) {
      fail(r, "requirement " + r.symbol + " is not supported: htamp plans without " + refused->second);
    }
    if (!kSupportedRequirements.count(r.symbol)) fail(r, "unknown requirement '" + r.symbol + "'");
    into.insert(r.symbol);
  }
}

// Sections whose absence of support we name rather than calling them unknown.
std::string refused_section_reason(const std::string& keyword) {
  if (keyword == ":functions") return "numeric fluents are not supported";
  if (keyword == ":durative-action") return "durative actions are not supported";
  if (keyword == ":derived") return "derived predicates are not supported";
  if (keyword == ":constraints") return "state trajectory constraints are not supported";
  if (keyword == ":metric") return "plan metrics (numeric fluents, action costs) are not supported";
  return "";
}

// One entry of a typed list "a b - t c - (either u v) d".
struct TypedEntry {
  const SExpr* name;
  std::vector<const SExpr*> types;  // empty: untyped (object)
};

std::vector<TypedEntry> read_typed_list(const SExpr& list, size_t first, const std::string& what) {
  std::vector<TypedEntry> entries;
  size_t pending_from = 0;
  for (size_t i = first; i < list.children.size(); ++i) {
    const SExpr& e = list.children[i];
    if (e.is_symbol("-")) {
      if (entries.size() == pending_from) fail(e, "expected " + what + " before '-'");
      if (i + 1 >= list.children.size()) fail(e, "expected a type after '-'");
      const SExpr& t = list.children[++i];
      std::vector<const SExpr*> types;
      if (t.is_list) {
        if (head_of(t) != "either") fail(t, "expected a type name or '(either ...)', found " + t.describe());
        if (t.children.size() < 2) fail(t, "expected at least one type in '(either ...)'");
        for (size_t k = 1; k < t.children.size(); ++k) {
          expect_name(t.children[k], "a type name in '(either ...)'");
          types.push_back(&t.children[k]);
        }
      } else {
        expect_name(t, "a type name after '-'");
        types.push_back(&t);
      }
      for (size_t k = pending_from; k < entries.size(); ++k) entries[k].types = types;
      pending_from = entries.size();
    } else {
      if (e.is_list) fail(e, "expected " + what + ", found " + e.describe());
      entries.push_back(TypedEntry{&e, {}});
    }
  }
  return entries;
}

// Variables in scope while reading a formula or effect: a stack so that quantifiers shadow.
struct Scope {
  std::vector<Variable>* table;
  std::vector<std::pair<std::string, int>> visible;

  int find(const std::string& name) const {
    for (auto it = visible.rbegin(); it != visible.rend(); ++it)
      if (it->first == name) return it->second;
    return -1;
  }
};

// Reads formulas and effects; shared by the domain (actions) and the problem (goal).
class FormulaReader {
 public:
  // `objects` resolves a constant or object name to its id, or -1.
  FormulaReader(const Domain& domain, std::function<int(const std::string&)> objects, std::string object_word)
      : domain_(domain), objects_(std::move(objects)), object_word_(std::move(object_word)) {}

  TypeSet resolve_types(const std::vector<const SExpr*>& names) const {
    TypeSet set;
    if (names.empty()) set.alternatives.push_back(kObjectType);
    for (const SExpr* n : names) {
      auto it = domain_.type_index.find(n->symbol);
      if (it == domain_.type_index.end()) fail(*n, "unknown type '" + n->symbol + "'");
      set.alternatives.push_back(it->second);
    }
    return set;
  }

  // Declares "(?x ?y - t)" in the scope; returns the new variable indices.
  std::vector<int> declare_variables(const SExpr& list, size_t first, Scope& scope, bool forbid_duplicates) {
    std::vector<int> ids;
    for (const TypedEntry& e : read_typed_list(list, first, "a variable such as '?x'")) {
      if (!is_variable_name(e.name->symbol)) fail(*e.name, "expected a variable such as '?x', found " + e.name->describe());
      if (forbid_duplicates) {
        for (int id : ids)
          if ((*scope.table)[id].name == e.name->symbol) fail(*e.name, "duplicate variable '" + e.name->symbol + "'");
      }
      int id = static_cast<int>(scope.table->size());
      scope.table->push_back(Variable{e.name->symbol, resolve_types(e.types)});
      scope.visible.emplace_back(e.name->symbol, id);
      ids.push_back(id);
    }
    return ids;
  }

  Term term(const SExpr& e, const Scope& scope) const {
    if (e.is_list) fail(e, "expected a variable or " + object_word_ + ", found " + e.describe());
    if (is_variable_name(e.symbol)) {
      int v = scope.find(e.symbol);
      if (v < 0) fail(e, "unknown variable '" + e.symbol + "'");
      return Term{true, v};
    }
    if (!is_plain_name(e.symbol)) fail(e, "expected a variable or " + object_word_ + ", found " + e.describe());
    int o = objects_(e.symbol);
    if (o < 0) fail(e, "unknown " + object_word_ + " '" + e.symbol + "'");
    return Term{false, o};
  }

  PredicateId atom(const SExpr& e, const Scope& scope, std::vector<Term>& args) const {
    const std::string& name = e.children.front().symbol;
    auto it = domain_.predicate_index.find(name);
    if (it == domain_.predicate_index.end()) fail(e.children.front(), "unknown predicate '" + name + "'");
    const Predicate& p = domain_.predicates[it->second];
    size_t arity = e.children.size() - 1;
    if (arity != p.parameters.size()) {
      fail(e, "predicate '" + name + "' takes " + std::to_string(p.parameters.size()) + " argument" +
                  (p.parameters.size() == 1 ? "" : "s") + ", found " + std::to_string(arity));
    }
    for (size_t i = 1; i < e.children.size(); ++i) args.push_back(term(e.children[i], scope));
    return it->second;
  }

  Formula formula(const SExpr& e, Scope& scope) {
    Formula f;
    f.where = e.where;
    if (!e.is_list) fail(e, "expected a formula '(...)', found " + e.describe());
    if (e.children.empty()) return f;  // "()" is the empty conjunction
    const SExpr& head = e.children.front();
    if (head.is_list) fail(head, "expected a predicate or connective, found " + head.describe());
    const std::string& h = head.symbol;
    size_t n = e.children.size() - 1;
    if (h == "and" || h == "or") {
      f.kind = h == "and" ? Formula::Kind::And : Formula::Kind::Or;
      for (size_t i = 1; i < e.children.size(); ++i) f.children.push_back(formula(e.children[i], scope));
    } else if (h == "not") {
      if (n != 1) fail(e, "expected exactly one formula in '(not ...)', found " + std::to_string(n));
      f.kind = Formula::Kind::Not;
      f.children.push_back(formula(e.children[1], scope));
    } else if (h == "imply") {
      if (n != 2) fail(e, "expected two formulas in '(imply ...)', found " + std::to_string(n));
      f.kind = Formula::Kind::Imply;
      f.children.push_back(formula(e.children[1], scope));
      f.children.push_back(formula(e.children[2], scope));
    } else if (h == "exists" || h == "forall") {
      if (n != 2) fail(e, "expected '(" + h + " (variables) formula)'");
      expect_list(e.children[1], "a variable list '(?x - type ...)' after '" + h + "'");
      f.kind = h == "exists" ? Formula::Kind::Exists : Formula::Kind::Forall;
      size_t depth = scope.visible.size();
      f.bound_variables = declare_variables(e.children[1], 0, scope, true);
      f.children.push_back(formula(e.children[2], scope));
      scope.visible.resize(depth);
    } else if (h == "=") {
      if (n != 2) fail(e, "expected two terms in '(= ...)', found " + std::to_string(n));
      for (size_t i = 1; i <= 2; ++i) {
        if (e.children[i].is_list) fail(e.children[i], "numeric fluents are not supported: expected a variable or " + object_word_ + " in '(= ...)'");
      }
      f.kind = Formula::Kind::Equals;
      f.args.push_back(term(e.children[1], scope));
      f.args.push_back(term(e.children[2], scope));
    } else if (h == "<" || h == ">" || h == "<=" || h == ">=") {
      fail(head, "numeric comparison '" + h + "' is not supported (numeric fluents)");
    } else if (h == "when") {
      fail(head, "'when' is a conditional effect, not allowed in a formula");
    } else {
      if (!is_plain_name(h)) fail(head, "expected a predicate or connective, found " + head.describe());
      f.kind = Formula::Kind::Atom;
      f.predicate = atom(e, scope, f.args);
    }
    return f;
  }

  Effect effect(const SExpr& e, Scope& scope) {
    Effect eff;
    eff.where = e.where;
    if (!e.is_list) fail(e, "expected an effect '(...)', found " + e.describe());
    if (e.children.empty()) return eff;
    const SExpr& head = e.children.front();
    if (head.is_list) fail(head, "expected a predicate, 'and', 'not', 'forall' or 'when', found " + head.describe());
    const std::string& h = head.symbol;
    size_t n = e.children.size() - 1;
    if (h == "and") {
      for (size_t i = 1; i < e.children.size(); ++i) eff.children.push_back(effect(e.children[i], scope));
    } else if (h == "forall") {
      if (n != 2) fail(e, "expected '(forall (variables) effect)'");
      expect_list(e.children[1], "a variable list '(?x - type ...)' after 'forall'");
      eff.kind = Effect::Kind::Forall;
      size_t depth = scope.visible.size();
      eff.bound_variables = declare_variables(e.children[1], 0, scope, true);
      eff.children.push_back(effect(e.children[2], scope));
      scope.visible.resize(depth);
    } else if (h == "when") {
      if (n != 2) fail(e, "expected '(when condition effect)'");
      eff.kind = Effect::Kind::When;
      eff.condition.push_back(formula(e.children[1], scope));
      eff.children.push_back(effect(e.children[2], scope));
    } else if (h == "not") {
      if (n != 1) fail(e, "expected exactly one atom in '(not ...)', found " + std::to_string(n));
      const SExpr& a = e.children[1];
      static const std::set<std::string> kConnectives = {"=", "and", "or", "not", "imply", "exists", "forall", "when"};
      if (!a.is_list || a.children.empty() || a.children.front().is_list || !is_plain_name(a.children.front().symbol) ||
          kConnectives.count(a.children.front().symbol))
        fail(a, "expected an atom '(predicate ...)' to delete, found " + a.describe());
      eff.kind = Effect::Kind::Delete;
      eff.predicate = atom(a, scope, eff.args);
    } else if (h == "increase" || h == "decrease" || h == "assign" || h == "scale-up" || h == "scale-down") {
      fail(head, "numeric effect '" + h + "' is not supported (numeric fluents)");
    } else if (h == "or" || h == "exists" || h == "imply" || h == "=") {
      fail(head, "'" + h + "' is not allowed in an effect, expected an atom, 'and', 'not', 'forall' or 'when'");
    } else {
      if (!is_plain_name(h)) fail(head, "expected a predicate, found " + head.describe());
      eff.kind = Effect::Kind::Add;
      eff.predicate = atom(e, scope, eff.args);
    }
    return eff;
  }

 private:
  const Domain& domain_;
  std::function<int(const std::string&)> objects_;
  std::string object_word_;
};

// Adds (or merges) an object declared under the given types.
void declare_object(std::vector<Object>& objects, std::map<std::string, ObjectId>& index, const SExpr& name,
                    const TypeSet& types) {
  auto [it, fresh] = index.emplace(name.symbol, static_cast<ObjectId>(objects.size()));
  if (fresh) objects.push_back(Object{name.symbol, {}, name.where});
  Object& o = objects[it->second];
  for (TypeId t : types.alternatives) {
    bool known = false;
    for (TypeId u : o.types) known = known || u == t;
    if (!known) o.types.push_back(t);
  }
}

class DomainParser {
 public:
  Domain parse(const SExpr& top) {
    if (head_of(top) != "define") fail(top, "expected '(define (domain NAME) ...)', found " + top.describe());
    if (top.children.size() < 2) fail(top, "expected '(domain NAME)' after 'define'");
    const SExpr& header = top.children[1];
    if (head_of(header) != "domain") {
      if (head_of(header) == "problem") fail(header, "expected a domain, found a problem '(problem ...)'");
      fail(header, "expected '(domain NAME)', found " + header.describe());
    }
    if (header.children.size() != 2) fail(header, "expected exactly one name in '(domain NAME)'");
    domain_.name = expect_name(header.children[1], "a domain name");
    domain_.types.push_back(Type{"object", {}, header.where});
    domain_.type_index["object"] = kObjectType;
    bool seen_actions = false;
    for (size_t i = 2; i < top.children.size(); ++i) {
      const SExpr& s = top.children[i];
      const std::string& key = head_of(s);
      if (!s.is_list || key.empty() || key[0] != ':')
        fail(s, "expected a domain section such as '(:predicates ...)', found " + s.describe());
      if (key == ":requirements") {
        check_requirements(s, domain_.requirements);
      } else if (key == ":types") {
        if (seen_actions) fail(s, "'(:types ...)' must come before the actions");
        read_types(s);
      } else if (key == ":constants") {
        read_constants(s);
      } else if (key == ":predicates") {
        read_predicates(s);
      } else if (key == ":action") {
        seen_actions = true;
        read_action(s);
      } else if (std::string why = refused_section_reason(key); !why.empty()) {
        fail(s.children.front(), "'" + key + "': " + why);
      } else {
        fail(s.children.front(), "unknown domain section '" + key +
                                     "', expected :requirements, :types, :constants, :predicates or :action");
      }
    }
    return std::move(domain_);
  }

 private:
  TypeId type_by_name(const SExpr& name) {
    auto [it, fresh] = domain_.type_index.emplace(name.symbol, static_cast<TypeId>(domain_.types.size()));
    if (fresh) domain_.types.push_back(Type{name.symbol, {}, name.where});
    return it->second;
  }

  void read_types(const SExpr& s) {
    for (const TypedEntry& e : read_typed_list(s, 1, "a type name")) {
      const std::string& name = expect_name(*e.name, "a type name");
      if (name == "object") {
        if (!e.types.empty()) fail(*e.name, "the root type 'object' cannot have a parent type");
        continue;
      }
      TypeId t = type_by_name(*e.name);
      for (const SExpr* p : e.types) {
        TypeId parent = type_by_name(*p);
        if (parent == t) fail(*p, "type '" + name + "' cannot be its own parent");
        bool known = false;
        for (TypeId q : domain_.types[t].parents) known = known || q == parent;
        if (!known) domain_.types[t].parents.push_back(parent);
      }
    }
    // Types declared without a parent (or only used as one) are subtypes of "object".
    for (size_t t = 1; t < domain_.types.size(); ++t)
      if (domain_.types[t].parents.empty()) domain_.types[t].parents.push_back(kObjectType);
    // A cycle would make every subtype test loop: refuse it.
    std::vector<int> state(domain_.types.size(), 0);  // 0 unvisited, 1 on stack, 2 done
    std::function<void(TypeId)> visit = [&](TypeId t) {
      state[t] = 1;
      for (TypeId p : domain_.types[t].parents) {
        if (state[p] == 1) fail(domain_.types[t].where, "type hierarchy has a cycle through '" + domain_.types[t].name + "'");
        if (state[p] == 0) visit(p);
      }
      state[t] = 2;
    };
    for (size_t t = 0; t < domain_.types.size(); ++t)
      if (state[t] == 0) visit(static_cast<TypeId>(t));
  }

  FormulaReader reader() {
    return FormulaReader(
        domain_,
        [this](const std::string& n) {
          auto it = domain_.constant_index.find(n);
          return it == domain_.constant_index.end() ? -1 : it->second;
        },
        "constant");
  }

  void read_constants(const SExpr& s) {
    FormulaReader r = reader();
    for (const TypedEntry& e : read_typed_list(s, 1, "a constant name")) {
      expect_name(*e.name, "a constant name");
      declare_object(domain_.constants, domain_.constant_index, *e.name, r.resolve_types(e.types));
    }
  }

  void read_predicates(const SExpr& s) {
    FormulaReader r = reader();
    for (size_t i = 1; i < s.children.size(); ++i) {
      const SExpr& p = s.children[i];
      if (!p.is_list || p.children.empty()) fail(p, "expected a predicate declaration '(name ?x ...)', found " + p.describe());
      Predicate pred;
      pred.name = expect_name(p.children.front(), "a predicate name");
      if (pred.name == "=" || pred.name == "and" || pred.name == "or" || pred.name == "not")
        fail(p.children.front(), "'" + pred.name + "' is reserved and cannot be declared as a predicate");
      pred.where = p.where;
      if (domain_.predicate_index.count(pred.name)) fail(p.children.front(), "duplicate predicate '" + pred.name + "'");
      Scope scope{&pred.parameters, {}};
      r.declare_variables(p, 1, scope, false);
      domain_.predicate_index[pred.name] = static_cast<PredicateId>(domain_.predicates.size());
      domain_.predicates.push_back(std::move(pred));
    }
  }

  void read_action(const SExpr& s) {
    if (s.children.size() < 2) fail(s, "expected an action name after ':action'");
    ActionSchema a;
    a.name = expect_name(s.children[1], "an action name");
    a.where = s.where;
    for (const ActionSchema& other : domain_.actions)
      if (other.name == a.name) fail(s.children[1], "duplicate action '" + a.name + "'");
    FormulaReader r = reader();
    Scope scope{&a.variables, {}};
    bool seen_parameters = false, seen_precondition = false, seen_effect = false;
    for (size_t i = 2; i < s.children.size(); i += 2) {
      const SExpr& key = s.children[i];
      if (!is_keyword(key)) fail(key, "expected ':parameters', ':precondition' or ':effect', found " + key.describe());
      if (i + 1 >= s.children.size()) fail(key, "expected a value after '" + key.symbol + "'");
      const SExpr& value = s.children[i + 1];
      if (key.symbol == ":parameters") {
        if (seen_parameters || seen_precondition || seen_effect)
          fail(key, "':parameters' must come first and only once in an action");
        seen_parameters = true;
        expect_list(value, "a parameter list '(?x - type ...)'");
        r.declare_variables(value, 0, scope, true);
        a.num_parameters = static_cast<int>(a.variables.size());
      } else if (key.symbol == ":precondition") {
        if (seen_precondition) fail(key, "duplicate ':precondition'");
        seen_precondition = true;
        a.precondition = r.formula(value, scope);
      } else if (key.symbol == ":effect") {
        if (seen_effect) fail(key, "duplicate ':effect'");
        seen_effect = true;
        a.effect = r.effect(value, scope);
      } else {
        fail(key, "unknown action key '" + key.symbol + "', expected ':parameters', ':precondition' or ':effect'");
      }
    }
    domain_.actions.push_back(std::move(a));
  }

  Domain domain_;
};

class ProblemParser {
 public:
  explicit ProblemParser(const Domain& domain) : domain_(domain) {}

  Problem parse(const SExpr& top) {
    if (head_of(top) != "define") fail(top, "expected '(define (problem NAME) ...)', found " + top.describe());
    if (top.children.size() < 2) fail(top, "expected '(problem NAME)' after 'define'");
    const SExpr& header = top.children[1];
    if (head_of(header) != "problem") {
      if (head_of(header) == "domain") fail(header, "expected a problem, found a domain '(domain ...)'");
      fail(header, "expected '(problem NAME)', found " + header.describe());
    }
    if (header.children.size() != 2) fail(header, "expected exactly one name in '(problem NAME)'");
    problem_.name = expect_name(header.children[1], "a problem name");
    problem_.objects = domain_.constants;
    problem_.object_index = domain_.constant_index;
    bool seen_domain = false, seen_goal = false, seen_init = false;
    for (size_t i = 2; i < top.children.size(); ++i) {
      const SExpr& s = top.children[i];
      const std::string& key = head_of(s);
      if (!s.is_list || key.empty() || key[0] != ':')
        fail(s, "expected a problem section such as '(:init ...)', found " + s.describe());
      if (key == ":domain") {
        if (s.children.size() != 2) fail(s, "expected '(:domain NAME)'");
        problem_.domain_name = expect_name(s.children[1], "a domain name");
        if (problem_.domain_name != domain_.name)
          fail(s.children[1], "problem is for domain '" + problem_.domain_name + "' but the domain is '" + domain_.name + "'");
        seen_domain = true;
      } else if (key == ":requirements") {
        std::set<std::string> ignored;
        check_requirements(s, ignored);
      } else if (key == ":objects") {
        if (seen_init || seen_goal) fail(s, "'(:objects ...)' must come before ':init' and ':goal'");
        read_objects(s);
      } else if (key == ":init") {
        if (seen_init) fail(s.children.front(), "duplicate ':init'");
        seen_init = true;
        read_init(s);
      } else if (key == ":goal") {
        if (seen_goal) fail(s.children.front(), "duplicate ':goal'");
        if (s.children.size() != 2) fail(s, "expected exactly one formula in '(:goal ...)'");
        seen_goal = true;
        FormulaReader r = reader();
        Scope scope{&problem_.goal_variables, {}};
        problem_.goal = r.formula(s.children[1], scope);
      } else if (std::string why = refused_section_reason(key); !why.empty()) {
        fail(s.children.front(), "'" + key + "': " + why);
      } else {
        fail(s.children.front(), "unknown problem section '" + key + "', expected :domain, :objects, :init or :goal");
      }
    }
    if (!seen_domain) fail(top, "problem has no '(:domain NAME)'");
    if (!seen_goal) fail(top, "problem has no '(:goal ...)'");
    return std::move(problem_);
  }

 private:
  FormulaReader reader() {
    return FormulaReader(
        domain_,
        [this](const std::string& n) {
          auto it = problem_.object_index.find(n);
          return it == problem_.object_index.end() ? -1 : it->second;
        },
        "object");
  }

  void read_objects(const SExpr& s) {
    FormulaReader r = reader();
    for (const TypedEntry& e : read_typed_list(s, 1, "an object name")) {
      expect_name(*e.name, "an object name");
      declare_object(problem_.objects, problem_.object_index, *e.name, r.resolve_types(e.types));
    }
  }

  void read_init(const SExpr& s) {
    FormulaReader r = reader();
    std::vector<Variable> no_variables;
    Scope scope{&no_variables, {}};
    for (size_t i = 1; i < s.children.size(); ++i) {
      const SExpr& a = s.children[i];
      const std::string& h = head_of(a);
      if (h == "not") continue;  // closed world: negative initial literals say nothing new
      if (h == "=") fail(a.children.front(), "'=' in ':init' is not supported (numeric fluents)");
      if (!a.is_list || h.empty() || !is_plain_name(h) || h == "and" || h == "or")
        fail(a, "expected an initial atom '(predicate object ...)', found " + a.describe());
      GroundAtom atom;
      atom.where = a.where;
      std::vector<Term> args;
      atom.predicate = r.atom(a, scope, args);
      for (const Term& t : args) {
        if (t.is_variable) fail(a, "variables are not allowed in ':init'");
        atom.args.push_back(t.index);
      }
      problem_.init.push_back(std::move(atom));
    }
  }

  const Domain& domain_;
  Problem problem_;
};

}  // namespace

bool is_subtype(const Domain& domain, TypeId t, TypeId ancestor) {
  if (t == ancestor || ancestor == kObjectType) return true;
  for (TypeId p : domain.types[t].parents)
    if (is_subtype(domain, p, ancestor)) return true;
  return false;
}

bool object_has_type(const Domain& domain, const Object& o, const TypeSet& type) {
  for (TypeId have : o.types)
    for (TypeId want : type.alternatives)
      if (is_subtype(domain, have, want)) return true;
  return false;
}

Domain parse_domain(std::string_view text, const std::string& file) {
  SExpr top = read_sexpr(text, file);
  Domain d = DomainParser().parse(top);
  d.file = file;
  return d;
}

Problem parse_problem(std::string_view text, const std::string& file, const Domain& domain) {
  SExpr top = read_sexpr(text, file);
  Problem p = ProblemParser(domain).parse(top);
  p.file = file;
  // Objects declared without a type are of type "object".
  for (Object& o : p.objects)
    if (o.types.empty()) o.types.push_back(kObjectType);
  return p;
}

Domain read_domain_file(const std::string& path) { return parse_domain(read_text_file(path), path); }
Problem read_problem_file(const std::string& path, const Domain& domain) {
  return parse_problem(read_text_file(path), path, domain);
}

}  // namespace htamp::pddl
