// The seeded OMPL sampler: reproducible per seed, independent of how many samplers existed before,
// always within the bounds.
#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "motion/seeded_state_sampler.h"

namespace htamp::motion {
namespace {

namespace ob = ompl::base;

std::shared_ptr<ob::RealVectorStateSpace> space() {
  auto s = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  b.setLow(-1);
  b.setHigh(2);
  s->setBounds(b);
  return s;
}

std::vector<double> draw(ob::StateSampler& sampler, const ob::StateSpacePtr& s, int n) {
  std::vector<double> out;
  ob::State* st = s->allocState();
  for (int i = 0; i < n; ++i) {
    sampler.sampleUniform(st);
    for (int k = 0; k < 3; ++k) out.push_back(st->as<ob::RealVectorStateSpace::StateType>()->values[k]);
  }
  s->freeState(st);
  return out;
}

TEST(SeededStateSampler, SameSeedSameSamples) {
  auto s = space();
  SeededStateSampler a(s.get(), 7), b(s.get(), 7), c(s.get(), 8);
  const auto va = draw(a, s, 50), vb = draw(b, s, 50), vc = draw(c, s, 50);
  EXPECT_EQ(va, vb);
  EXPECT_NE(va, vc);
  for (double v : va) {
    EXPECT_GE(v, -1.0);
    EXPECT_LE(v, 2.0);
  }
}

TEST(SeededStateSampler, AllocatorGivesReproducibleDistinctStreams) {
  auto s = space();
  auto alloc1 = seeded_sampler_allocator(3), alloc2 = seeded_sampler_allocator(3);
  auto first1 = alloc1(s.get()), second1 = alloc1(s.get());
  auto first2 = alloc2(s.get());
  const auto f1 = draw(*first1, s, 20), s1 = draw(*second1, s, 20), f2 = draw(*first2, s, 20);
  EXPECT_EQ(f1, f2);
  EXPECT_NE(f1, s1);
}

TEST(SeededStateSampler, NearAndGaussianStayInBounds) {
  auto s = space();
  SeededStateSampler a(s.get(), 1);
  ob::State* st = s->allocState();
  ob::State* c = s->allocState();
  auto* cv = c->as<ob::RealVectorStateSpace::StateType>()->values;
  cv[0] = 1.9, cv[1] = -0.9, cv[2] = 0.5;
  for (int i = 0; i < 200; ++i) {
    a.sampleUniformNear(st, c, 0.3);
    const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(v[k], std::max(-1.0, cv[k] - 0.3));
      EXPECT_LE(v[k], std::min(2.0, cv[k] + 0.3));
    }
    a.sampleGaussian(st, c, 1.0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(v[k], -1.0);
      EXPECT_LE(v[k], 2.0);
    }
  }
  s->freeState(st);
  s->freeState(c);
}

}  // namespace
}  // namespace htamp::motion
