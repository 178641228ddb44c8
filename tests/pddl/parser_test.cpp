// The parser on well-formed input: what it builds.
#include <gtest/gtest.h>

#include "pddl/parser.h"

namespace htamp::pddl {
namespace {

const std::string kData = HTAMP_PDDL_TEST_DATA;

TEST(Parser, ReadsTypedStripsDomain) {
  Domain d = read_domain_file(kData + "/blocks-domain.pddl");
  EXPECT_EQ(d.name, "blocks");
  EXPECT_EQ(d.requirements, (std::set<std::string>{":strips", ":typing"}));
  ASSERT_EQ(d.types.size(), 2u);  // object, block
  EXPECT_EQ(d.types[1].name, "block");
  EXPECT_EQ(d.types[1].parents, std::vector<TypeId>{kObjectType});
  ASSERT_EQ(d.predicates.size(), 5u);
  EXPECT_EQ(d.predicates[d.predicate_index.at("on")].parameters.size(), 2u);
  ASSERT_EQ(d.actions.size(), 4u);
  const ActionSchema& stack = d.actions[2];
  EXPECT_EQ(stack.name, "stack");
  EXPECT_EQ(stack.num_parameters, 2);
  EXPECT_EQ(stack.precondition.kind, Formula::Kind::And);
  EXPECT_EQ(stack.precondition.children.size(), 2u);
  EXPECT_EQ(stack.effect.children.size(), 5u);
  EXPECT_EQ(stack.effect.children[0].kind, Effect::Kind::Delete);
}

TEST(Parser, ReadsProblemAndLowerCasesNames) {
  Domain d = read_domain_file(kData + "/blocks-domain.pddl");
  Problem p = parse_problem("(define (problem P) (:domain BLOCKS) (:objects A B - Block)"
                            "(:init (ONTABLE a) (clear B)) (:goal (On a b)))",
                            "p.pddl", d);
  EXPECT_EQ(p.name, "p");
  ASSERT_EQ(p.objects.size(), 2u);
  EXPECT_EQ(p.objects[0].name, "a");
  ASSERT_EQ(p.init.size(), 2u);
  EXPECT_EQ(p.init[0].predicate, d.predicate_index.at("ontable"));
  EXPECT_EQ(p.goal.kind, Formula::Kind::Atom);
  EXPECT_EQ(p.goal.args[1].index, 1);
}

TEST(Parser, TypeHierarchyEitherConstantsAndQuantifiers) {
  Domain d = read_domain_file(kData + "/adl-domain.pddl");
  TypeId lamp = d.type_index.at("lamp"), bulb = d.type_index.at("bulb"), device = d.type_index.at("device");
  EXPECT_TRUE(is_subtype(d, bulb, lamp));
  EXPECT_TRUE(is_subtype(d, bulb, device));
  EXPECT_FALSE(is_subtype(d, lamp, bulb));
  ASSERT_EQ(d.constants.size(), 1u);
  EXPECT_EQ(d.constants[0].name, "main");
  const ActionSchema& repair = d.actions[2];
  EXPECT_EQ(repair.variables[0].type.alternatives.size(), 2u);  // (either bulb lamp)
  const Formula& forall = repair.precondition.children[3];
  EXPECT_EQ(forall.kind, Formula::Kind::Forall);
  ASSERT_EQ(forall.bound_variables.size(), 1u);
  EXPECT_EQ(forall.children[0].kind, Formula::Kind::Imply);
  const ActionSchema& flip = d.actions[1];
  EXPECT_EQ(flip.effect.children[2].kind, Effect::Kind::Forall);
  EXPECT_EQ(flip.effect.children[2].children[0].kind, Effect::Kind::When);
  // The precondition's "(= ?s main)" compares a parameter with a constant.
  const Formula& disj = flip.precondition.children[2];
  EXPECT_EQ(disj.kind, Formula::Kind::Or);
  EXPECT_EQ(disj.children[0].kind, Formula::Kind::Equals);
  EXPECT_FALSE(disj.children[0].args[1].is_variable);
}

TEST(Parser, ObjectDeclaredUnderTwoTypesBelongsToBoth) {
  Domain d = parse_domain("(define (domain m) (:types a b - object) (:predicates (p ?x)))", "d.pddl");
  Problem p = parse_problem("(define (problem q) (:domain m) (:objects x - a y - b x - b) (:init) (:goal (p x)))",
                            "q.pddl", d);
  ASSERT_EQ(p.objects.size(), 2u);
  const Object& x = p.objects[p.object_index.at("x")];
  EXPECT_EQ(x.types.size(), 2u);
  EXPECT_TRUE(object_has_type(d, x, TypeSet{{d.type_index.at("a")}}));
  EXPECT_TRUE(object_has_type(d, x, TypeSet{{d.type_index.at("b")}}));
}

TEST(Parser, NegativeInitialLiteralsAreIgnoredUnderClosedWorld) {
  Domain d = parse_domain("(define (domain m) (:predicates (p)))", "d.pddl");
  Problem p = parse_problem("(define (problem q) (:domain m) (:init (not (p))) (:goal (p)))", "q.pddl", d);
  EXPECT_TRUE(p.init.empty());
}

TEST(Parser, EmptyPreconditionAndEffectAreAllowed) {
  Domain d = parse_domain("(define (domain m) (:predicates (p)) (:action a :parameters () :precondition () :effect ()))",
                          "d.pddl");
  ASSERT_EQ(d.actions.size(), 1u);
  EXPECT_EQ(d.actions[0].precondition.kind, Formula::Kind::True);
  EXPECT_EQ(d.actions[0].effect.kind, Effect::Kind::And);
  EXPECT_TRUE(d.actions[0].effect.children.empty());
}

TEST(Parser, QuantifiedVariablesShadowAndGetTheirOwnSlots) {
  Domain d = parse_domain(
      "(define (domain m) (:predicates (p ?x) (q ?x ?y))"
      " (:action a :parameters (?x) :precondition (forall (?y) (exists (?x) (q ?x ?y))) :effect (p ?x)))",
      "d.pddl");
  const ActionSchema& a = d.actions[0];
  ASSERT_EQ(a.variables.size(), 3u);  // ?x, ?y, inner ?x
  const Formula& atom = a.precondition.children[0].children[0];
  EXPECT_EQ(atom.args[0].index, 2);  // the inner ?x
  EXPECT_EQ(atom.args[1].index, 1);
  EXPECT_EQ(a.effect.args[0].index, 0);
}

}  // namespace
}  // namespace htamp::pddl
