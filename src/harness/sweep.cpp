#include "harness/sweep.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <set>

#include "baselines/planner.h"
#include "core/error.h"
#include "core/file.h"
#include "core/stopwatch.h"
#include "harness/child_process.h"
#include "harness/first_failing_step.h"
#include "harness/manifest.h"
#include "harness/progress.h"
#include "harness/report.h"
#include "harness/report_files.h"
#include "harness/witnessed_clutter.h"
#include "render/frame_recorder.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "script/pick_place.h"
#include "plan/plan_json.h"
#include "sim/execution_monitor.h"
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

// "pick-place/scene1/seed1#2" -> "pick-place-scene1-seed1-repeat2": a file name.
std::string file_stem(const std::string& run_id) {
  std::string s;
  for (char c : run_id) s += c == '/' ? "-" : c == '#' ? "-repeat" : std::string(1, c);
  return s;
}

// Where a run's generated scene is kept for the other runs of the sweep ("" when it is not kept).
std::string scene_file(const ProblemGroup& g, uint64_t scene_seed, const std::string& out_dir) {
  if (g.source != ProblemGroup::Source::Clutter || out_dir.empty()) return "";
  return (fs::path(out_dir) / "scenes" /
          ("clutter_" + std::to_string(g.clutter_objects) + "_s" + std::to_string(scene_seed) + ".yaml"))
      .string();
}

scene::Problem make_problem(const ProblemGroup& g, uint64_t scene_seed, const geometry::RobotModel& robot, int& objects,
                            const std::string& out_dir) {
  if (g.source == ProblemGroup::Source::Clutter) {
    objects = g.clutter_objects;
    const std::string file = scene_file(g, scene_seed, out_dir);
    if (!file.empty() && fs::exists(file)) return scene::load_problem_file(file);
    // A seed without a witnessed scene is refused once: the other runs of the scene read why.
    const std::string refused = file.empty() ? "" : file + ".refused";
    if (!refused.empty() && fs::exists(refused)) throw InputError(read_text_file(refused));
    if (!file.empty()) fs::create_directories(fs::path(file).parent_path());
    scene::ClutterParams params;
    params.objects = g.clutter_objects;
    params.seed = scene_seed;
    // The benchmark's witnessed scenes (the ones `htamp generate clutter --witness` writes).
    scene::Problem p;
    try {
      p = tamp::generate_witnessed_clutter(params, robot, witnessed_clutter_options()).scene.problem;
    } catch (const InputError& e) {
      if (refused.empty()) throw;
      write_file_atomically(refused, e.what());
      throw;
    }
    if (file.empty()) return p;
    // Every run plans on the scene as read back from its file, the first one too: same input, same plan.
    write_file_atomically(file, scene::write_problem_yaml(p));
    return scene::load_problem_file(file);
  }
  scene::Problem p = g.source == ProblemGroup::Source::PickPlace ? script::make_pick_place_scene(scene_seed).problem
                                                                 : scene::load_problem_file(g.file);
  objects = static_cast<int>(p.movable.size());
  return p;
}

render::RecordingOptions media_options(const scene::Problem& problem, const std::string& stem, const std::string& out_dir,
                                       bool video) {
  render::RecordingOptions o;
  fs::create_directories(fs::path(out_dir) / "media");
  o.contact_sheet_path = (fs::path(out_dir) / "media" / (stem + ".png")).string();
  if (video) o.video_path = (fs::path(out_dir) / "media" / (stem + ".mp4")).string();
  o.target.lookat[0] = problem.table.center.x();
  o.target.lookat[1] = problem.table.center.y();
  o.target.lookat[2] = problem.table.top_z;
  o.target.half_extent = 0.5 * std::max(problem.table.size.x(), problem.table.size.y());
  return o;
}

