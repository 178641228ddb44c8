#include "harness/run_record.h"

#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "core/error.h"
#include "core/fingerprint.h"

namespace htamp::harness {

const std::vector<std::string>& run_csv_columns() {
  static const std::vector<std::string> columns{
      "experiment", "label",      "problem",    "objects",     "scene_seed",     "planner_seed", "planner",
      "physics",    "success",    "plan_length", "plan_hash",  "trials",         "t_total",      "t_grounding",
      "t_task",     "t_reasoning", "t_motion",  "t_reachability", "t_spatial",    "t_manipulation", "sim_time",
      "t_execute",  "evaluated",  "message"};
  return columns;
}

void write_run_csv_header(std::ostream& out) {
  const auto& c = run_csv_columns();
  for (size_t i = 0; i < c.size(); ++i) out << (i ? "," : "") << c[i];
  out << "\n";
}

namespace {

// Free text goes last and quoted, with inner quotes doubled (RFC 4180); line breaks become spaces.
std::string quoted(std::string s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += "\"\"";
    else if (ch == '\n' || ch == '\r') out += ' ';
    else out += ch;
  }
  return out + "\"";
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::string cur;
  bool in_quotes = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char ch = line[i];
    if (in_quotes) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (ch == '"') {
        in_quotes = false;
      } else {
        cur += ch;
      }
    } else if (ch == '"') {
      in_quotes = true;
    } else if (ch == ',') {
      fields.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  fields.push_back(cur);
  return fields;
}

}  // namespace

void write_run_csv_row(std::ostream& out, const RunRecord& r) {
  char times[256];
  std::snprintf(times, sizeof times, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f", r.t_total, r.t_grounding,
                r.t_task, r.t_reasoning, r.t_motion, r.t_reachability, r.t_spatial, r.t_manipulation, r.sim_time,
                r.t_execute);
  out << r.experiment << "," << r.label << "," << r.problem << "," << r.objects << "," << r.scene_seed << ","
      << r.planner_seed << "," << r.planner << "," << r.physics << "," << (r.success ? 1 : 0) << "," << r.plan_length
      << "," << r.plan_hash << "," << r.trials << "," << times << "," << r.evaluated << "," << quoted(r.message)
      << "\n";
  out.flush();
}

std::vector<RunRecord> read_run_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot open runs file");
  std::string line;
  int line_no = 0;
  std::vector<RunRecord> out;
  const auto& columns = run_csv_columns();
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> f = split_csv_line(line);
    if (line_no == 1) {
      if (f != columns) throw InputError(SourceLocation{path, 1, 1}, "not a runs file: unexpected header");
      continue;
    }
    if (line.empty()) continue;
    SourceLocation at{path, line_no, 1};
    if (f.size() != columns.size())
      throw InputError(at, "expected " + std::to_string(columns.size()) + " fields, got " + std::to_string(f.size()));
    size_t k = 0;
    auto next = [&]() -> const std::string& { return f[k++]; };
    auto number = [&](const std::string& s) {
      try {
        size_t used = 0;
        double v = std::stod(s, &used);
        if (used != s.size()) throw std::invalid_argument(s);
        return v;
      } catch (const std::exception&) {
        throw InputError(at, "field " + columns[k - 1] + ": not a number: '" + s + "'");
      }
    };
    RunRecord r;
    r.experiment = next();
    r.label = next();
    r.problem = next();
    r.objects = static_cast<int>(number(next()));
    r.scene_seed = static_cast<uint64_t>(number(next()));
    r.planner_seed = static_cast<uint64_t>(number(next()));
    r.planner = next();
    r.physics = next();
    r.success = number(next()) != 0;
    r.plan_length = static_cast<int>(number(next()));
    r.plan_hash = next();
    r.trials = static_cast<int>(number(next()));
    for (double* t : {&r.t_total, &r.t_grounding, &r.t_task, &r.t_reasoning, &r.t_motion, &r.t_reachability,
                      &r.t_spatial, &r.t_manipulation, &r.sim_time, &r.t_execute})
      *t = number(next());
    r.evaluated = static_cast<long>(number(next()));
    r.message = next();
    out.push_back(std::move(r));
  }
  if (line_no == 0) throw InputError(SourceLocation{path, 0, 0}, "empty runs file");
  return out;
}

std::string plan_hash(const std::vector<std::string>& actions) {
  std::string text;
  for (const std::string& a : actions) text += a + "\n";
  return fnv1a64_fingerprint(text);
}

}  // namespace htamp::harness
