#include "harness/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <tuple>
#include <map>
#include <numeric>
#include <sstream>

#include "core/statistics.h"
#include "harness/paper_results.h"

namespace htamp::harness {

namespace {


std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// "24x" for the paper's time over ours; one decimal below 10, so that a slower run reads "0.3x", not "0x".
std::string speedup_cell(double paper_seconds, double our_seconds) {
  if (our_seconds <= 0) return "-";
  const double ratio = paper_seconds / our_seconds;
  return fmt(ratio < 10 ? "%.1fx" : "%.0fx", ratio);
}

}  // namespace

std::pair<double, double> wilson_interval(int successes, int n) {
  if (n <= 0) return {0, 1};
  const double z = 1.959963984540054, p = static_cast<double>(successes) / n, z2n = z * z / n;
  const double center = (p + z2n / 2) / (1 + z2n);
  const double half = z / (1 + z2n) * std::sqrt(p * (1 - p) / n + z2n / (4.0 * n));
  return {std::max(0.0, center - half), std::min(1.0, center + half)};
}

std::string group_key(const RunRecord& r) {
  return r.planner_name == "htamp" ? r.label : r.label + " (" + r.planner_name + ")";
}

std::vector<GroupSummary> summarize(const std::vector<RunRecord>& runs) {
  std::vector<GroupSummary> out;
  std::map<std::string, std::vector<const RunRecord*>> by_label;
  for (const RunRecord& r : runs) {
    const std::string key = group_key(r);
    if (!by_label.count(key)) {
      GroupSummary g;
      g.label = key;
      g.planner = r.planner_name;
      out.push_back(g);
    }
    by_label[key].push_back(&r);
  }
  for (GroupSummary& g : out) {
    const auto& rs = by_label[g.label];
    g.runs = static_cast<int>(rs.size());
    g.objects = rs.front()->objects;
    std::vector<double>& totals = g.totals;
    std::vector<double> lengths;
    std::map<std::pair<uint64_t, uint64_t>, std::string> hash_of;
    for (const RunRecord* r : rs) {
      if (r->objects != g.objects) g.objects = 0;
      g.planned += r->planner == "solved";
      g.executed += r->physics != "not-run";
      g.successes += r->success;
      g.monitored += r->monitored_physics != "not-run";
      g.monitored_successes += r->monitored_success;
      if (r->planner == "solved" && r->objects_moved >= 0) {
        ++g.moved_recorded;
        g.mean_objects_moved += r->objects_moved;
      }
      if (r->planner == "error") continue;  // refused before planning: no planning time, no counters
      ++g.timed;
      g.mean_motion_calls += r->motion_calls;
      g.mean_trials += r->trials;
      g.mean_learned_facts += r->learned_facts;
      totals.push_back(r->t_total);
      g.mean_total += r->t_total;
      g.mean_task += r->t_task;
      g.mean_reasoning += r->t_reasoning;
      g.mean_motion += r->t_motion;
      g.mean_reachability += r->t_reachability;
      g.mean_spatial += r->t_spatial;
      g.mean_manipulation += r->t_manipulation;
      if (r->planner == "solved") {
        lengths.push_back(r->plan_length);
        auto key = std::make_pair(r->scene_seed, r->planner_seed);
        auto [it, fresh] = hash_of.emplace(key, r->plan_hash);
        if (!fresh) ++g.repeated_pairs;
        if (!fresh && it->second != r->plan_hash) g.deterministic = false;
      }
    }
    g.success_rate = static_cast<double>(g.successes) / g.runs;
    const double n = std::max(1, g.timed);
    for (double* m : {&g.mean_total, &g.mean_task, &g.mean_reasoning, &g.mean_motion, &g.mean_reachability,
                      &g.mean_spatial, &g.mean_manipulation})
      *m /= n;
    for (double* m : {&g.mean_motion_calls, &g.mean_trials, &g.mean_learned_facts}) *m /= n;
    if (g.moved_recorded > 0) g.mean_objects_moved /= g.moved_recorded;
    g.median_total = median(totals);
    g.q1_total = quantile(totals, 0.25);
    g.q3_total = quantile(totals, 0.75);
    std::tie(g.wilson_low, g.wilson_high) = wilson_interval(g.successes, g.runs);
    g.max_total = totals.empty() ? 0.0 : *std::max_element(totals.begin(), totals.end());
    g.median_plan_length = median(lengths);
  }
  return out;
}

std::string markdown_report(const std::vector<RunRecord>& runs, const std::string& title, const ReportOptions& options) {
  std::vector<GroupSummary> groups = summarize(runs);
  // A wall-clock figure, or "-" in a report meant to compare runs.
  auto t = [&](const char* f, double v) { return options.times ? fmt(f, v) : std::string("-"); };
  auto speedup = [&](double paper, double ours) { return options.times ? speedup_cell(paper, ours) : std::string("-"); };
  std::ostringstream md;
  md << "# " << title << "\n\n"
     << "Success = the plan, run in MuJoCo, leaves every goal literal true and no collateral damage (the\n"
     << "physics verdict, src/sim/verdict.h); a group whose runs were not executed counts the planner's answer\n"
     << "and says so. Times are wall-clock seconds of planning per run, from the clock, on this machine (one\n"
     << "core per run); failed runs count with the time they took; runs refused before planning (status error,\n"
     << "e.g. a scene without a witness) count as failures without a time. Paper: Akbari, Lagriffoul and\n"
     << "Rosell 2019, Tables 1 and 2 (Intel i7-4790U at 4.0 GHz; Ap1 = Srivastava et al. 2014, Ap2 =\n"
     << "Muhayyuddin et al. 2018).\n\n";

  bool any_clutter = false;
  for (const GroupSummary& g : groups) any_clutter = any_clutter || paper_clutter_row(g.objects).has_value();
  auto success_cell = [](const GroupSummary& g) {
    std::string s = fmt("%.0f", 100.0 * g.success_rate) + " (" + std::to_string(g.successes) + "/" +
                    std::to_string(g.runs) + ")";
    if (g.executed < g.runs) s += " planner only for " + std::to_string(g.runs - g.executed);
    return s;
  };
  if (any_clutter) {
    md << "## Table 1: success rate and planning time\n\n"
       << "| problem | runs | success % measured | HTAMP (paper) | Ap1 | Ap2 | mean time measured s | median | max | HTAMP (paper) s | Ap1 s | Ap2 s | speed-up vs the paper's same planner (mean) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const GroupSummary& g : groups) {
      auto p = paper_clutter_row(g.objects);
      if (!p) continue;
      md << "| " << g.label << " | " << g.runs << " | " << success_cell(g) << " | " << fmt("%.0f", p->success_htamp)
         << " | " << fmt("%.0f", p->success_ap1) << " | " << fmt("%.0f", p->success_ap2) << " | "
         << t("%.3f", g.mean_total) << " | " << t("%.3f", g.median_total) << " | " << t("%.3f", g.max_total)
         << " | " << fmt("%.1f", p->time_htamp) << " | " << fmt("%.0f", p->time_ap1) << " | "
         << fmt("%.1f", p->time_ap2) << " | "
         << speedup(g.planner == "ap1" ? p->time_ap1 : g.planner == "ap2" ? p->time_ap2 : p->time_htamp, g.mean_total)
         << " |\n";
    }
    md << "\n## Table 2: where the planning time goes (mean per run, s)\n\n"
       << "| problem | task search ours | geometric reasoning ours (reach / spatial / manip) | paper reach + spatial + manip | motion planning ours | paper motion |\n"
       << "|---|---|---|---|---|---|\n";
    for (const GroupSummary& g : groups) {
      auto p = paper_clutter_row(g.objects);
      if (!p) continue;
      std::string parts = options.times && g.mean_reachability + g.mean_spatial + g.mean_manipulation > 0
                              ? " (" + fmt("%.3f", g.mean_reachability) + " / " + fmt("%.3f", g.mean_spatial) + " / " +
                                    fmt("%.3f", g.mean_manipulation) + ")"
                              : "";
      md << "| " << g.label << " | " << t("%.3f", g.mean_task) << " | " << t("%.3f", g.mean_reasoning) << parts
         << " | " << fmt("%.2f", p->reachability) << " + " << fmt("%.2f", p->spatial) << " + "
         << fmt("%.2f", p->manipulation) << " = " << fmt("%.2f", p->reachability + p->spatial + p->manipulation)
         << " | " << t("%.3f", g.mean_motion) << " | " << fmt("%.2f", p->motion) << " |\n";
    }
    md << "\n## Counters (mean per run that planned)\n\n"
       << "Motion-planner calls are RRT-Connect queries (Ap2: its one kinodynamic query); trials are HTAMP's\n"
       << "restarts and Ap1's task plans; objects moved is over the solved runs (Ap2: the target and the\n"
       << "objects it pushed more than 2 cm), n/a where the runs file does not record it.\n\n"
       << "| problem | runs | motion-planner calls | trials | learned facts | objects moved (solved runs) |\n"
       << "|---|---|---|---|---|---|\n";
    for (const GroupSummary& g : groups) {
      if (!paper_clutter_row(g.objects)) continue;
      md << "| " << g.label << " | " << g.runs << " | " << fmt("%.1f", g.mean_motion_calls) << " | "
         << fmt("%.1f", g.mean_trials) << " | " << fmt("%.0f", g.mean_learned_facts) << " | "
         << (g.moved_recorded > 0 ? fmt("%.1f", g.mean_objects_moved) + " (" + std::to_string(g.moved_recorded) + ")"
                                  : std::string("n/a"))
         << " |\n";
    }
    md << "\n";
  }
  bool any_other = false;
  for (const GroupSummary& g : groups) any_other = any_other || !paper_clutter_row(g.objects).has_value();
  if (any_other) {
    PaperTrayShelf paper;
    md << "## Other scenes\n\n"
       << "| problem | runs | success % | mean time s | median | max | plan length (median) |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (const GroupSummary& g : groups) {
      if (paper_clutter_row(g.objects)) continue;
      md << "| " << g.label << " | " << g.runs << " | " << success_cell(g) << " | " << t("%.3f", g.mean_total)
         << " | " << t("%.3f", g.median_total) << " | " << t("%.3f", g.max_total) << " | "
         << fmt("%.0f", g.median_plan_length) << " |\n";
    }
    bool tray_shelf = std::any_of(runs.begin(), runs.end(), [](const RunRecord& r) {
      return r.problem.find("tray") != std::string::npos || r.label.find("tray") != std::string::npos;
    });
    if (tray_shelf)
      md << "\nPaper, Fig. 1 tray/shelf scene: a " << paper.plan_length << "-action plan, success "
         << fmt("%.0f", paper.success) << " % over " << paper.runs << " runs (no planning time given).\n";
    md << "\n";
  }
  if (std::any_of(groups.begin(), groups.end(), [](const GroupSummary& g) { return g.monitored > 0; })) {
    md << "## Open loop and monitored\n\n"
       << "The same plans run twice: open loop (the plan as written; the success rates above) and with execution\n"
       << "monitoring (each pick and place re-planned from the object's pose read from the simulation,\n"
       << "src/sim/execution_monitor.h).\n\n"
       << "| problem | runs | open loop | monitored |\n"
       << "|---|---|---|---|\n";
    for (const GroupSummary& g : groups) {
      if (g.monitored == 0) continue;
      md << "| " << g.label << " | " << g.runs << " | " << g.successes << "/" << g.runs << " | " << g.monitored_successes
         << "/" << g.runs << (g.monitored < g.runs ? " (" + std::to_string(g.runs - g.monitored) + " not executed)" : "")
         << " |\n";
    }
    md << "\n";
  }
  bool deterministic = std::all_of(groups.begin(), groups.end(), [](const GroupSummary& g) { return g.deterministic; });
  int repeated = std::accumulate(groups.begin(), groups.end(), 0,
                                 [](int n, const GroupSummary& g) { return n + g.repeated_pairs; });
  for (const std::string& f : options.figures) md << "![" << f << "](" << f << ")\n\n";
  md << "Determinism: "
     << (!deterministic ? "**some repeated (scene, seed) pairs gave different plans.**"
         : repeated > 0 ? "every repeated (scene, seed) pair gave the same plan (" + std::to_string(repeated) + " repeats)."
                        : "no (scene, seed) pair was planned twice in these runs.")
     << "\n";
  return md.str();
}

