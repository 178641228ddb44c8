// The htamp command on bad input (exit 2 with a clear message) and on a plan whose goal holds (exit 0),
// with frames and a contact sheet written. Runs the built binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../run_htamp.h"
#include "render/image.h"
#include "scene/problem_yaml.h"
#include "plan/problem_hash.h"


namespace htamp::sim {
namespace {

namespace fs = std::filesystem;

const std::string kProblem = std::string(HTAMP_SOURCE_DIR) + "/tests/sim/data/one_box.yaml";

using Outcome = htamp::testing::CommandOutcome;
using htamp::testing::run_htamp;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("htamp_cli_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    hash_ = plan::problem_hash(scene::load_problem_file(kProblem));
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string plan(const std::string& name, const std::string& hash, const std::string& steps) {
    return write(name, R"({"format": "htamp-plan", "version": 1, "problem": {"name": "one_box", "hash": ")" + hash +
                           R"("}, "steps": [)" + steps + "]}");
  }

  fs::path dir_;
  std::string hash_;
};

TEST_F(Cli, MalformedPlanJsonIsBadInput) {
  const std::string p = write("bad.json", "{\n  \"format\": \"htamp-plan\",\n  \"steps\": [\n");
  const Outcome o = run_htamp("execute " + kProblem + " " + p);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("bad.json:"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("malformed JSON"), std::string::npos) << o.output;
}

TEST_F(Cli, PlanForAnotherSceneIsRefused) {
  const std::string p = plan("other.json", "fnv1a64:0000000000000000", R"({"type": "wait", "duration": 0.1})");
  const Outcome o = run_htamp("execute " + kProblem + " " + p);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("the plan is for problem"), std::string::npos) << o.output;
}

TEST_F(Cli, UnknownObjectIsBadInput) {
  const std::string p =
      plan("unknown.json", hash_, R"({"type": "gripper", "arm": "left", "command": "close", "object": "zebra"})");
  const Outcome o = run_htamp("execute " + kProblem + " " + p);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("steps[0].object: unknown object 'zebra'"), std::string::npos) << o.output;
}

TEST_F(Cli, MissingProblemFileIsBadInput) {
  const Outcome o = run_htamp("execute " + (dir_ / "nope.yaml").string() + " " + plan("p.json", hash_, ""));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("nope.yaml"), std::string::npos) << o.output;
}

TEST_F(Cli, WaitingPlanMeetsAGoalThatAlreadyHoldsAndRecordsFrames) {
  const std::string p = plan("wait.json", hash_, R"j({"type": "wait", "duration": 0.4, "action": "(wait)"})j");
  const fs::path frames = dir_ / "frames";
  const std::string sheet = (dir_ / "sheet.png").string();
  const Outcome o = run_htamp("execute " + kProblem + " " + p + " --settle 0.2 --fps 10 --width 320 --height 240 --frames " +
                        frames.string() + " --contact-sheet " + sheet);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("\"goal_met\": true"), std::string::npos) << o.output;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(frames)) count += entry.path().extension() == ".png";
  EXPECT_GE(count, 6);  // 0.6 s at 10 fps, plus the first frame
  const render::Image first = render::read_png((frames / "frame_00000.png").string());
  EXPECT_EQ(first.width, 320);
  EXPECT_EQ(first.height, 240);
  EXPECT_TRUE(fs::exists(sheet));
}

// A plan without a pick or place: the monitor has nothing to watch and says so; the verdict is unchanged.
TEST_F(Cli, MonitoredExecutionSaysWhatItWatched) {
  const std::string p = plan("wait.json", hash_, R"j({"type": "wait", "duration": 0.2, "action": "(wait)"})j");
  const Outcome o = run_htamp("execute " + kProblem + " " + p + " --settle 0.2 --monitor");
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("monitor: nothing corrected (the plan has no pick or place to watch)"), std::string::npos)
      << o.output;
}

TEST_F(Cli, RenderWritesTheInitialScene) {
  const std::string png = (dir_ / "scene.png").string();
  const Outcome o = run_htamp("render " + kProblem + " -o " + png + " --width 320 --height 240 --camera top");
  EXPECT_EQ(o.exit_code, 0) << o.output;
  const render::Image img = render::read_png(png);
  EXPECT_EQ(img.width, 320);
  // The red box is seen from above.
  int red = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) red += img.pixel(x, y)[0] > img.pixel(x, y)[1] + 80;
  EXPECT_GT(red, 30);
  EXPECT_EQ(run_htamp("render " + kProblem + " -o " + png + " --camera sideways").exit_code, 2);
}

}  // namespace
}  // namespace htamp::sim
