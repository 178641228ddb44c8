// runs.csv (RFC 4180) and runs.jsonl: every field survives, including free text with commas, quotes and
// line breaks, as Python's csv module reads it; a torn last row is detected; columns are found by name.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/error.h"
#include "harness/csv.h"
#include "harness/run_record.h"
#include "harness/runs_folder.h"

namespace htamp::harness {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("htamp_run_record_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

RunRecord awkward() {
  RunRecord r;
  r.experiment = "exp";
  r.label = "clutter-15";
  r.problem = "table, \"left\"\nsecond line";
  r.objects = 15;
  r.scene_seed = 3;
  r.planner_seed = 2;
  r.planner = "solved";
  r.physics = "failure";
  r.plan_hash = "fnv1a64:0123456789abcdef";
  r.t_total = 1.25;
  r.message = "(on-region red goal): \"moved\", 3 cm\r\nthen fell";
  r.run_id = "clutter-15/scene3/seed2";
  r.run_index = 7;
  r.config_hash = "fnv1a64:aaaa";
  r.verdict_json = R"j({"success": false, "literals": [{"literal": "(on a b)", "holds": false}]})j";
  return r;
}

std::string capture(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    std::array<char, 4096> buf;
    while (size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
    pclose(p);
  }
  return out;
}

TEST(Csv, QuotesOnlyWhatMustBeQuotedAndParsesItBack) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
  const std::string text = csv_record({"a", "b,c", "d\ne", "\"q\""}) + csv_record({"1", "", "3", "4"});
  const CsvText t = parse_csv(text);
  ASSERT_EQ(t.records.size(), 2u);
  EXPECT_EQ(t.records[0].fields, (std::vector<std::string>{"a", "b,c", "d\ne", "\"q\""}));
  EXPECT_EQ(t.records[1].fields, (std::vector<std::string>{"1", "", "3", "4"}));
  EXPECT_EQ(t.records[1].line, 3);  // the quoted line break counts
  EXPECT_FALSE(t.torn);
  EXPECT_EQ(t.complete_bytes, text.size());
}

TEST(Csv, ACutShortLastRecordIsTorn) {
  const std::string whole = csv_record({"a", "b"});
  for (const std::string& tail : {std::string("x,y"), std::string("x,\"y\nz"), std::string("\"")}) {
    const CsvText t = parse_csv(whole + tail);
    EXPECT_TRUE(t.torn) << tail;
    EXPECT_EQ(t.records.size(), 1u) << tail;
    EXPECT_EQ(t.complete_bytes, whole.size()) << tail;
  }
}

TEST(RunsCsv, ANameWithCommaQuoteAndNewlineRoundTripsAndPythonReadsIt) {
  const fs::path d = fresh_dir("awkward");
  const RunRecord r = awkward();
  {
    std::ofstream out(d / "runs.csv", std::ios::binary);
    out << run_csv_header() << run_csv_row(r);
  }
  const std::vector<RunRecord> back = read_run_csv((d / "runs.csv").string());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].problem, r.problem);
  EXPECT_EQ(back[0].message, r.message);
  EXPECT_EQ(back[0].run_index, 7);
  EXPECT_EQ(back[0].config_hash, r.config_hash);
  EXPECT_DOUBLE_EQ(back[0].t_total, 1.25);
  // What a pandas-style reader sees: Python's csv module, one row, every column where the header says.
  const std::string py = "/usr/bin/python3 -c \"import csv,sys; rows=list(csv.DictReader(open(sys.argv[1], newline='')));"
                         " print(len(rows)); print(repr(rows[0]['problem'])); print(repr(rows[0]['message']));"
                         " print(rows[0]['objects'], rows[0]['run_index'], rows[0]['t_total'])\" " +
                         (d / "runs.csv").string();
  EXPECT_EQ(capture(py),
            "1\n'table, \"left\"\\nsecond line'\n'(on-region red goal): \"moved\", 3 cm\\r\\nthen fell'\n15 7 1.2500\n");
}

