#include "motion/seeded_state_sampler.h"

#include <algorithm>
#include <memory>

namespace htamp::motion {

namespace ob = ompl::base;

namespace {
// SplitMix64 finalizer: decorrelates nearby seeds (0, 1, 2, ...) before they seed a Mersenne Twister.
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
}  // namespace

SeededStateSampler::SeededStateSampler(const ob::StateSpace* space, uint64_t seed)
    : ob::StateSampler(space), gen_(mix(seed)) {}

const ob::RealVectorBounds& SeededStateSampler::bounds() const {
  return space_->as<ob::RealVectorStateSpace>()->getBounds();
}

void SeededStateSampler::sampleUniform(ob::State* state) {
  const ob::RealVectorBounds& b = bounds();
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (size_t i = 0; i < b.low.size(); ++i) v[i] = std::uniform_real_distribution<double>(b.low[i], b.high[i])(gen_);
}

void SeededStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  const ob::RealVectorBounds& b = bounds();
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  const double* c = near->as<ob::RealVectorStateSpace::StateType>()->values;
  for (size_t i = 0; i < b.low.size(); ++i) {
    const double lo = std::max(b.low[i], c[i] - distance), hi = std::min(b.high[i], c[i] + distance);
    v[i] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(gen_) : lo;
  }
}

void SeededStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  const ob::RealVectorBounds& b = bounds();
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  const double* m = mean->as<ob::RealVectorStateSpace::StateType>()->values;
  for (size_t i = 0; i < b.low.size(); ++i)
    v[i] = std::clamp(std::normal_distribution<double>(m[i], std_dev)(gen_), b.low[i], b.high[i]);
}

ob::StateSamplerAllocator seeded_sampler_allocator(uint64_t seed) {
  auto count = std::make_shared<uint64_t>(0);
  return [seed, count](const ob::StateSpace* space) -> ob::StateSamplerPtr {
    return std::make_shared<SeededStateSampler>(space, mix(seed) ^ (*count)++);
  };
}

}  // namespace htamp::motion
