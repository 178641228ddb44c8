// Typed reads out of YAML nodes for every YAML input of the project (problems, experiment configs):
// each mistake becomes an htamp::InputError at file:line:column saying what was expected, and keys
// outside the known set are refused, so a typo is an error rather than a silently ignored setting.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "core/error.h"

namespace htamp {

// Parses YAML text; a syntax error becomes an InputError at its line and column.
YAML::Node parse_yaml(const std::string& text, const std::string& source_name);

inline constexpr std::size_t kMaxNameLength = 128;

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  SourceLocation at(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const { throw InputError(at(node), what); }

  void require_map(const YAML::Node& node, const std::string& what) const;
  void require_sequence(const YAML::Node& node, const std::string& what) const;
  void check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& what) const;

  double number(const YAML::Node& node, const std::string& what) const;  // finite
  int integer(const YAML::Node& node, const std::string& what) const;
  bool boolean(const YAML::Node& node, const std::string& what) const;
  std::string text(const YAML::Node& node, const std::string& what) const;
  // A name (of an object, a region, a group): text of at most kMaxNameLength bytes, so that messages
  // quoting it stay short.
  std::string name(const YAML::Node& node, const std::string& what) const;
  // A list of [min_n, max_n] numbers.
  std::vector<double> numbers(const YAML::Node& node, const std::string& what, size_t min_n, size_t max_n) const;
  // A list of integers, or one integer (a list of one).
  std::vector<int> integers(const YAML::Node& node, const std::string& what) const;
  std::vector<std::string> names(const YAML::Node& node, const std::string& what) const;

 private:
  std::string source_;
};

}  // namespace htamp
