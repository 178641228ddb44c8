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

// The goal objects, and which facts and actions concern which of them: a fact the goal objects among its
// arguments (a complement its fact's), an action those of the facts its effects change.
struct GoalObjects {
  int count = 0;
  std::vector<std::vector<int>> objects_of;       // by fact: indices of goal objects, sorted
  std::vector<std::vector<FactId>> facts_of;      // by goal object
  std::vector<FactId> common;                     // facts about no goal object
  std::vector<std::vector<ActionId>> actions_of;  // by goal object
  std::vector<ActionId> common_actions;           // actions that change a common fact
};

GoalObjects goal_objects_of(const Task& task) {
  const int n = task.num_facts();
  std::vector<int> goal_objects;
  for (FactId g : task.goal)
    for (int o : task.facts[g].args) goal_objects.push_back(o);
  std::sort(goal_objects.begin(), goal_objects.end());
  goal_objects.erase(std::unique(goal_objects.begin(), goal_objects.end()), goal_objects.end());
  GoalObjects g;
  g.count = static_cast<int>(goal_objects.size());
  g.objects_of.resize(n);
  g.facts_of.resize(g.count);
  for (FactId f = 0; f < n; ++f) {
    const Fact& fact = task.facts[f];
    // A complement has its fact's arguments; normalization facts may have none.
    const std::vector<int>& args = fact.is_complement ? task.facts[fact.complement].args : fact.args;
    std::vector<int>& mine = g.objects_of[f];
    for (int o : args) {
      auto it = std::lower_bound(goal_objects.begin(), goal_objects.end(), o);
      if (it != goal_objects.end() && *it == o) mine.push_back(static_cast<int>(it - goal_objects.begin()));
    }
    std::sort(mine.begin(), mine.end());
    mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
    if (mine.empty()) g.common.push_back(f);
    for (int gi : mine) g.facts_of[gi].push_back(f);
  }
  g.actions_of.resize(g.count);
  std::vector<int> seen(g.count, -1);
  for (ActionId a = 0; a < task.num_actions(); ++a) {
    const GroundAction& action = task.actions[a];
    bool is_common = false;
    auto note = [&](const std::vector<FactId>& facts) {
      for (FactId f : facts) {
        if (g.objects_of[f].empty()) is_common = true;
        for (int gi : g.objects_of[f])
          if (seen[gi] != a) {
            seen[gi] = a;
            g.actions_of[gi].push_back(a);
          }
      }
    };
    note(action.add);
    note(action.del);
    for (const ConditionalEffect& e : action.conditional) {
      note(e.add);
      note(e.del);
    }
    if (is_common) g.common_actions.push_back(a);
  }
  return g;
}

// The lexicographically smallest subset of `s` one smaller that is in `sets`.
std::optional<std::vector<int>> first_subset_in(const std::set<std::vector<int>>& sets, const std::vector<int>& s) {
  std::optional<std::vector<int>> best;
  for (size_t drop = 0; drop < s.size(); ++drop) {
    std::vector<int> sub = s;
    sub.erase(sub.begin() + static_cast<long>(drop));
    if (sets.count(sub) && (!best || sub < *best)) best = std::move(sub);
  }
  return best;
}

}  // namespace

// Builds the patterns of one PatternDeadEnds: the abstraction of each pattern (a set of goal objects with
// the facts about them and the common facts) explored forward from the projected start and backward from
// the projected goal; a pattern is kept for the dead states no kept pattern over fewer objects recognizes.
class PatternDeadEnds::Builder {
 public:
  Builder(PatternDeadEnds& out, const Task& task, const State& start, const Deadline& deadline,
          const PatternDeadEndOptions& options)
      : out_(out), task_(task), start_(start), deadline_(deadline), options_(options), g_(goal_objects_of(task)),
        local_(task.num_facts(), -1), action_stamp_(task.num_actions(), -1), concrete_(task.num_facts()),
        work_(out.statistics_.work) {}

  // Patterns by growing sets of goal objects, until the start is proven dead or the budget is spent.
  void grow();

