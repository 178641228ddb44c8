// A report folder: report.md, summary.json (what the figures show) and the figures beside them — success
// rate against N with 95 % Wilson intervals, planning time against N (median, quartiles), where the time
// goes (the paper's Table 2) as stacked bars — drawn as PNG and SVG by matplotlib (plot_report.py).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "harness/run_record.h"

namespace htamp::harness {

// The figure files plot_report.py draws (PNG and SVG of each).
const std::vector<std::string>& figure_names();

// Writes report.md, summary.json and the figures into `dir`. When the figures cannot be drawn (no python3
// or matplotlib) the report says so and `log` gets the reason; the tables are written all the same.
// Returns whether the figures were drawn.
bool write_report_files(const std::string& dir, const std::vector<RunRecord>& runs, const std::string& title,
                        std::ostream* log, bool times = true);

}  // namespace htamp::harness
