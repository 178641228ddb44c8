#include "task/grounding.h"

#include <algorithm>
#include <functional>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"

namespace htamp::task {

namespace {

using pddl::Effect;
using pddl::Formula;
using pddl::ObjectId;
using pddl::PredicateId;
using pddl::Term;

// Interned ground atoms "(predicate args...)" as ints, with what grounding knows about each.
class AtomTable {
 public:
  int find(const std::vector<int>& key) const {
    auto it = index_.find(key);
    return it == index_.end() ? -1 : it->second;
  }
  int intern(const std::vector<int>& key) {
    auto [it, fresh] = index_.emplace(key, static_cast<int>(keys_.size()));
    if (fresh) {
      keys_.push_back(key);
      in_init_.push_back(0);
      reachable_.push_back(0);
    }
    return it->second;
  }
  const std::vector<int>& key(int atom) const { return keys_[atom]; }
  int size() const { return static_cast<int>(keys_.size()); }
  bool in_init(int atom) const { return in_init_[atom]; }
  void set_in_init(int atom) { in_init_[atom] = 1; }
  bool reachable(int atom) const { return reachable_[atom]; }
  // Returns true if the atom was not reachable before.
  bool mark_reachable(int atom) {
    if (reachable_[atom]) return false;
    reachable_[atom] = 1;
    return true;
  }
  void reset_reachable() { std::fill(reachable_.begin(), reachable_.end(), 0); }

 private:
  std::unordered_map<std::vector<int>, int, IntVectorHash> index_;
  std::vector<std::vector<int>> keys_;
  std::vector<char> in_init_;
  std::vector<char> reachable_;
};

// A literal over interned atoms: 2*atom + (1 if negated).
using Literal = int;
inline Literal make_literal(int atom, bool negated) { return 2 * atom + (negated ? 1 : 0); }
inline int literal_atom(Literal l) { return l >> 1; }
inline bool literal_negated(Literal l) { return l & 1; }

// A ground formula in negation normal form, simplified as it is built.
struct GroundFormula {
  enum class Kind { True, False, Literal, And, Or };
  Kind kind = Kind::True;
  Literal literal = 0;
  std::vector<GroundFormula> children;
};

using Conjunction = std::vector<Literal>;  // sorted, unique, consistent
using Dnf = std::vector<Conjunction>;

// A literal used to prune parameter bindings: checked as soon as its variables are bound.
struct PruneLiteral {
  enum class Kind { Atom, NegatedAtom, Equal, NotEqual };
  Kind kind = Kind::Atom;
  PredicateId predicate = -1;
  std::vector<Term> args;
};

// The effect of one ground action before it is attached to a precondition disjunct.
struct RawEffect {
  Conjunction condition;
  std::vector<int> add, del;  // atoms
};

struct CandidateAction {
  int schema = -1;
  std::vector<int> args;
  Conjunction pre;
  std::vector<RawEffect> effects;  // effects[0] has the empty condition (unconditional)
  bool auxiliary = false;
  bool alive = true;
};

class Grounder {
 public:
  Grounder(const pddl::Domain& d, const pddl::Problem& p, const GroundingOptions& o, GroundingStatistics& s)
      : domain_(d), problem_(p), options_(o), stats_(s) {}

  Task run() {
    classify_predicates();
    for (const pddl::GroundAtom& a : problem_.init) atoms_.set_in_init(atoms_.intern(key_of(a.predicate, a.args)));
    for (int a = 0; a < atoms_.size(); ++a) atoms_.mark_reachable(a);
    find_reachable_bindings();
    instantiate_actions();
    filter_by_relaxed_reachability();
    compile_away_constant_facts();
    return build_task();
  }

 private:
  // ----- predicates and objects -----

  void classify_predicates() {
    size_t n = domain_.predicates.size();
    fluent_.assign(n, 0);
    dynamic_.assign(n, 0);
    for (const std::string& name : options_.dynamic_predicates) {
      auto it = domain_.predicate_index.find(name);
      if (it == domain_.predicate_index.end())
        throw InputError(SourceLocation{domain_.file, 0, 0}, "dynamic predicate '" + name + "' is not declared in the domain");
      dynamic_[it->second] = 1;
      fluent_[it->second] = 1;
    }
    std::function<void(const Effect&)> mark = [&](const Effect& e) {
      if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete) fluent_[e.predicate] = 1;
      for (const Effect& c : e.children) mark(c);
    };
    for (const pddl::ActionSchema& a : domain_.actions) mark(a.effect);
  }

  const std::vector<ObjectId>& objects_of(const pddl::TypeSet& type) {
    auto cached = objects_by_typeset_.find(&type);
    if (cached != objects_by_typeset_.end()) return *cached->second;
    const std::vector<ObjectId>& objects = objects_of_alternatives(type);
    objects_by_typeset_.emplace(&type, &objects);
    return objects;
  }

  const std::vector<ObjectId>& objects_of_alternatives(const pddl::TypeSet& type) {
    std::vector<int> key = type.alternatives;
    std::sort(key.begin(), key.end());
    auto it = objects_by_type_.find(key);
    if (it != objects_by_type_.end()) return it->second;
    std::vector<ObjectId> objects;
    for (size_t o = 0; o < problem_.objects.size(); ++o)
      if (pddl::object_has_type(domain_, problem_.objects[o], type)) objects.push_back(static_cast<ObjectId>(o));
    return objects_by_type_.emplace(key, std::move(objects)).first->second;
  }