void execute(const Experiment& e, const scene::Problem& problem, const plan::HybridPlan& plan, const std::string& stem,
             const std::string& out_dir, const sim::VerdictThresholds& thresholds, const geometry::RobotModel& robot,
             RunRecord& r) {
  const bool record_all = e.media == Media::All && !out_dir.empty();
  const Stopwatch execution;
  sim::RunOptions physics;
  physics.execution.settle_time = e.settle;
  physics.thresholds = thresholds;
  sim::PlanRunner runner(problem, physics);
  std::unique_ptr<render::FrameRecorder> recorder;
  if (record_all) recorder = std::make_unique<render::FrameRecorder>(runner.model(), media_options(problem, stem, out_dir, e.media_video));
  FirstFailingStep watch(plan, problem, runner.scene().index, physics.thresholds, recorder.get());
  const sim::Verdict v = runner.run(plan, r.run_id, &watch);
  if (recorder) recorder->finish();
  r.t_execute = execution.seconds();
  r.sim_time = v.sim_time;
  r.physics = v.success() ? "success" : "failure";
  r.success = v.success();
  r.first_failing_step = watch.found();
  r.verdict_json = sim::verdict_to_json(v);
  if (!v.success()) r.message = verdict_message(v);
  if (e.monitor) {
    // The same plan once more with execution monitoring: reported beside the open-loop verdict, not instead.
    sim::ExecutionMonitor monitor(robot, problem, plan);
    sim::RunOptions monitored = physics;
    monitored.execution.monitor = &monitor;
    sim::PlanRunner closed(problem, monitored);
    const sim::Verdict mv = closed.run(plan, r.run_id);
    r.monitored_physics = mv.success() ? "success" : "failure";
    r.monitored_success = mv.success();
    r.monitored_verdict_json = sim::verdict_to_json(mv);
  }
  if (!v.success() && e.media == Media::Failures && !out_dir.empty()) {
    // The simulation is deterministic: running the plan again with a camera shows what the verdict judged.
    sim::PlanRunner again(problem, physics);
    render::FrameRecorder rec(again.model(), media_options(problem, stem, out_dir, e.media_video));
    again.run(plan, r.run_id, &rec);
    rec.finish();
  }
}

// Which run a record is of: from the sweep, whatever the run's work filled in.
void set_identity(const Experiment& e, const RunSpec& spec, RunRecord& r) {
  r.experiment = e.name;
  r.label = spec.group->label;
  r.scene_seed = spec.scene_seed;
  r.planner_seed = spec.planner_seed;
  r.run_id = spec.id;
  r.run_index = spec.index;
  r.planner_name = spec.planner;
  r.config_hash = e.config_hash;
}

RunRecord blank_record(const Experiment& e, const RunSpec& spec) {
  RunRecord r;
  set_identity(e, spec, r);
  r.planner = "error";
  r.physics = "not-run";
  if (spec.group->source == ProblemGroup::Source::Clutter) r.objects = spec.group->clutter_objects;
  return r;
}

}  // namespace

