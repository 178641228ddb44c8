// The sweep's progress: "[k/N] ok A, failed B, elapsed 1m05s, ETA 3m20s — last run". On a terminal one
// line updated in place; in a log one plain line per finished run. Heartbeats say what a long run is doing.
#pragma once

#include <iosfwd>
#include <string>

#include "core/stopwatch.h"
#include "harness/run_record.h"

namespace htamp::harness {

class SweepProgress {
 public:
  // `total` runs to do in this invocation; `terminal`: redraw one line instead of appending lines.
  SweepProgress(std::ostream* out, bool terminal, int total);

  void finished(const RunRecord& r);
  // "clutter-40/scene3/seed1: executing for 60 s".
  void heartbeat(const std::string& what);
  void note(const std::string& line);  // any other line (a warning, the interruption)
  void done();                         // ends the updating line

  static std::string clock(double seconds);  // "42s", "3m05s", "1h02m"

 private:
  std::string status() const;
  void print_status();

  std::ostream* out_;
  bool terminal_;
  int total_, finished_ = 0, ok_ = 0;
  std::string last_;
  Stopwatch watch_;
};

}  // namespace htamp::harness
