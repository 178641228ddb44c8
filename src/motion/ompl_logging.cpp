#include "motion/ompl_logging.h"

#include <ompl/util/Console.h>

namespace htamp::motion {

void quiet_ompl_logging() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }

}  // namespace htamp::motion