 private:
  Outcome explore(const std::vector<int>& subset);
  // The pattern's facts: the common ones from bit 0 (`common_size` bits), then the subset's own.
  bool lay_out(const std::vector<int>& subset, Layout& layout, int& common_size);
  Bits bits_of(const std::vector<FactId>& facts, bool* all_inside = nullptr);
  // The actions projected on the pattern, sorted and unique; false when one has too many uncertain effects.
  bool project_actions(const std::vector<int>& subset);
  void project(ActionId a, bool& too_uncertain);
  // Each action filed under its precondition bit used by fewest actions.
  void file_actions(int bits);
  // Forward from the projected start; false when the abstraction grows too large.
  bool explore_forward(const Layout& layout);
  void apply_action(int from, const AbstractAction& a, const Layout& layout);
  // Backward from the projected goal: marks alive_ and returns how many states are alive.
  int mark_alive(const Bits& goal);
  // Keeps the pattern for the dead states no smaller kept pattern recognizes.
  Outcome keep(const std::vector<int>& subset, const Layout& layout, int common_size);
  std::vector<std::vector<int>> next_level(const std::vector<std::vector<int>>& level, int k) const;

  PatternDeadEnds& out_;
  const Task& task_;
  const State& start_;
  const Deadline& deadline_;
  const PatternDeadEndOptions& options_;
  const GoalObjects g_;
  std::vector<int> local_;  // by concrete fact: its bit in the pattern being explored, -1 outside
  std::vector<int> action_stamp_;
  int stamp_ = 0;
  State concrete_;  // an abstract state's facts, to ask the smaller patterns
  long& work_;
  std::set<std::vector<int>> too_large_, with_dead_;
  std::map<std::vector<int>, int> pattern_of_;  // kept patterns by their goal objects
  // Buffers reused from pattern to pattern.
  std::vector<AbstractAction> actions_;
  std::vector<std::vector<int>> filed_;
  std::vector<int> unfiled_;
  std::vector<Bits> states_;
  std::unordered_map<Bits, int, BitsHash> index_;
  std::vector<std::pair<int, int>> edges_;  // (to, from)
  std::vector<const AbstractEffect*> open_effects_;
  std::vector<int> first_, from_of_, fill_, queue_;
  std::vector<char> alive_;
};

void PatternDeadEnds::Builder::grow() {
  PatternDeadEndStatistics& stats = out_.statistics_;
  std::vector<std::vector<int>> level{{}};
  for (int k = 0; k <= options_.max_objects && !level.empty(); ++k) {
    for (const std::vector<int>& s : level) {
      if (work_ > options_.work_budget) {
        stats.budget_exhausted = true;
        break;
      }
      if (first_subset_in(too_large_, s)) {
        too_large_.insert(s);
        continue;
      }
      Outcome outcome = explore(s);
      if (outcome == Outcome::TooLarge) too_large_.insert(s);
      if (outcome == Outcome::DeadStates) with_dead_.insert(s);
      if (outcome == Outcome::StartDead) {
        stats.start_dead = true;
        break;
      }
    }
    if (stats.start_dead || stats.budget_exhausted) break;
    level = next_level(level, k);
  }
}

// Every set one larger up to pairs, then the sets with a subset one smaller that has dead states (each
// made once, from the first such subset).
std::vector<std::vector<int>> PatternDeadEnds::Builder::next_level(const std::vector<std::vector<int>>& level,
                                                                   int k) const {
  std::vector<std::vector<int>> next;
  for (const std::vector<int>& s : level) {
    if (k + 1 >= 3 && !with_dead_.count(s)) continue;
    for (int gi = 0; gi < g_.count; ++gi) {
      if (std::binary_search(s.begin(), s.end(), gi)) continue;
      if (k + 1 < 3 && !s.empty() && gi < s.back()) continue;
      std::vector<int> t = s;
      t.insert(std::upper_bound(t.begin(), t.end(), gi), gi);
      if (k + 1 >= 3 && *first_subset_in(with_dead_, t) != s) continue;
      next.push_back(std::move(t));
    }
  }
  std::sort(next.begin(), next.end());
  return next;
}

Outcome PatternDeadEnds::Builder::explore(const std::vector<int>& subset) {
  ++out_.statistics_.patterns_tried;
  Layout layout(local_);
  int common_size = 0;
  if (!lay_out(subset, layout, common_size)) return Outcome::TooLarge;
  const Bits goal = bits_of(task_.goal);
  if (is_empty(goal)) return Outcome::NoDeadStates;
  if (!project_actions(subset)) return Outcome::TooLarge;
  file_actions(layout.size);
  if (!explore_forward(layout)) return Outcome::TooLarge;
  if (mark_alive(goal) == static_cast<int>(states_.size())) return Outcome::NoDeadStates;
  return keep(subset, layout, common_size);
}