  std::vector<int> key_of(PredicateId p, const std::vector<int>& args) const {
    std::vector<int> k;
    k.reserve(args.size() + 1);
    k.push_back(p);
    k.insert(k.end(), args.begin(), args.end());
    return k;
  }

  const std::vector<int>& key_of(PredicateId p, const std::vector<Term>& args, const std::vector<int>& binding) {
    key_buffer_.clear();
    key_buffer_.push_back(p);
    for (const Term& t : args) key_buffer_.push_back(t.is_variable ? binding[t.index] : t.index);
    return key_buffer_;
  }

  // Calls f() for every assignment of objects to `variables` (cartesian product over their types).
  void for_each_assignment(const std::vector<int>& variables, const std::vector<pddl::Variable>& table,
                           std::vector<int>& binding, const std::function<void()>& f, size_t i = 0) {
    if (i == variables.size()) {
      f();
      return;
    }
    const std::vector<ObjectId>& objects = objects_of(table[variables[i]].type);
    for (ObjectId o : objects) {
      binding[variables[i]] = o;
      for_each_assignment(variables, table, binding, f, i + 1);
    }
  }

  void tick() {
    if ((++ticks_ & 0xfff) == 0) options_.deadline.check();
  }

  // ----- step 1: parameter bindings reachable in the relaxation -----

  static void collect_prune_literals(const Formula& f, bool positive, std::vector<PruneLiteral>& out, bool& impossible) {
    switch (f.kind) {
      case Formula::Kind::Atom:
        out.push_back(PruneLiteral{positive ? PruneLiteral::Kind::Atom : PruneLiteral::Kind::NegatedAtom, f.predicate, f.args});
        break;
      case Formula::Kind::Equals:
        out.push_back(PruneLiteral{positive ? PruneLiteral::Kind::Equal : PruneLiteral::Kind::NotEqual, -1, f.args});
        break;
      case Formula::Kind::Not:
        collect_prune_literals(f.children[0], !positive, out, impossible);
        break;
      case Formula::Kind::And:
      case Formula::Kind::Or:
        if ((f.kind == Formula::Kind::And) == positive)
          for (const Formula& c : f.children) collect_prune_literals(c, positive, out, impossible);
        break;
      case Formula::Kind::Imply:
        if (!positive) {
          collect_prune_literals(f.children[0], true, out, impossible);
          collect_prune_literals(f.children[1], false, out, impossible);
        }
        break;
      case Formula::Kind::True:
      case Formula::Kind::False:
        if ((f.kind == Formula::Kind::False) == positive) impossible = true;
        break;
      default:
        break;  // quantifiers: checked exactly after binding
    }
  }

  bool prune_literal_holds(const PruneLiteral& l, const std::vector<int>& binding) {
    auto value = [&](const Term& t) { return t.is_variable ? binding[t.index] : t.index; };
    switch (l.kind) {
      case PruneLiteral::Kind::Equal:
        return value(l.args[0]) == value(l.args[1]);
      case PruneLiteral::Kind::NotEqual:
        return value(l.args[0]) != value(l.args[1]);
      case PruneLiteral::Kind::Atom: {
        if (dynamic_[l.predicate]) return true;
        int a = atoms_.find(key_of(l.predicate, l.args, binding));
        if (a < 0) return false;
        return fluent_[l.predicate] ? atoms_.reachable(a) : atoms_.in_init(a);
      }
      case PruneLiteral::Kind::NegatedAtom: {
        if (fluent_[l.predicate]) return true;
        int a = atoms_.find(key_of(l.predicate, l.args, binding));
        return a < 0 || !atoms_.in_init(a);
      }
    }
    return true;
  }

  // An atom of the precondition that binds the variables at depths [first, end) at once: its reachable
  // instances matching the variables bound before, instead of every object of each type. Kept up to date
  // as atoms become reachable, so that it visits what the cartesian product would, in the same order.
  struct Generator {
    int literal = -1;
    size_t first = 0, end = 0;
    bool built = false;
    std::vector<int> bound_args;  // argument positions bound before `first` (the look-up key, in order)
    std::vector<int> offset_of;   // parameter -> its depth minus `first`, or -1 if bound elsewhere
    std::vector<std::vector<char>> admits;  // [depth - first][object]: of the parameter's type
    // key -> the values of the variables at depths [first, end), sorted (the cartesian product's order)
    std::unordered_map<std::vector<int>, std::vector<std::vector<int>>, IntVectorHash> matches;
  };

  struct SchemaPlan {
    std::vector<int> order;                      // parameter binding order
    std::vector<std::vector<int>> checks;        // per depth: prune literals whose variables are then bound
    std::vector<PruneLiteral> literals;
    bool impossible = false;
    std::vector<int> generator_at;  // per depth: index into generators, or -1
    std::vector<Generator> generators;
    std::unordered_set<std::vector<int>, IntVectorHash> seen;
    std::vector<std::vector<int>> bindings;
  };

