// Sweeps whose runs misbehave: each run is its own process, so a run that outlives its wall-clock limit
// (while executing), crashes or runs out of memory is recorded as such — within the limit — and the sweep
// goes on with the next run.
#include <gtest/gtest.h>

#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "geometry/model_paths.h"
#include "harness/child_process.h"
#include "harness/experiment.h"
#include "harness/run_record.h"
#include "harness/sweep.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"

namespace htamp::harness {
namespace {

namespace fs = std::filesystem;

const geometry::RobotModel& robot() {
  static const geometry::RobotModel r = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
  return r;
}

Experiment three_runs(const std::vector<std::string>& overrides) {
  return load_experiment_string("name: misbehaving\ntimeout: 5\ngroups: [{label: pp, pick_place: {seeds: [1, 2, 3]}}]\n",
                                "misbehaving.yaml", ".", overrides);
}

// Run 1 (scene 1) misbehaves as told; the others finish at once with a plan.
RunWork misbehaving(const std::function<void()>& how) {
  return [how](const RunSpec& spec, const std::function<void(const RunRecord&)>& executing) {
    RunRecord r;
    r.planner = "solved";
    r.physics = "success";
    r.success = true;
    r.plan_length = 4;
    r.plan_hash = "fnv1a64:" + std::to_string(spec.scene_seed);
    if (spec.scene_seed == 1) {
      r.physics = "not-run";
      executing(r);
      how();
    }
    return r;
  };
}

SweepResult sweep(const Experiment& e, const RunWork& work, int jobs = 1) {
  SweepOptions o;
  o.work = work;
  o.jobs = jobs;
  return run_experiment(e, robot(), o);
}

TEST(IsolatedRuns, AnExecutionBeyondTheLimitIsATimeOutWithinTheLimit) {
  const Experiment e = three_runs({"run_limit=1.0"});
  const SweepResult r = sweep(e, misbehaving([] { std::this_thread::sleep_for(std::chrono::seconds(60)); }));
  ASSERT_EQ(r.runs.size(), 3u);
  const RunRecord& late = r.runs[0];
  EXPECT_EQ(late.run_id, "pp/scene1/seed1");
  EXPECT_EQ(late.planner, "solved");  // what the run did before the limit is kept
  EXPECT_EQ(late.physics, "timeout");
  EXPECT_FALSE(late.success);
  EXPECT_NE(late.message.find("reached while executing"), std::string::npos) << late.message;
  EXPECT_GE(late.t_wall, 1.0);
  EXPECT_LT(late.t_wall, 1.0 + 0.5);  // killed at the limit (polled every 0.1 s), not when the work ends
  EXPECT_TRUE(r.runs[1].success);
  EXPECT_TRUE(r.runs[2].success);
}

TEST(IsolatedRuns, ACrashIsThatRunsOutcomeAndTheSweepGoesOn) {
  const SweepResult r = sweep(three_runs({}), misbehaving([] { std::raise(SIGSEGV); }), 2);
  ASSERT_EQ(r.runs.size(), 3u);
  EXPECT_EQ(r.runs[0].physics, "crash");
  // AddressSanitizer catches the signal, reports it and exits with 1 (or, with ASAN_OPTIONS=abort_on_error=1,
  // raises SIGABRT): still a crash, without the original signal.
  const std::string& m = r.runs[0].message;
  if (kUnderAddressSanitizer)
    EXPECT_TRUE(m.find("exited with code 1") != std::string::npos || m.find("SIGABRT") != std::string::npos) << m;
  else
    EXPECT_NE(m.find("SIGSEGV"), std::string::npos) << m;
  EXPECT_EQ(r.runs[1].physics, "success");
  EXPECT_EQ(r.runs[2].physics, "success");
}

TEST(IsolatedRuns, ExhaustedMemoryIsRecordedAsOutOfMemory) {
  // Without the address-space limit the hog would take the machine's memory.
  if (kUnderAddressSanitizer) GTEST_SKIP() << "no memory limit under AddressSanitizer (child_process.h)";
  const SweepResult r = sweep(three_runs({"memory_limit=256"}), misbehaving([] {
                                std::vector<std::vector<char>> hog;
                                for (;;) hog.emplace_back(64 << 20, 1);
                              }));
  ASSERT_EQ(r.runs.size(), 3u);
  EXPECT_EQ(r.runs[0].physics, "out-of-memory");
  EXPECT_NE(r.runs[0].message.find("256 MB"), std::string::npos) << r.runs[0].message;
  EXPECT_LT(r.runs[0].peak_rss_mb, 300);
  EXPECT_TRUE(r.runs[2].success);
}

TEST(IsolatedRuns, AStopRequestEndsTheSweepWithWhatFinished) {
  volatile std::sig_atomic_t stop = 1;  // as if SIGTERM had come before the first poll
  SweepOptions o;
  o.work = misbehaving([] { std::this_thread::sleep_for(std::chrono::seconds(60)); });
  o.stop = &stop;
  const SweepResult r = run_experiment(three_runs({}), robot(), o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_TRUE(r.runs.empty());
  EXPECT_FALSE(r.checks_met());
}

// A clutter scene is made once per sweep and kept in the output folder: every run of it (here both planner
// seeds, in parallel) plans on the file that is there. The file put there first is a plain generated scene
// under another name, so a run that generated its own would show the benchmark's name instead.
// The runs of one clutter scene (N = 15, seed 7) with planner seeds 1 and 2, planned only, resumed in `out`
// (whose scenes/ the test has prepared).
SweepResult plan_clutter_15_seed_7(const fs::path& out, int jobs) {
  const Experiment e = load_experiment_string(
      "name: kept\ntimeout: 20\nexecute: false\nplanner_seeds: [1, 2]\ngroups: [{label: c, clutter: {objects: 15, seeds: [7]}}]\n",
      "kept.yaml");
  SweepOptions o;
  o.out_dir = out.string();
  o.existing = ExistingOutput::Resume;
  o.jobs = jobs;
  return run_experiment(e, robot(), o);
}

TEST(SceneFiles, RunsOfAClutterSceneReadTheSweepsSceneFile) {
  const fs::path out = fs::temp_directory_path() / ("htamp-scene-files-" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out / "scenes");
  scene::ClutterParams params;
  params.objects = 15;
  params.seed = 7;
  scene::Problem p = scene::generate_clutter(params).problem;
  p.name = "kept-scene";
  std::ofstream(out / "scenes" / "clutter_15_s7.yaml") << scene::write_problem_yaml(p);
  const SweepResult r = plan_clutter_15_seed_7(out, 2);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const RunRecord& run : r.runs) EXPECT_EQ(run.problem, "kept-scene") << run.run_id << ": " << run.message;
  fs::remove_all(out);
}

TEST(SceneFiles, ASeedRefusedOnceIsRefusedForEachOfItsRunsWithTheReason) {
  const fs::path out = fs::temp_directory_path() / ("htamp-scene-refused-" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out / "scenes");
  // What the generator leaves when no variant of the seed has a witness (generating takes minutes).
  std::ofstream(out / "scenes" / "clutter_15_s7.yaml.refused") << "clutter: none of 24 scenes for N = 15, seed 7 has a witness";
  const SweepResult r = plan_clutter_15_seed_7(out, 1);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const RunRecord& run : r.runs) {
    EXPECT_EQ(run.planner, "error") << run.run_id;
    EXPECT_NE(run.message.find("seed 7 has a witness"), std::string::npos) << run.run_id << ": " << run.message;
  }
  EXPECT_FALSE(fs::exists(out / "scenes" / "clutter_15_s7.yaml"));
  fs::remove_all(out);
}

TEST(Shards, TheShardsPartitionTheRuns) {
  const Experiment e = load_experiment_string(
      "name: s\nplanner_seeds: [1, 2]\ngroups: [{label: a, pick_place: {seeds: [1, 2, 1]}}, {label: b, clutter: {objects: 15, seeds: [4]}}]\n",
      "s.yaml");
  const std::vector<RunSpec> all = list_runs(e);
  ASSERT_EQ(all.size(), 8u);
  EXPECT_EQ(all[4].id, "a/scene1/seed1#1");  // scene 1 listed twice: the repeat has its own identity
  std::vector<int> seen(all.size(), 0);
  for (int k = 1; k <= 3; ++k) {
    SweepOptions o;
    o.shard = k;
    o.shards = 3;
    for (const RunSpec& s : select_runs(e, o)) ++seen[s.index];
  }
  EXPECT_EQ(seen, std::vector<int>(all.size(), 1));
  SweepOptions bad;
  bad.shard = 4;
  bad.shards = 3;
  EXPECT_THROW(select_runs(e, bad), InputError);
}

TEST(Overrides, SetReplacesKeysAndChangesTheConfigHash) {
  const Experiment plain = three_runs({});
  const Experiment set = three_runs({"timeout=30", "planner_seeds=[1,2]"});
  EXPECT_DOUBLE_EQ(set.timeout, 30);
  EXPECT_EQ(set.planner_seeds, (std::vector<uint64_t>{1, 2}));
  EXPECT_DOUBLE_EQ(set.run_limit, 3 * 30 + 60);
  EXPECT_NE(plain.config_hash, set.config_hash);
  EXPECT_NE(set.config_as_run.find("timeout: 30"), std::string::npos) << set.config_as_run;
  // Media do not change which runs belong together.
  EXPECT_EQ(three_runs({"media=failures"}).config_hash, plain.config_hash);
  EXPECT_THROW(three_runs({"timeuot=3"}), InputError);
  EXPECT_THROW(three_runs({"timeout"}), InputError);
  EXPECT_THROW(three_runs({"media=some"}), InputError);
}

}  // namespace
}  // namespace htamp::harness