bool PatternDeadEnds::Builder::lay_out(const std::vector<int>& subset, Layout& layout, int& common_size) {
  if (!layout.place(task_, g_.common)) return false;
  common_size = layout.size;
  std::vector<FactId> own;
  for (int gi : subset)
    for (FactId f : g_.facts_of[gi])
      if (local_[f] < 0 &&
          std::includes(subset.begin(), subset.end(), g_.objects_of[f].begin(), g_.objects_of[f].end()) &&
          std::find(own.begin(), own.end(), f) == own.end())
        own.push_back(f);
  std::sort(own.begin(), own.end());
  return layout.place(task_, own);
}

PatternDeadEnds::Bits PatternDeadEnds::Builder::bits_of(const std::vector<FactId>& facts, bool* all_inside) {
  Bits b;
  work_ += static_cast<long>(facts.size());
  for (FactId f : facts) {
    if (local_[f] >= 0)
      set_bit(b, local_[f]);
    else if (all_inside)
      *all_inside = false;
  }
  return b;
}

bool PatternDeadEnds::Builder::project_actions(const std::vector<int>& subset) {
  ++stamp_;
  actions_.clear();
  bool too_uncertain = false;
  for (ActionId a : g_.common_actions) project(a, too_uncertain);
  for (int gi : subset)
    for (ActionId a : g_.actions_of[gi]) project(a, too_uncertain);
  if (too_uncertain) return false;
  std::sort(actions_.begin(), actions_.end());
  actions_.erase(std::unique(actions_.begin(), actions_.end()), actions_.end());
  return true;
}

void PatternDeadEnds::Builder::project(ActionId a, bool& too_uncertain) {
  if (action_stamp_[a] == stamp_) return;
  action_stamp_[a] = stamp_;
  const GroundAction& action = task_.actions[a];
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
  if (static_cast<int>(p.uncertain.size()) > options_.max_uncertain_effects) too_uncertain = true;
  p.pre = bits_of(action.pre);
  std::sort(p.certain.begin(), p.certain.end());
  std::sort(p.uncertain.begin(), p.uncertain.end());
  actions_.push_back(std::move(p));
}

void PatternDeadEnds::Builder::file_actions(int bits) {
  std::vector<int> uses(bits, 0);
  for (const AbstractAction& a : actions_)
    for (int i = 0; i < bits; ++i)
      if (test_bit(a.pre, i)) ++uses[i];
  filed_.assign(bits, {});
  unfiled_.clear();
  for (int k = 0; k < static_cast<int>(actions_.size()); ++k) {
    int best = -1;
    for (int i = 0; i < bits; ++i)
      if (test_bit(actions_[k].pre, i) && (best < 0 || uses[i] < uses[best])) best = i;
    (best < 0 ? unfiled_ : filed_[best]).push_back(k);
  }
}

bool PatternDeadEnds::Builder::explore_forward(const Layout& layout) {
  states_.clear();
  index_.clear();
  edges_.clear();
  Bits init;
  for (FactId f : layout.members)
    if (start_.test(f)) set_bit(init, local_[f]);
  states_.push_back(init);
  index_.emplace(init, 0);
  for (size_t head = 0; head < states_.size(); ++head) {
    if ((head & 255) == 0) deadline_.check();
    if (static_cast<long>(states_.size()) > options_.max_abstract_states) {
      out_.statistics_.abstract_states += static_cast<long>(states_.size());
      return false;
    }
    const int from = static_cast<int>(head);
    auto try_action = [&](int k) {
      ++work_;
      if (is_subset(actions_[k].pre, states_[from])) apply_action(from, actions_[k], layout);
    };
    for (int k : unfiled_) try_action(k);
    for (int i = 0; i < layout.size; ++i)
      if (test_bit(states_[from], i))
        for (int k : filed_[i]) try_action(k);
  }
  out_.statistics_.abstract_states += static_cast<long>(states_.size());
  return true;
}