  void plan_schema(const pddl::ActionSchema& a, SchemaPlan& plan) {
    collect_prune_literals(a.precondition, true, plan.literals, plan.impossible);
    // Bind first the variables of static atoms (most selective), then of fluent atoms.
    std::vector<int> by_priority(plan.literals.size());
    for (size_t i = 0; i < by_priority.size(); ++i) by_priority[i] = static_cast<int>(i);
    auto rank = [&](const PruneLiteral& l) {
      if (l.kind != PruneLiteral::Kind::Atom) return 2;
      return fluent_[l.predicate] ? 1 : 0;
    };
    std::stable_sort(by_priority.begin(), by_priority.end(),
                     [&](int x, int y) { return rank(plan.literals[x]) < rank(plan.literals[y]); });
    std::vector<char> placed(a.num_parameters, 0);
    for (int li : by_priority) {
      if (rank(plan.literals[li]) == 2) continue;
      const size_t first = plan.order.size();
      bool parameters_only = true;
      for (const Term& t : plan.literals[li].args) {
        if (t.is_variable && t.index >= a.num_parameters) parameters_only = false;
        if (t.is_variable && t.index < a.num_parameters && !placed[t.index]) {
          placed[t.index] = 1;
          plan.order.push_back(t.index);
        }
      }
      if (rank(plan.literals[li]) < 2 && !dynamic_[plan.literals[li].predicate] && parameters_only &&
          plan.order.size() > first) {
        Generator g;
        g.literal = li;
        g.first = first;
        g.end = plan.order.size();
        plan.generators.push_back(std::move(g));
      }
    }
    for (int v = 0; v < a.num_parameters; ++v)
      if (!placed[v]) plan.order.push_back(v);
    std::vector<int> depth_of(a.num_parameters, 0);
    for (size_t d = 0; d < plan.order.size(); ++d) depth_of[plan.order[d]] = static_cast<int>(d);
    plan.generator_at.assign(plan.order.size(), -1);
    for (size_t gi = 0; gi < plan.generators.size(); ++gi) {
      Generator& g = plan.generators[gi];
      plan.generator_at[g.first] = static_cast<int>(gi);
      const PruneLiteral& l = plan.literals[g.literal];
      for (size_t i = 0; i < l.args.size(); ++i)
        if (l.args[i].is_variable && static_cast<size_t>(depth_of[l.args[i].index]) < g.first) g.bound_args.push_back(static_cast<int>(i));
    }
    plan.checks.assign(std::max<size_t>(plan.order.size(), 1), {});
    std::vector<char> generated(plan.literals.size(), 0);  // a generator's matches hold its literal
    for (const Generator& g : plan.generators) generated[g.literal] = 1;
    for (size_t li = 0; li < plan.literals.size(); ++li) {
      if (generated[li]) continue;
      int depth = 0;
      for (const Term& t : plan.literals[li].args)
        if (t.is_variable) depth = std::max(depth, depth_of[t.index]);
      plan.checks[depth].push_back(static_cast<int>(li));
    }
  }

  // Marks every atom the binding may add (conditions ignored) as reachable; true if any was new.
  bool mark_adds(const pddl::ActionSchema& a, const Effect& e, std::vector<int>& binding) {
    bool changed = false;
    switch (e.kind) {
      case Effect::Kind::And:
      case Effect::Kind::When:
        for (const Effect& c : e.children) changed = mark_adds(a, c, binding) || changed;
        break;
      case Effect::Kind::Forall:
        for_each_assignment(e.bound_variables, a.variables, binding,
                            [&] { changed = mark_adds(a, e.children[0], binding) || changed; });
        break;
      case Effect::Kind::Add:
        mark_reachable(atoms_.intern(key_of(e.predicate, e.args, binding)), changed);
        break;
      case Effect::Kind::Delete:
        break;
    }
    return changed;
  }

  // Adds a reachable atom of the generator's predicate to its matches, if it fits the literal.
  void add_match(const SchemaPlan& plan, Generator& g, const std::vector<int>& k) {
    const PruneLiteral& l = plan.literals[g.literal];
    if (k.size() != l.args.size() + 1) return;
    std::vector<int> values(g.end - g.first, -1);
    for (size_t i = 0; i < l.args.size(); ++i) {
      const Term& t = l.args[i];
      const int v = k[i + 1];
      if (!t.is_variable) {
        if (v != t.index) return;
      } else if (g.offset_of[t.index] >= 0) {
        int& slot = values[g.offset_of[t.index]];
        if (!g.admits[g.offset_of[t.index]][v] || (slot >= 0 && slot != v)) return;
        slot = v;
      }
    }
    std::vector<int> key;
    for (int i : g.bound_args) key.push_back(k[i + 1]);
    std::vector<std::vector<int>>& list = g.matches[key];
    auto at = std::lower_bound(list.begin(), list.end(), values);
    if (at == list.end() || *at != values) list.insert(at, std::move(values));
  }

  void build_generator(const pddl::ActionSchema& a, int schema, int index) {
    SchemaPlan& plan = plans_[schema];
    Generator& g = plan.generators[index];
    g.offset_of.assign(a.num_parameters, -1);
    g.admits.assign(g.end - g.first, std::vector<char>(problem_.objects.size(), 0));
    for (size_t d = g.first; d < g.end; ++d) {
      g.offset_of[plan.order[d]] = static_cast<int>(d - g.first);
      for (ObjectId o : objects_of(a.variables[plan.order[d]].type)) g.admits[d - g.first][o] = 1;
    }
    const PredicateId p = plan.literals[g.literal].predicate;
    for (int atom = 0; atom < atoms_.size(); ++atom)
      if (atoms_.key(atom)[0] == p && atoms_.reachable(atom)) add_match(plan, g, atoms_.key(atom));
    generators_of_[p].push_back({schema, index});
    g.built = true;
  }

