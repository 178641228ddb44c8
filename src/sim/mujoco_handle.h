// Owning handles for MuJoCo's C objects, so every mjModel / mjData has exactly one owner and is freed once.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

namespace htamp::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline DataPtr make_data(const mjModel* m) { return DataPtr(mj_makeData(m)); }

}  // namespace htamp::sim
