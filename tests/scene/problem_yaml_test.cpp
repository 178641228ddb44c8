// The problem format: loading, expansion of trays and shelves, validation errors with file:line, and the
// writer's round trip.
#include <gtest/gtest.h>

#include "scene/problem_yaml.h"
#include "scene/support.h"

namespace htamp::scene {
namespace {

const char* kSmall = R"(name: small
fixed:
  - {name: tray, type: tray, position: [0.40, 0.30], size: [0.12, 0.20], capacity: 2}
  - {name: shelf, type: shelf, position: [0.60, 0.35], size: [0.15, 0.2, 0.3], levels: [shelf1, shelf2]}
regions:
  - {name: middle, center: [0.45, 0.0], size: [0.06, 0.06], capacity: 1, stacking: false}
movable:
  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], mass: 0.1}
  - {name: B, size: [0.04, 0.04, 0.05], position: [0.45, -0.2], on: A}
  - {name: C, shape: cylinder, radius: 0.02, height: 0.08, position: [0.40, 0.30], on: tray}
  - {name: D, size: [0.04, 0.04, 0.08], position: [0.45, 0.0]}
  - {name: E, size: [0.03, 0.03, 0.05], position: [0.59, 0.35], on: shelf2}
goal:
  - (on-region A tray)
  - (on B A)
  - (in-region C shelf2)
  - (holding ?arm D)
)";

TEST(ProblemYaml, LoadsAndExpands) {
  const Problem p = load_problem_string(kSmall, "small.yaml");
  ASSERT_EQ(p.movable.size(), 5u);
  const double top = p.table.top_z;  // the robot model's table
  EXPECT_NEAR(p.find_movable("A")->pose.translation().z(), top + 0.05, 1e-12);
  EXPECT_NEAR(p.find_movable("B")->pose.translation().z(), top + 0.125, 1e-12);
  EXPECT_EQ(p.find_movable("B")->support, "A");
  EXPECT_EQ(p.find_movable("C")->support, "tray");
  EXPECT_NEAR(p.find_movable("C")->pose.translation().z(), top + 0.01 + 0.04, 1e-12);
  EXPECT_EQ(p.find_movable("E")->support, "shelf");
  const Region* tray = p.find_region("tray");
  ASSERT_NE(tray, nullptr);
  EXPECT_EQ(tray->capacity, 2);
  EXPECT_NEAR(tray->size.x(), 0.10, 1e-12);
  ASSERT_NE(p.find_region("shelf2"), nullptr);
  EXPECT_GT(p.find_region("shelf2")->pose.translation().z(), p.find_region("shelf1")->pose.translation().z());
  EXPECT_EQ(objects_on_region(p, *p.find_region("middle")).size(), 1u);
  ASSERT_EQ(p.goal.size(), 4u);
  EXPECT_EQ(p.goal[2].to_string(), "(in-region C shelf2)");
}

TEST(ProblemYaml, WriterRoundTrips) {
  const Problem p = load_problem_string(kSmall, "small.yaml");
  const std::string text = write_problem_yaml(p);
  const Problem q = load_problem_string(text, "written.yaml");
  EXPECT_EQ(write_problem_yaml(q), text);
  ASSERT_EQ(q.movable.size(), p.movable.size());
  for (size_t i = 0; i < p.movable.size(); ++i) {
    EXPECT_EQ(q.movable[i].name, p.movable[i].name);
    EXPECT_TRUE(q.movable[i].pose.isApprox(p.movable[i].pose, 1e-9));
    EXPECT_EQ(q.movable[i].support, p.movable[i].support);
  }
  EXPECT_EQ(q.regions.size(), p.regions.size());
}

// --- bad input: every error names the file and the line of the offending declaration ----------------------

struct BadCase {
  const char* what;
  std::string yaml;
  int line;                // expected line in "bad.yaml:LINE:..."
  const char* message;     // expected part of the message
};

// A valid problem; each case below replaces one line of it.
const std::vector<std::string> kBase = {
    "name: bad",                                                                   // 1
    "regions:",                                                                    // 2
    "  - {name: middle, center: [0.40, 0.0], size: [0.05, 0.05], capacity: 1}",   // 3
    "movable:",                                                                    // 4
    "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2]}",             // 5
    "  - {name: B, size: [0.04, 0.04, 0.1], position: [0.45, 0.2]}",              // 6
    "goal:",                                                                       // 7
    "  - (on B A)",                                                                // 8
};

std::string with_line(int line, const std::string& text) {
  std::string out;
  for (size_t i = 0; i < kBase.size(); ++i) out += (static_cast<int>(i) + 1 == line ? text : kBase[i]) + "\n";
  return out;
}

TEST(ProblemYaml, BaseOfTheBadCasesIsValid) { EXPECT_NO_THROW(load_problem_string(with_line(0, ""), "bad.yaml")); }

