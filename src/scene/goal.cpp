#include "scene/goal.h"

#include <cctype>

namespace htamp::scene {

namespace {

constexpr int kMaxGoalNesting = 16;

// A tiny s-expression: either an atom or a list.
struct Sexp {
  std::string atom;
  std::vector<Sexp> list;
  bool is_list = false;
};

class SexpParser {
 public:
  SexpParser(const std::string& text, const SourceLocation& where) : text_(text), where_(where) {}

  Sexp parse_all() {
    Sexp e = parse();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected text after the goal: " + htamp::quoted(std::string_view(text_).substr(pos_)));
    return e;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(where_, "goal " + htamp::quoted(text_) + ": " + what);
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  Sexp parse(int depth = 0) {
    skip_space();
    if (pos_ >= text_.size()) fail("unexpected end");
    Sexp e;
    if (text_[pos_] == '(') {
      // A goal is (and (not (p ...))) at its deepest; the bound keeps garbage from exhausting the stack.
      if (depth >= kMaxGoalNesting) fail("nested deeper than " + std::to_string(kMaxGoalNesting) + " levels");
      ++pos_;
      e.is_list = true;
      for (;;) {
        skip_space();
        if (pos_ >= text_.size()) fail("missing ')'");
        if (text_[pos_] == ')') { ++pos_; break; }
        e.list.push_back(parse(depth + 1));
      }
      return e;
    }
    if (text_[pos_] == ')') fail("unexpected ')'");
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) && text_[pos_] != '(' &&
           text_[pos_] != ')')
      ++pos_;
    e.atom = text_.substr(start, pos_ - start);
    return e;
  }

  const std::string& text_;
  SourceLocation where_;
  size_t pos_ = 0;
};

void collect(const Sexp& e, bool negated, const SourceLocation& where, const std::string& text,
             std::vector<Literal>& out) {
  auto fail = [&](const std::string& what) { throw InputError(where, "goal " + htamp::quoted(text) + ": " + what); };
  if (!e.is_list || e.list.empty() || e.list[0].is_list) fail("expected a literal such as (on-region A tray)");
  const std::string& head = e.list[0].atom;
  if (head == "and") {
    if (negated) fail("(not (and ...)) is not a conjunction of literals");
    for (size_t i = 1; i < e.list.size(); ++i) collect(e.list[i], false, where, text, out);
    return;
  }
  if (head == "not") {
    if (negated) fail("double negation");
    if (e.list.size() != 2) fail("(not ...) takes exactly one literal");
    collect(e.list[1], true, where, text, out);
    return;
  }
  Literal lit;
  lit.negated = negated;
  lit.where = where;
  size_t arity = 2;
  if (head == "on-region") lit.predicate = Literal::Predicate::OnRegion;
  else if (head == "in-region") lit.predicate = Literal::Predicate::InRegion;
  else if (head == "on") lit.predicate = Literal::Predicate::On;
  else if (head == "holding") lit.predicate = Literal::Predicate::Holding;
  else fail("unknown predicate " + htamp::quoted(head) + " (known: on-region, in-region, on, holding)");
  if (e.list.size() - 1 != arity)
    fail("(" + head + " ...) takes " + std::to_string(arity) + " arguments, got " +
         std::to_string(e.list.size() - 1));
  for (size_t i = 1; i < e.list.size(); ++i) {
    if (e.list[i].is_list) fail("arguments must be names");
    lit.args.push_back(e.list[i].atom);
  }
  out.push_back(std::move(lit));
}

}  // namespace

std::vector<Literal> without_repeats(const std::vector<Literal>& goal) {
  std::vector<Literal> out;
  for (const Literal& lit : goal) {
    bool seen = false;
    for (const Literal& kept : out)
      seen = seen || (kept.predicate == lit.predicate && kept.args == lit.args && kept.negated == lit.negated);
    if (!seen) out.push_back(lit);
  }
  return out;
}

std::vector<Literal> parse_goal(const std::string& text, const SourceLocation& where) {
  SexpParser parser(text, where);
  std::vector<Literal> out;
  collect(parser.parse_all(), false, where, text, out);
  return out;
}

}  // namespace htamp::scene
