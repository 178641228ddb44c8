// A scene::Problem as the symbolic task HTAMP searches (domains/tabletop/htamp-domain.pddl): one PDDL object
// per movable object; per object a few position symbols (slots) — where it stands initially, one per goal
// region it must reach, and `away_slots` places to put it out of the way — and per slot and arm that
// reaches the object a configuration symbol (the grasp of the object at that slot). No geometry is
// assigned here: slot poses other than the initial ones are sampled on demand by the reasoning
// (section 4.2: "sampled and assigned on demand during the planning process").
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pddl/ast.h"
#include "scene/problem.h"
#include "task/task.h"

namespace htamp::tamp {

struct Slot {
  enum class Kind { Initial, Goal, Away, OnTop, Handover };
  Kind kind = Kind::Initial;
  std::string region;                  // Goal: the goal region's name
  std::string pos;                     // position symbol
  std::array<std::string, 2> conf;     // configuration symbol per arm ("" if that arm does not reach it)
  // Stacking (tamp/stacking_symbols.h): on top of object `support` while it stands at its `support_slot`
  // (OnTop slots, and the initial slot of an object that starts on another one).
  int support = -1, support_slot = -1;
  int zone = -1;                       // Handover slots (and initial ones inside a zone): SymbolicTask::zones
  std::optional<std::array<bool, 2>> arms;  // arms with a configuration symbol; default: the object's reach
};

struct ObjectSymbols {
  std::string name;          // the scene's name
  std::string symbol;        // its PDDL name
  std::vector<Slot> slots;   // slots[0] is the initial one
};

struct SymbolicTask {
  std::vector<ObjectSymbols> objects;  // Problem::movable order
  std::vector<std::string> zones;      // shared areas (Problem::reach.both names) holding one object at a time
  std::string problem_text;            // the generated PDDL problem
  pddl::Domain domain;
  pddl::Problem problem;
  task::Task task;
  double ground_seconds = 0;
};

struct SymbolicOptions {
  std::string domain_file;  // default: <source>/domains/tabletop/htamp-domain.pddl
  int away_slots = 2;
  // Hand-over scenes: arms reaching each (object, goal region); see tamp/stacking_symbols.h.
  std::map<std::pair<int, std::string>, std::array<bool, 2>> region_reach;
};

std::string default_domain_file();

// reaches[i][arm]: does the arm reach movable object i at all (kinematics only); decides its symbols.
// Throws InputError for a goal the domain cannot express (negated literals, stacking the rules forbid).
SymbolicTask build_symbolic_task(const scene::Problem& problem, const std::vector<std::array<bool, 2>>& reaches,
                                 const SymbolicOptions& options);

}  // namespace htamp::tamp
