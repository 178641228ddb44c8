#include "core/error.h"

namespace htamp {

std::string SourceLocation::to_string() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  return s;
}

InputError::InputError(const std::string& message) : std::runtime_error(message), message_(message) {}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(where.to_string() + ": " + message), where_(std::move(where)), message_(message) {}

std::string quoted(std::string_view token) {
  std::string s;
  s.reserve(kQuoteLimit + 32);
  s.push_back('\'');
  s.append(token.substr(0, kQuoteLimit));
  if (token.size() <= kQuoteLimit) {
    s.push_back('\'');
  } else {
    s.append("...' (").append(std::to_string(token.size())).append(" bytes)");
  }
  return s;
}

}  // namespace htamp
