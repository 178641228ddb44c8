#include "harness/runs_folder.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"

namespace htamp::harness {

namespace fs = std::filesystem;

namespace {

void write_all(int fd, const std::string& text, const std::string& path) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(SourceLocation{path, 0, 0}, std::string("cannot write: ") + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}

std::vector<std::string> lines_of(const std::string& path) {
  std::vector<std::string> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  // A last line without its line break was cut short; getline cannot tell, so look at the last byte.
  std::ifstream raw(path, std::ios::binary | std::ios::ate);
  if (!out.empty() && raw && raw.tellg() > 0) {
    raw.seekg(-1, std::ios::end);
    if (raw.get() != '\n') out.pop_back();
  }
  return out;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  // Per process: runs of a parallel sweep may write the same file (a scene both its seeds need).
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(SourceLocation{path, 0, 0}, "cannot write");
    out << text;
    out.flush();
    if (!out) throw InputError(SourceLocation{path, 0, 0}, "cannot write");
  }
  fs::rename(tmp, path);
}

const std::vector<std::string>& RunsFolder::sweep_outputs() {
  static const std::vector<std::string> names{"runs.csv",          "runs.jsonl",       "manifest.json", "report.md",
                                              "summary.json",      "plans",            "media",         "success_rate.png",
                                              "success_rate.svg",  "planning_time.png", "planning_time.svg",
                                              "time_split.png",    "time_split.svg",   "scenes"};
  return names;
}

RunsFolder::RunsFolder(const std::string& dir, ExistingOutput existing, const std::string& config_hash) : dir_(dir) {
  const bool non_empty = fs::exists(dir) && fs::is_directory(dir) && !fs::is_empty(dir);
  if (fs::exists(dir) && !fs::is_directory(dir)) throw InputError(SourceLocation{dir, 0, 0}, "--out is not a folder");
  if (non_empty && existing == ExistingOutput::Refuse)
    throw InputError(SourceLocation{dir, 0, 0},
                     "the output folder is not empty: --resume continues its sweep, --force starts it over");
  if (existing == ExistingOutput::Overwrite)
    for (const std::string& name : sweep_outputs()) fs::remove_all(path(name));
  fs::create_directories(dir);
  if (existing == ExistingOutput::Resume && fs::exists(path("runs.csv"))) {
    const RunsFile csv = read_runs_file(path("runs.csv"));
    dropped_torn_ = csv.torn;
    for (const RunRecord& r : csv.runs)
      if (r.config_hash != config_hash)
        throw InputError(SourceLocation{path("runs.csv"), 0, 0},
                         "holds runs of another config (" + (r.config_hash.empty() ? "none recorded" : r.config_hash) +
                             ", this one is " + config_hash + "): resume needs the same config; --force starts over");
    // The verdicts come from runs.jsonl; a run is kept when both files have it (a kill can fall between).
    std::map<std::string, RunRecord> full;
    if (fs::exists(path("runs.jsonl")))
      for (const std::string& line : lines_of(path("runs.jsonl"))) {
        if (line.empty()) continue;
        RunRecord r = run_from_json_line(line, path("runs.jsonl"));
        full.emplace(r.run_id, std::move(r));
      }
    std::map<std::string, bool> seen;
    for (const RunRecord& r : csv.runs) {
      auto it = full.find(r.run_id);
      if (it == full.end() || seen[r.run_id]) continue;
      seen[r.run_id] = true;
      previous_.push_back(it->second);
    }
    rewrite(previous_);
  }
  open_for_append();
}

RunsFolder::~RunsFolder() {
  if (csv_fd_ >= 0) ::close(csv_fd_);
  if (jsonl_fd_ >= 0) ::close(jsonl_fd_);
}

std::string RunsFolder::path(const std::string& name) const { return (fs::path(dir_) / name).string(); }

void RunsFolder::open_for_append() {
  if (csv_fd_ >= 0) ::close(csv_fd_);
  if (jsonl_fd_ >= 0) ::close(jsonl_fd_);
  const bool fresh = !fs::exists(path("runs.csv")) || fs::file_size(path("runs.csv")) == 0;
  csv_fd_ = ::open(path("runs.csv").c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  jsonl_fd_ = ::open(path("runs.jsonl").c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (csv_fd_ < 0 || jsonl_fd_ < 0) throw InputError(SourceLocation{dir_, 0, 0}, "cannot open the runs files");
  if (fresh) write_all(csv_fd_, run_csv_header(), path("runs.csv"));
}

void RunsFolder::append(const RunRecord& r) {
  // The verdict first: a run counts as done once its CSV row is there, and then its verdict is too.
  write_all(jsonl_fd_, run_json_line(r), path("runs.jsonl"));
  write_all(csv_fd_, run_csv_row(r), path("runs.csv"));
}

void RunsFolder::rewrite(std::vector<RunRecord> runs) {
  std::stable_sort(runs.begin(), runs.end(),
                   [](const RunRecord& a, const RunRecord& b) { return a.run_index < b.run_index; });
  std::string csv = run_csv_header(), jsonl;
  for (const RunRecord& r : runs) {
    csv += run_csv_row(r);
    jsonl += run_json_line(r);
  }
  write_file_atomically(path("runs.jsonl"), jsonl);
  write_file_atomically(path("runs.csv"), csv);
  if (csv_fd_ >= 0) open_for_append();
}

std::vector<RunRecord> merge_runs(const std::vector<std::string>& inputs, int* torn) {
  std::vector<RunRecord> out;
  std::map<std::pair<std::string, std::string>, std::string> seen;  // (config, run) -> where
  std::set<std::string> configs;
  if (torn) *torn = 0;
  for (const std::string& input : inputs) {
    const std::string file = fs::is_directory(input) ? (fs::path(input) / "runs.csv").string() : input;
    const RunsFile f = read_runs_file(file);
    if (torn) *torn += f.torn;
    for (const RunRecord& r : f.runs) {
      configs.insert(r.config_hash);
      if (!r.run_id.empty()) {
        auto [it, fresh] = seen.emplace(std::make_pair(r.config_hash, r.run_id), file);
        if (!fresh)
          throw InputError(SourceLocation{file, 0, 0}, "run " + r.run_id + " (config " + r.config_hash +
                                                           ") is also in " + it->second + ": duplicates are refused");
      }
      out.push_back(r);
    }
  }
  if (configs.size() == 1)
    std::stable_sort(out.begin(), out.end(), [](const RunRecord& a, const RunRecord& b) { return a.run_index < b.run_index; });
  return out;
}

}  // namespace htamp::harness
