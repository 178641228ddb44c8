#include "sim/plan_runner.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "core/error.h"
#include "plan/problem_hash.h"
#include "sim/contact_partner.h"

namespace htamp::sim {
namespace {

// RunOptions::trace: prints the moment each object first moves (> 5 mm) or tilts (> 5 deg) from
// where it stood when the current step began, with the step and what it touches then, and the moment the
// robot first touches an object it does not hold in a step (what pushed it); forwards every call to the
// caller's observer.
class DisturbanceTrace : public ExecutionObserver {
 public:
  DisturbanceTrace(const scene::Problem& problem, const SceneIndex& index, const ResolvedRobot& robot,
                   ExecutionObserver* inner, std::FILE* out)
      : problem_(problem), index_(index), robot_(robot), inner_(inner), out_(out) {}
  void on_start(const mjModel* m, mjData* d) override {
    ref_ = object_poses(d, index_);
    start_ = ref_;
    reported_.assign(ref_.size(), 0);
    touched_.assign(ref_.size(), 0);
    object_of_geom_.assign(m->ngeom, -1);
    for (std::size_t i = 0; i < index_.movable_geom.size(); ++i) object_of_geom_[index_.movable_geom[i]] = static_cast<int>(i);
    finger_body_.assign(m->nbody, 0);
    for (const ResolvedArm& arm : robot_.arm)
      for (int b : arm.finger_body) finger_body_[b] = 1;
    if (inner_) inner_->on_start(m, d);
  }
  void on_physics_step(const mjModel* m, mjData* d, int step) override {
    const std::vector<ObjectPose> now = object_poses(d, index_);
    for (std::size_t i = 0; i < now.size(); ++i) {
      if (reported_[i]) continue;
      const double moved = (now[i].position - ref_[i].position).norm();
      const double tilt = ref_[i].orientation.angularDistance(now[i].orientation) * 180.0 / M_PI;
      if (moved < 0.005 && tilt < 5.0) continue;
      reported_[i] = 1;
      std::fprintf(out_, "trace t=%.3f step %d: %s moved %.1f mm, tilted %.0f deg; touches:", d->time, step,
                   problem_.movable[i].name.c_str(), 1000 * moved, tilt);
      for (int c = 0; c < d->ncon; ++c) {
        const mjContact& k = d->contact[c];
        const int g = index_.movable_geom[i];
        const int other = contact_partner(k, g);
        if (other < 0 || k.dist > 1e-3) continue;
        const char* name = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[other]);
        std::fprintf(out_, " %s", name ? name : "?");
      }
      std::fprintf(out_, "\n");
    }
    report_robot_touches(m, d, step);
    for (int a = 0; a < 2; ++a)
      for (std::size_t j = 0; j < robot_.arm[a].joint.size(); ++j) {
        const double e = std::abs(d->qpos[robot_.arm[a].qpos[j]] - d->ctrl[robot_.arm[a].actuator[j]]);
        if (e <= track_err_) continue;
        track_err_ = e;
        track_joint_ = robot_.arm[a].joint[j];
      }
    if (inner_) inner_->on_physics_step(m, d, step);
  }
  void on_step_end(const mjModel* m, mjData* d, int step, const std::string& label) override {
    const std::vector<ObjectPose> now = object_poses(d, index_);
    for (std::size_t i = 0; i < now.size(); ++i) {
      const Eigen::Vector3d z = now[i].orientation * Eigen::Vector3d::UnitZ();
      const double tilt = std::acos(std::min(1.0, z.z())) * 180.0 / M_PI;
      const Eigen::Vector3d dp = now[i].position - start_[i].position;
      if (reported_[i] || tilt > 3 || dp.norm() > 0.005)
        std::fprintf(out_, "trace   end of step %d %s: %s moved %+.3f %+.3f %+.3f tilt %.0f\n", step,
                     label.c_str(), problem_.movable[i].name.c_str(), dp.x(), dp.y(), dp.z(), tilt);
    }
    const char* joint = track_joint_ >= 0 ? mj_id2name(m, mjOBJ_JOINT, track_joint_) : nullptr;
    std::fprintf(out_, "trace step %d %s: max joint tracking error %.4f rad (%s)\n", step, label.c_str(), track_err_,
                 joint ? joint : "-");
    track_err_ = 0;
    track_joint_ = -1;
    robot_on_fixed_.clear();
    ref_ = now;
    reported_.assign(ref_.size(), 0);
    touched_.assign(ref_.size(), 0);
    if (inner_) inner_->on_step_end(m, d, step, label);
  }

