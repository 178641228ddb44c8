#include "harness/run_record.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/fingerprint.h"
#include "harness/csv.h"

namespace htamp::harness {

const std::vector<RunField>& run_fields() {
  using R = RunRecord;
  static const std::vector<RunField> fields{
      {"experiment", &R::experiment},
      {"label", &R::label},
      {"problem", &R::problem},
      {"objects", &R::objects},
      {"scene_seed", &R::scene_seed},
      {"planner_seed", &R::planner_seed},
      {"planner", &R::planner},
      {"physics", &R::physics},
      {"success", &R::success},
      {"plan_length", &R::plan_length},
      {"plan_hash", &R::plan_hash},
      {"trials", &R::trials},
      {"t_total", &R::t_total},
      {"t_grounding", &R::t_grounding},
      {"t_task", &R::t_task},
      {"t_reasoning", &R::t_reasoning},
      {"t_motion", &R::t_motion},
      {"t_reachability", &R::t_reachability},
      {"t_spatial", &R::t_spatial},
      {"t_manipulation", &R::t_manipulation},
      {"sim_time", &R::sim_time},
      {"t_execute", &R::t_execute},
      {"evaluated", &R::evaluated},
      {"message", &R::message},
      // Added later: older runs files lack them.
      {"run_id", &R::run_id, false},
      {"run_index", &R::run_index, false},
      {"config_hash", &R::config_hash, false},
      {"t_wall", &R::t_wall, false},
      {"peak_rss_mb", &R::peak_rss_mb, false},
      {"first_failing_step", &R::first_failing_step, false},
      {"motion_calls", &R::motion_calls, false},
      {"learned_facts", &R::learned_facts, false},
      {"planner_name", &R::planner_name, false},
      {"monitored_physics", &R::monitored_physics, false},
      {"monitored_success", &R::monitored_success, false},
      {"objects_moved", &R::objects_moved, false},
  };
  return fields;
}

std::vector<std::string> run_csv_columns() {
  std::vector<std::string> names;
  for (const RunField& f : run_fields()) names.push_back(f.name);
  return names;
}

std::string run_csv_header() { return csv_record(run_csv_columns()); }

namespace {

std::string text_of(const RunRecord& r, const RunField& f) {
  struct Visit {
    const RunRecord& r;
    std::string operator()(std::string RunRecord::*m) const { return r.*m; }
    std::string operator()(int RunRecord::*m) const { return std::to_string(r.*m); }
    std::string operator()(long RunRecord::*m) const { return std::to_string(r.*m); }
    std::string operator()(uint64_t RunRecord::*m) const { return std::to_string(r.*m); }
    std::string operator()(bool RunRecord::*m) const { return r.*m ? "1" : "0"; }
    std::string operator()(double RunRecord::*m) const {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.4f", r.*m);
      return buf;
    }
  };
  return std::visit(Visit{r}, f.member);
}

nlohmann::json json_of(const RunRecord& r, const RunField& f) {
  struct Visit {
    const RunRecord& r;
    nlohmann::json operator()(std::string RunRecord::*m) const { return r.*m; }
    nlohmann::json operator()(int RunRecord::*m) const { return r.*m; }
    nlohmann::json operator()(long RunRecord::*m) const { return r.*m; }
    nlohmann::json operator()(uint64_t RunRecord::*m) const { return r.*m; }
    nlohmann::json operator()(bool RunRecord::*m) const { return r.*m; }
    nlohmann::json operator()(double RunRecord::*m) const { return r.*m; }
  };
  return std::visit(Visit{r}, f.member);
}

template <class T>
bool set_integral(RunRecord& r, T RunRecord::*m, const std::string& s) {
  try {
    size_t used = 0;
    const long long v = std::stoll(s, &used);
    r.*m = static_cast<T>(v);
    return used == s.size() && !s.empty();
  } catch (const std::exception&) {
    return false;
  }
}

// Sets the member from its CSV text; false if the text is not a value of the member's type.
bool set_from_text(RunRecord& r, const RunField& f, const std::string& s) {
  struct Visit {
    RunRecord& r;
    const std::string& s;
    bool whole(size_t used) const { return used == s.size() && !s.empty(); }
    bool operator()(std::string RunRecord::*m) const {
      r.*m = s;
      return true;
    }
    bool operator()(int RunRecord::*m) const { return set_integral(r, m, s); }
    bool operator()(long RunRecord::*m) const { return set_integral(r, m, s); }
    bool operator()(uint64_t RunRecord::*m) const { return set_integral(r, m, s); }
    bool operator()(bool RunRecord::*m) const {
      if (s != "0" && s != "1") return false;
      r.*m = s == "1";
      return true;
    }
    bool operator()(double RunRecord::*m) const {
      try {
        size_t used = 0;
        r.*m = std::stod(s, &used);
        return whole(used);
      } catch (const std::exception&) {
        return false;
      }
    }
  };
  return std::visit(Visit{r, s}, f.member);
}

}  // namespace

std::string run_csv_row(const RunRecord& r) {
  std::vector<std::string> fields;
  for (const RunField& f : run_fields()) fields.push_back(text_of(r, f));
  return csv_record(fields);
}

std::string run_json_line(const RunRecord& r) {
  nlohmann::json run = nlohmann::json::object();
  for (const RunField& f : run_fields()) run[f.name] = json_of(r, f);
  nlohmann::json line{{"run", run}};
  line["verdict"] = r.verdict_json.empty() ? nlohmann::json(nullptr) : nlohmann::json::parse(r.verdict_json);
  if (!r.monitored_verdict_json.empty()) line["monitored_verdict"] = nlohmann::json::parse(r.monitored_verdict_json);
  return line.dump() + "\n";
}

RunRecord run_from_json_line(const std::string& line, const std::string& source) {
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("run") || !j["run"].is_object())
    throw InputError(SourceLocation{source, 0, 0}, "not a run record: " + line.substr(0, 80));
  RunRecord r;
  for (const RunField& f : run_fields()) {
    if (!j["run"].contains(f.name)) continue;
    const nlohmann::json& v = j["run"][f.name];
    const std::string text = v.is_string() ? v.get<std::string>() : v.is_boolean() ? (v.get<bool>() ? "1" : "0") : v.dump();
    if (!set_from_text(r, f, text))
      throw InputError(SourceLocation{source, 0, 0}, std::string("run record field ") + f.name + ": not a valid value");
  }
  if (j.contains("verdict") && !j["verdict"].is_null()) r.verdict_json = j["verdict"].dump();
  if (j.contains("monitored_verdict") && !j["monitored_verdict"].is_null())
    r.monitored_verdict_json = j["monitored_verdict"].dump();
  return r;
}

