// Commands of the sim and render layers: execute a plan in physics, render a problem's scene, the scripted
// pick-and-place demo, and their benchmarks.
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/heartbeat.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "render/frame_recorder.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "geometry/robot_model.h"
#include "script/pick_place.h"
#include "script/rrt_free_motion.h"
#include "plan/plan_json.h"
#include "sim/execution_monitor.h"
#include "sim/plan_runner.h"
#include "plan/problem_hash.h"

namespace htamp::cli {
namespace {

struct RecordingFlags {
  std::string frames_dir, video, contact_sheet, camera = "front", quality = "fast";
  double fps = 30;
  int width = 640, height = 480;

  void add_to(CLI::App* cmd) {
    cmd->add_option("--frames", frames_dir, "write PNG frames into this directory");
    cmd->add_option("--fps", fps, "frames per second of simulated time (default 30)")->check(CLI::PositiveNumber);
    cmd->add_option("--camera", camera, "front, top, left or right (default front)");
    cmd->add_option("--width", width, "frame width in pixels (default 640)")->check(CLI::Range(2, 8192));
    cmd->add_option("--height", height, "frame height in pixels (default 480)")->check(CLI::Range(2, 8192));
    cmd->add_option("--video", video, "write an MP4 (needs ffmpeg)");
    cmd->add_option("--contact-sheet", contact_sheet, "write key frames (start, every step's end) as one PNG");
    cmd->add_option("--quality", quality, "fast (no shadows, default) or full (shadows, reflections, anti-aliasing)");
  }

  render::RecordingOptions options(const scene::Problem& problem) const {
    render::RecordingOptions o;
    o.frames_dir = frames_dir;
    o.video_path = video;
    o.contact_sheet_path = contact_sheet;
    o.fps = fps;
    o.width = width;
    o.height = height;
    o.camera = render::parse_camera_view(camera);
    o.target = table_target(problem);
    o.quality = render::parse_render_quality(quality);
    if (fps <= 0) throw InputError("--fps must be positive");
    if (width <= 0 || height <= 0 || width > 1280 || height > 960)
      throw InputError("--width/--height must be within 1..1280 x 1..960");
    return o;
  }

  static render::CameraTarget table_target(const scene::Problem& problem) {
    render::CameraTarget t;
    t.lookat[0] = problem.table.center.x();
    t.lookat[1] = problem.table.center.y();
    t.lookat[2] = problem.table.top_z;
    t.half_extent = 0.5 * std::max(problem.table.size.x(), problem.table.size.y());
    return t;
  }
};

// Physics settings shared by the commands that run plans.
struct PhysicsFlags {
  bool weld = false;
  bool trace = false;
  double settle = 1.0;
  double timestep = sim::SceneBuildOptions{}.timestep;