TEST(ProblemYaml, BadInputIsReportedWithFileAndLine) {
  const std::vector<BadCase> cases = {
      {"malformed YAML", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2]"), 6, "malformed YAML"},
      {"unknown object in a goal", with_line(8, "  - (on B Z)"), 8, "unknown object 'Z'"},
      {"unknown region in a goal", with_line(8, "  - (on-region A nowhere)"), 8, "unknown region 'nowhere'"},
      {"overlapping objects", with_line(6, "  - {name: B, size: [0.04, 0.04, 0.1], position: [0.46, -0.19]}"), 6, "'A' and 'B' overlap"},
      {"negative size", with_line(5, "  - {name: A, size: [-0.04, 0.04, 0.1], position: [0.45, -0.2]}"), 5, "size must be positive"},
      {"zero radius", with_line(5, "  - {name: A, shape: cylinder, radius: 0, height: 0.1, position: [0.45, -0.2]}"), 5, "radius must be positive"},
      {"negative mass", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], mass: -1}"), 5, "mass must be positive"},
      {"duplicate name", with_line(6, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, 0.2]}"), 6, "duplicate object name 'A'"},
      {"off the table", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.75, -0.2]}"), 5, "off the table"},
      {"floating", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2, 0.4]}"), 5, "does not rest on anything"},
      {"unknown key", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], colour: [1, 0, 0]}"), 5, "unknown key 'colour'"},
      {"wrong type", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], mass: heavy}"), 5, "mass must be a number"},
      {"short vector", with_line(5, "  - {name: A, size: [0.04, 0.04], position: [0.45, -0.2]}"), 5, "must have 3 numbers"},
      {"unknown shape", with_line(5, "  - {name: A, shape: cone, size: [0.04, 0.04, 0.1], position: [0.45, -0.2]}"), 5, "unknown shape 'cone'"},
      {"unknown support", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], on: cloud}"), 5, "unknown support 'cloud'"},
      {"unclosed goal", with_line(8, "  - (on B A"), 8, "missing ')'"},
      {"unknown predicate", with_line(8, "  - (under B A)"), 8, "unknown predicate 'under'"},
      {"wrong arity", with_line(8, "  - (on B)"), 8, "takes 2 arguments"},
      {"bad arm", with_line(8, "  - (holding middle A)"), 8, "the arm must be left, right or a ?variable"},
      {"goal on a fixed object", with_line(8, "  - (on B table)"), 8, "unknown object 'table'"},
      {"capacity exceeded",
       "name: bad\n"
       "regions:\n"
       "  - {name: middle, center: [0.40, 0.0], size: [0.10, 0.05], capacity: 1}\n"
       "movable:\n"
       "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.375, 0.0]}\n"
       "  - {name: B, size: [0.04, 0.04, 0.1], position: [0.425, 0.0]}\n",
       3, "more than its capacity 1"},
      {"region off the table", with_line(3, "  - {name: middle, center: [0.40, 0.6], size: [0.05, 0.05]}"), 3, "off the table"},
      {"bad region name", with_line(3, "  - {name: \"mid dle\", center: [0.40, 0.0], size: [0.05, 0.05]}"), 3, "names may only use"},
      {"table not the model's", "table: {top_z: 0.0}\n" + with_line(0, ""), 1, "differs from the robot model's"},
      {"unknown top-level key", "tabel: {top_z: 0.1}\n" + with_line(0, ""), 1, "unknown key 'tabel'"},
      // Numbers that are not quantities: refused where they are written, not left to diverge in the physics.
      {"infinite mass", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], mass: .inf}"), 5, "mass must be a finite number"},
      {"NaN mass", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], mass: .nan}"), 5, "mass must be a finite number"},
      {"mass beyond a double", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], mass: 1e400}"), 5, "mass must be a"},
      {"absurd mass", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], mass: 1e30}"), 5, "mass above 50 kg"},
      {"absurd size", with_line(5, "  - {name: A, size: [0.04, 0.04, 1e300], position: [0.45, -0.2]}"), 5, "size above 1 m"},
      {"infinite size", with_line(5, "  - {name: A, size: [0.04, .inf, 0.1], position: [0.45, -0.2]}"), 5, "size must be a finite number"},
      {"infinite position", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [-.inf, -0.2]}"), 5, "position must be a finite number"},
      {"infinite friction", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], friction: .inf}"), 5, "friction must be a finite number"},
      {"infinite yaw", with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], yaw: .inf}"), 5, "yaw must be a finite number"},
      {"top grasp shift beyond the face", "grasps: {top_offsets: [0, 1.5]}\n" + with_line(0, ""), 1, "top_offsets are fractions"},
      {"negative region size", with_line(3, "  - {name: middle, center: [0.40, 0.0], size: [-0.05, 0.05]}"), 3, "size must be positive"},
      // Goals that cannot hold together: refused at the second literal, naming the first.
      {"one object on two objects",
       with_line(6, kBase[5] + "\n  - {name: C, size: [0.04, 0.04, 0.1], position: [0.35, 0.2]}") + "  - (on B C)\n",
       10, "contradicts (on B A) (bad.yaml:9:5): one object directly on two objects"},
      {"two objects on each other", with_line(8, "  - (and (on B A) (on A B))"), 8, "each on the other"},
      {"a literal and its negation", with_line(8, "  - (and (on B A) (not (on B A)))"), 8, "its negation"},
      {"one object held by both arms", with_line(8, "  - (and (holding left A) (holding right A))"), 8, "held by both arms"},
      {"one arm holding two objects", with_line(8, "  - (and (holding left A) (holding left B))"), 8, "one arm holding two objects"},
      {"held and placed", with_line(8, "  - (and (holding ?arm A) (on-region A middle))"), 8, "held in the hand"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    try {
      load_problem_string(c.yaml, "bad.yaml");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.where().file, "bad.yaml");
      EXPECT_EQ(e.where().line, c.line) << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << what;
      EXPECT_EQ(what.rfind("bad.yaml:" + std::to_string(c.line) + ":", 0), 0u) << what;
    }
  }
}

