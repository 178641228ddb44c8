#include "harness/first_failing_step.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace htamp::harness {

FirstFailingStep::FirstFailingStep(const plan::HybridPlan& plan, const scene::Problem& problem,
                                   const sim::SceneIndex& index, const sim::VerdictThresholds& thresholds,
                                   sim::ExecutionObserver* inner)
    : index_(index), thresholds_(thresholds), inner_(inner) {
  std::set<std::string> named;
  for (const plan::PlanStep& s : plan.steps)
    if (!s.object.empty()) named.insert(s.object);
  for (const auto& o : problem.movable) {
    names_.push_back(o.name);
    watched_.push_back(!named.count(o.name));
  }
}

void FirstFailingStep::on_start(const mjModel* m, mjData* d) {
  start_ = sim::object_poses(d, index_);
  if (inner_) inner_->on_start(m, d);
}

void FirstFailingStep::on_physics_step(const mjModel* m, mjData* d, int step_index) {
  if (inner_) inner_->on_physics_step(m, d, step_index);
}

void FirstFailingStep::on_step_end(const mjModel* m, mjData* d, int step_index, const std::string& label) {
  if (found_.empty()) {
    const std::vector<sim::ObjectPose> now = sim::object_poses(d, index_);
    for (size_t i = 0; i < now.size() && i < start_.size() && found_.empty(); ++i) {
      if (!watched_[i]) continue;
      const double moved = (now[i].position - start_[i].position).norm();
      const Eigen::Vector3d z = now[i].orientation * Eigen::Vector3d::UnitZ();
      const double tilt = std::acos(std::min(1.0, std::max(-1.0, z.z()))) * 180.0 / M_PI;
      if (moved <= thresholds_.moved && tilt <= thresholds_.tipped_tilt_deg) continue;
      char what[160];
      std::snprintf(what, sizeof what, " (%s moved %.0f mm, tilted %.0f deg)", names_[i].c_str(), 1000 * moved, tilt);
      found_ = std::to_string(step_index) + ": " + label + what;
    }
  }
  if (inner_) inner_->on_step_end(m, d, step_index, label);
}

}  // namespace htamp::harness
