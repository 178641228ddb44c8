#include "task/best_first_search.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <queue>
#include <stdexcept>

#include "task/h2_pruning.h"
#include "task/landmarks.h"
#include "task/novelty.h"
#include "task/pattern_dead_ends.h"
#include "task/search_run.h"
#include "task/state_registry.h"
#include "task/successor.h"

namespace htamp::task {

namespace {

struct OpenEntry {
  int key;        // h of the parent
  long sequence;  // insertion order, for FIFO ties
  int parent;     // node id
  ActionId action;
};

struct Later {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    return a.key != b.key ? a.key > b.key : a.sequence > b.sequence;
  }
};

using OpenList = std::priority_queue<OpenEntry, std::vector<OpenEntry>, Later>;

// The search's open lists, alternated as in LAMA: each has a priority counter, the non-empty list with
// the lowest is taken from next and counts up (preferred lists first on ties, then the others, each in
// their configured order), and progress lowers the preferred lists' counters by the boost.
class AlternatingOpenLists {
 public:
  AlternatingOpenLists(const std::vector<OpenListSpec>& specs, int preferred_boost)
      : lists_(specs.size()), priority_(specs.size(), 0), preferred_boost_(preferred_boost) {
    for (bool preferred : {true, false})
      for (size_t k = 0; k < specs.size(); ++k)
        if (specs[k].preferred == preferred) scan_.push_back(static_cast<int>(k));
    for (size_t k = 0; k < specs.size(); ++k)
      if (specs[k].preferred) preferred_.push_back(static_cast<int>(k));
  }

  void push(int list, int key, int parent, ActionId action) {
    lists_[list].push(OpenEntry{key, sequence_++, parent, action});
  }

  // From the non-empty list with the lowest counter; nothing when all are empty.
  std::optional<OpenEntry> pop() {
    int q = -1;
    for (int k : scan_)
      if (!lists_[k].empty() && (q < 0 || priority_[k] < priority_[q])) q = k;
    if (q < 0) return std::nullopt;
    ++priority_[q];
    OpenEntry entry = lists_[q].top();
    lists_[q].pop();
    return entry;
  }

  void boost_preferred() {
    for (int k : preferred_) priority_[k] -= preferred_boost_;
  }

 private:
  std::vector<OpenList> lists_;
  std::vector<long> priority_;
  std::vector<int> scan_;       // the order ties are broken in
  std::vector<int> preferred_;  // the lists boosted on progress
  long sequence_ = 0;           // shared by the lists
  int preferred_boost_;
};

struct Node {
  int parent;
  ActionId action;
};

// One run of the search (see best_first_search.h): its nodes, open lists and optional components.
class BestFirstSearch : SearchRun {
 public:
  BestFirstSearch(const Task& task, Heuristic& heuristic, const State& start, const BestFirstOptions& options)
      : SearchRun(task, heuristic, start, options.goal.empty() ? task.goal : options.goal),
        options_(options),
        exhausted_(options.goal.empty() ? SearchStatus::Unsolvable : SearchStatus::Failed),
        registry_(task.num_facts()),
        open_(options.open_lists, options.preferred_boost) {
    if (options.open_lists.empty()) throw std::invalid_argument("best-first search needs at least one open list");
    for (const OpenListSpec& spec : options.open_lists) helpful_lists_ = helpful_lists_ || spec.preferred;
    if (uses_key(options.open_lists, OpenListKey::NoveltyThenFf)) novelty_ = std::make_unique<NoveltyTable>(task.num_facts());
  }

  SearchResult run() { return clock_.run(result_, [this] { return search(); }); }

