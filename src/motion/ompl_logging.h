// OMPL prints an info line or two for every planning call; the CLI and tests call this once to keep only
// warnings and errors. (OMPL's log level is process-wide; this is the one explicit place that sets it.)
#pragma once

namespace htamp::motion {

void quiet_ompl_logging();

}  // namespace htamp::motion
