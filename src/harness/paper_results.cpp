#include "harness/paper_results.h"

namespace htamp::harness {

std::optional<PaperClutterRow> paper_clutter_row(int objects) {
  // Table 1 (success %, average planning time) and Table 2 (reasoning and motion times) of the paper.
  static const PaperClutterRow rows[] = {
      {15, 100, 100, 100, 32, 9.1, 10.1, 0.80, 0.11, 1.01, 5.74},
      {20, 94, 100, 100, 57, 16.7, 11.8, 1.12, 0.21, 1.90, 6.41},
      {25, 90, 96, 100, 69, 26, 15.3, 1.45, 0.32, 2.45, 8.42},
      {30, 84, 90, 100, 77, 41.2, 18.2, 1.59, 0.49, 3.60, 10.63},
      {35, 67, 73, 95, 41, 49.6, 19.3, 2.17, 0.71, 3.95, 9.81},
      {40, 63, 60, 95, 68, 71.6, 21.8, 3.07, 1.05, 5.17, 10.10},
  };
  for (const PaperClutterRow& r : rows)
    if (r.objects == objects) return r;
  return std::nullopt;
}

}  // namespace htamp::harness
