#include "motion/ompl_arm_adapters.h"

namespace htamp::motion {

namespace ob = ompl::base;

std::shared_ptr<ob::RealVectorStateSpace> make_arm_space(const geometry::ArmChain& chain) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(geometry::kArmDof);
  ob::RealVectorBounds bounds(geometry::kArmDof);
  for (int i = 0; i < geometry::kArmDof; ++i) {
    bounds.setLow(i, chain.lower[i]);
    bounds.setHigh(i, chain.upper[i]);
  }
  space->setBounds(bounds);
  return space;
}

ArmConfig to_config(const ob::State* state) {
  return Eigen::Map<const ArmConfig>(state->as<ob::RealVectorStateSpace::StateType>()->values);
}

void to_state(const ArmConfig& q, ob::State* state) {
  Eigen::Map<ArmConfig>(state->as<ob::RealVectorStateSpace::StateType>()->values) = q;
}

bool ArmMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool ok = edges_->valid(to_config(s1), to_config(s2));
  (ok ? valid_ : invalid_)++;
  return ok;
}

bool ArmMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                     std::pair<ob::State*, double>& last_valid) const {
  double fraction = 0;
  const ArmConfig a = to_config(s1), b = to_config(s2);
  const bool ok = edges_->valid(a, b, fraction);
  if (!ok && last_valid.first) to_state(a + fraction * (b - a), last_valid.first);
  last_valid.second = ok ? 1.0 : fraction;
  (ok ? valid_ : invalid_)++;
  return ok;
}

}  // namespace htamp::motion