TEST(ProblemYaml, StackingRuleAndNoStackingRegionsAreEnforcedAtTheStart) {
  const std::string big_on_small = R"(movable:
  - {name: A, size: [0.03, 0.03, 0.06], position: [0.45, -0.2], features: [small]}
  - {name: B, size: [0.03, 0.03, 0.06], position: [0.45, -0.2], on: A, features: [big]}
)";
  EXPECT_THROW(load_problem_string(big_on_small, "s.yaml"), InputError);
  const std::string stacked_in_no_stacking = R"(regions:
  - {name: middle, center: [0.45, -0.2], size: [0.05, 0.05], stacking: false}
movable:
  - {name: A, size: [0.03, 0.03, 0.06], position: [0.45, -0.2]}
  - {name: B, size: [0.03, 0.03, 0.06], position: [0.45, -0.2], on: A}
)";
  try {
    load_problem_string(stacked_in_no_stacking, "s.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("forbids stacking"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 5);
  }
}

TEST(ProblemYaml, OneObjectInTwoDisjointRegionsIsRefusedAtTheSecondGoal) {
  const std::string yaml = R"(regions:
  - {name: left, center: [0.40, 0.2], size: [0.06, 0.06]}
  - {name: right, center: [0.40, -0.2], size: [0.06, 0.06]}
  - {name: wide, center: [0.40, 0.15], size: [0.06, 0.2]}
movable:
  - {name: A, size: [0.04, 0.04, 0.1], position: [0.50, 0.0]}
goal:
  - (on-region A left)
  - (in-region A right)
)";
  try {
    load_problem_string(yaml, "g.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 9) << e.what();
    EXPECT_NE(std::string(e.what()).find("contradicts (on-region A left) (g.yaml:8:5): one object in two regions"),
              std::string::npos)
        << e.what();
  }
  // Regions that overlap can both hold the object: not a contradiction.
  std::string overlapping = yaml;
  overlapping.replace(overlapping.find("(in-region A right)"), 19, "(in-region A wide)");
  EXPECT_EQ(load_problem_string(overlapping, "g.yaml").goal.size(), 2u);
}

TEST(ProblemYaml, AGoalWrittenTwiceIsOneGoal) {
  // Twice the same literal asked the planner for two goal slots of one object (a 0.15 s problem became
  // a 20 s time-out).
  const Problem p = load_problem_string(with_line(8, "  - (on B A)\n  - (on B A)\n  - (and (on B A) (on B A))"), "twice.yaml");
  ASSERT_EQ(p.goal.size(), 1u);
  EXPECT_EQ(p.goal[0].to_string(), "(on B A)");
  EXPECT_EQ(p.goal[0].where.line, 8);
}

TEST(ProblemYaml, AMegabyteTokenIsQuotedByABoundedPrefix) {
  const std::string huge(1 << 20, 'x');
  const std::vector<std::string> cases = {
      with_line(5, "  - {name: " + huge + ", size: [0.04, 0.04, 0.1], position: [0.45, -0.2]}"),
      with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], mass: " + huge + "}"),
      with_line(5, "  - {name: A, shape: " + huge + ", size: [0.04, 0.04, 0.1], position: [0.45, -0.2]}"),
      with_line(8, "  - (on B " + huge + ")"),
      with_line(8, "  - (" + huge + " B A)"),
      with_line(8, "  - (on B A) " + huge),
  };
  // YAML itself refuses keys over 1024 bytes; a key of 200 is quoted by its first 60.
  const std::string long_key = with_line(5, "  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], " +
                                                std::string(200, 'x') + ": 1}");
  try {
    load_problem_string(long_key, "big.yaml");
    ADD_FAILURE() << "long key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'xxx"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("xxx...' (200 bytes)"), std::string::npos) << e.what();
  }
  for (size_t i = 0; i < cases.size(); ++i) {
    try {
      load_problem_string(cases[i], "big.yaml");
      ADD_FAILURE() << "case " << i << " accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_LT(what.size(), 400u) << "case " << i << ": " << what.substr(0, 400);
      EXPECT_NE(what.find("xxx...' (1048576 bytes)"), std::string::npos) << "case " << i << ": " << what.substr(0, 400);
    }
  }
}

TEST(ProblemYaml, MissingFileIsAnInputError) {
  EXPECT_THROW(load_problem_file("/nonexistent/problem.yaml"), InputError);
}

}  // namespace
}  // namespace htamp::scene
