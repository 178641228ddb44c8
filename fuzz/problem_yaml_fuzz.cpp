// libFuzzer target: the problem YAML loader with its validation (scene::load_problem_string).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "scene/problem_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    htamp::scene::load_problem_string(std::string(reinterpret_cast<const char*>(data), size), "problem.yaml");
  } catch (const htamp::InputError&) {
  }
  return 0;
}
