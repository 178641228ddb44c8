// Test helper: load an MJCF file, turning MuJoCo's error text into an htamp::InputError naming the file.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "core/error.h"

namespace htamp::geometry::testing {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

inline ModelPtr load_mjcf(const std::string& path) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) throw InputError(SourceLocation{path}, std::string("cannot load MJCF: ") + error);
  return ModelPtr(m);
}

}  // namespace htamp::geometry::testing