 private:
  // A robot body in contact with an object, reported once per object and step unless the object is held
  // (two contacts with fingers); and one in contact with the table or a fixed object (a link resting on
  // one cannot follow its command), once per body and step.
  void report_robot_touches(const mjModel* m, mjData* d, int step) {
    finger_contacts_.assign(index_.movable_geom.size(), 0);
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& k = d->contact[c];
      const int o1 = object_of_geom_[k.geom1], o2 = object_of_geom_[k.geom2];
      if (o1 >= 0 && finger_body_[m->geom_bodyid[k.geom2]]) ++finger_contacts_[o1];
      if (o2 >= 0 && finger_body_[m->geom_bodyid[k.geom1]]) ++finger_contacts_[o2];
    }
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& k = d->contact[c];
      if (k.dist > 0) continue;
      for (const auto& [mine, other] : {std::pair{k.geom1, k.geom2}, std::pair{k.geom2, k.geom1}}) {
        const int body = m->geom_bodyid[other];
        if (!robot_.is_robot_body[body]) continue;
        const int object = object_of_geom_[mine];
        if (object >= 0) {
          if (touched_[object] || finger_contacts_[object] >= 2) continue;
          touched_[object] = 1;
          const char* name = mj_id2name(m, mjOBJ_BODY, body);
          std::fprintf(out_, "trace t=%.3f step %d: %s touched by %s (depth %.1f mm)\n", d->time, step,
                       problem_.movable[object].name.c_str(), name ? name : "?", -1000 * k.dist);
        } else if (!robot_.is_robot_body[m->geom_bodyid[mine]] && robot_on_fixed_.insert(body).second) {
          const char* name = mj_id2name(m, mjOBJ_BODY, body);
          const char* fixed = mj_id2name(m, mjOBJ_GEOM, mine);
          std::fprintf(out_, "trace t=%.3f step %d: %s touches fixed geom %s (depth %.1f mm)\n", d->time, step,
                       name ? name : "?", fixed ? fixed : "?", -1000 * k.dist);
        }
      }
    }
  }

  const scene::Problem& problem_;
  const SceneIndex& index_;
  const ResolvedRobot& robot_;
  ExecutionObserver* inner_;
  std::FILE* out_;
  std::vector<ObjectPose> ref_, start_;
  std::vector<char> reported_, touched_;
  std::vector<int> object_of_geom_;  // movable object index per geom, -1
  std::vector<char> finger_body_;    // per body: a finger of either hand (the robot binding's)
  std::vector<int> finger_contacts_; // per object: contacts with fingers at this physics step
  std::set<int> robot_on_fixed_;     // robot bodies reported touching the table or a fixed object this step
  double track_err_ = 0;
  int track_joint_ = -1;  // model joint id of track_err_
};

}  // namespace

void check_plan_matches_problem(const plan::HybridPlan& plan, const scene::Problem& problem, const std::string& plan_source) {
  const std::string hash = plan::problem_hash(problem);
  if (plan.problem.name != problem.name || plan.problem.hash != hash) {
    throw InputError(SourceLocation{plan_source, 0, 0},
                     "the plan is for problem '" + plan.problem.name + "' (" + plan.problem.hash +
                         "), not for problem '" + problem.name + "' (" + hash + ")");
  }
}

PlanRunner::PlanRunner(const scene::Problem& problem, const RunOptions& options)
    : problem_(problem),
      options_(options),
      binding_(yumi_binding()),
      scene_(build_scene(problem, options.scene)),
      data_(make_data(scene_.model.get())),
      robot_(resolve_robot(scene_.model.get(), binding_)) {
  apply_robot_start(scene_.model.get(), data_.get(), problem_, binding_);
}

Verdict PlanRunner::run(const plan::HybridPlan& plan, const std::string& plan_source, ExecutionObserver* observer) {
  check_plan_matches_problem(plan, problem_, plan_source);
  check_plan_against_model(plan, scene_.model.get(), binding_, plan_source);
  // Displacements are measured from where the problem puts the objects (the state the planner reasoned on).
  const std::vector<ObjectPose> start = object_poses(data_.get(), scene_.index);
  Executor executor(scene_.model.get(), data_.get(), binding_);
  ExecutionOptions exec = options_.execution;
  exec.observer = observer;
  DisturbanceTrace trace(problem_, scene_.index, robot_, observer, options_.trace);
  if (options_.trace) exec.observer = &trace;
  execution_ = executor.run(plan, exec);
  Verdict v = judge(problem_, scene_.model.get(), data_.get(), scene_.index, robot_, start, execution_.manipulated,
                    options_.thresholds);
  v.diverged = execution_.diverged;
  return v;
}

}  // namespace htamp::sim