TEST(RunsCsv, ColumnsAreFoundByNameAndOlderFilesLackTheNewOnes) {
  const fs::path d = fresh_dir("columns");
  // An older file (no run_id ... columns) with the columns in another order and one this version lacks.
  std::vector<std::string> header;
  for (const RunField& f : run_fields())
    if (f.required) header.push_back(f.name);
  std::reverse(header.begin(), header.end());
  header.push_back("some_future_counter");
  std::vector<std::string> row;
  for (const std::string& name : header)
    row.push_back(name == "label" ? "c" : name == "objects" ? "20" : name == "success" ? "1"
                  : name == "some_future_counter" ? "99" : name == "message" || name == "problem" || name == "experiment" ||
                                                            name == "planner" || name == "physics" || name == "plan_hash"
                                                        ? "x"
                                                        : "0");
  {
    std::ofstream out(d / "runs.csv");
    out << csv_record(header) << csv_record(row);
  }
  const std::vector<RunRecord> back = read_run_csv((d / "runs.csv").string());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].label, "c");
  EXPECT_EQ(back[0].objects, 20);
  EXPECT_TRUE(back[0].success);
  EXPECT_EQ(back[0].run_id, "");
  // A required column missing is refused.
  header.erase(std::find(header.begin(), header.end(), "t_total"));
  {
    std::ofstream out(d / "runs.csv");
    out << csv_record(header);
  }
  EXPECT_THROW(read_run_csv((d / "runs.csv").string()), InputError);
}

TEST(RunsJsonl, TheVerdictAndEveryColumnComeBack) {
  const RunRecord r = awkward();
  const std::string line = run_json_line(r);
  EXPECT_EQ(line.back(), '\n');
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);  // one line, whatever the text holds
  const RunRecord back = run_from_json_line(line, "runs.jsonl");
  EXPECT_EQ(back.problem, r.problem);
  EXPECT_EQ(back.run_id, r.run_id);
  EXPECT_DOUBLE_EQ(back.t_total, r.t_total);
  EXPECT_NE(back.verdict_json.find("(on a b)"), std::string::npos);
  EXPECT_THROW(run_from_json_line("{\"x\": 1}", "f"), InputError);
}

TEST(RunsFolder, RefusesANonEmptyFolderAndResumesWithoutTheTornRow) {
  const fs::path d = fresh_dir("folder");
  RunRecord a = awkward(), b = awkward();
  b.run_id = "clutter-15/scene4/seed2";
  b.run_index = 8;
  {
    RunsFolder f(d.string(), ExistingOutput::Refuse, a.config_hash);
    f.append(a);
    f.append(b);
  }
  EXPECT_THROW(RunsFolder(d.string(), ExistingOutput::Refuse, a.config_hash), InputError);
  EXPECT_THROW(RunsFolder(d.string(), ExistingOutput::Resume, "fnv1a64:other"), InputError);
  // A crash while the second row was written: half of it is on disk.
  const std::string csv_path = (d / "runs.csv").string();
  const auto size = fs::file_size(csv_path);
  fs::resize_file(csv_path, size - 10);
  {
    RunsFolder f(d.string(), ExistingOutput::Resume, a.config_hash);
    EXPECT_TRUE(f.dropped_torn_row());
    ASSERT_EQ(f.previous().size(), 1u);
    EXPECT_EQ(f.previous()[0].run_id, a.run_id);
    EXPECT_NE(f.previous()[0].verdict_json.find("(on a b)"), std::string::npos);
    f.append(b);
  }
  const RunsFile back = read_runs_file(csv_path);
  EXPECT_FALSE(back.torn);
  ASSERT_EQ(back.runs.size(), 2u);
  EXPECT_EQ(back.runs[1].run_id, b.run_id);
  // --force removes what a sweep wrote and nothing else.
  { std::ofstream(d / "notes.txt") << "mine"; }
  RunsFolder over(d.string(), ExistingOutput::Overwrite, a.config_hash);
  EXPECT_TRUE(over.previous().empty());
  EXPECT_TRUE(fs::exists(d / "notes.txt"));
  EXPECT_EQ(read_runs_file(csv_path).runs.size(), 0u);
}

TEST(MergeRuns, FoldersMergeInRunOrderAndDuplicatesAreRefused) {
  const fs::path one = fresh_dir("merge1"), two = fresh_dir("merge2");
  RunRecord a = awkward(), b = awkward();
  b.run_id = "clutter-15/scene4/seed2";
  b.run_index = 2;
  a.run_index = 5;
  {
    RunsFolder f1(one.string(), ExistingOutput::Refuse, a.config_hash);
    f1.append(a);
    RunsFolder f2(two.string(), ExistingOutput::Refuse, a.config_hash);
    f2.append(b);
  }
  const std::vector<RunRecord> merged = merge_runs({one.string(), (two / "runs.csv").string()});
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].run_id, b.run_id);  // run_index 2 before 5
  try {
    merge_runs({one.string(), two.string(), one.string()});
    FAIL() << "a duplicate run was merged";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicates are refused"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace htamp::harness
