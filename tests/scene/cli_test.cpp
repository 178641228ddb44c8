// The scene commands of the htamp executable: `generate clutter` prints a loadable problem (or writes it
// with -o), `check` prints a JSON summary; bad input gives "htamp: error: file:line:col: ..." and exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scene/problem_yaml.h"

namespace htamp::scene {
namespace {

struct CommandRun {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path scratch_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("htamp_scene_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

CommandRun htamp(const std::string& args) {
  const auto dir = scratch_dir();
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string cmd = std::string("'") + HTAMP_BINARY + "' " + args + " > '" + out + "' 2> '" + err + "'";
  const int status = std::system(cmd.c_str());
  CommandRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = (scratch_dir() / name).string();
  std::ofstream(path) << text;
  return path;
}

// Removes the scratch folder when the tests are done.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override { std::filesystem::remove_all(scratch_dir()); }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

TEST(SceneCli, GenerateClutterPrintsALoadableProblem) {
  const CommandRun r = htamp("generate clutter --objects 15 --seed 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const Problem p = load_problem_string(r.out, "stdout");
  EXPECT_EQ(p.movable.size(), 16u);
  // -o writes the same text.
  const std::string path = (scratch_dir() / "clutter.yaml").string();
  ASSERT_EQ(htamp("generate clutter -n 15 -s 2 -o '" + path + "'").code, 0);
  EXPECT_EQ(slurp(path), r.out);
  // And `check` accepts it.
  EXPECT_EQ(htamp("check '" + path + "'").code, 0);
}

// --witness writes the scene's witness plan: executed on the written scene it holds in MuJoCo (exit 0).
TEST(SceneCli, GenerateClutterWritesAWitnessThatHoldsInMujoco) {
  const std::string scene = (scratch_dir() / "witnessed.yaml").string();
  const std::string plan = (scratch_dir() / "witness.json").string();
  const std::string summary = (scratch_dir() / "summary.json").string();
  const CommandRun g = htamp("generate clutter -n 15 -s 2 -o '" + scene + "' --witness '" + plan + "' --summary '" + summary + "'");
  ASSERT_EQ(g.code, 0) << g.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(summary));
  EXPECT_EQ(j["problem"].get<std::string>(), load_problem_file(scene).name);
  EXPECT_GE(j["removals"].size(), 1u);
  const CommandRun e = htamp("execute '" + scene + "' '" + plan + "'");
  EXPECT_EQ(e.code, 0) << e.out << e.err;
  EXPECT_TRUE(nlohmann::json::parse(e.out)["success"].get<bool>());
}

TEST(SceneCli, CheckPrintsASummary) {
  const CommandRun r = htamp(std::string("check '") + HTAMP_SOURCE_DIR + "/domains/tray_shelf/tray_shelf.yaml'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["counts"]["movable"].get<int>(), 6);
  EXPECT_EQ(j["goal"].size(), 4u);
  // --reach: which arms reach each object, from the model.
  const CommandRun reach = htamp(std::string("check --reach '") + HTAMP_SOURCE_DIR + "/domains/tray_shelf/tray_shelf.yaml'");
  ASSERT_EQ(reach.code, 0) << reach.err;
  const nlohmann::json k = nlohmann::json::parse(reach.out);
  EXPECT_EQ(k["reach"]["A"], nlohmann::json::array({"right"}));
  EXPECT_EQ(k["reach"]["D"], nlohmann::json::array({"left", "right"}));
}

TEST(SceneCli, BadInputExitsWithTwoAndNamesTheLine) {
  const std::string base =
      "movable:\n"
      "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2]}\n"
      "  - {name: B, size: [0.04, 0.04, 0.1], position: [0.45, 0.2]}\n";
  struct Case {
    const char* file;
    std::string text;
    std::string expect;  // in stderr
  };
  const std::vector<Case> cases = {
      {"malformed.yaml", "movable: [\n  {name: A\n", "malformed YAML"},
      {"unknown_object.yaml", base + "goal:\n  - (on B Z)\n", "unknown_object.yaml:5:5: goal (on B Z): unknown object 'Z'"},
      {"unknown_region.yaml", base + "goal:\n  - (in-region A shelf9)\n", "unknown_region.yaml:5:5: goal (in-region A shelf9): unknown region"},
      {"overlap.yaml", base + "  - {name: C, size: [0.04, 0.04, 0.1], position: [0.46, -0.21]}\n", "overlap.yaml:4:5: objects 'A' and 'C' overlap"},
      {"negative.yaml", "movable:\n  - {name: A, size: [0.04, -0.04, 0.1], position: [0.45, -0.2]}\n", "negative.yaml:2:"},
      {"limits.yaml", "robot: {left: [0, 1.5, 0, 0, 0, 0, 0]}\n" + base, "left joint 2 (chain order) = 1.5"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const CommandRun r = htamp("check '" + write_file(c.file, c.text) + "'");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("htamp: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
  EXPECT_EQ(htamp("check /nonexistent/problem.yaml").code, 2);
  EXPECT_EQ(htamp("generate clutter --objects 0").code, 2);
  EXPECT_EQ(htamp("generate clutter --objects many").code, 2);
}

}  // namespace
}  // namespace htamp::scene
