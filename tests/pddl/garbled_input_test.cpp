// Garbled input never crashes: truncated and mutated copies of the benchmark files (and of the test
// data in the repository) are either parsed or refused with an InputError — nothing else is thrown.
// Whatever parses is also grounded, under a short deadline. Run under ASan/UBSan to catch memory errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/error.h"
#include "pddl/parser.h"
#include "task/grounding.h"

namespace htamp::pddl {
namespace {

namespace fs = std::filesystem;

// The test's data is in the repository: a file that does not open, or is empty, fails the test.
std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open test data " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  if (s.str().empty()) throw std::runtime_error("empty test data " + p.string());
  return s.str();
}

struct Pair {
  std::string domain, problem, name;
};

// Deterministic: a fixed seed and only the raw engine output.
class Garbler {
 public:
  explicit Garbler(uint32_t seed) : rng_(seed) {}
  size_t below(size_t n) { return n == 0 ? 0 : rng_() % n; }

  std::string truncate(const std::string& s) { return s.substr(0, below(s.size() + 1)); }

  std::string mutate(std::string s) {
    static const char kPieces[] = "()-?:; \n=abcz09\x01\xff";
    int edits = 1 + static_cast<int>(below(4));
    for (int i = 0; i < edits && !s.empty(); ++i) {
      size_t at = below(s.size());
      switch (below(4)) {
        case 0:  // replace a byte
          s[at] = kPieces[below(sizeof kPieces - 1)];
          break;
        case 1:  // delete a span
          s.erase(at, 1 + below(8));
          break;
        case 2:  // insert a byte
          s.insert(s.begin() + static_cast<long>(at), kPieces[below(sizeof kPieces - 1)]);
          break;
        default: {  // duplicate a span elsewhere
          size_t len = 1 + below(30);
          std::string piece = s.substr(at, len);
          s.insert(below(s.size()), piece);
        }
      }
    }
    return s;
  }

 private:
  std::mt19937 rng_;
};

// Parses (and grounds) one domain/problem text pair; fails the test on anything but success or InputError.
void parse_and_ground(const std::string& domain_text, const std::string& problem_text, const std::string& what) {
  try {
    Domain d = parse_domain(domain_text, "domain.pddl");
    Problem p = parse_problem(problem_text, "problem.pddl", d);
    task::GroundingOptions o;
    o.deadline = task::Deadline(0.5);
    o.max_dnf_literals = 100000;
    task::ground(d, p, o);
  } catch (const InputError& e) {
    EXPECT_FALSE(std::string(e.what()).empty());
  } catch (const task::TimeoutError&) {
    // a mutation that makes grounding expensive is fine
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": unexpected exception " << e.what();
  }
}

std::vector<Pair> inputs() {
  std::vector<Pair> out;
  fs::path data = HTAMP_PDDL_TEST_DATA;
  out.push_back({read(data / "blocks-domain.pddl"), read(data / "blocks-3.pddl"), "blocks-3"});
  out.push_back({read(data / "gripper-domain.pddl"), read(data / "gripper-4.pddl"), "gripper-4"});
  out.push_back({read(data / "adl-domain.pddl"), read(data / "adl-problem.pddl"), "adl"});
  // IPC instances copied into the repository (tests/pddl/data/ipc/README.md names their source).
  for (const auto& dir : fs::directory_iterator(data / "ipc")) {
    if (!dir.is_directory()) continue;
    for (const auto& inst : fs::directory_iterator(dir.path() / "instances"))
      out.push_back({read(dir.path() / "domain.pddl"), read(inst.path()),
                     dir.path().filename().string() + "/" + inst.path().stem().string()});
  }
  // Sorted, so the garbling (one seeded generator over all inputs) does not depend on directory order.
  std::sort(out.begin(), out.end(), [](const Pair& a, const Pair& b) { return a.name < b.name; });
  return out;
}

// 3 small pairs plus the 19 IPC instances in tests/pddl/data/ipc (1, 2 and 21 of 7 domains; the gripper
// domains have 20).
constexpr size_t kInputs = 3 + 19;

TEST(GarbledInput, TruncatedFilesGiveCleanErrors) {
  Garbler g(20240601);
  for (const Pair& in : inputs()) {
    for (int k = 0; k < 25; ++k) {
      parse_and_ground(g.truncate(in.domain), in.problem, in.name + " truncated domain");
      parse_and_ground(in.domain, g.truncate(in.problem), in.name + " truncated problem");
    }
  }
}

TEST(GarbledInput, MutatedFilesGiveCleanErrors) {
  Garbler g(7);
  for (const Pair& in : inputs()) {
    for (int k = 0; k < 40; ++k) {
      parse_and_ground(g.mutate(in.domain), in.problem, in.name + " mutated domain");
      parse_and_ground(in.domain, g.mutate(in.problem), in.name + " mutated problem");
    }
  }
}

TEST(GarbledInput, EveryInputFileOpensAndIsGarbled) {
  const std::vector<Pair> in = inputs();  // throws when a file does not open
  EXPECT_EQ(in.size(), kInputs);
  for (const Pair& p : in) {
    EXPECT_NE(p.domain.find("(define"), std::string::npos) << p.name;
    EXPECT_NE(p.problem.find("(define"), std::string::npos) << p.name;
  }
}

}  // namespace
}  // namespace htamp::pddl
