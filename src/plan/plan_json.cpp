#include "plan/plan_json.h"

#include <climits>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file.h"

namespace htamp::plan {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "htamp-plan";
constexpr int kVersion = 1;

SourceLocation location_of_offset(const std::string& source, const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return SourceLocation{source, line, column};
}

// Builds the document like json::parse while keeping the path of the value being read, so that a
// malformed text or a number beyond a double's range (1e400) is reported at file:line:column with its path.
class PathTrackingSax {
 public:
  explicit PathTrackingSax(json& root) : dom_(root, false) {}

  bool null() { return next(), dom_.null(); }
  bool boolean(bool v) { return next(), dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return next(), dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return next(), dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) { return next(), dom_.number_float(v, s); }
  bool string(json::string_t& v) { return next(), dom_.string(v); }
  bool binary(json::binary_t& v) { return next(), dom_.binary(v); }
  bool start_object(std::size_t n) {
    next();
    frames_.push_back({false, -1, ""});
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    frames_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    next();
    frames_.push_back({true, -1, ""});
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return dom_.end_array();
  }
  template <class Exception>
  bool parse_error(std::size_t offset, const std::string& token, const Exception& e) {
    offset_ = offset;
    token_ = token;
    out_of_range_ = e.id == 406;
    message_ = e.what();
    return false;
  }

  std::size_t offset() const { return offset_; }
  // Where the error is: the value after the last one read ("steps[2].times[3]", "plan" at the top).
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      // The innermost array's next element is the one being read; outer ones are inside their current one.
      if (f.array) p += "[" + std::to_string(&f == &frames_.back() ? f.index + 1 : f.index) + "]";
      else if (!f.key.empty()) p += (p.empty() ? "" : ".") + (f.key.size() <= kQuoteLimit ? f.key : htamp::quoted(f.key));
    }
    return p.empty() ? "plan" : p;
  }
  std::string message() const {
    if (out_of_range_) return "number " + htamp::quoted(token_) + " is beyond the range of a double";
    // nlohmann's message ends with the whole token ("; last read: '...'"): quote a bounded prefix instead.
    const std::size_t cut = message_.find("; last read:");
    return message_.substr(0, cut) + (cut == std::string::npos ? "" : "; last read " + htamp::quoted(token_));
  }

 private:
  struct Frame {
    bool array;
    long index;        // of the last element read (arrays)
    std::string key;   // of the member being read (objects)
  };
  void next() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;
  std::size_t offset_ = 0;
  std::string token_, message_;
  bool out_of_range_ = false;
};

json parse_json_text(const std::string& text, const std::string& source) {
  json root;
  PathTrackingSax sax(root);
  if (!json::sax_parse(text, &sax))
    throw InputError(location_of_offset(source, text, sax.offset() > 0 ? sax.offset() - 1 : 0),
                     "malformed JSON at " + sax.path() + ": " + sax.message());
  return root;
}