  void add_to(CLI::App* cmd) {
    cmd->add_flag("--weld", weld, "attach grasped objects with welds instead of friction (diagnosis)");
    cmd->add_flag("--trace", trace, "print each step's object poses and contacts (and monitor corrections) on stderr");
    cmd->add_option("--settle", settle, "seconds simulated after the last step (default 1)")->check(seconds());
    cmd->add_option("--timestep", timestep, "physics timestep in seconds (default 0.004)")->check(CLI::PositiveNumber);
  }
  sim::RunOptions options() const {
    if (!(timestep > 0 && timestep <= 0.01)) throw InputError("--timestep must be in (0, 0.01]");
    if (settle < 0) throw InputError("--settle must be >= 0");
    sim::RunOptions o;
    o.execution.weld_grasps = weld;
    o.execution.settle_time = settle;
    o.scene.timestep = timestep;
    o.trace = trace ? stderr : nullptr;
    return o;
  }
};

void print_verdict(const sim::Verdict& v, const std::string& verdict_path) {
  const std::string json = sim::verdict_to_json(v);
  std::cout << json;
  if (!verdict_path.empty()) {
    std::ofstream out(verdict_path);
    if (!out) throw InputError(SourceLocation{verdict_path, 0, 0}, "cannot write verdict file");
    out << json;
  }
}

void register_execute(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string problem, plan, verdict;
    PhysicsFlags physics;
    RecordingFlags rec;
    bool monitor = false;
    double heartbeat = 30;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("execute", "run a hybrid plan in MuJoCo and judge the goal by physics");
  cmd->add_option("problem", args->problem, "problem file (YAML)")->required();
  cmd->add_option("plan", args->plan, "hybrid plan (JSON, docs/plan-format.md)")->required();
  args->physics.add_to(cmd);
  cmd->add_option("--verdict", args->verdict, "also write the verdict JSON to this file");
  cmd->add_flag("--monitor", args->monitor,
                "re-plan each pick and place from the object's pose read from the simulation (execution monitoring)");
  args->rec.add_to(cmd);
  add_heartbeat_option(cmd, args->heartbeat);
  cmd->callback([args, &ctx]() {
    const scene::Problem problem = scene::load_problem_file(args->problem);
    const plan::HybridPlan plan = plan::read_plan_file(args->plan);
    Heartbeat heartbeat(stderr, "htamp execute", args->heartbeat);
    heartbeat.stage("executing");
    sim::RunOptions options = args->physics.options();
    std::optional<sim::MonitorWithModel> watch;  // the robot model is read only when monitoring
    if (args->monitor) {
      sim::MonitorOptions mo;
      mo.log = options.trace;
      options.execution.monitor = &watch.emplace(problem, plan, mo).monitor;
    }
    const render::RecordingOptions rec = args->rec.options(problem);
    sim::PlanRunner runner(problem, options);
    std::unique_ptr<render::FrameRecorder> recorder;
    if (rec.any()) recorder = std::make_unique<render::FrameRecorder>(runner.model(), rec);
    const sim::Verdict v = runner.run(plan, args->plan, recorder.get());
    if (recorder) recorder->finish();
    print_verdict(v, args->verdict);
    if (watch) std::cerr << watch->monitor.summary() << "\n";
    ctx.exit_code = v.success() ? kOk : kNegative;
  });
}

void register_render(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string problem, output, camera = "front", quality = "full";
    int width = 1280, height = 960;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render", "render a problem's initial scene to a PNG");
  cmd->add_option("problem", args->problem, "problem file (YAML)")->required();
  cmd->add_option("-o,--output", args->output, "PNG file to write")->required();
  cmd->add_option("--camera", args->camera, "front, top, left or right (default front)");
  cmd->add_option("--width", args->width, "pixels (default 1280, at most 1280)");
  cmd->add_option("--height", args->height, "pixels (default 960, at most 960)");
  cmd->add_option("--quality", args->quality, "full (default) or fast");
  cmd->callback([args, &ctx]() {
    const render::RenderQuality quality = render::parse_render_quality(args->quality);
    const scene::Problem problem = scene::load_problem_file(args->problem);
    const render::CameraView view = render::parse_camera_view(args->camera);
    if (args->width <= 0 || args->height <= 0 || args->width > 1280 || args->height > 960)
      throw InputError("--width/--height must be within 1..1280 x 1..960");
    sim::PlanRunner runner(problem, sim::RunOptions{});
    render::OffscreenRenderer renderer(runner.model(), args->width, args->height, quality);
    render::write_png(renderer.render(runner.data(), render::make_camera(view, RecordingFlags::table_target(problem))),
                      args->output);
    std::cout << "wrote " << args->output << "\n";
    ctx.exit_code = kOk;
  });
}

// One seeded pick-and-place: scene, script, physics. Throws InputError if the script finds no plan.
struct PickPlaceRun {
  script::PickPlaceScene scene;
  script::PickPlaceScript script;
  sim::Verdict verdict;
};

PickPlaceRun run_pick_place(uint64_t seed, const sim::RunOptions& ro, const geometry::RobotModel& robot,
                            const RecordingFlags* recording) {
  PickPlaceRun run;
  run.scene = script::make_pick_place_scene(seed);
  script::PickPlaceOptions options;
  options.seed = seed;
  // Free motions (to the pre-grasp, the transfer, back home) by RRT-Connect around the table and objects.
  script::RrtFreeMotion motion(run.scene.problem, robot, seed);
  options.motion_planner = &motion;
  run.script = script::script_pick_place(run.scene.problem, run.scene.object, run.scene.goal_region, run.scene.arm,
                                      robot, options);
  if (!run.script.ok) {
    if (!motion.last_failure().empty()) run.script.message += " (last motion planning failure: " + motion.last_failure() + ")";
    return run;
  }
  sim::PlanRunner runner(run.scene.problem, ro);
  std::unique_ptr<render::FrameRecorder> recorder;
  if (recording) {
    const render::RecordingOptions rec = recording->options(run.scene.problem);
    if (rec.any()) recorder = std::make_unique<render::FrameRecorder>(runner.model(), rec);
  }
  run.verdict = runner.run(run.script.plan, "pick-place plan", recorder.get());
  if (recorder) recorder->finish();
  return run;
}

void register_pick_place(CLI::App& app, CommandContext& ctx) {
  struct Args {
    uint64_t seed = 1;
    PhysicsFlags physics;
    std::string plan_out, problem_out, verdict;
    RecordingFlags rec;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("pick-place", "scripted pick-and-place of one box, executed in MuJoCo");
  cmd->add_option("--seed", args->seed, "object pose seed (default 1)")->transform(unsigned_decimal());
  args->physics.add_to(cmd);
  cmd->add_option("--plan-out", args->plan_out, "write the hybrid plan (JSON)");
  cmd->add_option("--problem-out", args->problem_out, "write the problem (YAML)");
  cmd->add_option("--verdict", args->verdict, "also write the verdict JSON to this file");
  args->rec.add_to(cmd);
  cmd->callback([args, &ctx]() {
    const geometry::RobotModel robot = geometry::RobotModel::from_urdf_file(geometry::RobotModel::default_urdf_path());
    PickPlaceRun run = run_pick_place(args->seed, args->physics.options(), robot, &args->rec);
    if (!args->problem_out.empty()) {
      std::ofstream out(args->problem_out);
      if (!out) throw InputError(SourceLocation{args->problem_out, 0, 0}, "cannot write problem file");
      out << scene::write_problem_yaml(run.scene.problem);
    }
    if (!run.script.ok) {
      std::cerr << "htamp: pick-place: " << run.script.message << "\n";
      ctx.exit_code = kNegative;
      return;
    }
    if (!args->plan_out.empty()) plan::write_plan_file(run.script.plan, args->plan_out);
    print_verdict(run.verdict, args->verdict);
    ctx.exit_code = run.verdict.success() ? kOk : kNegative;
  });
}

// Wall-clock and process CPU time of a piece of work (CPU time is what one core spent, whatever else the
// machine runs).
struct WallAndCpu {
  Stopwatch wall_watch;
  std::clock_t cpu0 = std::clock();
  double wall() const { return wall_watch.seconds(); }
  double cpu() const { return static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC; }
};

void write_json_file(const nlohmann::json& j, const std::string& path) {
  std::cout << j.dump(2) << "\n";
  if (path.empty()) return;
  std::ofstream out(path);
  if (!out) throw InputError(SourceLocation{path, 0, 0}, "cannot write results file");
  out << j.dump(2) << "\n";
}

void register_bench(CLI::App& app, CommandContext& ctx) {
  CLI::App* bench = bench_command(app);

  struct PickArgs {
    int seeds = 20;
    uint64_t first = 1;
    PhysicsFlags physics;
    std::string out;
  };
  auto pa = std::make_shared<PickArgs>();
  CLI::App* pick = bench->add_subcommand("pick-place", "scripted pick-and-place over seeded object poses");
  pick->add_option("--seeds", pa->seeds, "how many seeds (default 20)");
  pick->add_option("--first", pa->first, "first seed (default 1)")->transform(unsigned_decimal());
  pa->physics.add_to(pick);
  pick->add_option("--out", pa->out, "also write the results JSON here");
  pick->callback([pa, &ctx]() {
    const geometry::RobotModel robot = geometry::RobotModel::from_urdf_file(geometry::RobotModel::default_urdf_path());
    nlohmann::json runs = nlohmann::json::array();
    const sim::RunOptions ro = pa->physics.options();
    int successes = 0;
    double sim_time = 0, cpu_time = 0;
    for (int k = 0; k < pa->seeds; ++k) {
      const uint64_t seed = pa->first + k;
      WallAndCpu watch;
      PickPlaceRun run = run_pick_place(seed, ro, robot, nullptr);
      const double cpu = watch.cpu();
      const bool ok = run.script.ok && run.verdict.success();
      successes += ok;
      nlohmann::json r = {{"seed", seed}, {"success", ok}, {"scripted", run.script.ok}, {"cpu_s", cpu}};
      if (!run.script.ok) r["why"] = run.script.message;
      else {
        r["grasp"] = run.script.grasp;
        r["sim_s"] = run.verdict.sim_time;
        r["collateral_damage"] = run.verdict.damage;
        for (const sim::LiteralOutcome& l : run.verdict.literals)
          if (!l.holds) r["failed"].push_back(l.literal + ": " + l.reason);
        sim_time += run.verdict.sim_time;
      }
      cpu_time += cpu;
      std::cerr << "seed " << seed << ": " << (ok ? "success" : "FAILED") << "\n";
      runs.push_back(r);
    }
    nlohmann::json j = {{"benchmark", "pick-place"},
                        {"grasps", pa->physics.weld ? "weld" : "friction"},
                        {"timestep", pa->physics.timestep},
                        {"seeds", pa->seeds},
                        {"successes", successes},
                        {"success_rate", pa->seeds ? static_cast<double>(successes) / pa->seeds : 0.0},
                        {"sim_seconds", sim_time},
                        {"cpu_seconds", cpu_time},
                        {"runs", runs}};
    write_json_file(j, pa->out);
    ctx.exit_code = successes * 100 >= 95 * pa->seeds ? kOk : kNegative;
  });

  struct SimArgs {
    int objects = 40;
    uint64_t seed = 0;
    double seconds = 10;
    double timestep = sim::SceneBuildOptions{}.timestep;
    int frames = 100;
    std::string out;
  };
  auto sa = std::make_shared<SimArgs>();
  CLI::App* simb = bench->add_subcommand("sim", "physics speed (clutter scene) and rendering throughput");
  simb->add_option("--objects", sa->objects, "clutter objects around the target (default 40)");
  simb->add_option("--seed", sa->seed, "clutter seed (default 0)")->transform(unsigned_decimal());
  simb->add_option("--seconds", sa->seconds, "simulated seconds (default 10)")->check(seconds());
  simb->add_option("--timestep", sa->timestep, "physics timestep (default 0.004)")->check(CLI::PositiveNumber);
  simb->add_option("--frames", sa->frames, "frames rendered at 640x480 (default 100)");
  simb->add_option("--out", sa->out, "also write the results JSON here");
  simb->callback([sa, &ctx]() {
    scene::ClutterParams params;
    params.objects = sa->objects;
    params.seed = sa->seed;
    params.table = scene::Table{};
    const scene::Problem problem = scene::generate_clutter(params).problem;
    sim::RunOptions ro;
    ro.execution.settle_time = sa->seconds;
    ro.scene.timestep = sa->timestep;
    sim::PlanRunner runner(problem, ro);
    // The robot holds its start posture while every object rests on the table: contacts of the whole
    // scene are computed every step, the executor's controller runs as in a plan.
    plan::HybridPlan still;
    still.problem = {problem.name, plan::problem_hash(problem)};
    WallAndCpu physics;
    const sim::Verdict v = runner.run(still, "bench");
    const double phys_wall = physics.wall(), phys_cpu = physics.cpu();

    const mjvCamera cam = render::make_camera(render::CameraView::Front, RecordingFlags::table_target(problem));
    nlohmann::json rendering = nlohmann::json::object();
    for (const char* quality : {"fast", "full"}) {
      render::OffscreenRenderer renderer(runner.model(), 640, 480, render::parse_render_quality(quality));
      renderer.render(runner.data(), cam);  // the first frame uploads the model: not counted
      WallAndCpu watch;
      for (int i = 0; i < sa->frames; ++i) renderer.render(runner.data(), cam);
      const double wall = watch.wall();
      const std::string png = (std::filesystem::temp_directory_path() / "htamp_bench_frame.png").string();
      WallAndCpu encoding;
      for (int i = 0; i < sa->frames; ++i) render::write_png(renderer.render(runner.data(), cam), png);
      const double encode_wall = encoding.wall();
      std::filesystem::remove(png);
      rendering[quality] = {{"frames", sa->frames}, {"fps", sa->frames / wall}, {"fps_with_png", sa->frames / encode_wall}};
    }
    double load[3] = {0, 0, 0};
    if (getloadavg(load, 3) < 0) load[0] = -1;

    nlohmann::json j = {
        {"benchmark", "sim"},
        {"scene", problem.name},
        {"movable_objects", problem.movable.size()},
        {"timestep", runner.model()->opt.timestep},
        {"physics",
         {{"sim_seconds", v.sim_time},
          {"steps", runner.execution().physics_steps},
          {"wall_seconds", phys_wall},
          {"cpu_seconds", phys_cpu},
          {"realtime_factor_wall", v.sim_time / phys_wall},
          {"realtime_factor_cpu", v.sim_time / phys_cpu},
          {"objects_drifting_over_1mm", std::count_if(v.objects.begin(), v.objects.end(),
                                                      [](const sim::ObjectOutcome& o) { return o.displacement > 1e-3; })}}},
        {"rendering_640x480", rendering},
        {"machine_load_average_1min", load[0]}};
    write_json_file(j, sa->out);
    ctx.exit_code = kOk;
  });
}

}  // namespace

void register_sim_commands(CLI::App& app, CommandContext& ctx) {
  register_execute(app, ctx);
  register_render(app, ctx);
  register_pick_place(app, ctx);
  register_bench(app, ctx);
}

}  // namespace htamp::cli
