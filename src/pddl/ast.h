// The lifted planning task as written in PDDL: types, objects, predicates, action schemas with
// formulas and effects, initial atoms and goal. Plain data; the parser builds it and the task
// layer (normalization, grounding, validation) reads it.
//
// Names are lower-cased. Objects, types, predicates are referred to by index into the tables of
// the Domain/Problem; variables by index into the enclosing action's (or goal's) variable table,
// so a binding is a vector indexed by variable.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"

namespace htamp::pddl {

using TypeId = int;
using ObjectId = int;
using PredicateId = int;

// The built-in root type "object" always has id 0.
inline constexpr TypeId kObjectType = 0;

struct Type {
  std::string name;
  std::vector<TypeId> parents;  // empty only for "object"; several after "a - (either b c)"
  SourceLocation where;
};

// The type of a parameter or variable: a value must belong to at least one alternative
// ("(either a b)" has two alternatives, a plain type one).
struct TypeSet {
  std::vector<TypeId> alternatives;
};

// An object or constant. It may be declared under several types ("p0 - going_down" and again
// "p0 - conflict_B"); it then belongs to all of them.
struct Object {
  std::string name;
  std::vector<TypeId> types;
  SourceLocation where;
};

struct Variable {
  std::string name;  // with the leading '?'
  TypeSet type;
};

struct Predicate {
  std::string name;
  std::vector<Variable> parameters;
  SourceLocation where;
};

// A term is a variable of the enclosing scope or an object (constant).
struct Term {
  bool is_variable = false;
  int index = 0;  // variable index, or ObjectId
};

struct Formula {
  enum class Kind { True, False, Atom, Equals, Not, And, Or, Imply, Exists, Forall };
  Kind kind = Kind::True;
  PredicateId predicate = -1;  // Atom
  std::vector<Term> args;      // Atom; Equals has exactly two
  std::vector<Formula> children;     // Not: 1, And/Or: any, Imply: 2, Exists/Forall: 1
  std::vector<int> bound_variables;  // Exists/Forall
  SourceLocation where;
};

struct Effect {
  enum class Kind { And, Forall, When, Add, Delete };
  Kind kind = Kind::And;
  std::vector<Effect> children;      // And: any, Forall/When: 1
  std::vector<Formula> condition;    // When: exactly one (a vector only to keep Effect copyable)
  std::vector<int> bound_variables;  // Forall
  PredicateId predicate = -1;        // Add/Delete
  std::vector<Term> args;            // Add/Delete
  SourceLocation where;
};

struct ActionSchema {
  std::string name;
  int num_parameters = 0;           // variables[0 .. num_parameters-1] are the parameters
  std::vector<Variable> variables;  // parameters, then every quantified variable
  Formula precondition;             // True when absent
  Effect effect;
  SourceLocation where;
};

struct Domain {
  std::string name;
  std::string file;
  std::set<std::string> requirements;  // as written, e.g. ":adl"
  std::vector<Type> types;             // types[0] is "object"
  std::map<std::string, TypeId> type_index;
  std::vector<Object> constants;
  std::map<std::string, ObjectId> constant_index;
  std::vector<Predicate> predicates;
  std::map<std::string, PredicateId> predicate_index;
  std::vector<ActionSchema> actions;
};

struct GroundAtom {
  PredicateId predicate = -1;
  std::vector<ObjectId> args;
  SourceLocation where;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::string file;
  // The domain's constants first (same ids), then the problem's objects.
  std::vector<Object> objects;
  std::map<std::string, ObjectId> object_index;
  std::vector<GroundAtom> init;        // positive atoms only (closed world)
  std::vector<Variable> goal_variables;  // quantified variables of the goal
  Formula goal;
};

// True if type `t` is `ancestor` or one of its descendants.
bool is_subtype(const Domain& domain, TypeId t, TypeId ancestor);
// True if object `o` belongs to the type set.
bool object_has_type(const Domain& domain, const Object& o, const TypeSet& type);

}  // namespace htamp::pddl