 private:
  SearchStatus search();
  // Builds the dead-end detectors and the landmark graph the options ask for (they check the deadline).
  void build_components();
  // Takes one entry from the open lists: its state is generated and, if new and not refused, expanded.
  // The search's end when it reaches the goal or the memory guard.
  std::optional<SearchStatus> take(const OpenEntry& entry);
  // A refused transition: the facts it names are added to the parent's state, which is expanded as a new
  // node on the same path; a refusal that teaches nothing forbids the action in that state.
  void refuse(const OpenEntry& entry, const State& parent, const TransitionCheck& check);
  // Evaluates the node's state and puts its successors into the open lists; false on a dead end.
  bool expand(State s, int id);
  // Records the best h_FF and landmark count; true when one improves on an earlier best.
  bool improves_best(int h, int lm);
  void push_successors(const State& s, int id, const Evaluation& e, int lm);

  std::pair<int, bool> register_node(const State& s, int parent, ActionId action);
  void copy_node(int from);  // the same path, for a state that learned facts
  void extract_plan(int id);
  bool h2_dead_end(const State& s) { return h2_ && h2_->dead_end(s, goal_, options_.deadline); }

  const BestFirstOptions& options_;
  const SearchStatus exhausted_;  // when the open lists run empty
  StateRegistry registry_;
  std::vector<Node> nodes_;
  AlternatingOpenLists open_;
  bool helpful_lists_ = false;  // some list takes only the successors by helpful actions
  std::unique_ptr<NoveltyTable> novelty_;
  int best_h_ = -1, best_lm_ = -1;
  std::vector<ActionId> applicable_;
  std::unique_ptr<LandmarkGraph> landmarks_;
  std::vector<LandmarkGraph::Reached> reached_;  // per node, when landmarks are used
  std::unique_ptr<ProbedH2DeadEnds> h2_;         // see BestFirstOptions::h2_dead_ends
};

SearchStatus BestFirstSearch::search() {
  build_components();
  const int root = register_node(start_, -1, -1).first;
  if (start_.contains_all(goal_)) {
    result_.end_state = start_;
    return SearchStatus::Solved;
  }
  if (!expand(start_, root)) return exhausted_;
  while (true) {
    options_.deadline.check();
    std::optional<OpenEntry> entry = open_.pop();
    if (!entry) return exhausted_;
    if (std::optional<SearchStatus> end = take(*entry)) return *end;
  }
}

void BestFirstSearch::build_components() {
  if (options_.h2_dead_ends) h2_ = std::make_unique<ProbedH2DeadEnds>(task_, options_.h2_max_facts, options_.h2_probe);
  if (uses_key(options_.open_lists, OpenListKey::LandmarkCount) && options_.goal.empty()) {
    landmarks_ = std::make_unique<LandmarkGraph>(task_, start_, options_.deadline, options_.goal_agenda);
    if (landmarks_->size() == 0) landmarks_.reset();
  }
}

std::optional<SearchStatus> BestFirstSearch::take(const OpenEntry& entry) {
  State parent = registry_.get(entry.parent);
  State child = apply(task_, parent, entry.action);
  ++stats().generated;
  if (registry_.find(child) >= 0) return std::nullopt;
  if (options_.validator) {
    TransitionCheck check = options_.validator->check(parent, entry.action, child);
    if (!check.accepted) {
      refuse(entry, parent, check);
      return std::nullopt;
    }
  }
  const int id = register_node(child, entry.parent, entry.action).first;
  if (child.contains_all(goal_)) {
    extract_plan(id);
    result_.end_state = child;
    return SearchStatus::Solved;
  }
  if (registry_.size() > options_.max_states) return SearchStatus::Failed;
  expand(child, id);
  return std::nullopt;
}

void BestFirstSearch::refuse(const OpenEntry& entry, const State& parent, const TransitionCheck& check) {
  ++stats().rejected_transitions;
  State updated = parent;
  add_facts(task_, updated, check.facts_to_add);
  if (updated == parent) {
    forbidden_.add(parent, entry.action);
    return;
  }
  auto [uid, fresh] = registry_.insert(updated);
  if (fresh) {
    copy_node(entry.parent);
    expand(updated, uid);
  }
}

bool BestFirstSearch::expand(State s, int id) {
  if (options_.pattern_dead_ends && options_.pattern_dead_ends->dead_end(s)) return false;
  Evaluation e = evaluate_and_learn(task_, heuristic_, s, goal_, stats());
  if (e.dead_end || h2_dead_end(s)) return false;
  if (!e.learned_facts.empty()) {
    auto [updated, fresh] = registry_.insert(s);
    if (fresh) copy_node(id);
    id = updated;
  }
  ++stats().expanded;
  const int lm = landmarks_ ? landmarks_->count(reached_[id], s) : 0;
  if (improves_best(e.h, lm)) open_.boost_preferred();
  push_successors(s, id, e, lm);
  return true;
}

bool BestFirstSearch::improves_best(int h, int lm) {
  bool improved = false;
  if (best_h_ < 0 || h < best_h_) {
    improved = best_h_ >= 0;
    best_h_ = h;
  }
  if (landmarks_ && (best_lm_ < 0 || lm < best_lm_)) {
    improved = improved || best_lm_ >= 0;
    best_lm_ = lm;
  }
  return improved;
}

void BestFirstSearch::push_successors(const State& s, int id, const Evaluation& e, int lm) {
  // Novelty first, h_FF among equal novelty (h fits below 2^24 in the key).
  const int novelty_key = novelty_ ? novelty_->record(s, e.h) * (1 << 24) + std::min(e.h, (1 << 24) - 1) : 0;
  successors_.applicable_actions(s, applicable_);
  const std::vector<OpenListSpec>& specs = options_.open_lists;
  for (ActionId a : applicable_) {
    if (!forbidden_.empty() && forbidden_.contains(s, a)) continue;
    const bool helpful =
        helpful_lists_ && std::binary_search(e.helpful_actions.begin(), e.helpful_actions.end(), a);
    for (size_t k = 0; k < specs.size(); ++k) {
      if (specs[k].preferred && !helpful) continue;
      switch (specs[k].key) {
        case OpenListKey::FfHeuristic: open_.push(static_cast<int>(k), e.h, id, a); break;
        case OpenListKey::LandmarkCount:
          if (landmarks_) open_.push(static_cast<int>(k), lm, id, a);
          break;
        case OpenListKey::NoveltyThenFf: open_.push(static_cast<int>(k), novelty_key, id, a); break;
      }
    }
  }
}

std::pair<int, bool> BestFirstSearch::register_node(const State& s, int parent, ActionId action) {
  auto [id, fresh] = registry_.insert(s);
  if (fresh) {
    nodes_.push_back(Node{parent, action});
    if (landmarks_)
      reached_.push_back(parent < 0 ? landmarks_->initial_reached(s) : landmarks_->progress(reached_[parent], s));
  }
  return {id, fresh};
}

void BestFirstSearch::copy_node(int from) {
  nodes_.push_back(nodes_[from]);
  if (landmarks_) reached_.push_back(reached_[from]);
}

void BestFirstSearch::extract_plan(int id) {
  for (int n = id; nodes_[n].parent >= 0; n = nodes_[n].parent) result_.plan.push_back(nodes_[n].action);
  std::reverse(result_.plan.begin(), result_.plan.end());
}

}  // namespace

bool uses_key(const std::vector<OpenListSpec>& lists, OpenListKey key) {
  return std::any_of(lists.begin(), lists.end(), [key](const OpenListSpec& s) { return s.key == key; });
}

std::vector<OpenListSpec> ff_open_lists() {
  return {{OpenListKey::FfHeuristic, false}, {OpenListKey::FfHeuristic, true}};
}

std::vector<OpenListSpec> lama_open_lists(bool novelty) {
  std::vector<OpenListSpec> lists = ff_open_lists();
  lists.push_back({OpenListKey::LandmarkCount, false});
  lists.push_back({OpenListKey::LandmarkCount, true});
  if (novelty) lists.push_back({OpenListKey::NoveltyThenFf, false});
  return lists;
}

SearchResult greedy_best_first_search(const Task& task, Heuristic& heuristic, const State& start,
                                      const BestFirstOptions& options) {
  return BestFirstSearch(task, heuristic, start, options).run();
}

}  // namespace htamp::task
