// Experiment configs: what they say, and clear errors (file:line:column) for what they must not say.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "harness/experiment.h"
#include "tamp/htamp_planner.h"

namespace htamp::harness {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    load_experiment_string(yaml, "exp.yaml", HTAMP_SOURCE_DIR "/experiments");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Experiment, ReadsGroupsSeedsAndRequirements) {
  Experiment e = load_experiment_string(R"(
name: mini
timeout: 12.5
planner_seeds: [3, 4]
execute: false
groups:
  - {label: c15, clutter: {objects: 15, seeds: [1, 2]}, require: 0.9}
  - label: fig1
    file: ../domains/tray_shelf/tray_shelf.yaml
  - {label: pp, pick_place: {seeds: [4, 5, 6]}}
)",
                                        "exp.yaml", HTAMP_SOURCE_DIR "/experiments");
  EXPECT_EQ(e.name, "mini");
  EXPECT_DOUBLE_EQ(e.timeout, 12.5);
  EXPECT_EQ(e.planner_seeds, (std::vector<uint64_t>{3, 4}));
  EXPECT_FALSE(e.execute);
  ASSERT_EQ(e.groups.size(), 3u);
  EXPECT_EQ(e.groups[0].source, ProblemGroup::Source::Clutter);
  EXPECT_EQ(e.groups[1].source, ProblemGroup::Source::File);
  EXPECT_EQ(e.groups[2].source, ProblemGroup::Source::PickPlace);
  EXPECT_EQ(e.groups[2].scene_seeds, (std::vector<uint64_t>{4, 5, 6}));
  EXPECT_EQ(e.groups[0].clutter_objects, 15);
  EXPECT_EQ(e.groups[0].scene_seeds, (std::vector<uint64_t>{1, 2}));
  ASSERT_TRUE(e.groups[0].require.has_value());
  EXPECT_DOUBLE_EQ(*e.groups[0].require, 0.9);
  EXPECT_EQ(e.groups[1].clutter_objects, 0);
  EXPECT_TRUE(std::filesystem::exists(e.groups[1].file));  // resolved against the config's folder
  EXPECT_FALSE(e.groups[1].require.has_value());
}

TEST(Experiment, DefaultsAndSingleSeed) {
  Experiment e = load_experiment_string("name: x\nplanner_seeds: 7\ngroups: [{label: a, clutter: {objects: 20}}]\n",
                                        "exp.yaml");
  EXPECT_EQ(e.planner_seeds, (std::vector<uint64_t>{7}));
  EXPECT_EQ(e.groups[0].scene_seeds, (std::vector<uint64_t>{1}));
  EXPECT_TRUE(e.execute);
  EXPECT_FALSE(e.monitor);
  EXPECT_DOUBLE_EQ(e.timeout, 60);
  EXPECT_EQ(e.trials, tamp::HtampOptions{}.max_trials);  // a config without `trials` plans as `htamp solve`
}

TEST(Experiment, MonitorIsABooleanThatChangesTheConfig) {
  const std::string base = "name: x\ngroups: [{label: a, clutter: {objects: 20}}]\n";
  const Experiment open = load_experiment_string(base, "exp.yaml");
  const Experiment monitored = load_experiment_string(base + "monitor: true\n", "exp.yaml");
  EXPECT_TRUE(monitored.monitor);
  EXPECT_NE(open.config_hash, monitored.config_hash);  // --resume must not mix the two
  EXPECT_NE(error_of(base + "monitor: often\n").find("monitor"), std::string::npos);
}

TEST(Experiment, BadInputNamesFileLineAndProblem) {
  struct Case {
    const char* yaml;
    const char* expected;
  } cases[] = {
      {"name: x\ngroups: [", "exp.yaml:"},  // malformed YAML
      {"name: x\ntimeuot: 3\ngroups: [{label: a, clutter: {objects: 15}}]\n", "exp.yaml:2:1: unknown key 'timeuot'"},
      {"name: x\ngroups: [{label: a}]\n", "needs exactly one of 'clutter', 'pick_place' and 'file'"},
      {"name: x\ngroups: [{label: a, pick_place: {seeds: [1]}, clutter: {objects: 15}}]\n", "needs exactly one of"},
      {"name: x\ngroups: [{label: a, pick_place: {sedes: [1]}}]\n", "unknown key 'sedes' in pick_place"},
      {"name: x\ngroups: [{label: a, clutter: {objects: 15}, file: f.yaml}]\n", "needs exactly one of"},
      {"name: x\ngroups: [{label: a, clutter: {objects: 0}}]\n", "exp.yaml:2:"},
      {"name: x\ngroups: [{label: a, clutter: {objects: many}}]\n", "must be an integer, got 'many'"},
      {"name: x\ngroups: [{label: a, clutter: {objects: 15}, require: 1.5}]\n", "require is a success rate"},
      {"name: x\ngroups: [{label: a, file: nowhere.yaml}]\n", "problem file not found"},
      {"name: x\ngroups: [{label: a, clutter: {objects: 15}}, {label: a, clutter: {objects: 20}}]\n",
       "duplicate group label 'a'"},
      {"name: x\ngroups: []\n", "groups must not be empty"},
      {"groups: [{label: a, clutter: {objects: 15}}]\n", "needs a name"},
      {"name: x\ntimeout: -1\ngroups: [{label: a, clutter: {objects: 15}}]\n", "timeout must be positive"},
      {"name: x\nplanner_seeds: [1, -2]\ngroups: [{label: a, clutter: {objects: 15}}]\n", "must be non-negative"},
      {"name: x\ngroups: [{label: 'a,b', clutter: {objects: 15}}]\n", "without commas"},
  };
  for (const Case& c : cases) {
    std::string e = error_of(c.yaml);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "yaml:\n" << c.yaml << "\nerror: " << e;
  }
}