  // An atom became reachable: the generators over its predicate see it at once.
  void mark_reachable(int atom, bool& changed) {
    if (!atoms_.mark_reachable(atom)) return;
    changed = true;
    auto it = generators_of_.find(atoms_.key(atom)[0]);
    if (it == generators_of_.end()) return;
    for (auto [schema, index] : it->second) add_match(plans_[schema], plans_[schema].generators[index], atoms_.key(atom));
  }

  bool checks_hold(const SchemaPlan& plan, size_t depth, const std::vector<int>& binding) {
    for (int li : plan.checks[depth])
      if (!prune_literal_holds(plan.literals[li], binding)) return false;
    return true;
  }

  // The cartesian product's visit of depths [g.first, g.end) over the generator's matches: tuples in
  // ascending order, the next one looked up after each subtree (the subtree may add matches), and each
  // depth's checks evaluated once per prefix, as the product evaluates them.
  void enumerate_matches(const pddl::ActionSchema& a, SchemaPlan& plan, int index, std::vector<int>& binding,
                         bool& changed) {
    Generator& g = plan.generators[index];
    if (!g.built) build_generator(a, static_cast<int>(&plan - plans_.data()), index);
    const PruneLiteral& l = plan.literals[g.literal];
    std::vector<int> key;
    for (int i : g.bound_args) key.push_back(binding[l.args[i].index]);
    const std::vector<std::vector<int>>& list = g.matches[key];  // node-based map: stays valid as it grows
    const size_t n = g.end - g.first;
    std::vector<int> previous;
    size_t failed_at = n;  // depth offset whose checks failed for previous's prefix, or n
    for (auto it = list.begin(); it != list.end();) {
      const std::vector<int> values = *it;
      size_t same = 0;  // length of the prefix shared with the previous tuple
      if (!previous.empty())
        while (same < n && values[same] == previous[same]) ++same;
      if (failed_at < same) {  // the product skipped every tuple under the failed prefix
        it = std::upper_bound(list.begin(), list.end(), values);
        continue;
      }
      for (size_t d = 0; d < n; ++d) binding[plan.order[g.first + d]] = values[d];
      failed_at = n;
      for (size_t d = previous.empty() ? 0 : same; d < n && failed_at == n; ++d)
        if (!checks_hold(plan, g.first + d, binding)) failed_at = d;
      previous = values;
      if (failed_at == n) enumerate(a, plan, binding, g.end, changed);
      it = std::upper_bound(list.begin(), list.end(), values);
    }
  }

  void enumerate(const pddl::ActionSchema& a, SchemaPlan& plan, std::vector<int>& binding, size_t depth, bool& changed) {
    tick();
    if (depth == plan.order.size()) {
      std::vector<int> args(binding.begin(), binding.begin() + a.num_parameters);
      if (plan.seen.insert(args).second) {
        plan.bindings.push_back(args);
        ++stats_.candidate_bindings;
        changed = mark_adds(a, a.effect, binding) || changed;
      }
      return;
    }
    if (plan.generator_at[depth] >= 0) {
      enumerate_matches(a, plan, plan.generator_at[depth], binding, changed);
      return;
    }
    int var = plan.order[depth];
    for (ObjectId o : objects_of(a.variables[var].type)) {
      binding[var] = o;
      if (checks_hold(plan, depth, binding)) enumerate(a, plan, binding, depth + 1, changed);
    }
  }

  void find_reachable_bindings() {
    plans_.resize(domain_.actions.size());
    for (size_t i = 0; i < domain_.actions.size(); ++i) plan_schema(domain_.actions[i], plans_[i]);
    bool changed = true;
    while (changed) {
      changed = false;
      ++stats_.reachability_passes;
      for (size_t i = 0; i < domain_.actions.size(); ++i) {
        const pddl::ActionSchema& a = domain_.actions[i];
        SchemaPlan& plan = plans_[i];
        if (plan.impossible) continue;
        std::vector<int> binding(a.variables.size(), 0);
        if (plan.order.empty()) {
          // No parameters: the literals without variables are checked here.
          bool ok = true;
          for (int li : plan.checks[0]) ok = ok && prune_literal_holds(plan.literals[li], binding);
          if (ok) enumerate(a, plan, binding, 0, changed);
        } else {
          enumerate(a, plan, binding, 0, changed);
        }
      }
    }
  }

  // ----- step 2: instantiate, normalize -----

  // Value of a ground atom known at grounding time: 1 true, 0 false, -1 unknown (a fluent literal).
  int atom_value(PredicateId p, int atom) const {
    if (dynamic_[p]) return -1;
    if (!fluent_[p]) return atom >= 0 && atoms_.in_init(atom) ? 1 : 0;
    if (atom < 0 || !atoms_.reachable(atom)) return 0;  // never true, even in the relaxation
    return -1;
  }

  static GroundFormula constant(bool value) {
    GroundFormula g;
    g.kind = value ? GroundFormula::Kind::True : GroundFormula::Kind::False;
    return g;
  }

  // Conjunction (and=true) or disjunction of simplified parts.
  static GroundFormula junction(bool is_and, std::vector<GroundFormula> parts) {
    GroundFormula g;
    g.kind = is_and ? GroundFormula::Kind::And : GroundFormula::Kind::Or;
    GroundFormula::Kind neutral = is_and ? GroundFormula::Kind::True : GroundFormula::Kind::False;
    GroundFormula::Kind absorbing = is_and ? GroundFormula::Kind::False : GroundFormula::Kind::True;
    for (GroundFormula& p : parts) {
      if (p.kind == absorbing) return constant(!is_and);
      if (p.kind == neutral) continue;
      if (p.kind == g.kind) {
        for (GroundFormula& c : p.children) g.children.push_back(std::move(c));
      } else {
        g.children.push_back(std::move(p));
      }
    }
    if (g.children.empty()) return constant(is_and);
    if (g.children.size() == 1) return std::move(g.children[0]);
    return g;
  }

