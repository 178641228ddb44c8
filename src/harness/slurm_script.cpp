#include "harness/slurm_script.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "harness/runs_folder.h"

namespace htamp::harness {

namespace fs = std::filesystem;

std::string shell_word(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

namespace {

// Slurm's --time as D-HH:MM:SS.
std::string slurm_time(double seconds) {
  const long s = static_cast<long>(std::ceil(seconds));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld-%02ld:%02ld:%02ld", s / 86400, (s % 86400) / 3600, (s % 3600) / 60, s % 60);
  return buf;
}

void write_script(const std::string& path, const std::string& text) {
  write_file_atomically(path, text);
  ::chmod(path.c_str(), 0755);
}

}  // namespace

void write_slurm_job(const SlurmJob& job, const Experiment& e) {
  if (job.shards < 1) throw InputError("--shards must be at least 1");
  fs::create_directories(fs::path(job.dir) / "logs");
  const std::string dir = job.dir;
  const int per_shard = (job.runs + job.shards - 1) / job.shards;
  // Every run may take its whole limit; a minute more for the process and the report.
  const double task_seconds = per_shard * e.run_limit + 60;
  const long task_mb = e.memory_limit_mb + 512;
  std::string passed;
  for (const std::string& o : job.overrides) {
    passed += " --set ";
    passed += shell_word(o);
  }
  for (const std::string& l : job.only) {
    passed += " --only ";
    passed += shell_word(l);
  }
  const std::string n = std::to_string(job.shards);

  std::string sweep = "#!/bin/bash\n";
  sweep += "# " + e.name + ": " + std::to_string(job.runs) + " runs in " + n + " shards (htamp sweep --shard K/" + n + ")\n";
  sweep += "#SBATCH --job-name=htamp-" + e.name + "\n";
  sweep += "#SBATCH --array=1-" + n + "\n";
  sweep += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  sweep += "#SBATCH --time=" + slurm_time(task_seconds) + "\n";
  sweep += "#SBATCH --mem=" + std::to_string(task_mb) + "M\n";
  sweep += "#SBATCH --output=" + dir + "/logs/shard-%a.log\n";
  sweep += "set -euo pipefail\n";
  sweep += "# --resume: a task that is requeued continues where it stopped.\n";
  sweep += "exec " + shell_word(job.htamp) + " sweep " + shell_word(job.config) + " --shard \"${SLURM_ARRAY_TASK_ID}/" + n +
           "\" --out " + shell_word(dir) + "/shard-\"${SLURM_ARRAY_TASK_ID}\" --resume" + passed + "\n";
  write_script((fs::path(dir) / "sweep.sbatch").string(), sweep);

  std::string merge = "#!/bin/bash\n";
  merge += "# Merges the shards' runs into one report (refuses duplicate runs; fails unless all " +
           std::to_string(job.runs) + " runs are there).\n";
  merge += "#SBATCH --job-name=htamp-" + e.name + "-merge\n";
  merge += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n#SBATCH --time=0-00:10:00\n#SBATCH --mem=1000M\n";
  merge += "#SBATCH --output=" + dir + "/logs/merge.log\n";
  merge += "set -euo pipefail\n";
  merge += "exec " + shell_word(job.htamp) + " report";
  for (int k = 1; k <= job.shards; ++k) {
    merge += ' ';
    merge += shell_word(dir + "/shard-" + std::to_string(k));
  }
  merge += " --out " + shell_word(dir + "/report") + " --expect-runs " + std::to_string(job.runs) + " --title " +
           shell_word("Experiment " + e.name + " (" + job.config + ")") + "\n";
  write_script((fs::path(dir) / "merge.sbatch").string(), merge);

  std::string submit = "#!/bin/bash\n# Submits the array and the merge that waits for it.\nset -euo pipefail\n";
  submit += "array=$(sbatch --parsable " + shell_word(dir + "/sweep.sbatch") + ")\n";
  submit += "array=${array%%;*}\n";
  submit += "merge=$(sbatch --parsable --dependency=afterany:\"${array}\" " + shell_word(dir + "/merge.sbatch") + ")\n";
  submit += "merge=${merge%%;*}\n";
  submit += "echo \"array ${array} (" + n + " tasks), merge ${merge}: report in " + dir + "/report\"\n";
  write_script((fs::path(dir) / "submit.sh").string(), submit);
}

}  // namespace htamp::harness
