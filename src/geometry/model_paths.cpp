#include "geometry/model_paths.h"

#include <cstdlib>

namespace htamp::geometry {

std::string model_dir() {
  const char* env = std::getenv("HTAMP_MODEL_DIR");
  if (env != nullptr && *env != '\0') return env;
  return HTAMP_SOURCE_DIR "/mjcf";
}

std::string default_urdf_path() { return model_dir() + "/yumi.urdf"; }
std::string default_mjcf_path() { return model_dir() + "/yumi.xml"; }

}  // namespace htamp::geometry
