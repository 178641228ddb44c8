// Malformed PDDL: each input must be refused with an InputError that says where (file:line:column)
// and what was expected.
#include <gtest/gtest.h>

#include "core/error.h"
#include "pddl/parser.h"

namespace htamp::pddl {
namespace {

struct Malformed {
  const char* name;
  const char* text;
  bool is_problem;     // parsed as a problem against kDomain
  const char* message;  // expected substring of the message
  int line;
  int column;
};

const char* kDomain =
    "(define (domain d) (:requirements :strips :typing)\n"
    " (:types block)\n"
    " (:predicates (on ?x - block ?y - block) (clear ?x - block))\n"
    " (:action a :parameters (?x - block) :precondition (clear ?x) :effect (not (clear ?x))))";

const Malformed kCases[] = {
    {"empty file", "   ; only a comment\n", false, "empty input", 2, 1},
    {"no opening paren", "define (domain d)", false, "expected '(' to start", 1, 1},
    {"unclosed list", "(define (domain d)\n (:predicates (p)\n", false, "expected ')' to close the '(' opened at line 2 column 2", 3, 1},
    {"stray closing paren", "(define (domain d)) )", false, "unexpected text after the closing ')'", 1, 21},
    {"bad byte", "(define (domain d\x01))", false, "unexpected character 0x01", 1, 18},
    {"not define", "(domian (domain d))", false, "expected '(define (domain NAME) ...)'", 1, 1},
    {"problem given as domain", "(define (problem p))", false, "expected a domain, found a problem", 1, 9},
    {"domain name missing", "(define (domain))", false, "expected exactly one name in '(domain NAME)'", 1, 9},
    {"unknown requirement", "(define (domain d) (:requirements :strips :magic))", false, "unknown requirement ':magic'", 1, 43},
    {"numeric fluents refused", "(define (domain d) (:requirements :numeric-fluents))", false,
     "requirement :numeric-fluents is not supported: htamp plans without numeric fluents", 1, 35},
    {"durative actions refused", "(define (domain d) (:requirements :durative-actions))", false,
     "requirement :durative-actions is not supported", 1, 35},
    {"derived predicates refused", "(define (domain d) (:requirements :derived-predicates))", false,
     "not supported: htamp plans without derived predicates", 1, 35},
    {"functions section refused", "(define (domain d)\n (:functions (f)))", false, "numeric fluents are not supported", 2, 3},
    {"durative action section refused", "(define (domain d)\n  (:durative-action move))", false,
     "durative actions are not supported", 2, 4},
    {"derived section refused", "(define (domain d) (:predicates (p))\n (:derived (p) (p)))", false,
     "derived predicates are not supported", 2, 3},
    {"unknown section", "(define (domain d) (:predicate (p)))", false, "unknown domain section ':predicate'", 1, 21},
    {"unknown type in parameters", "(define (domain d) (:predicates (p ?x - blok)))", false, "unknown type 'blok'", 1, 41},
    {"dash without type", "(define (domain d) (:types a -))", false, "expected a type after '-'", 1, 30},
    {"type cycle", "(define (domain d) (:types a - b b - a))", false, "type hierarchy has a cycle", 1, 32},
    {"duplicate predicate", "(define (domain d) (:predicates (p) (p)))", false, "duplicate predicate 'p'", 1, 38},
    {"parameter without question mark", "(define (domain d) (:predicates (p))\n (:action a :parameters (x) :effect (p)))", false,
     "expected a variable such as '?x', found 'x'", 2, 26},
    {"duplicate parameter", "(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?x ?x) :effect (p ?x)))", false,
     "duplicate variable '?x'", 2, 29},
    {"unknown predicate in precondition", "(define (domain d) (:predicates (p))\n (:action a :precondition (q) :effect (p)))", false,
     "unknown predicate 'q'", 2, 28},
    {"wrong arity", "(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?y) :precondition (p ?y ?y) :effect (p ?y)))", false,
     "predicate 'p' takes 1 argument, found 2", 2, 44},
    {"unbound variable", "(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?y) :effect (p ?z)))", false,
     "unknown variable '?z'", 2, 41},
    {"not with two arguments", "(define (domain d) (:predicates (p))\n (:action a :precondition (not (p) (p)) :effect (p)))", false,
     "expected exactly one formula in '(not ...)', found 2", 2, 27},
    {"imply with one argument", "(define (domain d) (:predicates (p))\n (:action a :precondition (imply (p)) :effect (p)))", false,
     "expected two formulas in '(imply ...)'", 2, 27},
    {"forall without variable list", "(define (domain d) (:predicates (p ?x))\n (:action a :precondition (forall ?x (p ?x)) :effect ()))", false,
     "expected a variable list '(?x - type ...)' after 'forall'", 2, 35},
    {"when in precondition", "(define (domain d) (:predicates (p))\n (:action a :precondition (when (p) (p)) :effect (p)))", false,
     "'when' is a conditional effect, not allowed in a formula", 2, 28},
    {"numeric effect", "(define (domain d) (:predicates (p))\n (:action a :effect (increase (total-cost) 1)))", false,
     "numeric effect 'increase' is not supported", 2, 22},
    {"or in effect", "(define (domain d) (:predicates (p))\n (:action a :effect (or (p) (p))))", false,
     "'or' is not allowed in an effect", 2, 22},
    {"delete of non-atom", "(define (domain d) (:predicates (p))\n (:action a :effect (not (and (p)))))", false,
     "expected an atom '(predicate ...)' to delete", 2, 26},
    {"unknown action key", "(define (domain d) (:predicates (p))\n (:action a :pre (p) :effect (p)))", false,
     "unknown action key ':pre'", 2, 13},
    {"key without value", "(define (domain d) (:predicates (p))\n (:action a :effect))", false, "expected a value after ':effect'", 2, 13},
    {"duplicate action", "(define (domain d) (:predicates (p))\n (:action a :effect (p))\n (:action a :effect (p)))", false,
     "duplicate action 'a'", 3, 11},
    {"numeric comparison", "(define (domain d) (:predicates (p))\n (:action a :precondition (< 1 2) :effect (p)))", false,
     "numeric comparison '<' is not supported", 2, 28},
    {"problem for other domain", "(define (problem p) (:domain e) (:goal (clear b)))", true, "problem is for domain 'e' but the domain is 'd'", 1, 30},
    {"problem without goal", "(define (problem p) (:domain d) (:objects b - block) (:init))", true, "problem has no '(:goal ...)'", 1, 1},
    {"unknown object in init", "(define (problem p) (:domain d) (:objects b - block)\n (:init (clear c)) (:goal (clear b)))", true,
     "unknown object 'c'", 2, 16},
    {"numeric init", "(define (problem p) (:domain d) (:objects b - block)\n (:init (= (f) 3)) (:goal (clear b)))", true,
     "'=' in ':init' is not supported (numeric fluents)", 2, 10},
    {"metric refused", "(define (problem p) (:domain d) (:objects b - block) (:init) (:goal (clear b))\n (:metric minimize (total-cost)))", true,
     "plan metrics (numeric fluents, action costs) are not supported", 2, 3},
    {"goal with two formulas", "(define (problem p) (:domain d) (:objects b - block) (:init) (:goal (clear b) (clear b)))", true,
     "expected exactly one formula in '(:goal ...)'", 1, 62},
    {"variable in init", "(define (problem p) (:domain d) (:objects b - block) (:init (clear ?x)) (:goal (clear b)))", true,
     "unknown variable '?x'", 1, 68},
    {"objects after init", "(define (problem p) (:domain d) (:init) (:objects b - block) (:goal (clear b)))", true,
     "'(:objects ...)' must come before ':init' and ':goal'", 1, 41},
    {"nesting bomb", nullptr, false, "lists nested deeper than", 1, 257},
};

class MalformedInput : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedInput, IsRefusedWithLocationAndExpectation) {
  const Malformed& c = GetParam();
  std::string text = c.text ? c.text : std::string(1000, '(');
  try {
    if (c.is_problem) {
      Domain d = parse_domain(kDomain, "domain.pddl");
      parse_problem(text, "bad.pddl", d);
    } else {
      parse_domain(text, "bad.pddl");
    }
    FAIL() << c.name << ": accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.name << ": message was: " << e.what();
    EXPECT_EQ(e.where().file, "bad.pddl") << c.name;
    EXPECT_EQ(e.where().line, c.line) << c.name << ": " << e.what();
    EXPECT_EQ(e.where().column, c.column) << c.name << ": " << e.what();
    std::string prefix = "bad.pddl:" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

std::string case_name(const ::testing::TestParamInfo<Malformed>& info) {
  std::string s;
  for (const char* p = info.param.name; *p; ++p) s += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Parser, MalformedInput, ::testing::ValuesIn(kCases), case_name);

TEST(MalformedInputFiles, MissingFileIsAnInputError) {
  EXPECT_THROW(read_domain_file("/nonexistent/domain.pddl"), InputError);
}

}  // namespace
}  // namespace htamp::pddl
