// A sweep as a Slurm job: an sbatch array with one task per shard (`htamp sweep --shard K/N`, each with its
// time and memory limits from the config), a merge job that runs after the array (`htamp report` over the
// shards' folders), and submit.sh that submits both.
#pragma once

#include <string>
#include <vector>

#include "harness/experiment.h"

namespace htamp::harness {

struct SlurmJob {
  std::string htamp;                   // absolute path of the htamp executable
  std::string config;                  // absolute path of the experiment file
  std::vector<std::string> overrides;  // --set key=value, passed on
  std::vector<std::string> only;       // --only labels, passed on
  std::string dir;                     // absolute: scripts, logs/, shard-K/, report/
  int shards = 1;
  int runs = 0;                        // runs of the sweep (all shards)
};

// Writes dir/sweep.sbatch, dir/merge.sbatch and dir/submit.sh. Throws InputError when it cannot.
void write_slurm_job(const SlurmJob& job, const Experiment& experiment);

// "'text'" with inner quotes escaped: one word for the shell.
std::string shell_word(const std::string& text);

}  // namespace htamp::harness
