// Commands of the harness: `htamp sweep CONFIG` runs an experiment (HTAMP, then MuJoCo; one process per
// run, --jobs at a time) and writes runs.csv, runs.jsonl, manifest.json, report.md with its figures and the
// plans; `--shard K/N` runs one slice, `--slurm DIR` writes the Slurm array job instead of running.
// `htamp report RUNS...` makes the report again from runs files or folders, merging them.
// sweep's exit code is 1 when a group misses the success rate its config requires, or when a (scene, seed)
// pair planned twice gave two plans — the checks CI makes; 130 / 143 when stopped by SIGINT / SIGTERM.
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "core/error.h"
#include "geometry/model_paths.h"
#include "harness/report.h"
#include "harness/report_files.h"
#include "harness/runs_folder.h"
#include "harness/slurm_script.h"
#include "harness/sweep.h"
#include "motion/ompl_logging.h"

namespace htamp::cli {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// SIGINT / SIGTERM stop the sweep between polls (no SA_RESTART: a waiting poll returns at once).
void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// "3/8" -> (3, 8).
std::pair<int, int> parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      size_t a = 0, b = 0;
      const int k = std::stoi(text.substr(0, slash), &a), n = std::stoi(text.substr(slash + 1), &b);
      if (a == slash && b == text.size() - slash - 1) return {k, n};
    }
  } catch (const std::exception&) {
  }
  throw InputError("--shard expects K/N (e.g. 2/8), got '" + text + "'");
}

}  // namespace