RunRecord run_one(const Experiment& e, const RunSpec& spec, const geometry::RobotModel& robot, const std::string& out_dir,
                  const std::function<void(const RunRecord&)>& executing,
                  const std::function<void(const RunRecord&)>& scene_ready) {
  RunRecord r = blank_record(e, spec);
  try {
    const scene::Problem problem = make_problem(*spec.group, spec.scene_seed, robot, r.objects, out_dir);
    r.problem = problem.name;
    if (scene_ready) scene_ready(r);
    // Every planner, HTAMP and the baselines, through the planners' common interface: the same time
    // split and counters.
    baselines::PlannerSettings settings;
    settings.seed = spec.planner_seed;
    settings.timeout = e.timeout;
    settings.trials = e.trials;
    const auto planner = baselines::make_planner(spec.planner, settings);
    if (!planner) throw InputError("unknown planner '" + spec.planner + "'");
    baselines::PlannerOutcome result = planner->solve(problem);
    r.planner = baselines::status_name(result.status);
    r.trials = result.counters.replans + 1;
    r.evaluated = std::max(0L, result.counters.heuristic_evaluations);
    r.motion_calls = std::max(0L, result.counters.motion_planner_calls);
    r.learned_facts = std::max(0L, result.counters.learned_facts);
    r.objects_moved = result.status == baselines::PlannerOutcome::Status::Solved ? result.counters.objects_moved : 0;
    r.t_total = result.times.total;
    r.t_grounding = result.times.grounding;
    r.t_task = result.times.task - result.times.grounding;
    r.t_reasoning = result.times.reasoning;
    r.t_motion = result.times.motion;
    r.t_reachability = result.times.reachability;
    r.t_spatial = result.times.spatial;
    r.t_manipulation = result.times.manipulation;
    r.message = result.message;
    const bool solved = result.status == baselines::PlannerOutcome::Status::Solved;
    const std::vector<std::string>& plan = result.plan;  // symbolic actions
    const plan::HybridPlan& hybrid = result.hybrid;
    const sim::VerdictThresholds& thresholds = result.thresholds;
    if (!solved) return r;
    r.plan_length = static_cast<int>(plan.size());
    r.plan_hash = plan_hash(plan);
    const std::string stem = file_stem(spec.id);
    if (!out_dir.empty()) {
      fs::create_directories(fs::path(out_dir) / "plans");
      const fs::path file = fs::path(out_dir) / "plans" / (stem + ".json");
      plan::write_plan_file(hybrid, file.string() + ".tmp");
      fs::rename(file.string() + ".tmp", file);
    }
    if (!e.execute) {
      r.success = true;
      return r;
    }
    if (executing) executing(r);
    execute(e, problem, hybrid, stem, out_dir, thresholds, robot, r);
  } catch (const std::bad_alloc&) {
    throw;  // the run's process reports it as out of memory
  } catch (const std::exception& ex) {  // InputError and anything else: recorded, and on to the next run
    r.message = ex.what();
  }
  return r;
}

std::vector<RunSpec> select_runs(const Experiment& e, const SweepOptions& options) {
  for (const std::string& label : options.only) {
    bool known = false;
    for (const ProblemGroup& g : e.groups) known = known || g.label == label;
    if (!known) throw InputError(SourceLocation{e.source, 0, 0}, "no group labelled '" + label + "'");
  }
  if (options.shards < 1 || options.shard < 1 || options.shard > options.shards)
    throw InputError("--shard K/N needs 1 <= K <= N, got " + std::to_string(options.shard) + "/" +
                     std::to_string(options.shards));
  std::vector<RunSpec> out;
  for (const RunSpec& s : list_runs(e)) {
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), s.group->label) == options.only.end())
      continue;
    if (s.index % options.shards != options.shard - 1) continue;
    out.push_back(s);
  }
  return out;
}

namespace {

// A run that generates its scene (a clutter scene's witnesses run in MuJoCo, minutes at N = 40) has this
// long for it; the run's own limit starts once the scene is made. Generation is bounded by its variants:
// this only ends a hang.
constexpr double kSceneLimit = 3600;

// One run's process as the sweep sees it.
struct Running {
  RunSpec spec;
  std::unique_ptr<ChildProcess> child;
  RunRecord latest;               // the record as far as the run got
  std::string scene;              // the scene file it makes when none is there yet ("": none)
  bool planning = false, executing = false, done = false;
  double next_heartbeat = 0;
};

const char* signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGKILL: return "SIGKILL";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    default: return "a signal";
  }
}