  GroundFormula instantiate(const Formula& f, const std::vector<pddl::Variable>& table, std::vector<int>& binding,
                            bool positive) {
    tick();
    switch (f.kind) {
      case Formula::Kind::True:
        return constant(positive);
      case Formula::Kind::False:
        return constant(!positive);
      case Formula::Kind::Equals: {
        auto value = [&](const Term& t) { return t.is_variable ? binding[t.index] : t.index; };
        return constant((value(f.args[0]) == value(f.args[1])) == positive);
      }
      case Formula::Kind::Atom: {
        const std::vector<int>& key = key_of(f.predicate, f.args, binding);
        int atom = dynamic_[f.predicate] ? atoms_.intern(key) : atoms_.find(key);
        int v = atom_value(f.predicate, atom);
        if (v >= 0) return constant((v == 1) == positive);
        GroundFormula g;
        g.kind = GroundFormula::Kind::Literal;
        g.literal = make_literal(atom, !positive);
        return g;
      }
      case Formula::Kind::Not:
        return instantiate(f.children[0], table, binding, !positive);
      case Formula::Kind::And:
      case Formula::Kind::Or: {
        std::vector<GroundFormula> parts;
        for (const Formula& c : f.children) {
          parts.push_back(instantiate(c, table, binding, positive));
          // Short-circuit on an absorbing element.
          bool is_and = (f.kind == Formula::Kind::And) == positive;
          if (parts.back().kind == (is_and ? GroundFormula::Kind::False : GroundFormula::Kind::True)) break;
        }
        return junction((f.kind == Formula::Kind::And) == positive, std::move(parts));
      }
      case Formula::Kind::Imply: {
        // a -> b  ==  !a | b
        std::vector<GroundFormula> parts;
        parts.push_back(instantiate(f.children[0], table, binding, !positive));
        parts.push_back(instantiate(f.children[1], table, binding, positive));
        return junction(!positive, std::move(parts));
      }
      case Formula::Kind::Exists:
      case Formula::Kind::Forall: {
        bool is_and = (f.kind == Formula::Kind::Forall) == positive;
        std::vector<GroundFormula> parts;
        for_each_assignment(f.bound_variables, table, binding,
                            [&] { parts.push_back(instantiate(f.children[0], table, binding, positive)); });
        return junction(is_and, std::move(parts));
      }
    }
    return constant(true);
  }

  // Conjunction of two consistent conjunctions, or false if they contradict.
  static bool conjoin(const Conjunction& a, const Conjunction& b, Conjunction& out) {
    out.clear();
    std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    out.erase(std::unique(out.begin(), out.end()), out.end());
    for (size_t i = 1; i < out.size(); ++i)
      if (literal_atom(out[i]) == literal_atom(out[i - 1])) return false;
    return true;
  }

  // Drops duplicate conjunctions and those implied by (supersets of) others.
  static void absorb(Dnf& dnf) {
    std::sort(dnf.begin(), dnf.end(), [](const Conjunction& x, const Conjunction& y) {
      return x.size() != y.size() ? x.size() < y.size() : x < y;
    });
    dnf.erase(std::unique(dnf.begin(), dnf.end()), dnf.end());
    if (dnf.size() > 512) return;  // quadratic; only worth it on small sets
    Dnf kept;
    for (Conjunction& c : dnf) {
      bool subsumed = false;
      for (const Conjunction& k : kept)
        if (std::includes(c.begin(), c.end(), k.begin(), k.end())) {
          subsumed = true;
          break;
        }
      if (!subsumed) kept.push_back(std::move(c));
    }
    dnf = std::move(kept);
  }

  Dnf to_dnf(const GroundFormula& g, const std::string& what) {
    tick();
    switch (g.kind) {
      case GroundFormula::Kind::True:
        return Dnf{Conjunction{}};
      case GroundFormula::Kind::False:
        return Dnf{};
      case GroundFormula::Kind::Literal:
        return Dnf{Conjunction{g.literal}};
      case GroundFormula::Kind::Or: {
        Dnf out;
        for (const GroundFormula& c : g.children) {
          Dnf d = to_dnf(c, what);
          for (Conjunction& x : d) out.push_back(std::move(x));
        }
        absorb(out);
        return out;
      }
      case GroundFormula::Kind::And: {
        Dnf out{Conjunction{}};
        Conjunction merged;
        for (const GroundFormula& c : g.children) {
          Dnf d = to_dnf(c, what);
          Dnf next;
          size_t literals = 0;
          for (const Conjunction& x : out)
            for (const Conjunction& y : d) {
              if (conjoin(x, y, merged)) {
                literals += merged.size() + 1;
                if (literals > options_.max_dnf_literals)
                  throw InputError(SourceLocation{domain_.file, 0, 0},
                                   what + ": disjunctive normal form exceeds " + std::to_string(options_.max_dnf_literals) + " literals");
                next.push_back(merged);
              }
            }
          absorb(next);
          out = std::move(next);
          if (out.empty()) break;
        }
        return out;
      }
    }
    return Dnf{};
  }

