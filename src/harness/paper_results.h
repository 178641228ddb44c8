// The published numbers the reports are set beside: Akbari, Lagriffoul and Rosell, "Combined Heuristic
// Task and Motion Planning for Bi-manual Robots" (Autonomous Robots, 2019), §8.2, Tables 1 and 2 and the
// text on the Fig. 1 scene. Measured there on an Intel Core i7-4790U at 4.00 GHz; times in seconds.
// Ap1 is Srivastava et al. 2014, Ap2 Muhayyuddin et al. 2018.
#pragma once

#include <optional>

namespace htamp::harness {

struct PaperClutterRow {
  int objects;
  double success_ap1, success_ap2, success_htamp;  // percent
  double time_ap1, time_ap2, time_htamp;           // average planning time, s
  // Table 2: average total time of each reasoning kind, and of motion planning, s.
  double reachability, spatial, manipulation, motion;
};

// The row for clutter problems with `objects` objects (15, 20, ..., 40), if the paper has one.
std::optional<PaperClutterRow> paper_clutter_row(int objects);

// The Fig. 1 tray/shelf scene: a 33-action plan, success rate 96 % (§8.2, over 30 runs).
struct PaperTrayShelf {
  int plan_length = 33;
  double success = 96;  // percent
  int runs = 30;
};

}  // namespace htamp::harness
