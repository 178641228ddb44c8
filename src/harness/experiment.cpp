#include "harness/experiment.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "baselines/planner_names.h"
#include "core/fingerprint.h"
#include "core/file.h"
#include "core/yaml_reader.h"

namespace htamp::harness {

namespace fs = std::filesystem;

namespace {

std::vector<uint64_t> seeds(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  std::vector<uint64_t> out;
  for (int s : r.integers(n, what)) {
    if (s < 0) r.fail(n, what + " must be non-negative");
    out.push_back(static_cast<uint64_t>(s));
  }
  return out;
}

ProblemGroup read_group(const YamlReader& r, const YAML::Node& n, const std::string& base_dir) {
  r.require_map(n, "a group");
  r.check_keys(n, {"label", "clutter", "pick_place", "file", "require"}, "a group");
  ProblemGroup g;
  g.where = r.at(n);
  if (!n["label"]) r.fail(n, "a group needs a label");
  g.label = r.name(n["label"], "label");
  if (g.label.empty() || g.label.find_first_of(",\"\n/") != std::string::npos)
    r.fail(n["label"], "label must be non-empty, without commas, quotes, slashes or line breaks");
  if (static_cast<int>(static_cast<bool>(n["clutter"])) + static_cast<bool>(n["pick_place"]) + static_cast<bool>(n["file"]) != 1)
    r.fail(n, "group '" + g.label + "' needs exactly one of 'clutter', 'pick_place' and 'file'");
  if (n["clutter"]) {
    const YAML::Node c = n["clutter"];
    r.require_map(c, "clutter");
    r.check_keys(c, {"objects", "seeds"}, "clutter");
    if (!c["objects"]) r.fail(c, "clutter needs 'objects'");
    g.source = ProblemGroup::Source::Clutter;
    g.clutter_objects = r.integer(c["objects"], "clutter objects");
    if (g.clutter_objects < 1 || g.clutter_objects > 60) r.fail(c["objects"], "clutter objects must be within 1..60");
    g.scene_seeds = c["seeds"] ? seeds(r, c["seeds"], "clutter seeds") : std::vector<uint64_t>{1};
  } else if (n["pick_place"]) {
    const YAML::Node c = n["pick_place"];
    r.require_map(c, "pick_place");
    r.check_keys(c, {"seeds"}, "pick_place");
    g.source = ProblemGroup::Source::PickPlace;
    g.scene_seeds = c["seeds"] ? seeds(r, c["seeds"], "pick_place seeds") : std::vector<uint64_t>{1};
  } else {
    std::string f = r.text(n["file"], "file");
    fs::path p(f);
    g.file = p.is_absolute() ? f : (fs::path(base_dir) / p).lexically_normal().string();
    std::error_code ec;  // a name too long for the file system is "not found", not an exception
    if (!fs::exists(g.file, ec)) r.fail(n["file"], "problem file not found: " + htamp::quoted(g.file));
  }
  if (n["require"]) {
    double q = r.number(n["require"], "require");
    if (q < 0 || q > 1) r.fail(n["require"], "require is a success rate within 0..1");
    g.require = q;
  }
  return g;
}


const std::set<std::string>& experiment_keys() {
  static const std::set<std::string> keys{"name",      "timeout",      "trials", "planner_seeds", "planners",
                                          "execute",   "groups",       "run_limit", "memory_limit", "media",
                                          "media_video", "settle", "monitor"};
  return keys;
}

// Replaces top-level keys by "key=value" (the value parsed as YAML).
void apply_overrides(YAML::Node root, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    const std::string where = "--set " + o;
    if (eq == std::string::npos || eq == 0) throw InputError(where + ": expected key=value");
    const std::string key = o.substr(0, eq);
    if (!experiment_keys().count(key)) throw InputError(where + ": unknown key '" + key + "'");
    root[key] = parse_yaml(o.substr(eq + 1), where);
  }
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter out;
  out << n;
  return std::string(out.c_str()) + "\n";
}

// One planner's name or a list of them, each known to baselines::make_planner, none twice.
std::vector<std::string> planners(const YamlReader& r, const YAML::Node& n) {
  std::vector<std::string> out;
  auto add = [&](const YAML::Node& item) {
    const std::string name = r.text(item, "planners");
    const std::vector<std::string>& known = baselines::planner_names();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      r.fail(item, "unknown planner '" + name + "' (known: " + list + ")");
    }
    if (std::find(out.begin(), out.end(), name) != out.end()) r.fail(item, "planner '" + name + "' listed twice");
    out.push_back(name);
  };
  if (n.IsSequence()) {
    for (const auto& item : n) add(item);
  } else {
    add(n);
  }
  if (out.empty()) r.fail(n, "planners must not be empty");
  return out;
}

