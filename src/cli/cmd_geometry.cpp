// Commands of the geometry layer:
//   htamp fk --arm left|right [--link flange|tcp|LINK] [--urdf PATH] -- q1 ... q7
//   htamp ik --arm left|right [--solutions N] [--seed S] [--attempts N] [--urdf PATH] -- x y z qw qx qy qz
//   htamp bench ik [--count N] [--seed S] [--urdf PATH] [--out FILE]
// Poses are world frame, metres; quaternions (w, x, y, z); joint values radians in chain order ABB 1,2,7,3,4,5,6.
// "--" ends the options so that negative numbers are read as values.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include "core/random.h"
#include "core/statistics.h"
#include <string>
#include <vector>

#include "cli/command.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "geometry/ik.h"
#include "geometry/model_paths.h"

namespace htamp::cli {
namespace {

using geometry::Arm;
using geometry::ArmConfig;
using geometry::Pose;
using nlohmann::json;

std::string model_path(const std::string& urdf) { return urdf.empty() ? geometry::default_urdf_path() : urdf; }

json pose_json(const Pose& t) {
  Eigen::Quaterniond q(t.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one of the two equal quaternions: w >= 0
  const Eigen::Vector3d p = t.translation();
  return {{"position", {p.x(), p.y(), p.z()}}, {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

json config_json(const ArmConfig& q) { return std::vector<double>(q.data(), q.data() + q.size()); }

struct FkArgs {
  std::string arm, link = "tcp", urdf;
  std::vector<double> q;
};

void run_fk(const FkArgs& a, CommandContext& ctx) {
  const Arm arm = geometry::parse_arm(a.arm);
  if (a.q.size() != geometry::kArmDof) throw InputError("fk: expected 7 joint values after --, got " + std::to_string(a.q.size()));
  const auto model = geometry::RobotModel::from_urdf_file(model_path(a.urdf));
  const geometry::ArmKinematics kin(model, arm);
  const ArmConfig q = Eigen::Map<const ArmConfig>(a.q.data());
  Pose t;
  if (a.link == "tcp") {
    t = kin.tcp(q);
  } else if (a.link == "flange") {
    t = kin.flange(q);
  } else {
    const int l = model.link_index(a.link);
    if (l < 0) throw InputError("fk: unknown link '" + a.link + "' (expected flange, tcp or a link of the model)");
    try {
      t = kin.link(q, l);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("fk: ") + e.what());
    }
  }
  json out = pose_json(t);
  out["arm"] = geometry::arm_name(arm);
  out["link"] = a.link;
  out["within_limits"] = kin.within_limits(q);
  std::cout << out.dump() << "\n";
  ctx.exit_code = kOk;
}

struct IkArgs {
  std::string arm, urdf;
  int solutions = 1;
  int attempts = 64;
  uint64_t seed = 0;
  std::vector<double> pose;
};

Pose parse_pose(const std::vector<double>& v) {
  if (v.size() != 7) throw InputError("ik: expected x y z qw qx qy qz after --, got " + std::to_string(v.size()) + " values");
  Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (!(q.norm() > 1e-9)) throw InputError("ik: the quaternion must not be zero");
  Pose t = Pose::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return t;
}

void run_ik(const IkArgs& a, CommandContext& ctx) {
  const Arm arm = geometry::parse_arm(a.arm);
  const Pose target = parse_pose(a.pose);
  if (a.solutions < 1) throw InputError("ik: --solutions must be at least 1");
  const auto model = geometry::RobotModel::from_urdf_file(model_path(a.urdf));
  const geometry::IkSolver solver(model, arm);
  geometry::IkRequest r;
  r.target = target;
  r.max_solutions = a.solutions;
  r.max_attempts = std::max(a.attempts, a.solutions);
  r.seed = a.seed;
  const geometry::IkResult res = solver.solve(r);
  json out = {{"arm", geometry::arm_name(arm)}, {"attempts", res.attempts}};
  if (!res.ok()) {
    out["error"] = "no IK solution within limits reaches the pose (" + std::to_string(res.attempts) + " restarts)";
    std::cout << out.dump() << "\n";
    ctx.exit_code = kNegative;
    return;
  }
  json sols = json::array();
  for (const ArmConfig& q : res.solutions) {
    const auto e = solver.error(q, target);
    sols.push_back({{"q", config_json(q)}, {"position_error", e.position}, {"orientation_error", e.orientation}});
  }
  out["solutions"] = sols;
  std::cout << out.dump() << "\n";
  ctx.exit_code = kOk;
}

struct BenchIkArgs {
  int count = 1000;
  uint64_t seed = 1;
  std::string urdf, out;
};

// IK on TCP poses from FK of uniformly random in-limit configurations, arms alternating. Default request
// (tolerances 0.1 mm / 1 mrad, 64 restarts); per-pose restart seed = seed + i.
void run_bench_ik(const BenchIkArgs& a, CommandContext& ctx) {
  if (a.count < 1) throw InputError("bench ik: --count must be at least 1");
  const auto model = geometry::RobotModel::from_urdf_file(model_path(a.urdf));
  const geometry::IkSolver solvers[2] = {{model, Arm::Left}, {model, Arm::Right}};
  Random rng(a.seed);
  std::vector<double> micros, attempts;
  int solved = 0;
  double max_pos = 0, max_rot = 0;
  for (int i = 0; i < a.count; ++i) {
    const geometry::IkSolver& s = solvers[i % 2];
    const auto& c = s.kinematics().chain();
    ArmConfig q;
    for (int k = 0; k < geometry::kArmDof; ++k) q[k] = rng.uniform_canonical(c.lower[k], c.upper[k]);
    geometry::IkRequest r;
    r.target = s.kinematics().tcp(q);
    r.seed = a.seed + static_cast<uint64_t>(i);
    const Stopwatch watch;
    const geometry::IkResult res = s.solve(r);
    micros.push_back(1e6 * watch.seconds());
    attempts.push_back(res.attempts);
    if (!res.ok()) continue;
    ++solved;
    const auto e = s.error(res.solutions.front(), r.target);
    max_pos = std::max(max_pos, e.position);
    max_rot = std::max(max_rot, e.orientation);
  }
  // FK cost, for scale: the same chain product IK evaluates per iteration.
  const auto& kin = solvers[0].kinematics();
  ArmConfig q = ArmConfig::Zero();
  double sink = 0;
  const int fk_calls = 200000;
  const Stopwatch fk_watch;
  for (int i = 0; i < fk_calls; ++i) {
    q[i % geometry::kArmDof] += 1e-6;
    sink += kin.tcp(q).translation().x();
  }
  const double fk_ns = 1e9 * fk_watch.seconds() / fk_calls;
  json out = {{"poses", a.count},
              {"seed", a.seed},
              {"solved", solved},
              {"success_rate", static_cast<double>(solved) / a.count},
              {"max_position_error_m", max_pos},
              {"max_orientation_error_rad", max_rot},
              {"median_us", quantile(micros, 0.5)},
              {"p95_us", quantile(micros, 0.95)},
              {"max_us", quantile(micros, 1.0)},
              {"median_restarts", quantile(attempts, 0.5)},
              {"p95_restarts", quantile(attempts, 0.95)},
              {"fk_tcp_ns", fk_ns},
              {"fk_checksum", sink}};
  const std::string text = out.dump(2);
  std::cout << text << "\n";
  if (!a.out.empty()) {
    std::ofstream f(a.out);
    if (!f) throw InputError(SourceLocation{a.out}, "cannot write the benchmark report");
    f << "# htamp bench ik --count " << a.count << " --seed " << a.seed
      << "  (TCP poses from FK of random in-limit configurations, arms alternating; single thread)\n"
      << text << "\n";
  }
  ctx.exit_code = solved >= 0.99 * a.count ? kOk : kNegative;  // the acceptance bar: 99 %
}

}  // namespace

void register_geometry_commands(CLI::App& app, CommandContext& ctx) {
  auto fk = std::make_shared<FkArgs>();
  CLI::App* f = app.add_subcommand("fk", "Forward kinematics of one arm: world pose of the TCP, flange or a link as JSON");
  f->add_option("--arm", fk->arm, "left or right")->required();
  f->add_option("--link", fk->link, "tcp (default), flange, or a link name of that arm");
  f->add_option("--urdf", fk->urdf, "robot model (default: $HTAMP_MODEL_DIR or the repository's mjcf/yumi.urdf)");
  f->add_option("q", fk->q, "7 joint values (rad, chain order ABB 1,2,7,3,4,5,6) after --")->expected(7);
  f->callback([fk, &ctx] { run_fk(*fk, ctx); });

  auto ik = std::make_shared<IkArgs>();
  CLI::App* i = app.add_subcommand("ik", "Inverse kinematics of one arm to a TCP pose; exit 0 solved, 1 no solution");
  i->add_option("--arm", ik->arm, "left or right")->required();
  i->add_option("--solutions", ik->solutions, "how many distinct solutions (default 1)");
  i->add_option("--seed", ik->seed, "seed of the random restarts (default 0)")->transform(unsigned_decimal());
  i->add_option("--attempts", ik->attempts, "random restarts (default 64)");
  i->add_option("--urdf", ik->urdf, "robot model (default: $HTAMP_MODEL_DIR or the repository's mjcf/yumi.urdf)");
  i->add_option("pose", ik->pose, "x y z qw qx qy qz after --")->expected(7);
  i->callback([ik, &ctx] { run_ik(*ik, ctx); });

  auto b = std::make_shared<BenchIkArgs>();
  CLI::App* bi = bench_command(app)->add_subcommand("ik", "IK success rate, errors and time over random reachable TCP poses");
  bi->add_option("--count", b->count, "poses (default 1000)");
  bi->add_option("--seed", b->seed, "seed (default 1)")->transform(unsigned_decimal());
  bi->add_option("--urdf", b->urdf, "robot model");
  bi->add_option("--out", b->out, "also write the report to this file");
  bi->callback([b, &ctx] { run_bench_ik(*b, ctx); });
}

}  // namespace htamp::cli
