// libFuzzer target: the experiment loader (harness::load_experiment_string); group files are looked up
// under a folder that does not exist, so only the loader's checks run.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "harness/experiment.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    htamp::harness::load_experiment_string(std::string(reinterpret_cast<const char*>(data), size), "experiment.yaml",
                                           "/nonexistent");
  } catch (const htamp::InputError&) {
  }
  return 0;
}