Media media_of(const YamlReader& r, const YAML::Node& n) {
  const std::string m = r.text(n, "media");
  if (m == "none") return Media::None;
  if (m == "failures") return Media::Failures;
  if (m == "all") return Media::All;
  r.fail(n, "media must be none, failures or all, got '" + m + "'");
}

}  // namespace

std::vector<RunSpec> list_runs(const Experiment& e) {
  std::vector<RunSpec> out;
  for (const ProblemGroup& g : e.groups) {
    const bool generated = g.source != ProblemGroup::Source::File;
    const std::vector<uint64_t> scene_seeds = generated ? g.scene_seeds : std::vector<uint64_t>{0};
    std::map<std::string, int> seen;
    for (uint64_t scene_seed : scene_seeds)
      for (const std::string& planner : e.planners)
        for (uint64_t planner_seed : e.planner_seeds) {
          RunSpec s;
          s.index = static_cast<int>(out.size());
          s.group = &g;
          s.scene_seed = scene_seed;
          s.planner_seed = planner_seed;
          s.planner = planner;
          s.id = g.label + (planner == "htamp" ? "" : "/" + planner) + "/scene" + std::to_string(scene_seed) +
                 "/seed" + std::to_string(planner_seed);
          const int repeat = seen[s.id]++;
          if (repeat > 0) s.id += '#' + std::to_string(repeat);
          out.push_back(s);
        }
  }
  return out;
}

Experiment load_experiment_string(const std::string& yaml, const std::string& source_name, const std::string& base_dir,
                                  const std::vector<std::string>& overrides) {
  YAML::Node root = parse_yaml(yaml, source_name);
  YamlReader r(source_name);
  r.require_map(root, "an experiment");
  apply_overrides(root, overrides);
  r.check_keys(root, experiment_keys(), "the experiment");
  Experiment e;
  e.source = source_name;
  if (!root["name"]) r.fail(root, "the experiment needs a name");
  e.name = r.name(root["name"], "name");
  if (root["timeout"]) {
    e.timeout = r.number(root["timeout"], "timeout");
    if (e.timeout <= 0) r.fail(root["timeout"], "timeout must be positive (seconds)");
  }
  if (root["trials"]) {
    e.trials = r.integer(root["trials"], "trials");
    if (e.trials < 1) r.fail(root["trials"], "trials must be at least 1");
  }
  e.run_limit = 3 * e.timeout + 60;
  if (root["run_limit"]) {
    e.run_limit = r.number(root["run_limit"], "run_limit");
    if (e.run_limit <= 0) r.fail(root["run_limit"], "run_limit must be positive (seconds)");
  }
  if (root["memory_limit"]) {
    e.memory_limit_mb = r.integer(root["memory_limit"], "memory_limit");
    if (e.memory_limit_mb < 64) r.fail(root["memory_limit"], "memory_limit is in MB and must be at least 64");
  }
  if (root["media"]) e.media = media_of(r, root["media"]);
  if (root["media_video"]) e.media_video = r.boolean(root["media_video"], "media_video");
  if (root["planner_seeds"]) e.planner_seeds = seeds(r, root["planner_seeds"], "planner_seeds");
  if (root["planners"]) e.planners = planners(r, root["planners"]);
  if (root["execute"]) e.execute = r.boolean(root["execute"], "execute");
  if (root["settle"]) {
    e.settle = r.number(root["settle"], "settle");
    if (e.settle < 0) r.fail(root["settle"], "settle must be >= 0 (simulated seconds)");
  }
  if (root["monitor"]) e.monitor = r.boolean(root["monitor"], "monitor");
  if (!root["groups"]) r.fail(root, "the experiment needs groups");
  r.require_sequence(root["groups"], "groups");
  for (const auto& g : root["groups"]) {
    e.groups.push_back(read_group(r, g, base_dir));
    for (size_t k = 0; k + 1 < e.groups.size(); ++k)
      if (e.groups[k].label == e.groups.back().label) r.fail(g, "duplicate group label '" + e.groups.back().label + "'");
  }
  if (e.groups.empty()) r.fail(root["groups"], "groups must not be empty");
  e.config_as_run = emit(root);
  YAML::Node deciding = YAML::Clone(root);
  deciding.remove("media");
  deciding.remove("media_video");
  e.config_hash = fnv1a64_fingerprint(emit(deciding));
  return e;
}

Experiment load_experiment_file(const std::string& path, const std::vector<std::string>& overrides) {
  return load_experiment_string(read_text_file(path), path, fs::path(path).parent_path().string(), overrides);
}

}  // namespace htamp::harness