// The record of a run whose process ended: what it sent, or why it sent nothing more.
RunRecord finish(const Experiment& e, Running& run, const ProcessEnd& end) {
  RunRecord r = run.latest;
  r.t_wall = end.wall_seconds;
  r.peak_rss_mb = end.peak_rss_mb;
  if (run.done && end.how == ProcessEnd::How::Exited && end.code == 0) return r;
  const char* stage = run.executing ? "executing" : "planning";
  std::string& outcome = run.executing ? r.physics : r.planner;
  r.success = false;
  if (end.how == ProcessEnd::How::KilledAtLimit) {
    outcome = "timeout";
    char limit[96];
    std::snprintf(limit, sizeof limit, "wall-clock limit of %g s (planning and execution) reached while ", e.run_limit);
    r.message = limit;
    r.message += stage;
  } else if (end.how == ProcessEnd::How::Exited && end.code == kChildOutOfMemory) {
    outcome = "out-of-memory";
    r.message = "out of memory (limit " + std::to_string(e.memory_limit_mb) + " MB) while " + stage;
  } else if (end.how == ProcessEnd::How::Signalled) {
    outcome = end.code == SIGKILL ? "out-of-memory" : "crash";
    r.message = std::string("killed by ") + signal_name(end.code) + " (" + std::to_string(end.code) + ") while " +
                stage + (end.code == SIGKILL ? " (the kernel's out-of-memory killer?)" : "");
  } else {
    outcome = "crash";
    r.message = "the run's process exited with code " + std::to_string(end.code) + " while " + stage;
  }
  return r;
}

void check_groups(const Experiment& e, SweepResult& out) {
  for (const ProblemGroup& g : e.groups) {
    if (!g.require) continue;
    int runs = 0, successes = 0;
    for (const RunRecord& r : out.runs)
      if (r.label == g.label && r.planner_name == e.planners.front()) {  // the planner under test
        ++runs;
        successes += r.success;
      }
    if (runs == 0) continue;  // not run here (--only, another shard)
    GroupCheck c;
    c.label = g.label;
    c.required = *g.require;
    c.achieved = static_cast<double>(successes) / runs;
    c.met = c.achieved + 1e-12 >= c.required;
    out.checks.push_back(c);
  }
  for (const GroupSummary& g : summarize(out.runs))
    if (!g.deterministic) out.nondeterministic.push_back(g.label);
}

}  // namespace

