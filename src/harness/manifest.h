// manifest.json: what produced a sweep's results — the config as run (after --set), the source tree's git
// commit and whether it had uncommitted changes, the build, the machine, the date and the command line.
// Each invocation on the same folder (a --resume) is added to the list, the first one kept.
#pragma once

#include <string>

#include "harness/experiment.h"

namespace htamp::harness {

struct SweepOptions;

// The provenance of this process as JSON text (no config).
std::string provenance_json(const std::string& command_line);

void write_manifest(const std::string& path, const Experiment& experiment, const SweepOptions& options);

}  // namespace htamp::harness
