// Commands of the collision and motion layers:
//   htamp motion-demo [--seed N] [--objects N] [--budget S]   one motion per arm among table objects
//   htamp bench collision [--objects N] [--seed S] [--out FILE]
//   htamp bench motion [--queries N] [--seed S] [--budget S] [--out FILE]
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <numeric>
#include <sstream>

#include "cli/command.h"
#include "collision/collision_world.h"
#include "core/error.h"
#include "core/random.h"
#include "core/statistics.h"
#include "core/stopwatch.h"
#include "geometry/kinematics.h"
#include "geometry/model_paths.h"
#include "motion/arm_motion_planner.h"
#include "motion/ompl_logging.h"
#include "motion/table_scene.h"
#include "plan/path_timing.h"

namespace htamp::cli {
namespace {

using collision::CollisionWorld;
using geometry::Arm;
using geometry::ArmConfig;

std::string format(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

// The model, its allowed-collision matrix (computed once) and a world at ABB's home posture.
struct Setup {
  geometry::RobotModel model;
  std::shared_ptr<const collision::AllowedCollisions> allowed;

  Setup()
      : model(geometry::RobotModel::from_urdf_file(geometry::default_urdf_path())),
        allowed(std::make_shared<collision::AllowedCollisions>(collision::compute_allowed_collisions(model))) {}

  CollisionWorld world() const {
    collision::CollisionWorldOptions o;
    o.allowed = allowed;
    CollisionWorld w(model, o);
    w.set_robot_state(collision::yumi_home_state());
    return w;
  }
};

// A world at home with a seeded table scene.
struct TableWorld {
  CollisionWorld world;
  motion::TableScene scene;

  TableWorld(const Setup& setup, int objects, uint64_t seed) : world(setup.world()) {
    motion::TableSceneParams sp;
    sp.objects = objects;
    sp.seed = seed;
    scene = motion::add_table_scene(world, sp);
  }
};

// Start and goal for one arm: collision-free top pre-grasps above two objects, TCPs at least min_apart.
// Objects on the arm's side of the table or in the middle (|y| <= 0.25 on the far side): each arm's goals lie
// where the model's workspace says it reaches (geometry/yumi_constants.h), not deep on the other arm's side.
bool pick_endpoints(CollisionWorld& world, Arm arm, const std::vector<collision::ObjectId>& all_objects,
                    Random& rng, double min_apart, ArmConfig& start, ArmConfig& goal) {
  const geometry::ArmKinematics kin(world.model(), arm);
  const std::vector<collision::ObjectId> objects = motion::objects_on_arm_side(world, arm, all_objects);
  for (int attempt = 0; attempt < 20; ++attempt) {
    auto a = motion::sample_pregrasp_config(world, arm, objects, rng);
    auto b = motion::sample_pregrasp_config(world, arm, objects, rng);
    if (!a || !b) return false;
    if ((kin.tcp(*a).translation() - kin.tcp(*b).translation()).norm() < min_apart) continue;
    start = *a;
    goal = *b;
    return true;
  }
  return false;
}

std::string vec_str(const ArmConfig& q) {
  std::string s = "[";
  for (int i = 0; i < q.size(); ++i) s += format(i ? ", %.3f" : "%.3f", q[i]);
  return s + "]";
}

void write_out(const std::string& path, const std::string& text) {
  if (path.empty()) return;
  std::ofstream f(path);
  if (!f) throw InputError(SourceLocation{path, 0, 0}, "cannot write the output file");
  f << text;
  std::cout << "(written to " << path << ")\n";
}

// ----- motion-demo -----

struct DemoArgs {
  uint64_t seed = 1;
  int objects = 20;
  double budget = 1.0;
};

void run_demo(const DemoArgs& args, CommandContext& ctx) {
  if (args.objects < 0 || args.objects > 60) throw InputError("--objects must be within 0..60");
  if (args.budget <= 0) throw InputError("--budget must be positive");
  motion::quiet_ompl_logging();
  const Setup setup;
  TableWorld tw(setup, args.objects, args.seed);
  CollisionWorld& world = tw.world;
  const motion::TableScene& scene = tw.scene;
  std::cout << "motion-demo (seed " << args.seed << "): YuMi at home, a table with " << scene.objects.size()
            << " objects (boxes and cylinders), RRT-Connect budget " << args.budget << " s per arm\n";
  const motion::MotionPlannerOptions po;
  std::cout << format("validation: %.3f rad per joint step and %.3f m TCP step between checked states; %.0f mm "
                      "clearance from objects and the other arm between the endpoints\n",
                      po.resolution.max_joint_step, po.resolution.max_tcp_step, 1e3 * po.clearance);

  motion::ArmMotionPlanner planner(world, po);
  int worst = kOk;
  for (Arm arm : {Arm::Left, Arm::Right}) {
    Random rng(args.seed * 7919 + static_cast<uint64_t>(geometry::arm_index(arm)));
    ArmConfig start, goal;
    std::cout << "\n[" << geometry::arm_name(arm) << " arm]\n";
    if (!pick_endpoints(world, arm, scene.objects, rng, 0.2, start, goal)) {
      std::cout << "  no collision-free start/goal pair found above the table\n";
      worst = std::max(worst, static_cast<int>(kNegative));
      continue;
    }
    const geometry::ArmKinematics kin(world.model(), arm);
    std::cout << "  start " << vec_str(start) << "  TCP " << format("(%.3f, %.3f, %.3f)", kin.tcp(start).translation().x(), kin.tcp(start).translation().y(), kin.tcp(start).translation().z()) << "\n";
    std::cout << "  goal  " << vec_str(goal) << "  TCP " << format("(%.3f, %.3f, %.3f)", kin.tcp(goal).translation().x(), kin.tcp(goal).translation().y(), kin.tcp(goal).translation().z()) << "\n";
    motion::MotionQuery q;
    q.arm = arm;
    q.start = start;
    q.goal = goal;
    q.seed = args.seed;
    q.time_budget = args.budget;
    const motion::MotionPlan plan = planner.plan(q);
    const motion::MotionStats& s = plan.stats;
    std::cout << "  status: " << motion::motion_status_name(plan.status) << (plan.message.empty() ? "" : " — " + plan.message) << "\n";
    std::cout << format("  planning %.1f ms (RRT-Connect %s), shortcutting %.1f ms\n", 1e3 * s.planning_seconds,
                        s.tree_states ? format("%u tree states", s.tree_states).c_str() : "not needed: straight segment free",
                        1e3 * s.shortcut_seconds);
    std::cout << format("  collision checks: %ld states on %ld segments\n", s.state_checks, s.segment_checks);
    if (!plan.ok()) {
      const auto names = motion::blocking_names(world, plan);
      std::string list;
      for (size_t i = 0; i < names.size() && i < 8; ++i) list += (i ? ", " : "") + names[i];
      if (!list.empty()) std::cout << "  blocked by: " << list << "\n";
      worst = std::max(worst, static_cast<int>(plan.status == motion::MotionStatus::Timeout ? kTimeout : kNegative));
      continue;
    }
    std::cout << format("  path: %d waypoints, %.3f rad before shortcutting; %d waypoints, %.3f rad after\n",
                        s.raw_waypoints, s.raw_length, s.waypoints, s.length);
    // Timed as a plan's trajectory step is (plan/path_timing.h): one smooth profile over the whole path.
    const plan::PlanStep timed = plan::timed_path(arm, plan.path);
    std::cout << format("  trajectory: %.3f s, %zu rows, no joint above %.2f rad/s\n", timed.times.back(),
                        timed.times.size(), plan::PathTimingLimits{}.max_joint_speed);
    world.set_arm(arm, goal);  // the next arm plans around this one where it ended
  }
  std::cout << "\nexit code " << worst << (worst == kOk ? " (both arms planned)" : "") << "\n";
  ctx.exit_code = worst;
}

// ----- bench collision -----

struct BenchCollisionArgs {
  int objects = 40;
  uint64_t seed = 1;
  int checks = 50000;
  std::string out;
};

geometry::RobotState random_state(const geometry::RobotModel& model, Random& rng) {
  geometry::RobotState s;
  for (Arm a : {Arm::Left, Arm::Right}) {
    const geometry::ArmChain& c = model.arm(a);
    for (int k = 0; k < geometry::kArmDof; ++k) s.q(a)[k] = c.lower[k] + rng.canonical() * (c.upper[k] - c.lower[k]);
    s.gripper[geometry::arm_index(a)] = 0.025 * rng.canonical();
  }
  return s;
}

void run_bench_collision(const BenchCollisionArgs& args, CommandContext& ctx) {
  if (args.objects < 0 || args.objects > 80 || args.checks <= 0) throw InputError("bad --objects or --checks");
  const Setup setup;
  TableWorld tw(setup, args.objects, args.seed);
  CollisionWorld& world = tw.world;
  const motion::TableScene& scene = tw.scene;
  std::ostringstream out;
  out << "htamp bench collision --objects " << args.objects << " --seed " << args.seed << " --checks " << args.checks
      << "\n";
  out << "scene: table + " << scene.objects.size() << " movable objects (boxes, cylinders); robot: "
      << world.model().links().size() << " links, allowed pairs " << setup.allowed->allowed_pair_count()
      << "; single thread, FirstHit unless noted\n\n";

  Random rng(args.seed);
  std::vector<geometry::RobotState> random_states;
  for (int i = 0; i < args.checks; ++i) random_states.push_back(random_state(world.model(), rng));
  // Free states: both grippers a few cm above objects (IK), whole robot collision-free.
  std::vector<geometry::RobotState> free_states;
  for (int i = 0; i < 200; ++i) {
    geometry::RobotState s = collision::yumi_home_state();
    world.set_robot_state(s);
    auto l = motion::sample_pregrasp_config(world, Arm::Left, scene.objects, rng);
    if (!l) continue;
    world.set_arm(Arm::Left, *l);
    auto r = motion::sample_pregrasp_config(world, Arm::Right, scene.objects, rng);
    if (!r) continue;
    s.q(Arm::Left) = *l;
    s.q(Arm::Right) = *r;
    world.set_robot_state(s);
    if (!world.robot_in_collision()) free_states.push_back(s);
  }
  if (free_states.empty()) throw InputError("no free states found for the benchmark");

  auto time_loop = [&](const char* label, int n, auto&& body) {
    long hits = 0;
    const Stopwatch watch;
    for (int i = 0; i < n; ++i) hits += body(i) ? 1 : 0;
    const double secs = watch.seconds();
    out << format("  %-58s %9.0f /s  (%.2f us each, %d runs, %.0f%% in collision)\n", label, n / secs,
                  1e6 * secs / n, n, 100.0 * hits / n);
    return n / secs;
  };
  const int n = args.checks;
  const auto all = collision::RobotQuery::whole_robot();
  const auto all_objects = collision::RobotQuery::whole_robot(collision::QueryMode::AllObjects);
  const int nf = static_cast<int>(free_states.size());
  out << "whole robot (both arms: vs obstacles, objects, each other, the body), set_robot_state (FK) + check:\n";
  const double random_rate = time_loop("random configurations", n, [&](int i) {
    world.set_robot_state(random_states[i]);
    return world.check_robot(all).collision;
  });
  const double free_rate = time_loop("free configurations (no early exit)", n, [&](int i) {
    world.set_robot_state(free_states[i % nf]);
    return world.check_robot(all).collision;
  });
  time_loop("free configurations, AllObjects mode", n, [&](int i) {
    world.set_robot_state(free_states[i % nf]);
    return world.check_robot(all_objects).collision;
  });
  out << "check only (robot already placed):\n";
  world.set_robot_state(free_states[0]);
  time_loop("free configuration, whole robot", n, [&](int) { return world.check_robot(all).collision; });
  out << "one arm, as in motion planning (set_arm + check_arm):\n";
  time_loop("left arm, random configurations", n, [&](int i) {
    world.set_arm(Arm::Left, random_states[i].q(Arm::Left));
    return world.check_arm(Arm::Left).collision;
  });
  time_loop("left arm, free configurations", n, [&](int i) {
    world.set_arm(Arm::Right, free_states[i % nf].q(Arm::Right));  // untimed part of the state: cheap
    world.set_arm(Arm::Left, free_states[i % nf].q(Arm::Left));
    return world.check_arm(Arm::Left).collision;
  });
  out << "hypothetical object moves (what the heuristic does):\n";
  world.set_robot_state(free_states[0]);
  std::vector<geometry::Pose> poses;
  for (int i = 0; i < n; ++i) {
    geometry::Pose p = world.object_pose(scene.objects[0]);
    p.translation().x() = rng.uniform_canonical(0.25, 0.62);
    p.translation().y() = rng.uniform_canonical(-0.45, 0.45);
    poses.push_back(p);
  }
  time_loop("check_object_at(random table pose), AllObjects", n,
            [&](int i) { return world.check_object_at(scene.objects[0], poses[i]).collision; });
  time_loop("set_object_pose + whole-robot check", n, [&](int i) {
    world.set_object_pose(scene.objects[i % scene.objects.size()], poses[i]);
    return world.check_robot(all).collision;
  });
  out << format("\ntarget >= 20000 full-scene checks/s: random %.0f /s, free %.0f /s -> %s\n", random_rate,
                free_rate, std::min(random_rate, free_rate) >= 20000 ? "met" : "NOT met");
  std::cout << out.str();
  write_out(args.out, out.str());
  ctx.exit_code = kOk;
}

// ----- bench motion -----

struct BenchMotionArgs {
  int queries = 100;
  uint64_t seed = 1;
  double budget = 1.0;
  int min_objects = 20, max_objects = 40;
  double range = motion::MotionPlannerOptions{}.range;
  int first = 0;  // index of the first query (to re-run one: --first K --queries 1)
  std::string out;
};

void run_bench_motion(const BenchMotionArgs& args, CommandContext& ctx) {
  if (args.queries <= 0 || args.budget <= 0 || args.min_objects < 0 || args.max_objects < args.min_objects)
    throw InputError("bad --queries, --budget or object counts");
  motion::quiet_ompl_logging();
  const Setup setup;
  std::ostringstream out;
  out << "htamp bench motion --queries " << args.queries << " --seed " << args.seed << " --budget " << args.budget
      << "\n";
  out << format("each query: a fresh table with %d..%d objects, one arm (alternating), the other at home; start and "
                "goal: collision-free top pre-grasps (IK) 3-7 cm above two objects on the arm's side or the middle "
                "(|y| <= 0.25 on the far side), TCPs >= 0.2 m apart; "
                "RRT-Connect + shortcutting, validation 0.02 rad / 1 cm TCP, 3 mm clearance\n\n",
                args.min_objects, args.max_objects);
  std::vector<double> total_ms, plan_ms, searched_ms;  // searched: queries the straight segment did not solve
  int solved = 0, direct = 0, skipped = 0;
  long checks = 0;
  double raw_wp = 0, wp = 0;
  std::vector<std::string> failures;
  for (int i = args.first; i < args.first + args.queries; ++i) {
    const uint64_t qseed = args.seed * 100003 + static_cast<uint64_t>(i);
    const int objects = args.min_objects + i % (args.max_objects - args.min_objects + 1);
    TableWorld tw(setup, objects, qseed);
    CollisionWorld& world = tw.world;
    const motion::TableScene& scene = tw.scene;
    const Arm arm = i % 2 == 0 ? Arm::Left : Arm::Right;
    Random rng(qseed);
    motion::MotionQuery q;
    q.arm = arm;
    q.seed = qseed;
    q.time_budget = args.budget;
    if (!pick_endpoints(world, arm, scene.objects, rng, 0.2, q.start, q.goal)) {
      ++skipped;
      continue;
    }
    motion::MotionPlannerOptions po;
    po.range = args.range;
    motion::ArmMotionPlanner planner(world, po);
    const Stopwatch watch;
    const motion::MotionPlan plan = planner.plan(q);
    const double ms = 1e3 * watch.seconds();
    checks += plan.stats.state_checks;
    plan_ms.push_back(1e3 * plan.stats.planning_seconds);
    if (plan.ok()) {
      ++solved;
      total_ms.push_back(ms);
      if (plan.stats.tree_states == 0)
        ++direct;
      else
        searched_ms.push_back(ms);
      raw_wp += plan.stats.raw_waypoints;
      wp += plan.stats.waypoints;
    } else {
      total_ms.push_back(std::max(ms, 1e3 * args.budget));  // a failure counts as the cut-off
      searched_ms.push_back(total_ms.back());
      std::string blockers;
      for (size_t k = 0; k < plan.blockers.size() && k < 3; ++k)
        blockers += format("%s%s x%d", k ? ", " : "", world.object_name(plan.blockers[k].object).c_str(),
                           plan.blockers[k].hits);
      if (plan.robot_hits) blockers += format("%srobot x%d", blockers.empty() ? "" : ", ", plan.robot_hits);
      const geometry::ArmKinematics kin(world.model(), arm);
      const Eigen::Vector3d a = kin.tcp(q.start).translation(), b = kin.tcp(q.goal).translation();
      failures.push_back(format("query %d (%s arm, %d objects, TCP (%.2f, %.2f, %.2f) -> (%.2f, %.2f, %.2f)): %s; "
                                "hits: %s",
                                i, geometry::arm_name(arm), objects, a.x(), a.y(), a.z(), b.x(), b.y(), b.z(),
                                plan.message.c_str(), blockers.c_str()));
    }
  }
  const int run = static_cast<int>(total_ms.size());
  out << format("queries run: %d (skipped, no endpoints found: %d)\n", run, skipped);
  out << format("success: %d / %d = %.1f%% within %.1f s\n", solved, run, run ? 100.0 * solved / run : 0.0,
                args.budget);
  out << format("time per query (planning + shortcutting; failures count as the cut-off):\n"
                "  median %.1f ms, p95 %.1f ms, max %.1f ms, mean %.1f ms\n",
                quantile(total_ms, 0.5), quantile(total_ms, 0.95), quantile(total_ms, 1.0),
                run ? std::accumulate(total_ms.begin(), total_ms.end(), 0.0) / run : 0.0);
  out << format("RRT-Connect alone: median %.1f ms, p95 %.1f ms\n", quantile(plan_ms, 0.5), quantile(plan_ms, 0.95));
  out << format("queries that needed a search (%zu): median %.1f ms, p95 %.1f ms (planning + shortcutting)\n",
                searched_ms.size(), quantile(searched_ms, 0.5), quantile(searched_ms, 0.95));
  out << format("solved by the straight segment (no search): %d; waypoints before/after shortcutting: %.1f / %.1f "
                "(mean over solved)\n",
                direct, solved ? raw_wp / solved : 0.0, solved ? wp / solved : 0.0);
  out << format("collision checks per query: %.0f (mean)\n", run ? static_cast<double>(checks) / run : 0.0);
  for (const std::string& f : failures) out << "  failed: " << f << "\n";
  const bool met = run > 0 && 100.0 * solved / run >= 99.0 && quantile(total_ms, 0.5) <= 20.0;
  out << format("\ntargets (>= 99%% success, median <= 20 ms): %s\n", met ? "met" : "NOT met");
  std::cout << out.str();
  write_out(args.out, out.str());
  ctx.exit_code = solved == run ? kOk : kNegative;
}

}  // namespace

void register_motion_commands(CLI::App& app, CommandContext& ctx) {
  auto demo = std::make_shared<DemoArgs>();
  CLI::App* d = app.add_subcommand("motion-demo", "Plan one collision-free motion per arm among table objects and print its statistics");
  d->add_option("--seed", demo->seed, "scene, endpoints and planner seed (default 1)")->transform(unsigned_decimal());
  d->add_option("--objects", demo->objects, "objects on the table (default 20)");
  d->add_option("--budget", demo->budget, "RRT-Connect time budget per arm, seconds (default 1)")->check(seconds());
  d->callback([demo, &ctx] { run_demo(*demo, ctx); });

  CLI::App* bench = bench_command(app);
  auto bc = std::make_shared<BenchCollisionArgs>();
  CLI::App* c = bench->add_subcommand("collision", "Full-scene collision checks per second (single thread)");
  c->add_option("--objects", bc->objects, "objects on the table (default 40)");
  c->add_option("--seed", bc->seed, "seed (default 1)")->transform(unsigned_decimal());
  c->add_option("--checks", bc->checks, "checks per measurement (default 50000)");
  c->add_option("--out", bc->out, "also write the report to this file");
  c->callback([bc, &ctx] { run_bench_collision(*bc, ctx); });

  auto bm = std::make_shared<BenchMotionArgs>();
  CLI::App* m = bench->add_subcommand("motion", "RRT-Connect over a fixed, seeded set of table queries");
  m->add_option("--queries", bm->queries, "number of queries (default 100)");
  m->add_option("--seed", bm->seed, "seed (default 1)")->transform(unsigned_decimal());
  m->add_option("--budget", bm->budget, "time budget per query, seconds (default 1)")->check(seconds());
  m->add_option("--min-objects", bm->min_objects, "fewest objects on the table (default 20)");
  m->add_option("--max-objects", bm->max_objects, "most objects on the table (default 40)");
  m->add_option("--range", bm->range, "RRT-Connect extension length, rad (default 0.5)");
  m->add_option("--first", bm->first, "index of the first query (re-run query K: --first K --queries 1)");
  m->add_option("--out", bm->out, "also write the report to this file");
  m->callback([bm, &ctx] { run_bench_motion(*bm, ctx); });
}

}  // namespace htamp::cli