std::string summary_json(const std::vector<RunRecord>& runs, const std::string& title) {
  nlohmann::json groups = nlohmann::json::array();
  for (const GroupSummary& g : summarize(runs)) {
    nlohmann::json j{{"label", g.label},          {"planner", g.planner},         {"objects", g.objects},
                     {"runs", g.runs},
                     {"planned", g.planned},      {"successes", g.successes},     {"success_rate", g.success_rate},
                     {"wilson_low", g.wilson_low}, {"wilson_high", g.wilson_high}, {"median_total", g.median_total},
                     {"q1_total", g.q1_total},    {"q3_total", g.q3_total},       {"mean_total", g.mean_total},
                     {"t_total", g.totals},         {"mean_task", g.mean_task},     {"mean_reasoning", g.mean_reasoning},
                     {"mean_motion", g.mean_motion}, {"mean_reachability", g.mean_reachability},
                     {"mean_spatial", g.mean_spatial}, {"mean_manipulation", g.mean_manipulation}};
    if (g.monitored > 0) j["monitored"] = {{"runs", g.monitored}, {"successes", g.monitored_successes}};
    if (auto p = paper_clutter_row(g.objects))
      j["paper"] = {{"success_htamp", p->success_htamp / 100}, {"success_ap1", p->success_ap1 / 100},
                    {"success_ap2", p->success_ap2 / 100},     {"time_htamp", p->time_htamp},
                    {"time_ap1", p->time_ap1},                 {"time_ap2", p->time_ap2},
                    {"reachability", p->reachability},         {"spatial", p->spatial},
                    {"manipulation", p->manipulation},         {"motion", p->motion}};
    groups.push_back(j);
  }
  return nlohmann::json{{"title", title}, {"groups", groups}}.dump(2) + "\n";
}

}  // namespace htamp::harness
