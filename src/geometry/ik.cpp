#include "geometry/ik.h"

namespace htamp::geometry {

IkSolver::IkSolver(const RobotModel& model, Arm arm) : kin_(model, arm) {}

IkResult IkSolver::solve(const IkRequest&) const { return {}; }

}  // namespace htamp::geometry
