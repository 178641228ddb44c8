// PDDL text as a tree of parenthesised lists and symbols, with the position of every element.
//
// Reading PDDL in two steps (text -> s-expression tree -> domain/problem) keeps the lexical errors
// (bad characters, unbalanced parentheses) apart from the grammatical ones, and lets every later
// error point at the element it is about.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace htamp::pddl {

struct SExpr {
  bool is_list = false;
  std::string symbol;           // lower-cased (PDDL is case-insensitive); empty for lists
  std::vector<SExpr> children;  // for lists
  SourceLocation where;         // of the symbol, or of the opening parenthesis

  bool is_symbol() const { return !is_list; }
  bool is_symbol(std::string_view s) const { return !is_list && symbol == s; }
  // Short description for error messages: "'foo'" or "a list '(foo ...'".
  std::string describe() const;
};

// Deepest nesting accepted; deeper input is refused rather than risking the stack.
inline constexpr int kMaxNesting = 256;
// Longest symbol accepted, so that the messages quoting names stay short.
inline constexpr size_t kMaxSymbolLength = 256;

// Reads exactly one top-level list from `text` (comments after ';' are skipped).
// Throws InputError with file:line:column on bad characters, unbalanced parentheses,
// empty input or trailing text after the list.
SExpr read_sexpr(std::string_view text, const std::string& file);

}  // namespace htamp::pddl
