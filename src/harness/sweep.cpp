#include "harness/sweep.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>

#include "core/error.h"
#include "harness/report.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "sim/plan_json.h"
#include "sim/pick_place.h"
#include "sim/plan_runner.h"
#include "tamp/clutter_witness.h"
#include "tamp/htamp_planner.h"

namespace htamp::harness {

namespace fs = std::filesystem;

namespace {

// Why the physics said no: the first unmet goal literal or the first damage.
std::string verdict_message(const sim::Verdict& v) {
  if (v.diverged) return "simulation diverged";
  for (const sim::LiteralOutcome& l : v.literals)
    if (!l.holds) return l.literal + ": " + l.reason;
  if (!v.damage.empty()) return v.damage.front();
  return "";
}

void run_one(const Experiment& e, const ProblemGroup& g, const scene::Problem& problem, uint64_t scene_seed,
             uint64_t planner_seed, const geometry::RobotModel& robot, const SweepOptions& options, RunRecord& r) {
  tamp::HtampOptions o;
  o.seed = planner_seed;
  o.timeout = e.timeout;
  o.max_trials = e.trials;
  const tamp::HtampResult result = tamp::solve_htamp(problem, robot, o);
  r.planner = tamp::status_name(result.status);
  r.trials = result.trials;
  r.evaluated = result.evaluated;
  r.t_total = result.times.total;
  r.t_grounding = result.times.grounding;
  r.t_task = result.times.task;
  r.t_reasoning = result.times.reasoning;
  r.t_motion = result.times.motion;
  r.t_reachability = result.times.reachability;
  r.t_spatial = result.times.spatial;
  r.t_manipulation = result.times.manipulation;
  r.message = result.message;
  if (result.status != tamp::HtampResult::Status::Solved) return;
  r.plan_length = static_cast<int>(result.plan.size());
  r.plan_hash = plan_hash(result.plan);
  if (!options.out_dir.empty()) {
    fs::create_directories(fs::path(options.out_dir) / "plans");
    sim::write_plan_file(result.hybrid, (fs::path(options.out_dir) / "plans" /
                                         (g.label + "-scene" + std::to_string(scene_seed) + "-seed" +
                                          std::to_string(planner_seed) + ".json"))
                                            .string());
  }
  if (!e.execute) {
    r.success = true;
    return;
  }
  auto t0 = std::chrono::steady_clock::now();
  sim::PlanRunner runner(problem, sim::RunOptions{});
  const sim::Verdict v = runner.run(result.hybrid, g.label);
  r.t_execute = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.sim_time = v.sim_time;
  r.physics = v.success() ? "success" : "failure";
  r.success = v.success();
  if (!v.success()) r.message = verdict_message(v);
}

}  // namespace

SweepResult run_experiment(const Experiment& e, const geometry::RobotModel& robot, const SweepOptions& options) {
  for (const std::string& label : options.only) {
    bool known = false;
    for (const ProblemGroup& g : e.groups) known = known || g.label == label;
    if (!known) throw InputError(SourceLocation{e.source, 0, 0}, "no group labelled '" + label + "'");
  }
  std::unique_ptr<std::ofstream> csv;
  if (!options.out_dir.empty()) {
    fs::create_directories(options.out_dir);
    csv = std::make_unique<std::ofstream>(fs::path(options.out_dir) / "runs.csv");
    write_run_csv_header(*csv);
  }
  SweepResult out;
  for (const ProblemGroup& g : e.groups) {
    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), g.label) == options.only.end())
      continue;
    const bool generated = g.source != ProblemGroup::Source::File;
    const std::vector<uint64_t> scene_seeds = generated ? g.scene_seeds : std::vector<uint64_t>{0};
    int group_runs = 0, group_successes = 0;
    for (uint64_t scene_seed : scene_seeds) {
      std::optional<scene::Problem> witnessed;  // this scene seed's clutter scene, generated once
      for (uint64_t planner_seed : e.planner_seeds) {
        RunRecord r;
        r.experiment = e.name;
        r.label = g.label;
        r.scene_seed = scene_seed;
        r.planner_seed = planner_seed;
        r.planner = "error";
        r.physics = "not-run";
        try {
          scene::Problem problem;
          if (g.source == ProblemGroup::Source::Clutter) {
            scene::ClutterParams params;
            params.objects = g.clutter_objects;
            params.seed = scene_seed;
            // The benchmark's witnessed scenes (the ones `htamp generate clutter --witness` writes).
            if (!witnessed)
              witnessed = tamp::generate_witnessed_clutter(params, robot, tamp::witnessed_clutter_options()).scene.problem;
            problem = *witnessed;
            r.objects = g.clutter_objects;
          } else if (g.source == ProblemGroup::Source::PickPlace) {
            problem = sim::make_pick_place_scene(scene_seed).problem;
            r.objects = static_cast<int>(problem.movable.size());
          } else {
            problem = scene::load_problem_file(g.file);
            r.objects = static_cast<int>(problem.movable.size());
          }
          r.problem = problem.name;
          run_one(e, g, problem, scene_seed, planner_seed, robot, options, r);
        } catch (const std::exception& ex) {  // InputError and anything else: recorded, and on to the next run
          r.message = ex.what();
        }
        ++group_runs;
        group_successes += r.success;
        if (csv) write_run_csv_row(*csv, r);
        if (options.progress)
          *options.progress << g.label << " scene " << scene_seed << " seed " << planner_seed << ": " << r.planner
                            << ", physics " << r.physics << ", " << r.t_total << " s"
                            << (r.message.empty() ? "" : " (" + r.message + ")") << std::endl;
        out.runs.push_back(std::move(r));
      }
    }
    if (g.require) {
      GroupCheck c;
      c.label = g.label;
      c.required = *g.require;
      c.achieved = group_runs ? static_cast<double>(group_successes) / group_runs : 0;
      c.met = c.achieved + 1e-12 >= c.required;
      out.checks.push_back(c);
    }
  }
  for (const GroupSummary& g : summarize(out.runs))
    if (!g.deterministic) out.nondeterministic.push_back(g.label);
  if (!options.out_dir.empty()) {
    std::ofstream md(fs::path(options.out_dir) / "report.md");
    md << markdown_report(out.runs, "Experiment " + e.name + " (" + e.source + ")");
  }
  return out;
}

}  // namespace htamp::harness
