#include "pddl/sexpr.h"

#include <cctype>
#include <cstdio>

namespace htamp::pddl {

std::string SExpr::describe() const {
  if (!is_list) return htamp::quoted(symbol);
  if (children.empty()) return "an empty list '()'";
  if (children.front().is_list) return "a list '((...'";
  return "a list " + htamp::quoted("(" + children.front().symbol) + " ...";
}

namespace {

// Characters allowed inside a symbol: printable ASCII except parentheses and ';'.
bool is_symbol_char(unsigned char c) { return c > 32 && c < 127 && c != '(' && c != ')' && c != ';'; }

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  SExpr read_top() {
    skip_space();
    if (pos_ >= text_.size()) error(here(), "empty input, expected '(define ...'");
    if (text_[pos_] != '(') error(here(), "expected '(' to start '(define ...'");
    SExpr top = read_list();
    skip_space();
    if (pos_ < text_.size()) error(here(), "unexpected text after the closing ')' of the definition");
    return top;
  }

 private:
  [[noreturn]] void error(const SourceLocation& where, const std::string& message) const {
    throw InputError(where, message);
  }

  SourceLocation here() const { return SourceLocation{file_, line_, column_}; }

  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  void skip_space() {
    while (pos_ < text_.size()) {
      unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c == ';') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        advance();
      } else {
        return;
      }
    }
  }

  // Iterative, so that deeply nested garbage cannot exhaust the stack.
  SExpr read_list() {
    std::vector<SExpr> stack;
    SExpr root;
    root.is_list = true;
    root.where = here();
    advance();  // '('
    stack.push_back(std::move(root));
    while (true) {
      skip_space();
      if (pos_ >= text_.size()) {
        error(here(), "unexpected end of file, expected ')' to close the '(' opened at line " +
                          std::to_string(stack.back().where.line) + " column " +
                          std::to_string(stack.back().where.column));
      }
      unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c == '(') {
        if (static_cast<int>(stack.size()) >= kMaxNesting) {
          error(here(), "lists nested deeper than " + std::to_string(kMaxNesting) + " levels");
        }
        SExpr list;
        list.is_list = true;
        list.where = here();
        advance();
        stack.push_back(std::move(list));
      } else if (c == ')') {
        advance();
        SExpr done = std::move(stack.back());
        stack.pop_back();
        if (stack.empty()) return done;
        stack.back().children.push_back(std::move(done));
      } else if (is_symbol_char(c)) {
        SExpr sym;
        sym.where = here();
        const size_t start = pos_;
        while (pos_ < text_.size() && is_symbol_char(static_cast<unsigned char>(text_[pos_]))) {
          sym.symbol.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(text_[pos_]))));
          advance();
        }
        if (sym.symbol.size() > kMaxSymbolLength)
          error(sym.where, "a name longer than " + std::to_string(kMaxSymbolLength) + " characters: " +
                               htamp::quoted(text_.substr(start, pos_ - start)));
        stack.back().children.push_back(std::move(sym));
      } else {
        char code[8];
        std::snprintf(code, sizeof code, "0x%02x", static_cast<unsigned>(c));
        error(here(), std::string("unexpected character ") + code + ", expected a name, '(' or ')'");
      }
    }
  }

  std::string_view text_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

SExpr read_sexpr(std::string_view text, const std::string& file) { return Reader(text, file).read_top(); }

}  // namespace htamp::pddl
