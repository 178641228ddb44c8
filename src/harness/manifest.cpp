#include "harness/manifest.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "harness/runs_folder.h"
#include "harness/sweep.h"

#ifndef HTAMP_BUILD_TYPE
#define HTAMP_BUILD_TYPE "unknown"
#endif

namespace htamp::harness {

namespace {

// The first line a command prints ("" when it fails).
std::string first_line_of(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen((command + " 2>/dev/null").c_str(), "r")) {
    std::array<char, 512> buf{};
    if (std::fgets(buf.data(), buf.size(), p)) out = buf.data();
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

std::string provenance_json(const std::string& command_line) {
  nlohmann::json j;
  const std::string git = "git -C '" + std::string(HTAMP_SOURCE_DIR) + "' ";
  const std::string commit = first_line_of(git + "rev-parse HEAD");
  j["git_commit"] = commit.empty() ? "unknown" : commit;
  // Uncommitted changes to the sources; results/ holds outputs (a sweep may be rewriting one right now).
  j["git_dirty"] = !commit.empty() &&
                   !first_line_of(git + "status --porcelain --untracked-files=no -- . ':(exclude)results'").empty();
  j["build_type"] = HTAMP_BUILD_TYPE;
#if defined(__clang__)
  j["compiler"] = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  j["compiler"] = std::string("gcc ") + __VERSION__;
#else
  j["compiler"] = "unknown";
#endif
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  j["host"] = host;
  j["cpu"] = cpu_model();
  j["cpus"] = std::thread::hardware_concurrency();
  j["date"] = utc_now();
  j["command_line"] = command_line;
  return j.dump();
}

void write_manifest(const std::string& path, const Experiment& e, const SweepOptions& options) {
  nlohmann::json j = nlohmann::json::parse(provenance_json(options.command_line));
  j["experiment"] = e.name;
  j["config_file"] = e.source;
  j["config_as_run"] = e.config_as_run;
  j["config_hash"] = e.config_hash;
  j["jobs"] = options.jobs;
  j["shard"] = std::to_string(options.shard) + "/" + std::to_string(options.shards);
  j["run_limit_s"] = e.run_limit;
  j["memory_limit_mb"] = e.memory_limit_mb;
  nlohmann::json manifest;
  if (options.existing == ExistingOutput::Resume && std::filesystem::exists(path)) {
    std::ifstream in(path);
    manifest = nlohmann::json::parse(in, nullptr, false);
  }
  if (!manifest.is_object() || !manifest.contains("invocations")) manifest = nlohmann::json{{"invocations", nlohmann::json::array()}};
  manifest["invocations"].push_back(j);
  write_file_atomically(path, manifest.dump(2) + "\n");
}

}  // namespace htamp::harness