void register_harness_commands(CLI::App& app, CommandContext& ctx) {
  struct SweepArgs {
    std::string config, out, shard = "1/1", slurm;
    std::vector<std::string> only, set;
    int jobs = 1, shards = 0;
    bool resume = false, force = false;
    double heartbeat = 30;
  };
  auto sweep_args = std::make_shared<SweepArgs>();
  CLI::App* sweep = app.add_subcommand("sweep", "run an experiment (experiments/*.yaml): plan, execute in MuJoCo, report");
  sweep->add_option("config", sweep_args->config, "experiment file (YAML)")->required();
  sweep->add_option("--out,-o", sweep_args->out, "write runs.csv, runs.jsonl, manifest.json, report.md, figures and plans/ here");
  sweep->add_option("--only", sweep_args->only, "run only the groups with these labels");
  sweep->add_option("--jobs,-j", sweep_args->jobs, "runs at a time, each in its own process (default 1)");
  sweep->add_flag("--resume", sweep_args->resume, "continue the sweep in --out: skip the runs it recorded for this config");
  sweep->add_flag("--force", sweep_args->force, "start over in a non-empty --out (removes what a sweep wrote there)");
  sweep->add_option("--shard", sweep_args->shard, "run one slice K/N of the runs (those whose index % N == K - 1)");
  sweep->add_option("--set", sweep_args->set, "override a config key: --set timeout=30 --set planner_seeds=[1,2]");
  sweep->add_option("--slurm", sweep_args->slurm, "write a Slurm array job (sweep.sbatch, merge.sbatch, submit.sh) here instead of running");
  sweep->add_option("--shards", sweep_args->shards, "with --slurm: tasks of the array (default: one per run, at most 100)");
  sweep->add_option("--heartbeat", sweep_args->heartbeat, "seconds between the lines about a run still working (default 30)");
  sweep->callback([sweep_args, &ctx] {
    motion::quiet_ompl_logging();  // the progress lines, not OMPL's per-query chatter, on stderr
    const SweepArgs& a = *sweep_args;
    if (a.resume && a.force) throw InputError("--resume and --force exclude each other");
    const harness::Experiment e = harness::load_experiment_file(a.config, a.set);
    if (!a.slurm.empty()) {
      namespace fs = std::filesystem;
      harness::SweepOptions all;
      all.only = a.only;
      const int runs = static_cast<int>(harness::select_runs(e, all).size());
      harness::SlurmJob job;
      job.htamp = fs::canonical("/proc/self/exe").string();
      job.config = fs::absolute(a.config).lexically_normal().string();
      job.overrides = a.set;
      job.only = a.only;
      job.dir = fs::absolute(a.slurm).lexically_normal().string();
      job.runs = runs;
      job.shards = a.shards > 0 ? a.shards : std::max(1, std::min(runs, 100));
      harness::write_slurm_job(job, e);
      std::cout << "wrote " << job.dir << "/sweep.sbatch (" << job.shards << " tasks for " << runs
                << " runs), merge.sbatch and submit.sh: bash " << job.dir << "/submit.sh\n";
      ctx.exit_code = kOk;
      return;
    }
    const auto robot = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
    harness::SweepOptions o;
    o.out_dir = a.out;
    o.existing = a.resume ? harness::ExistingOutput::Resume
                 : a.force ? harness::ExistingOutput::Overwrite
                           : harness::ExistingOutput::Refuse;
    o.only = a.only;
    o.jobs = a.jobs;
    std::tie(o.shard, o.shards) = parse_shard(a.shard);
    o.progress = &std::cerr;
    o.progress_on_terminal = ::isatty(STDERR_FILENO);
    o.heartbeat_seconds = a.heartbeat;
    o.stop = &g_stop_signal;
    o.command_line = ctx.command_line;
    install_stop_handlers();
    const harness::SweepResult r = harness::run_experiment(e, robot, o);
    std::cout << harness::markdown_report(r.runs, "Experiment " + e.name);
    for (const harness::GroupCheck& c : r.checks)
      std::cout << "check " << c.label << ": success " << c.achieved * 100 << " % (required " << c.required * 100
                << " %) " << (c.met ? "met" : "NOT MET") << "\n";
    for (const std::string& label : r.nondeterministic)
      std::cout << "check " << label << ": the same scene and seed gave different plans: NOT MET\n";
    if (r.interrupted) {
      std::cout << "interrupted: " << r.runs.size() << " runs recorded" << (a.out.empty() ? "" : "; --resume continues") << "\n";
      ctx.exit_code = g_stop_signal == SIGTERM ? 143 : 130;
      return;
    }
    ctx.exit_code = r.checks_met() ? kOk : kNegative;
  });

  struct ReportArgs {
    std::vector<std::string> runs;
    std::string out, title = "HTAMP runs";
    bool no_times = false;
    int expect_runs = -1;
  };
  auto report_args = std::make_shared<ReportArgs>();
  CLI::App* report = app.add_subcommand("report", "the tables (beside the paper's) and figures from runs files or sweep folders");
  report->add_option("runs", report_args->runs, "runs.csv files or folders written by htamp sweep (merged; duplicates refused)")->required();
  report->add_option("--out,-o", report_args->out,
                     "a folder: report.md, figures, summary.json (and the merged runs.csv when it is not an input); "
                     "or a .md file (figures beside it); default: the Markdown on standard output");
  report->add_option("--title", report_args->title, "heading of the report");
  report->add_flag("--no-times", report_args->no_times, "leave out wall-clock figures (to compare the outcomes of two sweeps)");
  report->add_option("--expect-runs", report_args->expect_runs, "exit 1 unless exactly this many runs were merged");
  report->callback([report_args, &ctx] {
    namespace fs = std::filesystem;
    const ReportArgs& a = *report_args;
    int torn = 0;
    const std::vector<harness::RunRecord> runs = harness::merge_runs(a.runs, &torn);
    if (torn) std::cerr << "report: left out " << torn << " torn last row(s)\n";
    harness::ReportOptions options;
    options.times = !a.no_times;
    if (a.out.empty()) {
      std::cout << harness::markdown_report(runs, a.title, options);
    } else {
      const bool md_file = fs::path(a.out).extension() == ".md";
      const std::string dir = md_file ? fs::absolute(a.out).parent_path().string() : a.out;
      harness::write_report_files(dir, runs, a.title, &std::cerr, options.times);
      if (md_file) fs::rename(fs::path(dir) / "report.md", a.out);
      bool input = false;
      for (const std::string& in : a.runs)
        input = input || (fs::exists(in) && fs::exists(dir) &&
                          fs::equivalent(fs::is_directory(in) ? fs::path(in) : fs::path(in).parent_path(), dir));
      if (!md_file && !input) {
        std::string csv = harness::run_csv_header();
        for (const harness::RunRecord& r : runs) csv += harness::run_csv_row(r);
        harness::write_file_atomically((fs::path(dir) / "runs.csv").string(), csv);
      }
      std::cout << "wrote " << (md_file ? a.out : (fs::path(dir) / "report.md").string()) << " (" << runs.size()
                << " runs)\n";
    }
    ctx.exit_code = a.expect_runs >= 0 && static_cast<int>(runs.size()) != a.expect_runs ? kNegative : kOk;
    if (ctx.exit_code != kOk)
      std::cerr << "report: " << runs.size() << " runs, expected " << a.expect_runs << "\n";
  });
}

}  // namespace htamp::cli