// Reads fields of one JSON object and reports errors with the field's path, e.g. "steps[2].times".
class Reader {
 public:
  Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(SourceLocation{source_, 0, 0}, path + ": " + what);
  }

  const json& member(const json& obj, const std::string& path, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(path, std::string("missing field '") + key + "'");
    return *it;
  }
  std::string string_at(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "must be a string");
    return v.get<std::string>();
  }
  double number_at(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "must be a number");
    double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, "must be finite");
    return x;
  }
  std::vector<double> numbers_at(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, "must be an array of numbers");
    std::vector<double> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(number_at(v[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }
  std::vector<std::vector<double>> rows_at(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, "must be an array of arrays of numbers");
    std::vector<std::vector<double>> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(numbers_at(v[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }
  std::vector<std::string> strings_at(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, "must be an array of strings");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(string_at(v[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }
  void only_known_fields(const json& obj, const std::string& path, std::initializer_list<const char*> known) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      for (const char* k : known) ok = ok || it.key() == k;
      if (!ok) fail(path, "unknown field " + htamp::quoted(it.key()));
    }
  }

 private:
  std::string source_;
};

// A JSON integer in 0..INT_MAX, or -1 (get<int> would wrap 2^32 + 1 to 1).
int small_integer(const json& v) {
  if (!v.is_number_integer()) return -1;
  if (v.is_number_unsigned()) return v.get<std::uint64_t>() <= INT_MAX ? static_cast<int>(v.get<std::uint64_t>()) : -1;
  const std::int64_t i = v.get<std::int64_t>();
  return i >= 0 && i <= INT_MAX ? static_cast<int>(i) : -1;
}

PlanArm parse_arm(const Reader& r, const json& v, const std::string& path, bool allow_both) {
  std::string s = r.string_at(v, path);
  if (s == "left") return PlanArm::Left;
  if (s == "right") return PlanArm::Right;
  if (s == "both" && allow_both) return PlanArm::Both;
  r.fail(path, htamp::quoted(s) + " is not " + (allow_both ? "left, right or both" : "left or right"));
}

PlanStep parse_step(const Reader& r, const json& j, const std::string& path) {
  if (!j.is_object()) r.fail(path, "must be an object");
  PlanStep s;
  std::string type = r.string_at(r.member(j, path, "type"), path + ".type");
  if (j.contains("action")) s.action = r.string_at(j["action"], path + ".action");
  if (j.contains("action_index")) {
    const json& v = j["action_index"];
    s.action_index = small_integer(v);
    if (s.action_index < 0) r.fail(path + ".action_index", "must be an integer in 0..2^31-1");
  }
  if (j.contains("object")) s.object = r.string_at(j["object"], path + ".object");

  if (type == "trajectory") {
    r.only_known_fields(j, path, {"type", "action", "action_index", "object", "arm", "times", "positions", "velocities"});
    s.kind = StepKind::Trajectory;
    s.arm = parse_arm(r, r.member(j, path, "arm"), path + ".arm", true);
    s.times = r.numbers_at(r.member(j, path, "times"), path + ".times");
    s.positions = r.rows_at(r.member(j, path, "positions"), path + ".positions");
    if (j.contains("velocities")) s.velocities = r.rows_at(j["velocities"], path + ".velocities");
    if (s.times.empty()) r.fail(path + ".times", "needs at least one sample");
    if (s.times.front() != 0.0) r.fail(path + ".times[0]", "must be 0 (times count from the start of the step)");
    for (std::size_t i = 1; i < s.times.size(); ++i)
      if (!(s.times[i] > s.times[i - 1]))
        r.fail(path + ".times[" + std::to_string(i) + "]", "times must be strictly increasing");
    if (s.positions.size() != s.times.size())
      r.fail(path + ".positions", "has " + std::to_string(s.positions.size()) + " rows for " +
                                      std::to_string(s.times.size()) + " times");
    if (!s.velocities.empty() && s.velocities.size() != s.times.size())
      r.fail(path + ".velocities", "has " + std::to_string(s.velocities.size()) + " rows for " +
                                       std::to_string(s.times.size()) + " times");
    std::size_t width = s.positions.front().size();
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
      if (s.positions[i].size() != width)
        r.fail(path + ".positions[" + std::to_string(i) + "]", "rows differ in length");
      if (!s.velocities.empty() && s.velocities[i].size() != width)
        r.fail(path + ".velocities[" + std::to_string(i) + "]", "must have as many values as the positions row");
    }
  } else if (type == "gripper") {
    r.only_known_fields(j, path, {"type", "action", "action_index", "object", "arm", "command", "opening", "duration"});
    s.kind = StepKind::Gripper;
    s.arm = parse_arm(r, r.member(j, path, "arm"), path + ".arm", false);
    std::string cmd = r.string_at(r.member(j, path, "command"), path + ".command");
    if (cmd == "open") s.command = GripperCommand::Open;
    else if (cmd == "close") s.command = GripperCommand::Close;
    else r.fail(path + ".command", htamp::quoted(cmd) + " is not open or close");
    if (j.contains("opening")) {
      if (s.command == GripperCommand::Close) r.fail(path + ".opening", "only an open command takes an opening");
      double o = r.number_at(j["opening"], path + ".opening");
      if (o < 0) r.fail(path + ".opening", "must be >= 0");
      s.opening = o;
    }
    s.duration = j.contains("duration") ? r.number_at(j["duration"], path + ".duration") : 0.6;
    if (s.duration <= 0) r.fail(path + ".duration", "must be > 0");
  } else if (type == "wait") {
    r.only_known_fields(j, path, {"type", "action", "action_index", "object", "duration"});
    s.kind = StepKind::Wait;
    s.duration = r.number_at(r.member(j, path, "duration"), path + ".duration");
    if (s.duration <= 0) r.fail(path + ".duration", "must be > 0");
  } else {
    r.fail(path + ".type", htamp::quoted(type) + " is not trajectory, gripper or wait");
  }
  return s;
}

}  // namespace

HybridPlan parse_plan_json(const std::string& text, const std::string& source_name) {
  const json root = parse_json_text(text, source_name);
  Reader r(source_name);
  if (!root.is_object()) r.fail("plan", "must be a JSON object");
  r.only_known_fields(root, "plan", {"format", "version", "problem", "joints", "initial", "steps"});
  std::string format = r.string_at(r.member(root, "plan", "format"), "format");
  if (format != kFormat) r.fail("format", "is " + htamp::quoted(format) + ", expected '" + kFormat + "'");
  const json& version = r.member(root, "plan", "version");
  if (small_integer(version) != kVersion)
    r.fail("version", "unsupported (this executor reads version " + std::to_string(kVersion) + ")");

  HybridPlan plan;
  const json& problem = r.member(root, "plan", "problem");
  if (!problem.is_object()) r.fail("problem", "must be an object with name and hash");
  plan.problem.name = r.string_at(r.member(problem, "problem", "name"), "problem.name");
  plan.problem.hash = r.string_at(r.member(problem, "problem", "hash"), "problem.hash");

  static const char* kArmKeys[2] = {"left", "right"};
  if (root.contains("joints")) {
    const json& joints = root["joints"];
    if (!joints.is_object()) r.fail("joints", "must be an object {left: [...], right: [...]}");
    r.only_known_fields(joints, "joints", {"left", "right"});
    for (int a = 0; a < 2; ++a)
      if (joints.contains(kArmKeys[a]))
        plan.joints[a] = r.strings_at(joints[kArmKeys[a]], std::string("joints.") + kArmKeys[a]);
  }
  if (root.contains("initial")) {
    const json& init = root["initial"];
    if (!init.is_object()) r.fail("initial", "must be an object");
    r.only_known_fields(init, "initial", {"left", "right", "gripper"});
    for (int a = 0; a < 2; ++a)
      if (init.contains(kArmKeys[a]))
        plan.initial.arm[a] = r.numbers_at(init[kArmKeys[a]], std::string("initial.") + kArmKeys[a]);
    if (init.contains("gripper")) {
      const json& g = init["gripper"];
      if (!g.is_object()) r.fail("initial.gripper", "must be an object {left: opening, right: opening}");
      r.only_known_fields(g, "initial.gripper", {"left", "right"});
      for (int a = 0; a < 2; ++a)
        if (g.contains(kArmKeys[a]))
          plan.initial.gripper[a] = r.number_at(g[kArmKeys[a]], std::string("initial.gripper.") + kArmKeys[a]);
    }
  }
  const json& steps = r.member(root, "plan", "steps");
  if (!steps.is_array()) r.fail("steps", "must be an array");
  for (std::size_t i = 0; i < steps.size(); ++i)
    plan.steps.push_back(parse_step(r, steps[i], "steps[" + std::to_string(i) + "]"));
  return plan;
}

HybridPlan read_plan_file(const std::string& path) { return parse_plan_json(htamp::read_text_file(path), path); }

std::string plan_to_json(const HybridPlan& plan) {
  json root;
  root["format"] = kFormat;
  root["version"] = kVersion;
  root["problem"] = {{"name", plan.problem.name}, {"hash", plan.problem.hash}};
  static const char* kArmKeys[2] = {"left", "right"};
  if (!plan.joints[0].empty() || !plan.joints[1].empty()) {
    json joints = json::object();
    for (int a = 0; a < 2; ++a)
      if (!plan.joints[a].empty()) joints[kArmKeys[a]] = plan.joints[a];
    root["joints"] = joints;
  }
  json init = json::object();
  for (int a = 0; a < 2; ++a)
    if (!plan.initial.arm[a].empty()) init[kArmKeys[a]] = plan.initial.arm[a];
  json grip = json::object();
  for (int a = 0; a < 2; ++a)
    if (plan.initial.gripper[a]) grip[kArmKeys[a]] = *plan.initial.gripper[a];
  if (!grip.empty()) init["gripper"] = grip;
  if (!init.empty()) root["initial"] = init;

  json steps = json::array();
  for (const PlanStep& s : plan.steps) {
    json j;
    switch (s.kind) {
      case StepKind::Trajectory:
        j["type"] = "trajectory";
        j["arm"] = plan_arm_name(s.arm);
        j["times"] = s.times;
        j["positions"] = s.positions;
        if (!s.velocities.empty()) j["velocities"] = s.velocities;
        break;
      case StepKind::Gripper:
        j["type"] = "gripper";
        j["arm"] = plan_arm_name(s.arm);
        j["command"] = s.command == GripperCommand::Open ? "open" : "close";
        if (s.opening) j["opening"] = *s.opening;
        j["duration"] = s.duration;
        break;
      case StepKind::Wait:
        j["type"] = "wait";
        j["duration"] = s.duration;
        break;
    }
    if (!s.action.empty()) j["action"] = s.action;
    if (s.action_index >= 0) j["action_index"] = s.action_index;
    if (!s.object.empty()) j["object"] = s.object;
    steps.push_back(j);
  }
  root["steps"] = steps;
  return root.dump(1) + "\n";
}

void write_plan_file(const HybridPlan& plan, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(SourceLocation{path, 0, 0}, "cannot write plan file");
  out << plan_to_json(plan);
}

}  // namespace htamp::plan