SweepResult run_experiment(const Experiment& e, const geometry::RobotModel& robot, const SweepOptions& options) {
  const std::vector<RunSpec> selected = select_runs(e, options);
  if (options.jobs < 1) throw InputError("--jobs must be at least 1");
  std::unique_ptr<RunsFolder> folder;
  SweepResult out;
  std::set<std::string> done_ids;
  if (!options.out_dir.empty()) {
    folder = std::make_unique<RunsFolder>(options.out_dir, options.existing, e.config_hash);
    write_manifest(folder->path("manifest.json"), e, options);
    for (const RunRecord& r : folder->previous()) {
      out.runs.push_back(r);
      done_ids.insert(r.run_id);
    }
    out.resumed = static_cast<int>(out.runs.size());
  }
  std::vector<RunSpec> todo;
  for (const RunSpec& s : selected)
    if (!done_ids.count(s.id)) todo.push_back(s);

  SweepProgress progress(options.progress, options.progress_on_terminal, static_cast<int>(todo.size()));
  if (folder && folder->dropped_torn_row()) progress.note("resume: dropped a torn last row of runs.csv");
  if (out.resumed) progress.note("resume: " + std::to_string(out.resumed) + " runs already done, " + std::to_string(todo.size()) + " to go");
  const ProcessLimits limits{e.run_limit, e.memory_limit_mb};
  std::vector<std::unique_ptr<Running>> running;
  size_t next = 0;
  auto stopping = [&] { return options.stop && *options.stop; };
  while (!stopping() && (next < todo.size() || !running.empty())) {
    while (running.size() < static_cast<size_t>(options.jobs) && next < todo.size()) {
      // A run whose scene another run is generating now waits for that file (generated once, not twice).
      size_t pick = next;
      for (; pick < todo.size(); ++pick) {
        const std::string f = scene_file(*todo[pick].group, todo[pick].scene_seed, options.out_dir);
        bool wait = false;
        for (const auto& r : running) wait = wait || (!f.empty() && r->scene == f && !r->planning);
        if (!wait) break;
      }
      if (pick == todo.size()) break;
      std::rotate(todo.begin() + static_cast<long>(next), todo.begin() + static_cast<long>(pick),
                  todo.begin() + static_cast<long>(pick) + 1);
      auto run = std::make_unique<Running>();
      run->spec = todo[next++];
      run->scene = scene_file(*run->spec.group, run->spec.scene_seed, options.out_dir);
      if (fs::exists(run->scene)) run->scene.clear();
      run->latest = blank_record(e, run->spec);
      run->next_heartbeat = options.heartbeat_seconds;
      const RunSpec spec = run->spec;
      run->child = std::make_unique<ChildProcess>(
          [&e, spec, &robot, &options](int fd) {
            auto message = [&](const char* stage, const RunRecord& r) {
              RunRecord named = r;
              set_identity(e, spec, named);
              nlohmann::json j = nlohmann::json::parse(run_json_line(named));
              j["stage"] = stage;
              send_to_parent(fd, j.dump());
            };
            auto executing = [&](const RunRecord& planned) { message("executing", planned); };
            auto planning = [&](const RunRecord& made) { message("planning", made); };
            message("done", options.work ? options.work(spec, executing)
                                         : run_one(e, spec, robot, options.out_dir, executing, planning));
          },
          limits, run->scene.empty() ? 0 : kSceneLimit);
      running.push_back(std::move(run));
    }
    std::vector<pollfd> fds;
    for (const auto& run : running)
      if (run->child->fd() >= 0) fds.push_back(pollfd{run->child->fd(), POLLIN, 0});
    ::poll(fds.data(), fds.size(), 100);
    for (size_t k = 0; k < running.size();) {
      Running& run = *running[k];
      std::vector<std::string> lines;
      const bool open = run.child->read_lines(lines);
      for (const std::string& line : lines) {
        const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded() || !j.contains("stage")) continue;
        run.latest = run_from_json_line(line, run.spec.id);
        if (j["stage"] == "planning" && !run.planning) run.child->restart_limit();  // the limit is the run's, not the scene's
        run.planning = true;
        run.executing = j["stage"] == "executing" || run.executing;
        run.done = j["stage"] == "done";
      }
      const bool over = open && !run.done && run.child->over_limit();
      if (over) run.child->kill(true);
      if (open && !over) {
        if (run.child->elapsed() > run.next_heartbeat) {
          progress.heartbeat(run.spec.id + ": " + (run.executing ? "executing" : "planning") + " for " +
                             SweepProgress::clock(run.child->elapsed()));
          run.next_heartbeat += options.heartbeat_seconds;
        }
        ++k;
        continue;
      }
      const RunRecord r = finish(e, run, run.child->wait());
      if (folder) folder->append(r);
      progress.finished(r);
      out.runs.push_back(r);
      running.erase(running.begin() + static_cast<long>(k));
    }
  }
  if (stopping() || next < todo.size()) {
    out.interrupted = true;
    for (auto& run : running) run->child->kill(false);  // their runs are not recorded: --resume does them
    for (auto& run : running) run->child->wait();
    progress.note("interrupted: " + std::to_string(out.runs.size()) + " runs recorded; --resume continues");
  }
  progress.done();
  std::stable_sort(out.runs.begin(), out.runs.end(),
                   [](const RunRecord& a, const RunRecord& b) { return a.run_index < b.run_index; });
  if (folder) {
    if (!out.interrupted) folder->rewrite(out.runs);
    write_report_files(options.out_dir, out.runs, "Experiment " + e.name + " (" + e.source + ")", options.progress);
  }
  check_groups(e, out);
  return out;
}

}  // namespace htamp::harness
