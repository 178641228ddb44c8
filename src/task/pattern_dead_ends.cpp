#include "task/pattern_dead_ends.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "core/stopwatch.h"

namespace htamp::task {

namespace {

using Bits = PatternDeadEnds::Bits;
constexpr int kWords = PatternDeadEnds::kMaxPatternFacts / 64;

void set_bit(Bits& b, int i) { b.w[i >> 6] |= uint64_t{1} << (i & 63); }
bool test_bit(const Bits& b, int i) { return (b.w[i >> 6] >> (i & 63)) & 1u; }
bool is_subset(const Bits& a, const Bits& s) {
  for (int i = 0; i < kWords; ++i)
    if (a.w[i] & ~s.w[i]) return false;
  return true;
}
bool is_empty(const Bits& b) {
  for (uint64_t w : b.w)
    if (w) return false;
  return true;
}

struct BitsHash {
  size_t operator()(const Bits& b) const { return State::hash_words(b.w.data(), kWords); }
};

struct AbstractEffect {
  Bits condition, add, del;
  auto key() const { return std::tie(condition, add, del); }
  bool operator<(const AbstractEffect& o) const { return key() < o.key(); }
  bool operator==(const AbstractEffect& o) const { return key() == o.key(); }
};

struct AbstractAction {
  Bits pre, add, del;
  std::vector<AbstractEffect> certain;    // condition inside the pattern
  std::vector<AbstractEffect> uncertain;  // condition partly outside: may or may not fire
  auto key() const { return std::tie(pre, add, del, certain, uncertain); }
  bool operator<(const AbstractAction& o) const { return key() < o.key(); }
  bool operator==(const AbstractAction& o) const { return key() == o.key(); }
};

// Where the facts of one pattern live in its bit-set: each fact with its complement at the next bit
// (an even one), then the facts without complement.
struct Layout {
  std::vector<int>& local;  // by concrete fact, -1 outside the pattern (reset by the destructor)
  std::vector<FactId> members;
  Bits pair_low;  // the primary bit of each pair
  int size = 0;

  explicit Layout(std::vector<int>& l) : local(l) {}
  ~Layout() {
    for (FactId f : members) local[f] = -1;
  }
  Layout(const Layout&) = delete;
  Layout& operator=(const Layout&) = delete;

