// Commands of the harness: `htamp sweep CONFIG` runs an experiment (HTAMP, then MuJoCo) and writes
// runs.csv, report.md and the plans; `htamp report RUNS.csv` makes the report again from a runs file.
// sweep's exit code is 1 when a group misses the success rate its config requires, or when a (scene, seed)
// pair planned twice gave two plans — the checks CI makes.
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "core/error.h"
#include "geometry/model_paths.h"
#include "harness/report.h"
#include "harness/sweep.h"
#include "motion/ompl_logging.h"

namespace htamp::cli {

void register_harness_commands(CLI::App& app, CommandContext& ctx) {
  struct SweepArgs {
    std::string config, out;
    std::vector<std::string> only;
  };
  auto sweep_args = std::make_shared<SweepArgs>();
  CLI::App* sweep = app.add_subcommand("sweep", "run an experiment (experiments/*.yaml): plan, execute in MuJoCo, report");
  sweep->add_option("config", sweep_args->config, "experiment file (YAML)")->required();
  sweep->add_option("--out,-o", sweep_args->out, "write runs.csv, report.md and plans/ here");
  sweep->add_option("--only", sweep_args->only, "run only the groups with these labels");
  sweep->callback([sweep_args, &ctx] {
    motion::quiet_ompl_logging();  // the progress lines, not OMPL's per-query chatter, on stderr
    const harness::Experiment e = harness::load_experiment_file(sweep_args->config);
    const auto robot = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
    harness::SweepOptions o;
    o.out_dir = sweep_args->out;
    o.only = sweep_args->only;
    o.progress = &std::cerr;
    const harness::SweepResult r = harness::run_experiment(e, robot, o);
    std::cout << harness::markdown_report(r.runs, "Experiment " + e.name);
    for (const harness::GroupCheck& c : r.checks)
      std::cout << "check " << c.label << ": success " << c.achieved * 100 << " % (required " << c.required * 100
                << " %) " << (c.met ? "met" : "NOT MET") << "\n";
    for (const std::string& label : r.nondeterministic)
      std::cout << "check " << label << ": the same scene and seed gave different plans: NOT MET\n";
    ctx.exit_code = r.checks_met() ? kOk : kNegative;
  });

  struct ReportArgs {
    std::string runs, out, title = "HTAMP runs";
  };
  auto report_args = std::make_shared<ReportArgs>();
  CLI::App* report = app.add_subcommand("report", "the tables (beside the paper's) from a runs.csv");
  report->add_option("runs", report_args->runs, "runs file written by htamp sweep")->required();
  report->add_option("--out,-o", report_args->out, "write the Markdown here (default: standard output)");
  report->add_option("--title", report_args->title, "heading of the report");
  report->callback([report_args, &ctx] {
    const std::string md = harness::markdown_report(harness::read_run_csv(report_args->runs), report_args->title);
    if (report_args->out.empty()) {
      std::cout << md;
    } else {
      std::ofstream out(report_args->out);
      if (!out) throw InputError(SourceLocation{report_args->out, 0, 0}, "cannot write the report");
      out << md;
    }
    ctx.exit_code = kOk;
  });
}

}  // namespace htamp::cli
