// The link between the symbolic task and geometry: which object / slot / arm each PDDL symbol stands for,
// the fact ids HTAMP reads and adds (on-surface, holding, at; isCrit, UnReach, Infeas), a state decoded
// into where every object is, and a key of the state without the learned facts (the geometry of a state
// depends only on its other facts).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tamp/symbolic_task.h"
#include "task/state.h"

namespace htamp::tamp {

struct ConfRef {
  int object = -1, slot = -1, arm = -1;
  bool home = false;  // home-l / home-r
};

struct ActionRef {
  enum class Kind { Move, Retreat, Pickup, MoveHolding, PutDown, Other };
  Kind kind = Kind::Other;
  int arm = -1;
  int object = -1;     // Move: the object the target configuration grasps
  int from_slot = -1;  // Pickup, MoveHolding: where the object was picked
  int to_slot = -1;    // Move: the slot the configuration grasps at; MoveHolding, PutDown: destination
};

struct DecodedState {
  std::vector<int> slot;               // per object: the slot it stands at, -1 when held
  std::array<int, 2> held{-1, -1};     // per arm: object held, -1 none
  std::array<int, 2> held_slot{-1, -1};  // per arm: the slot the held object is carried to (or picked from)
  std::array<ConfRef, 2> at;           // per arm
};

class TaskGeometry {
 public:
  explicit TaskGeometry(const SymbolicTask& symbolic);

  const SymbolicTask& symbolic() const { return sym_; }
  const task::Task& task() const { return sym_.task; }
  int num_objects() const { return static_cast<int>(sym_.objects.size()); }

  ActionRef action(task::ActionId a) const { return actions_[a]; }
  DecodedState decode(const task::State& s) const;
  std::vector<uint64_t> key(const task::State& s) const;  // the state's words without dynamic facts

  // Learned facts (absent from the task if grounding dropped them: nullopt).
  std::optional<task::FactId> iscrit(int blocker, int object, int slot, int arm) const;
  std::optional<task::FactId> unreach(int arm, int object, int slot) const;
  std::optional<task::FactId> infeas(int object, int slot) const;
  // Objects known critical for the configuration (object, slot, arm) in s.
  std::vector<int> known_critical(const task::State& s, int object, int slot, int arm) const;

  const std::string& conf_symbol(int object, int slot, int arm) const {
    return sym_.objects[object].slots[slot].conf[arm];
  }

 private:
  std::optional<task::FactId> find(const std::string& predicate, const std::vector<std::string>& args) const;
  void index_slot_facts();  // on_surface_, holding_, at_, crit_ from the task's facts

  const SymbolicTask& sym_;
  task::FactIndex facts_;
  std::vector<ActionRef> actions_;
  std::vector<std::vector<task::FactId>> on_surface_;               // [object][slot]
  std::vector<std::vector<std::array<task::FactId, 2>>> holding_;   // [object][slot][arm]
  std::vector<std::vector<std::array<task::FactId, 2>>> at_;        // [object][slot][arm]
  std::array<task::FactId, 2> at_home_{-1, -1};
  std::vector<std::vector<std::array<std::vector<task::FactId>, 2>>> crit_;  // [object][slot][arm][blocker]
  std::vector<uint64_t> mask_;  // words of the non-dynamic facts
};

}  // namespace htamp::tamp
