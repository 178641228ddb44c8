// Errors that every layer raises for bad input, so the CLI can print one clear line and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace htamp {

// Where in an input file something went wrong. line/column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  std::string to_string() const;  // "file:line:column", omitting unknown parts
};

// Malformed or inconsistent input (PDDL, URDF, MJCF, YAML, JSON, CLI arguments).
// what() is "file:line:column: message" so it can be printed as is.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message);
  InputError(SourceLocation where, const std::string& message);

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// An offending token as error messages quote it: in single quotes, cut to its first kQuoteLimit bytes
// ("'abc...' (1048576 bytes)") so that a huge token cannot make a huge message.
inline constexpr std::size_t kQuoteLimit = 60;
std::string quoted(std::string_view token);

}  // namespace htamp