TEST(Experiment, NumbersMustBeFiniteAndALongTimeoutIsAccepted) {
  EXPECT_EQ(load_experiment_string("name: x\ntimeout: 1e10\ngroups: [{label: a, clutter: {objects: 15}}]\n", "exp.yaml", "")
                .timeout,
            1e10);
  for (const char* t : {".inf", ".nan", "1e400"})
    EXPECT_NE(error_of(std::string("name: x\ntimeout: ") + t + "\ngroups: [{label: a, clutter: {objects: 15}}]\n")
                  .find("exp.yaml:2:10: timeout must be a"),
              std::string::npos)
        << t;
}

TEST(Experiment, AMegabyteTokenIsQuotedByABoundedPrefix) {
  const std::string huge(1 << 20, 'x');
  for (const std::string& yaml : {"name: " + huge + "\ngroups: [{label: a, clutter: {objects: 15}}]\n",
                                  "name: x\ngroups: [{label: a, file: " + huge + "}]\n",
                                  // YAML refuses keys over 1024 bytes itself
                                  "name: x\n" + std::string(200, 'x') + ": 1\ngroups: [{label: a, clutter: {objects: 15}}]\n"}) {
    const std::string e = error_of(yaml);
    EXPECT_LT(e.size(), 600u) << e.substr(0, 600);
    EXPECT_NE(e.find("xxx...' ("), std::string::npos) << e.substr(0, 600);
  }
}

TEST(Experiment, MissingFileIsAnInputError) {
  EXPECT_THROW(load_experiment_file("/nonexistent/exp.yaml"), InputError);
}

TEST(Experiment, EachPlannerPlansEveryProblemAndSeed) {
  const Experiment e = load_experiment_string(
      "name: x\nplanners: [htamp, ap1]\nplanner_seeds: [1, 2]\ngroups: [{label: pp, pick_place: {seeds: [3]}}]\n",
      "exp.yaml");
  EXPECT_EQ(e.planners, (std::vector<std::string>{"htamp", "ap1"}));
  const std::vector<RunSpec> runs = list_runs(e);
  ASSERT_EQ(runs.size(), 4u);
  // HTAMP's run ids are those of an experiment without the key (resume keeps working); a baseline's name it.
  EXPECT_EQ(runs[0].id, "pp/scene3/seed1");
  EXPECT_EQ(runs[1].id, "pp/scene3/seed2");
  EXPECT_EQ(runs[2].id, "pp/ap1/scene3/seed1");
  EXPECT_EQ(runs[3].id, "pp/ap1/scene3/seed2");
  EXPECT_EQ(runs[2].planner, "ap1");
  EXPECT_EQ(load_experiment_string("name: x\nplanners: ap2\ngroups: [{label: a, clutter: {objects: 15}}]\n", "exp.yaml")
                .planners,
            (std::vector<std::string>{"ap2"}));
  EXPECT_EQ(load_experiment_string("name: x\ngroups: [{label: a, clutter: {objects: 15}}]\n", "exp.yaml").planners,
            (std::vector<std::string>{"htamp"}));
  EXPECT_NE(error_of("name: x\nplanners: [htamp, ap9]\ngroups: [{label: a, clutter: {objects: 15}}]\n")
                .find("exp.yaml:2:19: unknown planner 'ap9' (known: htamp, ap1, ap2)"),
            std::string::npos)
      << error_of("name: x\nplanners: [htamp, ap9]\ngroups: [{label: a, clutter: {objects: 15}}]\n");
  EXPECT_NE(error_of("name: x\nplanners: [ap1, ap1]\ngroups: [{label: a, clutter: {objects: 15}}]\n")
                .find("listed twice"),
            std::string::npos);
  EXPECT_NE(error_of("name: x\nplanners: []\ngroups: [{label: a, clutter: {objects: 15}}]\n").find("must not be empty"),
            std::string::npos);
}

TEST(Experiment, TheRepositoryExperimentsLoad) {
  for (const char* name : {"clutter.yaml", "clutter_baselines.yaml", "tray_shelf.yaml", "ci.yaml"}) {
    Experiment e = load_experiment_file(std::string(HTAMP_SOURCE_DIR) + "/experiments/" + name);
    EXPECT_FALSE(e.groups.empty()) << name;
  }
}

}  // namespace
}  // namespace htamp::harness