  // Places `facts` (closed under complement) from bit `size` on; false when the bits run out.
  bool place(const Task& task, const std::vector<FactId>& facts) {
    size += size & 1;
    for (FactId f : facts) {
      const Fact& fact = task.facts[f];
      if (fact.is_complement || fact.complement < 0) continue;
      if (size + 2 > PatternDeadEnds::kMaxPatternFacts) return false;
      set_bit(pair_low, size);
      assign(f, size++);
      assign(fact.complement, size++);
    }
    for (FactId f : facts) {
      const Fact& fact = task.facts[f];
      if (fact.is_complement || fact.complement >= 0) continue;
      if (size + 1 > PatternDeadEnds::kMaxPatternFacts) return false;
      assign(f, size++);
    }
    return true;
  }
  void assign(FactId f, int bit) {
    local[f] = bit;
    members.push_back(f);
  }
  // The complements of the primary facts in `m`.
  Bits complements(const Bits& m) const {
    Bits c;
    for (int i = 0; i < kWords; ++i) c.w[i] = (m.w[i] & pair_low.w[i]) << 1;
    return c;
  }
};

enum class Outcome { NoDeadStates, DeadStates, StartDead, TooLarge };

}  // namespace

PatternDeadEnds::PatternDeadEnds(const Task& task, const State& start, const Deadline& deadline,
                                 const PatternDeadEndOptions& options)
    : task_(task) {
  const Stopwatch watch;
  const int n = task.num_facts();

  // Goal objects, and for each fact the goal objects among its arguments (indices into `goal_objects`).
  std::vector<int> goal_objects;
  for (FactId g : task.goal)
    for (int o : task.facts[g].args) goal_objects.push_back(o);
  std::sort(goal_objects.begin(), goal_objects.end());
  goal_objects.erase(std::unique(goal_objects.begin(), goal_objects.end()), goal_objects.end());
  const int num_objects = static_cast<int>(goal_objects.size());
  std::vector<std::vector<int>> objects_of(n);
  std::vector<std::vector<FactId>> facts_of(num_objects);
  std::vector<FactId> common;
  for (FactId f = 0; f < n; ++f) {
    const Fact& fact = task.facts[f];
    // A complement has its fact's arguments; normalization facts may have none.
    const std::vector<int>& args = fact.is_complement ? task.facts[fact.complement].args : fact.args;
    for (int o : args) {
      auto it = std::lower_bound(goal_objects.begin(), goal_objects.end(), o);
      if (it != goal_objects.end() && *it == o) objects_of[f].push_back(static_cast<int>(it - goal_objects.begin()));
    }
    std::sort(objects_of[f].begin(), objects_of[f].end());
    objects_of[f].erase(std::unique(objects_of[f].begin(), objects_of[f].end()), objects_of[f].end());
    if (objects_of[f].empty()) common.push_back(f);
    for (int gi : objects_of[f]) facts_of[gi].push_back(f);
  }
  // Actions by the goal objects of the facts their effects change; `common_actions` change a common fact.
  std::vector<ActionId> common_actions;
  std::vector<std::vector<ActionId>> actions_of(num_objects);
  {
    std::vector<int> seen(num_objects, -1);
    for (ActionId a = 0; a < task.num_actions(); ++a) {
      const GroundAction& action = task.actions[a];
      bool is_common = false;
      auto note = [&](const std::vector<FactId>& facts) {
        for (FactId f : facts) {
          if (objects_of[f].empty()) is_common = true;
          for (int gi : objects_of[f])
            if (seen[gi] != a) {
              seen[gi] = a;
              actions_of[gi].push_back(a);
            }
        }
      };
      note(action.add);
      note(action.del);
      for (const ConditionalEffect& e : action.conditional) {
        note(e.add);
        note(e.del);
      }
      if (is_common) common_actions.push_back(a);
    }
  }

  std::vector<int> local(n, -1);
  std::vector<int> action_stamp(task.num_actions(), -1);
  int stamp = 0;
  long& work = statistics_.work;
  // Buffers reused from pattern to pattern.
  std::vector<Bits> states;
  std::unordered_map<Bits, int, BitsHash> index;
  std::vector<std::pair<int, int>> edges;  // (to, from)
  std::vector<int> first, from_of, fill, queue;
  std::vector<char> alive;
  State concrete(n);                      // an abstract state's facts, to ask the smaller patterns
  std::map<std::vector<int>, int> pattern_of;  // kept patterns by their goal objects

  // Builds and explores the abstraction of the pattern for goal objects `subset`.
  auto explore = [&](const std::vector<int>& subset) -> Outcome {
    ++statistics_.patterns_tried;
    Layout layout(local);
    if (!layout.place(task, common)) return Outcome::TooLarge;
    const int common_size = layout.size;
    std::vector<FactId> own;
    for (int gi : subset)
      for (FactId f : facts_of[gi])
        if (local[f] < 0 && std::includes(subset.begin(), subset.end(), objects_of[f].begin(), objects_of[f].end()) &&
            std::find(own.begin(), own.end(), f) == own.end())
          own.push_back(f);
    std::sort(own.begin(), own.end());
    if (!layout.place(task, own)) return Outcome::TooLarge;
    auto bits_of = [&](const std::vector<FactId>& facts, bool* all_inside = nullptr) {
      Bits b;
      work += static_cast<long>(facts.size());
      for (FactId f : facts) {
        if (local[f] >= 0)
          set_bit(b, local[f]);
        else if (all_inside)
          *all_inside = false;
      }
      return b;
    };
    Bits goal = bits_of(task.goal);
    if (is_empty(goal)) return Outcome::NoDeadStates;

    // Projected actions.
    ++stamp;
    std::vector<AbstractAction> actions;
    bool too_uncertain = false;
    auto project = [&](ActionId a) {
      if (action_stamp[a] == stamp) return;
      action_stamp[a] = stamp;
      const GroundAction& action = task.actions[a];
      AbstractAction p;
      p.add = bits_of(action.add);
      p.del = bits_of(action.del);
      for (const ConditionalEffect& e : action.conditional) {
        AbstractEffect pe;
        pe.add = bits_of(e.add);
        pe.del = bits_of(e.del);
        if (is_empty(pe.add) && is_empty(pe.del)) continue;
        bool inside = true;
        pe.condition = bits_of(e.condition, &inside);
        (inside ? p.certain : p.uncertain).push_back(pe);
      }
      if (is_empty(p.add) && is_empty(p.del) && p.certain.empty() && p.uncertain.empty()) return;
      if (static_cast<int>(p.uncertain.size()) > options.max_uncertain_effects) too_uncertain = true;
      p.pre = bits_of(action.pre);
      std::sort(p.certain.begin(), p.certain.end());
      std::sort(p.uncertain.begin(), p.uncertain.end());
      actions.push_back(std::move(p));
    };
    for (ActionId a : common_actions) project(a);
    for (int gi : subset)
      for (ActionId a : actions_of[gi]) project(a);
    if (too_uncertain) return Outcome::TooLarge;
    std::sort(actions.begin(), actions.end());
    actions.erase(std::unique(actions.begin(), actions.end()), actions.end());

    // Each action filed under its precondition bit used by fewest actions.
    std::vector<int> uses(layout.size, 0);
    for (const AbstractAction& a : actions)
      for (int i = 0; i < layout.size; ++i)
        if (test_bit(a.pre, i)) ++uses[i];
    std::vector<std::vector<int>> filed(layout.size);
    std::vector<int> unfiled;
    for (int k = 0; k < static_cast<int>(actions.size()); ++k) {
      int best = -1;
      for (int i = 0; i < layout.size; ++i)
        if (test_bit(actions[k].pre, i) && (best < 0 || uses[i] < uses[best])) best = i;
      (best < 0 ? unfiled : filed[best]).push_back(k);
    }

    // Forward from the projected start.
    states.clear();
    index.clear();
    edges.clear();
    Bits init;
    for (FactId f : layout.members)
      if (start.test(f)) set_bit(init, local[f]);
    states.push_back(init);
    index.emplace(init, 0);
    std::vector<const AbstractEffect*> open_effects;
    auto apply_action = [&](int from, const AbstractAction& a) {
      const Bits s = states[from];  // a copy: states grows below
      Bits add = a.add, del = a.del;
      for (const AbstractEffect& e : a.certain)
        if (is_subset(e.condition, s))
          for (int i = 0; i < kWords; ++i) add.w[i] |= e.add.w[i], del.w[i] |= e.del.w[i];
      open_effects.clear();
      for (const AbstractEffect& e : a.uncertain)
        if (is_subset(e.condition, s)) open_effects.push_back(&e);
      const unsigned choices = 1u << open_effects.size();
      for (unsigned choice = 0; choice < choices; ++choice) {
        Bits A = add, D = del;
        for (size_t j = 0; j < open_effects.size(); ++j)
          if (choice >> j & 1u)
            for (int i = 0; i < kWords; ++i) A.w[i] |= open_effects[j]->add.w[i], D.w[i] |= open_effects[j]->del.w[i];
        for (int i = 0; i < kWords; ++i) D.w[i] &= ~A.w[i];  // deletes first, then adds
        Bits cA = layout.complements(A), cD = layout.complements(D);
        Bits t;
        for (int i = 0; i < kWords; ++i) t.w[i] = (((s.w[i] & ~D.w[i]) | A.w[i]) & ~cA.w[i]) | cD.w[i];
        ++work;
        auto [it, fresh] = index.emplace(t, static_cast<int>(states.size()));
        if (fresh) states.push_back(t);
        if (it->second != from) edges.emplace_back(it->second, from);
      }
    };
    for (size_t head = 0; head < states.size(); ++head) {
      if ((head & 255) == 0) deadline.check();
      if (static_cast<long>(states.size()) > options.max_abstract_states) {
        statistics_.abstract_states += static_cast<long>(states.size());
        return Outcome::TooLarge;
      }
      const int from = static_cast<int>(head);
      auto try_action = [&](int k) {
        ++work;
        if (is_subset(actions[k].pre, states[from])) apply_action(from, actions[k]);
      };
      for (int k : unfiled) try_action(k);
      for (int i = 0; i < layout.size; ++i)
        if (test_bit(states[from], i))
          for (int k : filed[i]) try_action(k);
    }
    statistics_.abstract_states += static_cast<long>(states.size());

    // Backward from the projected goal.
    const int m = static_cast<int>(states.size());
    first.assign(m + 1, 0);  // predecessors of state i: from[first[i] .. first[i + 1])
    for (const auto& e : edges) ++first[e.first + 1];
    for (int i = 0; i < m; ++i) first[i + 1] += first[i];
    from_of.resize(edges.size());
    fill.assign(first.begin(), first.end() - 1);
    for (const auto& e : edges) from_of[fill[e.first]++] = e.second;
    alive.assign(m, 0);
    queue.clear();
    for (int i = 0; i < m; ++i)
      if (is_subset(goal, states[i])) alive[i] = 1, queue.push_back(i);
    for (size_t head = 0; head < queue.size(); ++head)
      for (int k = first[queue[head]]; k < first[queue[head] + 1]; ++k)
        if (!alive[from_of[k]]) alive[from_of[k]] = 1, queue.push_back(from_of[k]);
    if (static_cast<int>(queue.size()) == m) return Outcome::NoDeadStates;

    if (common_facts_.empty())
      for (FactId f : common) common_facts_.emplace_back(f, local[f]);
    Pattern p;
    for (FactId f : layout.members)
      if (local[f] >= common_size) p.object_facts.emplace_back(f, local[f]);
    // Only the dead states no kept pattern over a subset of the objects recognizes.
    std::vector<const Pattern*> smaller;
    for (unsigned mask = 0; mask + 1 < (1u << subset.size()); ++mask) {
      std::vector<int> sub;
      for (size_t j = 0; j < subset.size(); ++j)
        if (mask >> j & 1u) sub.push_back(subset[j]);
      auto it = pattern_of.find(sub);
      if (it != pattern_of.end()) smaller.push_back(&patterns_[it->second]);
    }
    for (int i = 0; i < m; ++i) {
      if (alive[i]) continue;
      for (FactId f : layout.members) concrete.assign(f, test_bit(states[i], local[f]));
      const Bits c = project_common(concrete);
      work += static_cast<long>(smaller.size());
      if (std::none_of(smaller.begin(), smaller.end(), [&](const Pattern* q) { return recognizes(*q, c, concrete); }))
        p.dead.push_back(states[i]);
    }
    for (FactId f : layout.members) concrete.reset(f);
    if (p.dead.empty()) return Outcome::DeadStates;
    std::sort(p.dead.begin(), p.dead.end());
    statistics_.dead_abstract_states += static_cast<long>(p.dead.size());
    pattern_of.emplace(subset, static_cast<int>(patterns_.size()));
    patterns_.push_back(std::move(p));
    return alive[0] ? Outcome::DeadStates : Outcome::StartDead;
  };

  // Patterns by growing sets of goal objects.
  std::set<std::vector<int>> too_large, with_dead;
  std::vector<std::vector<int>> level{{}};
  // The lexicographically smallest subset of `s` one smaller that is in `sets`.
  auto first_subset_in = [](const std::set<std::vector<int>>& sets,
                            const std::vector<int>& s) -> std::optional<std::vector<int>> {
    std::optional<std::vector<int>> best;
    for (size_t drop = 0; drop < s.size(); ++drop) {
      std::vector<int> sub = s;
      sub.erase(sub.begin() + static_cast<long>(drop));
      if (sets.count(sub) && (!best || sub < *best)) best = std::move(sub);
    }
    return best;
  };
  for (int k = 0; k <= options.max_objects && !level.empty(); ++k) {
    for (const std::vector<int>& s : level) {
      if (work > options.work_budget) {
        statistics_.budget_exhausted = true;
        break;
      }
      if (first_subset_in(too_large, s)) {
        too_large.insert(s);
        continue;
      }
      Outcome outcome = explore(s);
      if (outcome == Outcome::TooLarge) too_large.insert(s);
      if (outcome == Outcome::DeadStates) with_dead.insert(s);
      if (outcome == Outcome::StartDead) {
        statistics_.start_dead = true;
        break;
      }
    }
    if (statistics_.start_dead || statistics_.budget_exhausted) break;
    // Next level: every set one larger up to pairs, then the sets with a subset one smaller that
    // has dead states (each made once, from the first such subset).
    std::vector<std::vector<int>> next;
    for (const std::vector<int>& s : level) {
      if (k + 1 >= 3 && !with_dead.count(s)) continue;
      for (int gi = 0; gi < num_objects; ++gi) {
        if (std::binary_search(s.begin(), s.end(), gi)) continue;
        if (k + 1 < 3 && !s.empty() && gi < s.back()) continue;
        std::vector<int> t = s;
        t.insert(std::upper_bound(t.begin(), t.end(), gi), gi);
        if (k + 1 >= 3 && *first_subset_in(with_dead, t) != s) continue;
        next.push_back(std::move(t));
      }
    }
    std::sort(next.begin(), next.end());
    level = std::move(next);
  }
  statistics_.patterns_kept = static_cast<int>(patterns_.size());
  statistics_.seconds = watch.seconds();
}

bool PatternDeadEnds::recognizes(const Pattern& p, const Bits& common, const State& s) {
  Bits b = common;
  for (const auto& [f, bit] : p.object_facts)
    if (s.test(f)) set_bit(b, bit);
  return std::binary_search(p.dead.begin(), p.dead.end(), b);
}

PatternDeadEnds::Bits PatternDeadEnds::project_common(const State& s) const {
  Bits b;
  for (const auto& [f, bit] : common_facts_)
    if (s.test(f)) set_bit(b, bit);
  return b;
}

bool PatternDeadEnds::dead_end(const State& s) const {
  if (patterns_.empty()) return false;
  const Bits common = project_common(s);
  return std::any_of(patterns_.begin(), patterns_.end(), [&](const Pattern& p) { return recognizes(p, common, s); });
}

}  // namespace htamp::task
