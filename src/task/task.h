// The ground planning task the FF planner searches: facts and ground actions as integer ids.
//
// Produced by grounding (grounding.h) from the lifted PDDL; read by the successor generator, the
// heuristics and the searches. Strings appear only for printing and for looking facts up by name.
//
// Negative preconditions and conditions are compiled FF-style into complement facts: for every fact
// f that is needed false somewhere, a fact "(not-f)" exists that is true exactly when f is false.
// Effects only mention primary facts; applying an action keeps each complement equal to the negation
// of its fact (see successor.h), and so must anyone who edits a state (set_fact).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace htamp::task {

using FactId = int;
using ActionId = int;

struct Fact {
  int predicate = -1;          // index into Task::predicate_names; -1 for facts made by normalization
  std::vector<int> args;       // object ids
  FactId complement = -1;      // the fact that is true exactly when this one is false, or -1
  bool is_complement = false;  // this is "not-f" for f = complement
  bool dynamic = false;        // of a predicate the caller may add during search (isCrit, UnReach, ...)
};

struct ConditionalEffect {
  std::vector<FactId> condition;  // all must hold in the state the action is applied to
  std::vector<FactId> add;        // primary facts only
  std::vector<FactId> del;        // primary facts only
};

struct GroundAction {
  int schema = -1;        // index into Task::schema_names; -1 for auxiliary actions
  std::vector<int> args;  // object ids of the schema's parameters
  std::vector<FactId> pre;  // pre, add, del and the conditional effects' lists are sorted
  std::vector<FactId> add;  // unconditional; primary facts only
  std::vector<FactId> del;  // unconditional; primary facts only, never also in add
  std::vector<ConditionalEffect> conditional;
  // Made by normalization (e.g. one per disjunct of a disjunctive goal): applied by the search but
  // left out of the printed plan.
  bool auxiliary = false;
};

struct Task {
  std::vector<std::string> predicate_names;
  std::vector<std::string> object_names;
  std::vector<std::string> schema_names;
  std::vector<Fact> facts;
  std::vector<GroundAction> actions;
  std::vector<FactId> initial_facts;  // true in the initial state (complements included)
  std::vector<FactId> goal;           // conjunction

  int num_facts() const { return static_cast<int>(facts.size()); }
  int num_actions() const { return static_cast<int>(actions.size()); }

  // "(on a b)", "(not-on a b)" for a complement.
  std::string fact_name(FactId f) const;
  // IPC form "(stack a b)".
  std::string action_name(ActionId a) const;
  // The fact for predicate(args...) given by names, if grounding kept it (one look-up: FactIndex for many).
  std::optional<FactId> find_fact(const std::string& predicate, const std::vector<std::string>& args) const;
};

// FNV-1a over a vector of ints: the hash of ground-atom keys {predicate, args...}.
struct IntVectorHash {
  size_t operator()(const std::vector<int>& v) const {
    uint64_t h = 0xcbf29ce484222325ull;
    for (int x : v) {
      h ^= static_cast<uint32_t>(x);
      h *= 0x100000001b3ull;
    }
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

// A task's primary facts by name, for callers that look many up: building it costs one pass over the facts,
// each look-up a hash of the names.
class FactIndex {
 public:
  explicit FactIndex(const Task& task);
  std::optional<FactId> find(const std::string& predicate, const std::vector<std::string>& args) const;

 private:
  std::unordered_map<std::string, int> predicates_, objects_;
  std::unordered_map<std::vector<int>, FactId, IntVectorHash> facts_;  // {predicate, args...}
};

// True if an effect with these adds and deletes (primary facts, sorted) makes `f` false: it deletes f,
// or f is the complement "not-g" and it adds g.
bool effect_falsifies(const Task& task, const std::vector<FactId>& add, const std::vector<FactId>& del, FactId f);

}  // namespace htamp::task
