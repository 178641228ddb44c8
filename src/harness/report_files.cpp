#include "harness/report_files.h"

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <ostream>

#include "harness/report.h"
#include "harness/runs_folder.h"

extern char** environ;

namespace htamp::harness {

namespace fs = std::filesystem;

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names{"success_rate", "planning_time", "time_split"};
  return names;
}

namespace {

// Runs `argv` and waits; its exit code, or -1 when it could not start or was killed.
int run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid;
  if (::posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool write_report_files(const std::string& dir, const std::vector<RunRecord>& runs, const std::string& title,
                        std::ostream* log, bool times) {
  fs::create_directories(dir);
  const std::string summary = (fs::path(dir) / "summary.json").string();
  write_file_atomically(summary, summary_json(runs, title));
  ReportOptions options;
  options.times = times;
  for (const std::string& f : figure_names()) {
    fs::remove(fs::path(dir) / (f + ".png"));
    fs::remove(fs::path(dir) / (f + ".svg"));
  }
  const int code = runs.empty() ? -1 : run_program({fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3", HTAMP_SOURCE_DIR "/src/harness/plot_report.py", summary, dir});
  bool drawn = code == 0;
  for (const std::string& f : figure_names()) drawn = drawn && fs::exists(fs::path(dir) / (f + ".png"));
  if (drawn)
    for (const std::string& f : figure_names()) options.figures.push_back(f + ".png");
  else if (log && !runs.empty())
    *log << "report: the figures were not drawn (python3 src/harness/plot_report.py exited " << code
         << "; it needs python3-matplotlib)" << std::endl;
  write_file_atomically((fs::path(dir) / "report.md").string(), markdown_report(runs, title, options));
  return drawn;
}

}  // namespace htamp::harness
