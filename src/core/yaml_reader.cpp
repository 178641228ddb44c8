#include "core/yaml_reader.h"

#include <cmath>

namespace htamp {

YAML::Node parse_yaml(const std::string& text, const std::string& source_name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{source_name, e.mark.is_null() ? 0 : e.mark.line + 1,
                                    e.mark.is_null() ? 0 : e.mark.column + 1},
                     "malformed YAML: " + e.msg);
  }
}

SourceLocation YamlReader::at(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {source_, 0, 0};
  return {source_, mark.line + 1, mark.column + 1};
}

void YamlReader::require_map(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) fail(node, what + " must be a mapping (key: value)");
}

void YamlReader::require_sequence(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) fail(node, what + " must be a list");
}

void YamlReader::check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& what) const {
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail(kv.first, "a key in " + what + " must be a name, not a list or a mapping");
    const std::string key = kv.first.Scalar();
    if (!known.count(key)) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(kv.first, "unknown key " + htamp::quoted(key) + " in " + what + " (known: " + list + ")");
    }
  }
}

double YamlReader::number(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a number");
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, what + " must be a number, got " + htamp::quoted(node.Scalar()));
  }
  // No quantity of a problem or an experiment is infinite or NaN (.inf, .nan, or 1e400 read as inf).
  if (!std::isfinite(v)) fail(node, what + " must be a finite number, got " + htamp::quoted(node.Scalar()));
  return v;
}

int YamlReader::integer(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be an integer");
  try {
    return node.as<int>();
  } catch (const YAML::Exception&) {
    fail(node, what + " must be an integer, got " + htamp::quoted(node.Scalar()));
  }
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail(node, what + " must be true or false, got " + htamp::quoted(node.Scalar()));
  }
}

std::string YamlReader::text(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a string");
  return node.Scalar();
}

std::string YamlReader::name(const YAML::Node& node, const std::string& what) const {
  std::string s = text(node, what);
  if (s.size() > kMaxNameLength)
    fail(node, what + " is longer than " + std::to_string(kMaxNameLength) + " characters: " + htamp::quoted(s));
  return s;
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& what, size_t min_n,
                                        size_t max_n) const {
  if (!node.IsSequence()) fail(node, what + " must be a list of numbers");
  if (node.size() < min_n || node.size() > max_n) {
    const std::string n = min_n == max_n ? std::to_string(min_n) : std::to_string(min_n) + " to " + std::to_string(max_n);
    fail(node, what + " must have " + n + " numbers, got " + std::to_string(node.size()));
  }
  std::vector<double> out;
  for (const auto& item : node) out.push_back(number(item, what));
  return out;
}

std::vector<int> YamlReader::integers(const YAML::Node& node, const std::string& what) const {
  if (node.IsScalar()) return {integer(node, what)};
  if (!node.IsSequence() || node.size() == 0) fail(node, what + " must be an integer or a non-empty list of integers");
  std::vector<int> out;
  for (const auto& item : node) out.push_back(integer(item, what));
  return out;
}

std::vector<std::string> YamlReader::names(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) fail(node, what + " must be a list of names");
  std::vector<std::string> out;
  for (const auto& item : node) out.push_back(name(item, what));
  return out;
}

}  // namespace htamp