  Dnf product(const Dnf& a, const Dnf& b) {
    Dnf out;
    Conjunction merged;
    for (const Conjunction& x : a)
      for (const Conjunction& y : b)
        if (conjoin(x, y, merged)) out.push_back(merged);
    absorb(out);
    return out;
  }

  // Flattens an effect into (condition, add/delete atom) pairs, grouped by condition.
  void collect_effects(const pddl::ActionSchema& a, const Effect& e, std::vector<int>& binding, const Dnf& condition,
                       std::map<Conjunction, RawEffect>& out) {
    switch (e.kind) {
      case Effect::Kind::And:
        for (const Effect& c : e.children) collect_effects(a, c, binding, condition, out);
        break;
      case Effect::Kind::Forall:
        for_each_assignment(e.bound_variables, a.variables, binding,
                            [&] { collect_effects(a, e.children[0], binding, condition, out); });
        break;
      case Effect::Kind::When: {
        GroundFormula c = instantiate(e.condition[0], a.variables, binding, true);
        if (c.kind == GroundFormula::Kind::False) break;
        Dnf d = product(condition, to_dnf(c, "effect condition of action '" + a.name + "'"));
        if (!d.empty()) collect_effects(a, e.children[0], binding, d, out);
        break;
      }
      case Effect::Kind::Add:
      case Effect::Kind::Delete: {
        const std::vector<int>& key = key_of(e.predicate, e.args, binding);
        int atom;
        if (e.kind == Effect::Kind::Add || dynamic_[e.predicate]) {
          atom = atoms_.intern(key);
        } else {
          atom = atoms_.find(key);
          if (atom < 0 || !atoms_.reachable(atom)) break;  // deleting what is never true
        }
        for (const Conjunction& c : condition) {
          RawEffect& r = out[c];
          r.condition = c;
          (e.kind == Effect::Kind::Add ? r.add : r.del).push_back(atom);
        }
        break;
      }
    }
  }

  void instantiate_actions() {
    for (size_t s = 0; s < domain_.actions.size(); ++s) {
      const pddl::ActionSchema& a = domain_.actions[s];
      std::vector<std::vector<int>>& bindings = plans_[s].bindings;
      std::sort(bindings.begin(), bindings.end());
      for (const std::vector<int>& args : bindings) {
        std::vector<int> binding(a.variables.size(), 0);
        std::copy(args.begin(), args.end(), binding.begin());
        GroundFormula pre = instantiate(a.precondition, a.variables, binding, true);
        if (pre.kind == GroundFormula::Kind::False) continue;
        Dnf pre_dnf = to_dnf(pre, "precondition of action '" + a.name + "'");
        if (pre_dnf.empty()) continue;
        std::map<Conjunction, RawEffect> grouped;
        collect_effects(a, a.effect, binding, Dnf{Conjunction{}}, grouped);
        for (Conjunction& p : pre_dnf) {
          CandidateAction c;
          c.schema = static_cast<int>(s);
          c.args = args;
          c.pre = std::move(p);
          c.effects.push_back(RawEffect{});
          for (const auto& [cond, raw] : grouped) attach_effect(c, raw);
          candidates_.push_back(std::move(c));
        }
      }
    }
  }

  // Adds an effect to an action, dropping the condition literals its precondition already implies
  // and the effect if its condition contradicts the precondition.
  static void attach_effect(CandidateAction& c, const RawEffect& raw) {
    Conjunction condition;
    for (Literal l : raw.condition) {
      if (std::binary_search(c.pre.begin(), c.pre.end(), l)) continue;
      if (std::binary_search(c.pre.begin(), c.pre.end(), l ^ 1)) return;
      condition.push_back(l);
    }
    RawEffect* target = &c.effects[0];
    if (!condition.empty()) {
      target = nullptr;
      for (RawEffect& e : c.effects)
        if (e.condition == condition) target = &e;
      if (!target) {
        c.effects.push_back(RawEffect{condition, {}, {}});
        target = &c.effects.back();
      }
    }
    target->add.insert(target->add.end(), raw.add.begin(), raw.add.end());
    target->del.insert(target->del.end(), raw.del.begin(), raw.del.end());
  }

  // ----- step 3: exact relaxed reachability over the ground actions -----

  bool literal_relaxed_true(Literal l) const {
    if (literal_negated(l)) return true;  // over-approximation: negations are not tracked
    return atoms_.reachable(literal_atom(l)) || atom_is_dynamic(literal_atom(l));
  }

  bool atom_is_dynamic(int atom) const { return atom >= 0 && atom < atoms_.size() && dynamic_[atoms_.key(atom)[0]]; }

