#include <gtest/gtest.h>

#include <cstring>

#include "baselines/mujoco_propagator.h"
#include "clutter_problem.h"
#include "sim/executor.h"
#include "plan/problem_hash.h"

namespace htamp::baselines {
namespace {

// A fixed, varied control sequence for the right arm (rad/s).
std::vector<std::array<double, 7>> controls(int n) {
  std::vector<std::array<double, 7>> out;
  for (int i = 0; i < n; ++i) {
    std::array<double, 7> u;
    for (int j = 0; j < 7; ++j) u[j] = 0.4 * std::sin(0.7 * i + 1.3 * j);
    out.push_back(u);
  }
  return out;
}

TEST(MujocoPropagator, StartStateIsValidAndRestsOnItsOwn) {
  const scene::Problem problem = clutter(15, 1);
  MujocoPropagator prop(problem, {});
  const std::vector<double> s0 = prop.start_state();
  EXPECT_EQ(s0[StateLayout::kValid], 1.0);
  std::vector<double> s1(s0.size());
  const std::array<double, 7> zero{};
  prop.propagate(s0.data(), zero.data(), s1.data());
  EXPECT_EQ(s1[StateLayout::kValid], 1.0);
  EXPECT_EQ(prop.propagations(), 1);
  EXPECT_NEAR(s1[StateLayout::kTcp], s0[StateLayout::kTcp], 1e-3);
}

// The propagator restores a stored state and steps on: chaining propagations from stored states equals
// MuJoCo's own uninterrupted rollout of the same controls, executed by the executor from the hybrid plan of
// the knots — to the bit.
TEST(MujocoPropagator, ReproducesTheExecutorsRolloutOfTheSameControlsExactly) {
  const scene::Problem problem = clutter(15, 2);
  MujocoPropagator prop(problem, {});
  std::vector<std::vector<double>> states{prop.start_state()};
  for (const auto& u : controls(12)) {
    std::vector<double> next(states.back().size());
    prop.propagate(states.back().data(), u.data(), next.data());
    states.push_back(next);
  }
  std::vector<const double*> rows;
  for (const auto& s : states) rows.push_back(s.data());
  plan::HybridPlan plan;
  plan.problem = {problem.name, plan::problem_hash(problem)};
  plan.initial = prop.plan_initial();
  plan.steps.push_back(knots_to_trajectory(prop, rows));

  // Stop the executor after exactly as many physics steps as the propagations made.
  struct Capture : sim::ExecutionObserver {
    long want = 0, seen = 0;
    std::vector<double> qpos, qvel;
    void on_physics_step(const mjModel* m, mjData* d, int) override {
      if (++seen != want) return;
      qpos.assign(d->qpos, d->qpos + m->nq);
      qvel.assign(d->qvel, d->qvel + m->nv);
    }
  } capture;
  capture.want = 12L * prop.options().physics_steps_per_propagation;
  sim::BuiltScene scene = sim::build_scene(problem, prop.options().scene);
  sim::DataPtr d = sim::make_data(scene.model.get());
  sim::apply_robot_start(scene.model.get(), d.get(), problem, prop.binding());
  sim::ExecutionOptions exec;
  exec.settle_time = 0;
  exec.observer = &capture;
  sim::Executor(scene.model.get(), d.get(), prop.binding()).run(plan, exec);
  ASSERT_EQ(capture.qpos.size(), static_cast<std::size_t>(prop.layout().nq));
  const double* last = states.back().data();
  int differing = 0;
  for (int i = 0; i < prop.layout().nq; ++i)
    differing += std::memcmp(&capture.qpos[i], last + StateLayout::kQpos + i, sizeof(double)) != 0;
  for (int i = 0; i < prop.layout().nv; ++i)
    differing += std::memcmp(&capture.qvel[i], last + prop.layout().qvel() + i, sizeof(double)) != 0;
  EXPECT_EQ(differing, 0);
  // The controls did move the arm (the comparison is not of a robot standing still).
  EXPECT_GT(std::abs(last[StateLayout::kTcp] - states.front()[StateLayout::kTcp]) +
                std::abs(last[StateLayout::kTcp + 1] - states.front()[StateLayout::kTcp + 1]),
            0.02);
}

// Nothing of one propagation leaks into the next: the same propagation before and after others is the same.
TEST(MujocoPropagator, SamePropagationTwiceGivesTheSameState) {
  const scene::Problem problem = clutter(15, 3);
  MujocoPropagator prop(problem, {});
  const std::vector<double> s0 = prop.start_state();
  std::vector<double> a(s0.size()), b(s0.size()), other(s0.size());
  const auto u = controls(3);
  prop.propagate(s0.data(), u[0].data(), a.data());
  prop.propagate(a.data(), u[1].data(), other.data());
  prop.propagate(other.data(), u[2].data(), other.data());
  prop.propagate(s0.data(), u[0].data(), b.data());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

}  // namespace
}  // namespace htamp::baselines
