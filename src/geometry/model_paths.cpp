#include "geometry/model_paths.h"

#include <utility>

namespace htamp::geometry {
namespace {
std::string& chosen_dir() {
  static std::string dir;
  return dir;
}
}  // namespace

void set_model_dir(std::string dir) { chosen_dir() = std::move(dir); }

std::string model_dir() { return chosen_dir().empty() ? std::string(HTAMP_SOURCE_DIR "/mjcf") : chosen_dir(); }

std::string default_urdf_path() { return model_dir() + "/yumi.urdf"; }
std::string default_mjcf_path() { return model_dir() + "/yumi.xml"; }

}  // namespace htamp::geometry