  void filter_by_relaxed_reachability() {
    options_.deadline.check();
    // Relaxed operators: one per (action, effect), precondition = action pre + effect condition.
    struct Op {
      int action;
      int effect;
      int unsatisfied;
    };
    std::vector<Op> ops;
    std::unordered_map<int, std::vector<int>> waiting;  // atom -> ops needing it
    atoms_.reset_reachable();
    std::vector<int> queue;
    for (int a = 0; a < atoms_.size(); ++a)
      if (atoms_.in_init(a) && atoms_.mark_reachable(a)) queue.push_back(a);
    std::vector<int> ready;
    for (size_t i = 0; i < candidates_.size(); ++i) {
      const CandidateAction& c = candidates_[i];
      for (size_t e = 0; e < c.effects.size(); ++e) {
        Op op{static_cast<int>(i), static_cast<int>(e), 0};
        int id = static_cast<int>(ops.size());
        auto need = [&](Literal l) {
          if (literal_negated(l) || atom_is_dynamic(literal_atom(l))) return;
          ++op.unsatisfied;
          waiting[literal_atom(l)].push_back(id);
        };
        for (Literal l : c.pre) need(l);
        for (Literal l : c.effects[e].condition) need(l);
        ops.push_back(op);
        if (op.unsatisfied == 0) ready.push_back(id);
      }
    }
    // Atoms already true count at once.
    for (int a : queue) {
      auto it = waiting.find(a);
      if (it == waiting.end()) continue;
      for (int id : it->second)
        if (--ops[id].unsatisfied == 0) ready.push_back(id);
    }
    std::vector<char> effect_reached;
    std::vector<size_t> effect_base(candidates_.size() + 1, 0);
    for (size_t i = 0; i < candidates_.size(); ++i) effect_base[i + 1] = effect_base[i] + candidates_[i].effects.size();
    effect_reached.assign(effect_base.back(), 0);
    while (!ready.empty()) {
      tick();
      int id = ready.back();
      ready.pop_back();
      const Op& op = ops[id];
      effect_reached[effect_base[op.action] + op.effect] = 1;
      for (int atom : candidates_[op.action].effects[op.effect].add) {
        if (!atoms_.mark_reachable(atom)) continue;
        auto it = waiting.find(atom);
        if (it == waiting.end()) continue;
        for (int w : it->second)
          if (--ops[w].unsatisfied == 0) ready.push_back(w);
      }
    }
    for (size_t i = 0; i < candidates_.size(); ++i) {
      CandidateAction& c = candidates_[i];
      if (!effect_reached[effect_base[i]]) {
        c.alive = false;
        continue;
      }
      std::vector<RawEffect> kept;
      for (size_t e = 0; e < c.effects.size(); ++e)
        if (e == 0 || effect_reached[effect_base[i] + e]) kept.push_back(std::move(c.effects[e]));
      c.effects = std::move(kept);
    }
  }

  // ----- step 4: facts no reachable action changes are constants -----

  void compile_away_constant_facts() {
    changed_.assign(atoms_.size(), 0);
    for (const CandidateAction& c : candidates_) {
      if (!c.alive) continue;
      for (const RawEffect& e : c.effects) {
        for (int a : e.add) changed_[a] = 1;
        for (int a : e.del) changed_[a] = 1;
      }
    }
    // 1 true, 0 false, -1 varies.
    auto value = [this](int atom) -> int {
      if (atom_is_dynamic(atom)) return -1;
      if (atom >= static_cast<int>(changed_.size()) || !changed_[atom]) return atoms_.in_init(atom) ? 1 : 0;
      if (!atoms_.reachable(atom)) return 0;
      return -1;
    };
    auto simplify = [&](Conjunction& conj) -> bool {  // false if unsatisfiable
      Conjunction kept;
      for (Literal l : conj) {
        int v = value(literal_atom(l));
        if (v < 0) {
          kept.push_back(l);
          continue;
        }
        if ((v == 1) == literal_negated(l)) return false;
      }
      conj = std::move(kept);
      return true;
    };
    for (CandidateAction& c : candidates_) {
      if (!c.alive) continue;
      if (!simplify(c.pre)) {
        c.alive = false;
        continue;
      }
      std::vector<RawEffect> kept;
      for (size_t e = 0; e < c.effects.size(); ++e) {
        RawEffect& r = c.effects[e];
        if (!simplify(r.condition)) continue;
        // Deleting an atom that is never true does nothing.
        r.del.erase(std::remove_if(r.del.begin(), r.del.end(), [&](int a) { return value(a) == 0; }), r.del.end());
        if (e > 0 && r.condition.empty()) {
          kept[0].add.insert(kept[0].add.end(), r.add.begin(), r.add.end());
          kept[0].del.insert(kept[0].del.end(), r.del.begin(), r.del.end());
          continue;
        }
        kept.push_back(std::move(r));
      }
      c.effects = std::move(kept);
    }
    constant_value_ = value;
  }

  // ----- step 5: the Task -----

  Dnf ground_goal() {
    std::vector<int> binding(problem_.goal_variables.size(), 0);
    GroundFormula g = instantiate(problem_.goal, problem_.goal_variables, binding, true);
    Dnf d = to_dnf(g, "goal");
    Dnf kept;
    for (Conjunction& c : d) {
      Conjunction k;
      bool ok = true;
      for (Literal l : c) {
        int v = constant_value_(literal_atom(l));
        if (v < 0)
          k.push_back(l);
        else if ((v == 1) == literal_negated(l))
          ok = false;
      }
      if (ok) kept.push_back(std::move(k));
    }
    absorb(kept);
    return kept;
  }

