#include "motion/seeded_state_sampler.h"

#include <algorithm>
#include <memory>

#include "core/seed.h"

namespace htamp::motion {

namespace ob = ompl::base;

SeededStateSampler::SeededStateSampler(const ob::StateSpace* space, uint64_t seed)
    : ob::StateSampler(space), gen_(splitmix64(seed)) {}

const ob::RealVectorBounds& SeededStateSampler::bounds() const {
  return space_->as<ob::RealVectorStateSpace>()->getBounds();
}

void SeededStateSampler::sampleUniform(ob::State* state) {
  const ob::RealVectorBounds& b = bounds();
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (size_t i = 0; i < b.low.size(); ++i) v[i] = gen_.uniform_canonical(b.low[i], b.high[i]);
}

void SeededStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  const ob::RealVectorBounds& b = bounds();
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  const double* c = near->as<ob::RealVectorStateSpace::StateType>()->values;
  for (size_t i = 0; i < b.low.size(); ++i) {
    const double lo = std::max(b.low[i], c[i] - distance), hi = std::min(b.high[i], c[i] + distance);
    v[i] = lo < hi ? gen_.uniform_canonical(lo, hi) : lo;
  }
}

void SeededStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  const ob::RealVectorBounds& b = bounds();
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  const double* m = mean->as<ob::RealVectorStateSpace::StateType>()->values;
  for (size_t i = 0; i < b.low.size(); ++i)
    v[i] = std::clamp(gen_.normal(m[i], std_dev), b.low[i], b.high[i]);
}

ob::StateSamplerAllocator seeded_sampler_allocator(uint64_t seed) {
  auto count = std::make_shared<uint64_t>(0);
  return [seed, count](const ob::StateSpace* space) -> ob::StateSamplerPtr {
    return std::make_shared<SeededStateSampler>(space, splitmix64(seed) ^ (*count)++);
  };
}

}  // namespace htamp::motion