RunsFile read_runs_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot open runs file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const CsvText csv = parse_csv(buffer.str());
  if (csv.records.empty()) throw InputError(SourceLocation{path, 0, 0}, "empty runs file");
  // Columns by name: the file may have columns this version does not know, or lack ones added later.
  const std::vector<std::string>& header = csv.records.front().fields;
  std::map<std::string, size_t> column;
  for (size_t k = 0; k < header.size(); ++k) column[header[k]] = k;
  std::vector<std::pair<const RunField*, size_t>> used;
  for (const RunField& f : run_fields()) {
    auto it = column.find(f.name);
    if (it != column.end()) used.emplace_back(&f, it->second);
    else if (f.required) throw InputError(SourceLocation{path, 1, 1}, std::string("not a runs file: no column '") + f.name + "'");
  }
  RunsFile out;
  out.torn = csv.torn;
  out.complete_bytes = csv.complete_bytes;
  for (size_t k = 1; k < csv.records.size(); ++k) {
    const CsvRecord& rec = csv.records[k];
    const SourceLocation at{path, rec.line, 1};
    if (rec.fields.size() != header.size())
      throw InputError(at, "expected " + std::to_string(header.size()) + " fields, got " + std::to_string(rec.fields.size()));
    RunRecord r;
    for (const auto& [f, index] : used)
      if (!set_from_text(r, *f, rec.fields[index]))
        throw InputError(at, std::string("field ") + f->name + ": not a valid value: '" + rec.fields[index] + "'");
    out.runs.push_back(std::move(r));
  }
  return out;
}

std::vector<RunRecord> read_run_csv(const std::string& path) { return read_runs_file(path).runs; }

std::string plan_hash(const std::vector<std::string>& actions) {
  std::string text;
  for (const std::string& a : actions) text += a + "\n";
  return fnv1a64_fingerprint(text);
}

}  // namespace htamp::harness