  Task build_task() {
    options_.deadline.check();
    Dnf goal = ground_goal();
    Task task;
    for (const pddl::Predicate& p : domain_.predicates) task.predicate_names.push_back(p.name);
    for (const pddl::Object& o : problem_.objects) task.object_names.push_back(o.name);
    for (const pddl::ActionSchema& a : domain_.actions) task.schema_names.push_back(a.name);

    // Primary facts: every atom mentioned by a live action or the goal, in atom order.
    std::vector<char> used(atoms_.size(), 0), negated(atoms_.size(), 0);
    auto use_literal = [&](Literal l) {
      used[literal_atom(l)] = 1;
      if (literal_negated(l)) negated[literal_atom(l)] = 1;
    };
    for (const CandidateAction& c : candidates_) {
      if (!c.alive) continue;
      for (Literal l : c.pre) use_literal(l);
      for (const RawEffect& e : c.effects) {
        for (Literal l : e.condition) use_literal(l);
        for (int a : e.add) used[a] = 1;
        for (int a : e.del) used[a] = 1;
      }
    }
    for (const Conjunction& c : goal)
      for (Literal l : c) use_literal(l);
    std::vector<FactId> fact_of(atoms_.size(), -1);
    for (int a = 0; a < atoms_.size(); ++a) {
      if (!used[a]) continue;
      fact_of[a] = task.num_facts();
      Fact f;
      f.predicate = atoms_.key(a)[0];
      f.args.assign(atoms_.key(a).begin() + 1, atoms_.key(a).end());
      f.dynamic = dynamic_[f.predicate];
      task.facts.push_back(std::move(f));
    }
    std::vector<FactId> complement_of(atoms_.size(), -1);
    for (int a = 0; a < atoms_.size(); ++a) {
      if (!negated[a]) continue;
      FactId id = task.num_facts();
      Fact f = task.facts[fact_of[a]];
      f.is_complement = true;
      f.complement = fact_of[a];
      task.facts[fact_of[a]].complement = id;
      task.facts.push_back(std::move(f));
      complement_of[a] = id;
    }
    auto fact_of_literal = [&](Literal l) {
      return literal_negated(l) ? complement_of[literal_atom(l)] : fact_of[literal_atom(l)];
    };
    auto to_facts = [&](const Conjunction& c) {
      std::vector<FactId> out;
      for (Literal l : c) out.push_back(fact_of_literal(l));
      std::sort(out.begin(), out.end());
      return out;
    };
    auto atoms_to_facts = [&](const std::vector<int>& atoms) {
      std::vector<FactId> out;
      for (int a : atoms) out.push_back(fact_of[a]);
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
      return out;
    };

    for (const CandidateAction& c : candidates_) {
      if (!c.alive) continue;
      GroundAction a;
      a.schema = c.schema;
      a.args = c.args;
      a.pre = to_facts(c.pre);
      a.add = atoms_to_facts(c.effects[0].add);
      a.del = atoms_to_facts(c.effects[0].del);
      // Add after delete: an atom both added and deleted stays true.
      std::vector<FactId> del;
      std::set_difference(a.del.begin(), a.del.end(), a.add.begin(), a.add.end(), std::back_inserter(del));
      a.del = std::move(del);
      for (size_t e = 1; e < c.effects.size(); ++e) {
        ConditionalEffect ce;
        ce.condition = to_facts(c.effects[e].condition);
        ce.add = atoms_to_facts(c.effects[e].add);
        ce.del = atoms_to_facts(c.effects[e].del);
        if (ce.add.empty() && ce.del.empty()) continue;
        a.conditional.push_back(std::move(ce));
      }
      task.actions.push_back(std::move(a));
    }

    // Goal: one conjunction, or an artificial fact reached by one auxiliary action per disjunct.
    if (goal.size() == 1) {
      task.goal = to_facts(goal[0]);
    } else {
      FactId reached = task.num_facts();
      Fact f;
      f.predicate = -1;  // "goal-reached" (goal.size() > 1) or "goal-impossible" (no disjunct)
      task.facts.push_back(f);
      task.goal = {reached};
      for (const Conjunction& c : goal) {
        GroundAction a;
        a.pre = to_facts(c);
        a.add = {reached};
        a.auxiliary = true;
        task.actions.push_back(std::move(a));
      }
    }

    for (int a = 0; a < atoms_.size(); ++a) {
      if (fact_of[a] >= 0 && atoms_.in_init(a)) task.initial_facts.push_back(fact_of[a]);
      if (complement_of[a] >= 0 && !atoms_.in_init(a)) task.initial_facts.push_back(complement_of[a]);
    }
    std::sort(task.initial_facts.begin(), task.initial_facts.end());
    stats_.ground_actions = task.num_actions();
    stats_.facts = task.num_facts();
    return task;
  }

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  const GroundingOptions& options_;
  GroundingStatistics& stats_;
  std::vector<char> fluent_, dynamic_;
  AtomTable atoms_;
  std::map<std::vector<int>, std::vector<ObjectId>> objects_by_type_;  // node-based: references stay valid
  std::unordered_map<const pddl::TypeSet*, const std::vector<ObjectId>*> objects_by_typeset_;
  std::vector<int> key_buffer_;
  std::vector<SchemaPlan> plans_;
  std::unordered_map<PredicateId, std::vector<std::pair<int, int>>> generators_of_;  // -> (schema, generator)
  std::vector<CandidateAction> candidates_;
  std::vector<char> changed_;  // atom changed by some reachable action
  std::function<int(int)> constant_value_;
  unsigned long ticks_ = 0;
};

}  // namespace

Task ground(const pddl::Domain& domain, const pddl::Problem& problem, const GroundingOptions& options,
            GroundingStatistics* statistics) {
  GroundingStatistics local;
  GroundingStatistics& stats = statistics ? *statistics : local;
  stats = GroundingStatistics{};
  Task task = Grounder(domain, problem, options, stats).run();
  if (options.h2_pruning && options.dynamic_predicates.empty()) {
    stats.h2 = prune_by_h2(task, options.deadline, options.h2);
    stats.ground_actions = task.num_actions();
    stats.facts = task.num_facts();
  }
  return task;
}

}  // namespace htamp::task
