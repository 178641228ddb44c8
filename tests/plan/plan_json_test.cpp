// The plan file format: a written plan reads back the same, and malformed or inconsistent files are refused
// with the file, the place and what is wrong.
#include <gtest/gtest.h>

#include "core/error.h"
#include "plan/plan_json.h"

namespace htamp::plan {
namespace {

plan::HybridPlan sample_plan() {
  plan::HybridPlan p;
  p.problem = {"demo", "fnv1a64:0123456789abcdef"};
  p.initial.arm[0] = {0, 1, 2, 3, 4, 5, 6};
  p.initial.gripper[1] = 0.025;
  plan::PlanStep t;
  t.kind = plan::StepKind::Trajectory;
  t.arm = plan::PlanArm::Right;
  t.action = "(move right q0 q1)";
  t.action_index = 0;
  t.times = {0.0, 0.5};
  t.positions = {{0, 0, 0, 0, 0, 0, 0}, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}};
  t.velocities = {{0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0}};
  p.steps.push_back(t);
  plan::PlanStep g;
  g.kind = plan::StepKind::Gripper;
  g.arm = plan::PlanArm::Right;
  g.command = plan::GripperCommand::Close;
  g.object = "a";
  g.duration = 0.8;
  p.steps.push_back(g);
  plan::PlanStep w;
  w.kind = plan::StepKind::Wait;
  w.duration = 0.25;
  p.steps.push_back(w);
  return p;
}

std::string error_of(const std::string& text) {
  try {
    plan::parse_plan_json(text, "plan.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlanJson, RoundTrips) {
  plan::HybridPlan p = sample_plan();
  plan::HybridPlan q = plan::parse_plan_json(plan::plan_to_json(p), "mem");
  EXPECT_EQ(q.problem.name, "demo");
  EXPECT_EQ(q.problem.hash, p.problem.hash);
  ASSERT_EQ(q.steps.size(), 3u);
  EXPECT_EQ(q.steps[0].kind, plan::StepKind::Trajectory);
  EXPECT_EQ(q.steps[0].arm, plan::PlanArm::Right);
  EXPECT_EQ(q.steps[0].action, "(move right q0 q1)");
  EXPECT_EQ(q.steps[0].positions, p.steps[0].positions);
  EXPECT_EQ(q.steps[0].velocities, p.steps[0].velocities);
  EXPECT_EQ(q.steps[1].command, plan::GripperCommand::Close);
  EXPECT_EQ(q.steps[1].object, "a");
  EXPECT_DOUBLE_EQ(q.steps[1].duration, 0.8);
  EXPECT_EQ(q.initial.arm[0], p.initial.arm[0]);
  ASSERT_TRUE(q.initial.gripper[1]);
  EXPECT_DOUBLE_EQ(*q.initial.gripper[1], 0.025);
  EXPECT_NEAR(q.duration(), 0.5 + 0.8 + 0.25, 1e-12);
}

TEST(PlanJson, MalformedJsonNamesLineAndColumn) {
  std::string e = error_of("{\n  \"format\": \"htamp-plan\",\n  \"version\": 1,,\n}");
  EXPECT_NE(e.find("plan.json:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
}

TEST(PlanJson, WrongFieldsAreNamed) {
  const std::string head = R"({"format": "htamp-plan", "version": 1, "problem": {"name": "x", "hash": "h"}, "steps": [)";
  EXPECT_NE(error_of(head + R"({"type": "trajectory", "arm": "left", "times": [0, 0], "positions": [[0], [1]]}]})")
                .find("steps[0].times[1]: times must be strictly increasing"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"({"type": "trajectory", "arm": "middle", "times": [0], "positions": [[0]]}]})")
                .find("steps[0].arm"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"({"type": "jump"}]})").find("steps[0].type"), std::string::npos);
  EXPECT_NE(error_of(head + R"({"type": "gripper", "arm": "left", "command": "squeeze"}]})").find("steps[0].command"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"({"type": "wait", "duration": 1, "speed": 2}]})").find("unknown field 'speed'"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"format": "other", "version": 1})").find("format"), std::string::npos);
  EXPECT_NE(error_of(R"({"format": "htamp-plan", "version": 1, "steps": []})").find("missing field 'problem'"),
            std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("must be a JSON object"), std::string::npos);
}

TEST(PlanJson, NumberBeyondADoubleNamesFileLineAndPath) {
  const std::string e = error_of(R"({"format": "htamp-plan", "version": 1, "problem": {"name": "x", "hash": "h"},
 "steps": [{"type": "wait", "duration": 1},
           {"type": "trajectory", "arm": "left", "times": [0, 1e400], "positions": [[0], [1]]}]})");
  EXPECT_EQ(e.rfind("plan.json:3:", 0), 0u) << e;
  EXPECT_NE(e.find("steps[1].times[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("'1e400' is beyond the range of a double"), std::string::npos) << e;
}

TEST(PlanJson, IntegersBeyondAnIntAreRefusedNotWrapped) {
  const std::string head = R"({"format": "htamp-plan", "version": )";
  // 2^32 + 1 read as an int is 1, the supported version.
  EXPECT_NE(error_of(head + R"(4294967297, "problem": {"name": "x", "hash": "h"}, "steps": []})").find("version"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"(1, "problem": {"name": "x", "hash": "h"},
                     "steps": [{"type": "wait", "duration": 1, "action_index": 4294967296}]})")
                .find("steps[0].action_index"),
            std::string::npos);
}

TEST(PlanJson, AMegabyteTokenIsQuotedByABoundedPrefix) {
  const std::string huge(1 << 20, 'x');
  const std::string head = R"({"format": "htamp-plan", "version": 1, "problem": {"name": "x", "hash": "h"}, "steps": [)";
  for (const std::string& text : {head + R"({"type": ")" + huge + R"("}]})", head + R"({"type": "wait", ")" + huge + R"(": 1}]})",
                                  R"({"format": ")" + huge + R"("})"}) {
    const std::string e = error_of(text);
    EXPECT_LT(e.size(), 400u) << e.substr(0, 400);
    EXPECT_NE(e.find("xxx...' ("), std::string::npos) << e.substr(0, 400);
  }
  // Malformed: the JSON reader stops at the first bad byte, and the message quotes what it read.
  const std::string bare = error_of(head + "[" + huge + "]}");
  EXPECT_LT(bare.size(), 400u) << bare.substr(0, 400);
  EXPECT_NE(bare.find("plan.json:1:90: malformed JSON at steps[0][0]"), std::string::npos) << bare.substr(0, 400);
}

}  // namespace
}  // namespace htamp::plan
