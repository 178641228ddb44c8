// Normalization and grounding: ground-action counts on small domains, static facts compiled away,
// disjunctions split, complements for negative literals, dynamic predicates kept.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "task/successor.h"
#include "test_support.h"

namespace htamp::task {
namespace {

using testing::data_file;
using testing::fact;
using testing::load;
using testing::load_text;

TEST(Grounding, GripperCountsAndStaticTypePredicatesCompiledAway) {
  Task t = load(data_file("gripper-domain.pddl"), data_file("gripper-4.pddl")).task;
  // move: 2 x 2 room pairs; pick and drop: 4 balls x 2 rooms x 2 grippers each.
  EXPECT_EQ(t.num_actions(), 4 + 16 + 16);
  // at-robby 2, at 8, free 2, carry 8; room/ball/gripper are static and gone.
  EXPECT_EQ(t.num_facts(), 20);
  EXPECT_FALSE(t.find_fact("room", {"rooma"}));
  ActionId pick = testing::action(t, "(pick ball1 rooma left)");
  EXPECT_EQ(t.actions[pick].pre.size(), 3u);  // at, at-robby, free
}

TEST(Grounding, BlocksCountsFollowRelaxedReachability) {
  Task t = load(data_file("blocks-domain.pddl"), data_file("blocks-3.pddl"), {}, false).task;
  // pick-up 3, put-down 3, stack 9, unstack 9 (x = y is not excluded by the domain and is reachable
  // in the relaxation; h^2 pruning removes it when asked to: see h2_pruning_test.cpp).
  EXPECT_EQ(t.num_actions(), 24);
  EXPECT_EQ(t.num_facts(), 19);  // on 9, ontable 3, clear 3, holding 3, handempty
}

TEST(Grounding, UnreachableActionsAreNotGrounded) {
  // Nothing can be picked from roomc: it is no room, so pick/drop there are statically false.
  const char* problem =
      "(define (problem g) (:domain gripper-strips) (:objects rooma roomb roomc b1 left)"
      " (:init (room rooma) (room roomb) (ball b1) (gripper left) (at-robby rooma) (free left) (at b1 roomc))"
      " (:goal (at b1 roomb)))";
  testing::Loaded l = load_text(
      std::string("(define (domain gripper-strips) (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r)"
                  " (free ?g) (carry ?o ?g))"
                  " (:action move :parameters (?from ?to) :precondition (and (room ?from) (room ?to) (at-robby ?from))"
                  "  :effect (and (at-robby ?to) (not (at-robby ?from))))"
                  " (:action pick :parameters (?obj ?room ?gripper) :precondition (and (ball ?obj) (room ?room) (gripper ?gripper)"
                  "  (at ?obj ?room) (at-robby ?room) (free ?gripper)) :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))"
                  " (:action drop :parameters (?obj ?room ?gripper) :precondition (and (ball ?obj) (room ?room) (gripper ?gripper)"
                  "  (carry ?obj ?gripper) (at-robby ?room)) :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))"),
      problem, {}, false);
  EXPECT_EQ(l.task.num_actions(), 4);  // only the moves (h^2 pruning, off here, proves the goal unreachable)
}

TEST(Grounding, DisjunctivePreconditionIsSplitAndNegationGetsAComplement) {
  testing::Loaded l = load_text(
      "(define (domain d) (:requirements :adl) (:predicates (p) (q) (r) (g))"
      " (:action a :precondition (or (p) (and (q) (not (r)))) :effect (g))"
      " (:action mk-r :effect (r)) (:action mk-q :effect (q)) (:action del-p :effect (not (p))))",
      "(define (problem x) (:domain d) (:init (p)) (:goal (g)))");
  const Task& t = l.task;
  int variants = 0;
  for (ActionId a = 0; a < t.num_actions(); ++a)
    if (t.action_name(a) == "(a)") ++variants;
  EXPECT_EQ(variants, 2);
  FactId r = fact(t, "r", {});
  ASSERT_GE(t.facts[r].complement, 0);
  FactId not_r = t.facts[r].complement;
  EXPECT_TRUE(t.facts[not_r].is_complement);
  EXPECT_EQ(t.fact_name(not_r), "(not-r)");
  // r is false initially, so not-r is true; making r true makes not-r false.
  State s = initial_state(t);
  EXPECT_TRUE(s.test(not_r));
  State after = apply(t, s, testing::action(t, "(mk-r)"));
  EXPECT_TRUE(after.test(r));
  EXPECT_FALSE(after.test(not_r));
}

TEST(Grounding, QuantifiersExpandOverTypedObjectsIncludingObjectsOfTwoTypes) {
  testing::Loaded l = load_text(
      "(define (domain d) (:requirements :adl) (:types up down - person)"
      " (:predicates (served ?p - person) (boarded ?p - person))"
      " (:action serve-all :precondition (forall (?p - down) (boarded ?p))"
      "  :effect (forall (?p - up) (served ?p)))"
      " (:action board :parameters (?p - person) :effect (boarded ?p)))",
      "(define (problem x) (:domain d) (:objects p0 - up p1 - down p0 - down) (:goal (and (served p0) (boarded p1))))");
  const Task& t = l.task;
  ActionId serve = testing::action(t, "(serve-all)");
  // p0 and p1 are both "down": both must be boarded; only p0 is "up": only p0 gets served.
  EXPECT_EQ(t.actions[serve].pre.size(), 2u);
  EXPECT_EQ(t.actions[serve].add, std::vector<FactId>{fact(t, "served", {"p0"})});
  EXPECT_EQ(t.goal.size(), 2u);
}

// Parameters bound from the atoms that match a precondition literal (grounding.cpp's generators): the
// same bindings as every combination of typed objects would give, in the same order, with repeated
// variables, constants, typing and atoms that become reachable while the pass runs.
TEST(Grounding, BindingsFromMatchingAtomsKeepTypesConstantsRepeatsAndOrder) {
  testing::Loaded l = load_text(
      "(define (domain d) (:requirements :typing) (:types node token - object) (:constants hub - node)"
      " (:predicates (link ?a ?b) (self ?a ?b) (at ?n - node) (has ?t - token ?n - node))"
      " (:action go :parameters (?a ?b - node) :precondition (and (at ?a) (link ?a ?b))"
      "  :effect (and (not (at ?a)) (at ?b)))"
      " (:action loop :parameters (?a - node) :precondition (and (self ?a ?a) (at ?a)) :effect (at hub))"
      " (:action take :parameters (?t - token ?n - node) :precondition (and (at ?n) (has ?t ?n) (link hub ?n))"
      "  :effect (not (has ?t ?n))))",
      "(define (problem x) (:domain d) (:objects n1 n2 n3 n4 - node k1 k2 - token)"
      " (:init (at n3) (link n3 n2) (link n2 n1) (link n1 n4) (link k1 n1) (link hub n4) (link hub n2)"
      "  (self n1 n1) (self n2 n3) (self k1 k1) (has k2 n4) (has k1 n4) (has k1 n2))"
      " (:goal (at hub)))");
  const Task& t = l.task;
  std::vector<std::string> names;
  for (ActionId a = 0; a < t.num_actions(); ++a) names.push_back(t.action_name(a));
  // go: along the links from n3 (n2 and n1 reached during the pass) and from the hub once loop reaches it,
  // never from k1 (a token); loop: only where (self ?a ?a) holds for a node; take: tokens at the hub's links.
  EXPECT_EQ(names, (std::vector<std::string>{"(go hub n2)", "(go hub n4)", "(go n1 n4)", "(go n2 n1)", "(go n3 n2)", "(loop n1)", "(take k1 n2)",
                                             "(take k1 n4)", "(take k2 n4)"}));
}

TEST(Grounding, ConditionalEffectsStayConditional) {
  Task t = load(data_file("adl-domain.pddl"), data_file("adl-problem.pddl")).task;
  EXPECT_EQ(t.num_actions(), 5);  // walk x2, flip main in hall, flip s1 in kitchen, repair b1
  ActionId flip = testing::action(t, "(flip s1 kitchen)");
  // on s1 -> off (s1 and its lamp b1); off -> on; off and b1 not broken -> b1 on.
  EXPECT_EQ(t.actions[flip].conditional.size(), 3u);
  ActionId repair = testing::action(t, "(repair b1 kitchen)");
  // (forall switches: wired -> not on): only s1 is wired to b1; in-room facts are static and gone.
  EXPECT_EQ(t.actions[repair].pre.size(), 3u);
}

TEST(Grounding, DisjunctiveGoalGetsAuxiliaryActions) {
  testing::Loaded l = load_text(
      "(define (domain d) (:predicates (p) (q)) (:action a :effect (p)) (:action b :effect (q)))",
      "(define (problem x) (:domain d) (:init) (:goal (or (p) (q))))");
  const Task& t = l.task;
  int auxiliary = 0;
  for (const GroundAction& a : t.actions) auxiliary += a.auxiliary ? 1 : 0;
  EXPECT_EQ(auxiliary, 2);
  ASSERT_EQ(t.goal.size(), 1u);
  EXPECT_EQ(t.fact_name(t.goal[0]), "(goal-reached)");
}

TEST(Grounding, DynamicPredicatesKeepTheirLiteralsAndActions) {
  const char* domain =
      "(define (domain d) (:requirements :adl) (:types q) (:predicates (at ?x - q) (blocked ?x - q) (seen ?x - q))"
      " (:action go :parameters (?a ?b - q) :precondition (and (at ?a) (not (blocked ?b))) :effect (and (not (at ?a)) (at ?b)))"
      " (:action look :parameters (?a - q) :precondition (blocked ?a) :effect (seen ?a)))";
  const char* problem = "(define (problem x) (:domain d) (:objects q1 q2 - q) (:init (at q1)) (:goal (at q2)))";
  // Without marking: "blocked" is static and false, so "not blocked" is compiled away and "look" is
  // never applicable.
  Task plain = load_text(domain, problem).task;
  EXPECT_FALSE(plain.find_fact("blocked", {"q2"}));
  for (ActionId a = 0; a < plain.num_actions(); ++a) EXPECT_EQ(plain.action_name(a).rfind("(look", 0), std::string::npos);
  // Marked dynamic: the literals stay, "look" is grounded, and the facts exist for the caller.
  Task dyn = load_text(domain, problem, {"blocked"}).task;
  auto blocked = dyn.find_fact("blocked", {"q2"});
  ASSERT_TRUE(blocked);
  EXPECT_TRUE(dyn.facts[*blocked].dynamic);
  ActionId go = testing::action(dyn, "(go q1 q2)");
  EXPECT_TRUE(std::binary_search(dyn.actions[go].pre.begin(), dyn.actions[go].pre.end(), dyn.facts[*blocked].complement));
  EXPECT_NO_THROW(testing::action(dyn, "(look q2)"));
  // Adding the atom to a state makes "go" inapplicable there.
  State s = initial_state(dyn);
  EXPECT_TRUE(is_applicable(dyn, s, go));
  set_fact(dyn, s, *blocked, true);
  EXPECT_FALSE(is_applicable(dyn, s, go));
}

TEST(Grounding, UnknownDynamicPredicateIsAnInputError) {
  EXPECT_THROW(load(data_file("blocks-domain.pddl"), data_file("blocks-3.pddl"), {"iscrit"}), InputError);
}

TEST(Grounding, AddWinsOverDeleteAndComplementsFollow) {
  testing::Loaded l = load_text(
      "(define (domain d) (:requirements :adl) (:predicates (p) (q) (g))"
      " (:action flip :effect (and (when (q) (not (p))) (when (q) (p)) (g)))"
      " (:action need-not-p :precondition (not (p)) :effect (q)))",
      "(define (problem x) (:domain d) (:init) (:goal (g)))");
  const Task& t = l.task;
  State s = initial_state(t);
  s = apply(t, s, testing::action(t, "(need-not-p)"));
  State after = apply(t, s, testing::action(t, "(flip)"));
  FactId p = fact(t, "p", {});
  EXPECT_TRUE(after.test(p));
  EXPECT_FALSE(after.test(t.facts[p].complement));
}

}  // namespace
}  // namespace htamp::task
