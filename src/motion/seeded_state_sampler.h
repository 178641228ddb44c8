// A uniform sampler for a RealVectorStateSpace that draws from its own explicitly seeded generator.
//
// Why: OMPL's samplers take their seeds from one process-wide generator (ompl::RNG::setSeed, settable once,
// before any RNG exists), so a planning call's samples would depend on how many samplers were created before
// it. Installing this sampler on the state space for each query makes each query a function of its own seed.
// Internal to the motion layer (OMPL headers).
#pragma once

#include <cstdint>

#include "core/random.h"

#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace htamp::motion {

class SeededStateSampler : public ompl::base::StateSampler {
 public:
  SeededStateSampler(const ompl::base::StateSpace* space, uint64_t seed);

  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double std_dev) override;

 private:
  const ompl::base::RealVectorBounds& bounds() const;
  Random gen_;
};

// An allocator for StateSpace::setStateSamplerAllocator: the k-th sampler it makes is seeded with a mix of
// seed and k, so a planner that allocates more than one sampler still gets distinct, reproducible streams.
ompl::base::StateSamplerAllocator seeded_sampler_allocator(uint64_t seed);

}  // namespace htamp::motion
