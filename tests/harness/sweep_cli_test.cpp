// `htamp sweep` and `htamp report` end to end on fast pick-and-place runs: a sweep killed with SIGKILL and
// resumed has every run exactly once, keeps what finished before the kill, and reports what an uninterrupted
// sweep reports; --jobs 2 gives the rows and plans of --jobs 1; SIGTERM writes the report of what finished;
// shards merge; the records carry their provenance; the report has its figures.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "../run_htamp.h"
#include "harness/run_record.h"

namespace htamp::harness {
namespace {

namespace fs = std::filesystem;
using htamp::testing::run_htamp;

// The words joined by spaces: a command line for run_htamp.
std::string words(std::initializer_list<std::string> parts) {
  std::string out;
  for (const std::string& p : parts) {
    if (!out.empty()) out += ' ';
    out += p;
  }
  return out;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("htamp_sweep_cli_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Eight planning-only pick-and-place runs (about half a second each).
std::string config(const fs::path& dir) {
  const fs::path p = dir / "eight.yaml";
  std::ofstream(p) << "name: eight\ntimeout: 30\nplanner_seeds: [1, 2]\nexecute: false\n"
                      "groups: [{label: pp, pick_place: {seeds: [1, 2, 3, 4]}}]\n";
  return p.string();
}

size_t complete_rows(const fs::path& csv) {
  if (!fs::exists(csv)) return 0;
  std::ifstream in(csv);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;  // no free text with line breaks in these runs
}

// Starts `htamp args...` in the background.
pid_t start_htamp(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(HTAMP_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(HTAMP_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

bool wait_for_rows(const fs::path& csv, size_t rows, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (complete_rows(csv) >= rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// What must not depend on how the sweep was run: identity, outcome, plan.
std::string outcomes(const std::vector<RunRecord>& runs) {
  std::ostringstream s;
  for (const RunRecord& r : runs)
    s << r.run_index << " " << r.run_id << " " << r.planner << " " << r.physics << " " << r.success << " "
      << r.plan_length << " " << r.plan_hash << " " << r.config_hash << "\n";
  return s.str();
}

std::string report_without_times(const fs::path& dir) {
  const auto o = run_htamp(words({"report", dir.string(), "--no-times --title t"}));
  EXPECT_EQ(o.exit_code, 0) << o.output;
  return o.output;
}

TEST(SweepCli, KilledMidwayAndResumedEveryRunOnceNoneRedone) {
  const fs::path d = fresh_dir("kill");
  const std::string cfg = config(d);
  const fs::path out = d / "out";
  const pid_t pid = start_htamp({"sweep", cfg, "--out", out.string()});
  ASSERT_TRUE(wait_for_rows(out / "runs.csv", 3, 120)) << "the sweep recorded no runs";
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const RunsFile before = read_runs_file((out / "runs.csv").string());
  ASSERT_GE(before.runs.size(), 3u);
  ASSERT_LT(before.runs.size(), 8u) << "the sweep ended before the kill";

  // Without --resume (or --force) the folder is refused and left as it is.
  const auto refused = run_htamp(words({"sweep", cfg, "--out", out.string()}));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("not empty"), std::string::npos) << refused.output;
  EXPECT_EQ(read_runs_file((out / "runs.csv").string()).runs.size(), before.runs.size());

  const auto resumed = run_htamp(words({"sweep", cfg, "--out", out.string(), "--resume"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(words({"resume:", std::to_string(before.runs.size()), "runs already done"})), std::string::npos)
      << resumed.output;
  const std::vector<RunRecord> after = read_run_csv((out / "runs.csv").string());
  ASSERT_EQ(after.size(), 8u);
  std::set<std::string> ids;
  for (const RunRecord& r : after) ids.insert(r.run_id);
  EXPECT_EQ(ids.size(), 8u);  // every run exactly once
  // The runs finished before the kill are the same records (their wall times too): none was run again.
  std::map<std::string, RunRecord> now;
  for (const RunRecord& r : after) now[r.run_id] = r;
  for (const RunRecord& r : before.runs) {
    EXPECT_DOUBLE_EQ(now[r.run_id].t_wall, r.t_wall) << r.run_id;
    EXPECT_EQ(now[r.run_id].plan_hash, r.plan_hash) << r.run_id;
  }
  std::ifstream manifest(out / "manifest.json");
  const nlohmann::json m = nlohmann::json::parse(manifest);
  EXPECT_EQ(m["invocations"].size(), 2u);  // the first sweep and the resume

  // The same report as a sweep that was never interrupted.
  const fs::path whole = d / "whole";
  ASSERT_EQ(run_htamp(words({"sweep", cfg, "--out", whole.string()})).exit_code, 0);
  EXPECT_EQ(report_without_times(out), report_without_times(whole));
  EXPECT_EQ(outcomes(after), outcomes(read_run_csv((whole / "runs.csv").string())));

  // --jobs 2: the same rows and plans.
  const fs::path two = d / "two";
  const auto parallel = run_htamp(words({"sweep", cfg, "--out", two.string(), "--jobs 2"}));
  ASSERT_EQ(parallel.exit_code, 0) << parallel.output;
  EXPECT_EQ(outcomes(read_run_csv((two / "runs.csv").string())), outcomes(after));
}

TEST(SweepCli, SigtermWritesTheReportOfWhatFinished) {
  const fs::path d = fresh_dir("term");
  const std::string cfg = config(d);
  const fs::path out = d / "out";
  const pid_t pid = start_htamp({"sweep", cfg, "--out", out.string()});
  ASSERT_TRUE(wait_for_rows(out / "runs.csv", 1, 120));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const size_t rows = read_run_csv((out / "runs.csv").string()).size();
  ASSERT_TRUE(fs::exists(out / "report.md"));
  std::ifstream in(out / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find(words({"| pp |", std::to_string(rows), "|"})), std::string::npos) << md;
}

TEST(SweepCli, ShardsMergeIntoTheSerialReportWithFiguresAndProvenance) {
  const fs::path d = fresh_dir("shards");
  const std::string cfg = config(d);
  for (int k = 1; k <= 3; ++k) {
    const std::string n = std::to_string(k);
    const auto o = run_htamp(words({"sweep", cfg, "--shard", n + "/3", "--out", (d / "s").string() + n}));
    ASSERT_EQ(o.exit_code, 0) << o.output;
  }
  const auto dup = run_htamp(words({"report", (d / "s1").string(), (d / "s1").string()}));
  EXPECT_EQ(dup.exit_code, 2) << dup.output;
  EXPECT_NE(dup.output.find("duplicates are refused"), std::string::npos) << dup.output;
  const fs::path merged = d / "merged";
  const auto o = run_htamp(words({"report", (d / "s1").string(), (d / "s2").string(), (d / "s3" / "runs.csv").string(), "--out",
                                  merged.string(), "--expect-runs 8"}));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const fs::path serial = d / "serial";
  ASSERT_EQ(run_htamp(words({"sweep", cfg, "--out", serial.string()})).exit_code, 0);
  EXPECT_EQ(report_without_times(merged), report_without_times(serial));
  EXPECT_EQ(run_htamp(words({"report", merged.string(), "--expect-runs 9"})).exit_code, 1);
  // Figures beside the report, embedded in it.
  for (const char* f : {"success_rate", "planning_time", "time_split"})
    for (const char* ext : {".png", ".svg"}) {
      const fs::path p = merged / (std::string(f) + ext);
      EXPECT_TRUE(fs::exists(p) && fs::file_size(p) > 1000) << p;
    }
  std::ifstream in(merged / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("![success_rate.png](success_rate.png)"), std::string::npos) << md;
  // Provenance of the serial sweep.
  std::ifstream manifest(serial / "manifest.json");
  const nlohmann::json m = nlohmann::json::parse(manifest)["invocations"][0];
  for (const char* key : {"git_commit", "git_dirty", "build_type", "compiler", "host", "cpu", "date", "command_line",
                          "config_as_run", "config_hash"})
    EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_NE(m["command_line"].get<std::string>().find("'sweep'"), std::string::npos);
  EXPECT_NE(m["config_as_run"].get<std::string>().find("planner_seeds"), std::string::npos);
  // runs.jsonl: one record per run.
  std::ifstream jl(serial / "runs.jsonl");
  int lines = 0;
  for (std::string line; std::getline(jl, line);) lines += !line.empty();
  EXPECT_EQ(lines, 8);
}

TEST(SweepCli, AnExecutionBeyondItsLimitIsRecordedAsATimeOutWithinTheLimit) {
  // Pick-and-place: about 0.6 s of planning here; then 10 simulated minutes of settling in MuJoCo, which the
  // limit of 2.5 s ends (on a very loaded machine, planning may be what it ends): a time-out, within the limit.
  const fs::path d = fresh_dir("limit");
  const fs::path cfg = d / "one.yaml";
  std::ofstream(cfg) << "name: one\ntimeout: 30\nrun_limit: 2.5\nsettle: 600\ngroups: [{label: pp, pick_place: {seeds: [1]}}]\n";
  const auto o = run_htamp(words({"sweep", cfg.string(), "--out", (d / "out").string()}));
  EXPECT_EQ(o.exit_code, 0) << o.output;  // no `require`: the sweep itself succeeded
  const std::vector<RunRecord> runs = read_run_csv((d / "out" / "runs.csv").string());
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_TRUE(runs[0].physics == "timeout" || runs[0].planner == "timeout") << runs[0].message;
  EXPECT_FALSE(runs[0].success);
  EXPECT_NE(runs[0].message.find("wall-clock limit of 2.5 s"), std::string::npos) << runs[0].message;
  EXPECT_GE(runs[0].t_wall, 2.5);
  EXPECT_LT(runs[0].t_wall, 3.0);
}

TEST(SweepCli, MediaAllWritesEachRunsContactSheet) {
  const fs::path d = fresh_dir("media");
  const fs::path cfg = d / "one.yaml";
  std::ofstream(cfg) << "name: one\ntimeout: 30\nmedia: all\ngroups: [{label: pp, pick_place: {seeds: [2]}}]\n";
  const auto o = run_htamp(words({"sweep", cfg.string(), "--out", (d / "out").string()}));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const fs::path sheet = d / "out" / "media" / "pp-scene2-seed1.png";
  ASSERT_TRUE(fs::exists(sheet)) << o.output;
  EXPECT_GT(fs::file_size(sheet), 10000u);
  EXPECT_EQ(read_run_csv((d / "out" / "runs.csv").string())[0].physics, "success");
}

// `planners: [htamp, ap1]`: both plan the same scene; each run records its planner, the report gives each
// planner its own row, and the group's require judges the planner listed first.
TEST(SweepCli, EachPlannerGetsItsRunsAndItsRow) {
  const fs::path d = fresh_dir("planners");
  const fs::path cfg = d / "two.yaml";
  std::ofstream(cfg) << "name: two\ntimeout: 30\nplanners: [htamp, ap1]\n"
                        "groups: [{label: pp, pick_place: {seeds: [2]}, require: 1.0}]\n";
  const auto o = run_htamp(words({"sweep", cfg.string(), "--out", (d / "out").string()}));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::vector<RunRecord> runs = read_run_csv((d / "out" / "runs.csv").string());
  ASSERT_EQ(runs.size(), 2u);
  std::map<std::string, RunRecord> by_planner;
  for (const RunRecord& r : runs) by_planner[r.planner_name] = r;
  ASSERT_EQ(by_planner.count("htamp"), 1u);
  ASSERT_EQ(by_planner.count("ap1"), 1u);
  EXPECT_EQ(by_planner["ap1"].run_id, "pp/ap1/scene2/seed1");
  EXPECT_EQ(by_planner["ap1"].physics, "success") << by_planner["ap1"].message;
  EXPECT_GT(by_planner["ap1"].motion_calls, 0);
  EXPECT_EQ(by_planner["htamp"].physics, "success") << by_planner["htamp"].message;
  std::ifstream in(d / "out" / "report.md");
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("| pp | 1 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| pp (ap1) | 1 |"), std::string::npos) << report;
  EXPECT_NE(o.output.find("check pp: success 100 %"), std::string::npos) << o.output;
}

TEST(SweepCli, SlurmWritesAnArrayJobAndItsMerge) {
  const fs::path d = fresh_dir("slurm");
  const auto o = run_htamp(words({"sweep", config(d), "--slurm", (d / "job").string(), "--shards 4 --set run_limit=50"}));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(d / "job" / "sweep.sbatch");
  const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(s.find("#SBATCH --array=1-4"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --time=0-00:02:40"), std::string::npos) << s;  // 2 runs x 50 s + 60 s
  EXPECT_NE(s.find("#SBATCH --mem=4608M"), std::string::npos) << s;
  EXPECT_NE(s.find("--shard \"${SLURM_ARRAY_TASK_ID}/4\""), std::string::npos) << s;
  EXPECT_NE(s.find("--set 'run_limit=50'"), std::string::npos) << s;
  EXPECT_TRUE(fs::exists(d / "job" / "merge.sbatch"));
  EXPECT_TRUE(fs::exists(d / "job" / "submit.sh"));
}

}  // namespace
}  // namespace htamp::harness