// Every combination of the uncertain effects whose condition holds may fire.
void PatternDeadEnds::Builder::apply_action(int from, const AbstractAction& a, const Layout& layout) {
  const Bits s = states_[from];  // a copy: states_ grows below
  Bits add = a.add, del = a.del;
  for (const AbstractEffect& e : a.certain)
    if (is_subset(e.condition, s))
      for (int i = 0; i < kWords; ++i) add.w[i] |= e.add.w[i], del.w[i] |= e.del.w[i];
  open_effects_.clear();
  for (const AbstractEffect& e : a.uncertain)
    if (is_subset(e.condition, s)) open_effects_.push_back(&e);
  const unsigned choices = 1u << open_effects_.size();
  for (unsigned choice = 0; choice < choices; ++choice) {
    Bits A = add, D = del;
    for (size_t j = 0; j < open_effects_.size(); ++j)
      if (choice >> j & 1u)
        for (int i = 0; i < kWords; ++i) A.w[i] |= open_effects_[j]->add.w[i], D.w[i] |= open_effects_[j]->del.w[i];
    for (int i = 0; i < kWords; ++i) D.w[i] &= ~A.w[i];  // deletes first, then adds
    Bits cA = layout.complements(A), cD = layout.complements(D);
    Bits t;
    for (int i = 0; i < kWords; ++i) t.w[i] = (((s.w[i] & ~D.w[i]) | A.w[i]) & ~cA.w[i]) | cD.w[i];
    ++work_;
    auto [it, fresh] = index_.emplace(t, static_cast<int>(states_.size()));
    if (fresh) states_.push_back(t);
    if (it->second != from) edges_.emplace_back(it->second, from);
  }
}

int PatternDeadEnds::Builder::mark_alive(const Bits& goal) {
  const int m = static_cast<int>(states_.size());
  first_.assign(m + 1, 0);  // predecessors of state i: from_of_[first_[i] .. first_[i + 1])
  for (const auto& e : edges_) ++first_[e.first + 1];
  for (int i = 0; i < m; ++i) first_[i + 1] += first_[i];
  from_of_.resize(edges_.size());
  fill_.assign(first_.begin(), first_.end() - 1);
  for (const auto& e : edges_) from_of_[fill_[e.first]++] = e.second;
  alive_.assign(m, 0);
  queue_.clear();
  for (int i = 0; i < m; ++i)
    if (is_subset(goal, states_[i])) alive_[i] = 1, queue_.push_back(i);
  for (size_t head = 0; head < queue_.size(); ++head)
    for (int k = first_[queue_[head]]; k < first_[queue_[head] + 1]; ++k)
      if (!alive_[from_of_[k]]) alive_[from_of_[k]] = 1, queue_.push_back(from_of_[k]);
  return static_cast<int>(queue_.size());
}

Outcome PatternDeadEnds::Builder::keep(const std::vector<int>& subset, const Layout& layout, int common_size) {
  if (out_.common_facts_.empty())
    for (FactId f : g_.common) out_.common_facts_.emplace_back(f, local_[f]);
  Pattern p;
  for (FactId f : layout.members)
    if (local_[f] >= common_size) p.object_facts.emplace_back(f, local_[f]);
  // Only the dead states no kept pattern over a subset of the objects recognizes.
  std::vector<const Pattern*> smaller;
  for (unsigned mask = 0; mask + 1 < (1u << subset.size()); ++mask) {
    std::vector<int> sub;
    for (size_t j = 0; j < subset.size(); ++j)
      if (mask >> j & 1u) sub.push_back(subset[j]);
    auto it = pattern_of_.find(sub);
    if (it != pattern_of_.end()) smaller.push_back(&out_.patterns_[it->second]);
  }
  for (int i = 0; i < static_cast<int>(states_.size()); ++i) {
    if (alive_[i]) continue;
    for (FactId f : layout.members) concrete_.assign(f, test_bit(states_[i], local_[f]));
    const Bits c = out_.project_common(concrete_);
    work_ += static_cast<long>(smaller.size());
    if (std::none_of(smaller.begin(), smaller.end(), [&](const Pattern* q) { return recognizes(*q, c, concrete_); }))
      p.dead.push_back(states_[i]);
  }
  for (FactId f : layout.members) concrete_.reset(f);
  if (p.dead.empty()) return Outcome::DeadStates;
  std::sort(p.dead.begin(), p.dead.end());
  out_.statistics_.dead_abstract_states += static_cast<long>(p.dead.size());
  pattern_of_.emplace(subset, static_cast<int>(out_.patterns_.size()));
  out_.patterns_.push_back(std::move(p));
  return alive_[0] ? Outcome::DeadStates : Outcome::StartDead;
}

PatternDeadEnds::PatternDeadEnds(const Task& task, const State& start, const Deadline& deadline,
                                 const PatternDeadEndOptions& options) {
  const Stopwatch watch;
  Builder(*this, task, start, deadline, options).grow();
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
