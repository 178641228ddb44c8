// Commands of the task layer:
//   htamp pddl DOMAIN PROBLEM [--search ehc|gbfs] [--timeout S]   plan; the plan on stdout, statistics on stderr
//   htamp validate-pddl DOMAIN PROBLEM PLAN                        check a plan in IPC form
//   htamp bench-pddl [--root DIR] [--domain NAME]... [--timeout S] [--out DIR]
//                                                                  IPC sweep: per domain solved, times, plan lengths
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "cli/command.h"
#include "core/error.h"
#include "core/file.h"
#include "core/statistics.h"
#include "pddl/parser.h"
#include "task/plan_validator.h"
#include "task/solve.h"

namespace htamp::cli {

namespace {

namespace fs = std::filesystem;
using task::SolveOutcome;

task::SearchMode parse_mode(const std::string& s) {
  if (s == "ehc") return task::SearchMode::EnforcedHillClimbing;
  if (s == "ehc-only") return task::SearchMode::EnforcedHillClimbingOnly;
  if (s == "gbfs") return task::SearchMode::BestFirst;
  throw InputError("--search must be 'ehc', 'ehc-only' or 'gbfs', not '" + s + "'");
}

int exit_code_for(SolveOutcome::Kind k) {
  switch (k) {
    case SolveOutcome::Kind::Solved:
      return kOk;
    case SolveOutcome::Kind::Unsolvable:
      return kNegative;
    case SolveOutcome::Kind::Timeout:
      return kTimeout;
    case SolveOutcome::Kind::BadInput:
      return kBadInput;
    case SolveOutcome::Kind::Failed:
      return kTimeout;  // gave up without a proof: the state memory guard, or ehc-only without fall-back
  }
  return kBadInput;
}

struct PddlArgs {
  std::string domain, problem, search = "ehc";
  double timeout = 0;
  std::vector<std::string> dynamic;
};

void run_pddl(const PddlArgs& args, CommandContext& ctx) {
  task::SolveOptions o;
  o.mode = parse_mode(args.search);
  o.timeout_seconds = args.timeout;
  o.dynamic_predicates.insert(args.dynamic.begin(), args.dynamic.end());
  o.validate = true;
  SolveOutcome r = task::solve_pddl(args.domain, args.problem, o);
  if (r.kind == SolveOutcome::Kind::BadInput) throw InputError(r.error);  // main prints it, exit 2
  for (const std::string& step : r.plan) std::cout << step << "\n";
  std::cerr << std::fixed << std::setprecision(3) << "htamp pddl: " << task::to_string(r.kind) << "\n"
            << "facts " << r.facts << ", ground actions " << r.actions << "\n"
            << "expanded " << r.search.expanded << ", evaluated " << r.search.evaluated << ", generated "
            << r.search.generated << (r.used_fallback ? " (enforced hill-climbing failed; best-first search)" : "")
            << "\n"
            << "time " << r.total_seconds << " s (parse " << r.parse_seconds << ", ground " << r.ground_seconds
            << ", search " << r.search.seconds << ")\n";
  if (r.kind == SolveOutcome::Kind::Solved) {
    std::cerr << "plan length " << r.plan.size() << "; validator: " << r.validation_message << "\n";
    if (!r.plan_valid) {
      std::cerr << "htamp pddl: internal error: the plan found does not validate\n";
      ctx.exit_code = kInternalError;
      return;
    }
  }
  if (r.kind == SolveOutcome::Kind::Unsolvable) std::cerr << "proven unsolvable: no plan exists\n";
  if (r.kind == SolveOutcome::Kind::Timeout) std::cerr << "time limit reached\n";
  ctx.exit_code = exit_code_for(r.kind);
}

void run_validate(const std::string& domain_file, const std::string& problem_file, const std::string& plan_file,
                  CommandContext& ctx) {
  pddl::Domain d = pddl::read_domain_file(domain_file);
  pddl::Problem p = pddl::read_problem_file(problem_file, d);
  task::PlanValidation v = task::validate_plan(d, p, task::parse_plan(read_text_file(plan_file), plan_file));
  std::cout << (v.valid ? "valid: " : "invalid: ") << v.message << "\n";
  ctx.exit_code = v.valid ? kOk : kNegative;
}

// ----- bench-pddl -----

struct BenchArgs {
  std::string root = std::string(HTAMP_SHARED_DIR) + "/benchmarks/ipc";
  std::vector<std::string> domains;
  double timeout = 60;
  std::string out;
  std::string search = "ehc";
  int max_instances = 0;
};

int instance_number(const fs::path& p) {
  std::string s = p.stem().string();
  size_t dash = s.rfind('-');
  try {
    return dash == std::string::npos ? 0 : std::stoi(s.substr(dash + 1));
  } catch (...) {
    return 0;
  }
}

void run_bench(const BenchArgs& args, CommandContext& ctx) {
  if (!fs::is_directory(args.root)) throw InputError(SourceLocation{args.root, 0, 0}, "benchmark folder not found");
  std::vector<std::string> domains = args.domains;
  if (domains.empty()) {
    for (const auto& e : fs::directory_iterator(args.root))
      if (e.is_directory() && fs::exists(e.path() / "domain.pddl")) domains.push_back(e.path().filename().string());
    std::sort(domains.begin(), domains.end());
  }
  task::SolveOptions o;
  o.mode = parse_mode(args.search);
  o.timeout_seconds = args.timeout;
  if (!args.out.empty()) fs::create_directories(args.out);
  std::ostringstream summary;
  summary << "| domain | instances | solved | proven unsolvable | median s (all, unsolved = limit) | median s (solved) | "
             "max s (solved) | plan length min / median / max | invalid plans |\n"
          << "|---|---|---|---|---|---|---|---|---|\n";
  int invalid_total = 0;
  for (const std::string& name : domains) {
    fs::path dir = fs::path(args.root) / name;
    std::vector<fs::path> instances;
    for (const auto& e : fs::directory_iterator(dir / "instances"))
      if (e.path().extension() == ".pddl") instances.push_back(e.path());
    std::sort(instances.begin(), instances.end(),
              [](const fs::path& a, const fs::path& b) { return instance_number(a) < instance_number(b); });
    if (args.max_instances > 0 && static_cast<int>(instances.size()) > args.max_instances)
      instances.resize(args.max_instances);
    std::unique_ptr<std::ofstream> csv;
    if (!args.out.empty()) {
      csv = std::make_unique<std::ofstream>(fs::path(args.out) / (name + ".csv"));
      *csv << "instance,result,seconds,plan_length,valid,expanded,evaluated,fallback,facts,actions,error\n";
    }
    std::vector<double> all_times, solved_times, lengths;
    int solved = 0, unsolvable = 0, invalid = 0;
    for (const fs::path& inst : instances) {
      SolveOutcome r = task::solve_pddl((dir / "domain.pddl").string(), inst.string(), o);
      bool ok = r.kind == SolveOutcome::Kind::Solved;
      if (ok) {
        ++solved;
        solved_times.push_back(r.total_seconds);
        lengths.push_back(static_cast<double>(r.plan.size()));
        if (!r.plan_valid) ++invalid;
      }
      if (r.kind == SolveOutcome::Kind::Unsolvable) ++unsolvable;
      all_times.push_back(ok || r.kind == SolveOutcome::Kind::Unsolvable ? r.total_seconds : args.timeout);
      std::cerr << name << " " << inst.filename().string() << ": " << task::to_string(r.kind) << " "
                << std::fixed << std::setprecision(3) << r.total_seconds << " s";
      if (ok) std::cerr << ", length " << r.plan.size() << (r.plan_valid ? "" : " INVALID: " + r.validation_message);
      if (!r.error.empty()) std::cerr << ", " << r.error;
      std::cerr << "\n";
      if (csv) {
        std::string err = r.error;
        std::replace(err.begin(), err.end(), ',', ';');
        *csv << inst.filename().string() << "," << task::to_string(r.kind) << "," << std::fixed << std::setprecision(3)
             << r.total_seconds << "," << (ok ? static_cast<long>(r.plan.size()) : -1) << "," << (r.plan_valid ? 1 : 0)
             << "," << r.search.expanded << "," << r.search.evaluated << "," << (r.used_fallback ? 1 : 0) << ","
             << r.facts << "," << r.actions << "," << err << "\n";
      }
    }
    invalid_total += invalid;
    std::sort(lengths.begin(), lengths.end());
    summary << std::fixed << std::setprecision(2) << "| " << name << " | " << instances.size() << " | " << solved << " | "
            << unsolvable << " | " << median(all_times) << " | " << median(solved_times) << " | "
            << (solved_times.empty() ? 0 : *std::max_element(solved_times.begin(), solved_times.end())) << " | ";
    if (lengths.empty())
      summary << "- | ";
    else
      summary << std::setprecision(0) << lengths.front() << " / " << median(lengths) << " / " << lengths.back() << " | ";
    summary << invalid << " |\n";
  }
  std::cout << summary.str();
  if (!args.out.empty()) {
    std::ofstream md(fs::path(args.out) / "summary.md");
    md << "Timeout " << args.timeout << " s per instance, search " << args.search
       << "; times are wall-clock seconds measured in-process: parse + ground + search + plan validation.\n\n"
       << summary.str();
  }
  ctx.exit_code = invalid_total == 0 ? kOk : kNegative;
}

}  // namespace

void register_pddl_commands(CLI::App& app, CommandContext& ctx) {
  auto pddl_args = std::make_shared<PddlArgs>();
  CLI::App* plan = app.add_subcommand("pddl", "Plan with FF on a PDDL domain and problem; exit 0 plan, 1 unsolvable, 2 bad input, 3 time-out");
  plan->add_option("domain", pddl_args->domain, "PDDL domain file")->required();
  plan->add_option("problem", pddl_args->problem, "PDDL problem file")->required();
  plan->add_option("--search", pddl_args->search, "ehc (enforced hill-climbing, best-first fall-back), ehc-only (no fall-back) or gbfs");
  plan->add_option("--timeout", pddl_args->timeout, "time limit in seconds (0: none)")->check(seconds());
  plan->add_option("--dynamic", pddl_args->dynamic, "predicates added during search (kept by grounding)");
  plan->callback([pddl_args, &ctx] { run_pddl(*pddl_args, ctx); });

  auto files = std::make_shared<std::vector<std::string>>(3);
  CLI::App* validate = app.add_subcommand("validate-pddl", "Check a plan (IPC form) against a PDDL domain and problem; exit 0 valid, 1 invalid");
  validate->add_option("domain", (*files)[0], "PDDL domain file")->required();
  validate->add_option("problem", (*files)[1], "PDDL problem file")->required();
  validate->add_option("plan", (*files)[2], "plan file, one '(action args)' per line")->required();
  validate->callback([files, &ctx] { run_validate((*files)[0], (*files)[1], (*files)[2], ctx); });

  auto bench = std::make_shared<BenchArgs>();
  CLI::App* b = app.add_subcommand("bench-pddl", "Run the IPC benchmark sweep: per domain solved, median and max time, plan lengths");
  b->add_option("--root", bench->root, "folder with one sub-folder per domain (domain.pddl, instances/)");
  b->add_option("--domain", bench->domains, "only these domains (default: all)");
  b->add_option("--timeout", bench->timeout, "seconds per instance")->check(seconds());
  b->add_option("--out", bench->out, "write <domain>.csv and summary.md here");
  b->add_option("--search", bench->search, "ehc, ehc-only or gbfs");
  b->add_option("--max-instances", bench->max_instances, "only the first N instances of each domain");
  b->callback([bench, &ctx] { run_bench(*bench, ctx); });
}

}  // namespace htamp::cli
