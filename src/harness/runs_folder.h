// The output folder of a sweep. runs.csv and runs.jsonl grow by one whole row per finished run, each row
// one append-mode write, so a kill leaves at most a torn last row — which the next --resume drops. A
// folder that already holds files is refused unless the sweep resumes it (same config) or starts over.
#pragma once

#include <string>
#include <vector>

#include "harness/run_record.h"

namespace htamp::harness {

enum class ExistingOutput { Refuse, Resume, Overwrite };

class RunsFolder {
 public:
  // Throws InputError: a non-empty folder with Refuse; with Resume, rows of another config. Resume keeps the
  // rows of this config (torn rows and rows missing from either file are dropped); Overwrite removes the
  // files a sweep writes (and nothing else).
  RunsFolder(const std::string& dir, ExistingOutput existing, const std::string& config_hash);
  ~RunsFolder();
  RunsFolder(const RunsFolder&) = delete;
  RunsFolder& operator=(const RunsFolder&) = delete;

  const std::string& dir() const { return dir_; }
  std::string path(const std::string& name) const;
  const std::vector<RunRecord>& previous() const { return previous_; }  // kept by Resume
  bool dropped_torn_row() const { return dropped_torn_; }

  void append(const RunRecord& r);
  // Both files again, rows ordered by run_index (written aside and renamed over).
  void rewrite(std::vector<RunRecord> runs);

  // The files and folders a sweep writes into its output folder.
  static const std::vector<std::string>& sweep_outputs();

 private:
  void open_for_append();

  std::string dir_;
  int csv_fd_ = -1, jsonl_fd_ = -1;
  std::vector<RunRecord> previous_;
  bool dropped_torn_ = false;
};

// The runs of several runs files or sweep folders (a folder: its runs.csv), one list: ordered by run_index
// when they all come from one config. Throws InputError naming both places when a run (its run_id under
// one config) appears twice; a torn last row of a file is left out and counted in `torn`.
std::vector<RunRecord> merge_runs(const std::vector<std::string>& inputs, int* torn = nullptr);

// Writes `text` to `path` through a temporary file renamed over it. Throws InputError when it cannot.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace htamp::harness
