// Commands of the sim and render layers: execute a plan in physics, render a problem's scene, the scripted
// pick-and-place demo, and their benchmarks.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "cli/command.h"
#include "core/error.h"
#include "render/frame_recorder.h"
#include "scene/problem_yaml.h"
#include "sim/plan_json.h"
#include "sim/plan_runner.h"

namespace htamp::cli {
namespace {

struct RecordingFlags {
  std::string frames_dir, video, contact_sheet, camera = "front";
  double fps = 30;
  int width = 640, height = 480;

  void add_to(CLI::App* cmd) {
    cmd->add_option("--frames", frames_dir, "write PNG frames into this directory");
    cmd->add_option("--fps", fps, "frames per second of simulated time (default 30)");
    cmd->add_option("--camera", camera, "front, top, left or right (default front)");
    cmd->add_option("--width", width, "frame width in pixels (default 640)");
    cmd->add_option("--height", height, "frame height in pixels (default 480)");
    cmd->add_option("--video", video, "write an MP4 (needs ffmpeg)");
    cmd->add_option("--contact-sheet", contact_sheet, "write key frames (start, every step's end) as one PNG");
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
    bool weld = false;
    double settle = 1.0;
    RecordingFlags rec;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("execute", "run a hybrid plan in MuJoCo and judge the goal by physics");
  cmd->add_option("problem", args->problem, "problem file (YAML)")->required();
  cmd->add_option("plan", args->plan, "hybrid plan (JSON, docs/plan-format.md)")->required();
  cmd->add_flag("--weld", args->weld, "attach grasped objects with welds instead of friction (diagnosis)");
  cmd->add_option("--settle", args->settle, "seconds simulated after the last step (default 1)");
  cmd->add_option("--verdict", args->verdict, "also write the verdict JSON to this file");
  args->rec.add_to(cmd);
  cmd->callback([args, &ctx]() {
    const scene::Problem problem = scene::load_problem_file(args->problem);
    const sim::HybridPlan plan = sim::read_plan_file(args->plan);
    sim::RunOptions options;
    options.execution.weld_grasps = args->weld;
    options.execution.settle_time = args->settle;
    const render::RecordingOptions rec = args->rec.options(problem);
    sim::PlanRunner runner(problem, options);
    std::unique_ptr<render::FrameRecorder> recorder;
    if (rec.any()) recorder = std::make_unique<render::FrameRecorder>(runner.model(), rec);
    const sim::Verdict v = runner.run(plan, args->plan, recorder.get());
    if (recorder) recorder->finish();
    print_verdict(v, args->verdict);
    ctx.exit_code = v.success() ? kOk : kNegative;
  });
}

void register_render(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string problem, output, camera = "front";
    int width = 1280, height = 960;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render", "render a problem's initial scene to a PNG");
  cmd->add_option("problem", args->problem, "problem file (YAML)")->required();
  cmd->add_option("-o,--output", args->output, "PNG file to write")->required();
  cmd->add_option("--camera", args->camera, "front, top, left or right (default front)");
  cmd->add_option("--width", args->width, "pixels (default 1280, at most 1280)");
  cmd->add_option("--height", args->height, "pixels (default 960, at most 960)");
  cmd->callback([args, &ctx]() {
    const scene::Problem problem = scene::load_problem_file(args->problem);
    const render::CameraView view = render::parse_camera_view(args->camera);
    if (args->width <= 0 || args->height <= 0 || args->width > 1280 || args->height > 960)
      throw InputError("--width/--height must be within 1..1280 x 1..960");
    sim::PlanRunner runner(problem, sim::RunOptions{});
    render::OffscreenRenderer renderer(runner.model(), args->width, args->height);
    render::write_png(renderer.render(runner.data(), render::make_camera(view, RecordingFlags::table_target(problem))),
                      args->output);
    std::cout << "wrote " << args->output << "\n";
    ctx.exit_code = kOk;
  });
}

}  // namespace

void register_sim_commands(CLI::App& app, CommandContext& ctx) {
  register_execute(app, ctx);
  register_render(app, ctx);
}

}  // namespace htamp::cli
