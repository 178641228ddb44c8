// OMPL's views of one arm: the joint space, a StateValidityChecker over an ArmStateChecker and a
// MotionValidator over an EdgeChecker. Thin adapters with one job each; internal to the motion layer.
// Not thread-safe (the checkers move the collision world's arm), so planners here run single-threaded.
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "motion/edge_checker.h"

namespace htamp::motion {

// A 7-D RealVectorStateSpace bounded by the joint limits (Euclidean metric in radians).
std::shared_ptr<ompl::base::RealVectorStateSpace> make_arm_space(const geometry::ArmChain& chain);

ArmConfig to_config(const ompl::base::State* state);
void to_state(const ArmConfig& q, ompl::base::State* state);

class ArmValidityChecker : public ompl::base::StateValidityChecker {
 public:
  ArmValidityChecker(const ompl::base::SpaceInformationPtr& si, ArmStateChecker& checker)
      : ompl::base::StateValidityChecker(si), checker_(&checker) {}
  bool isValid(const ompl::base::State* state) const override { return checker_->valid(to_config(state)); }

 private:
  ArmStateChecker* checker_;
};

class ArmMotionValidator : public ompl::base::MotionValidator {
 public:
  ArmMotionValidator(const ompl::base::SpaceInformationPtr& si, EdgeChecker& edges)
      : ompl::base::MotionValidator(si), edges_(&edges) {}
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  EdgeChecker* edges_;
};

}  // namespace htamp::motion
