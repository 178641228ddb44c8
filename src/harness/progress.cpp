#include "harness/progress.h"

#include <cstdio>
#include <ostream>

namespace htamp::harness {

SweepProgress::SweepProgress(std::ostream* out, bool terminal, int total)
    : out_(out), terminal_(terminal), total_(total) {}

std::string SweepProgress::clock(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t < 60) std::snprintf(buf, sizeof buf, "%lds", t);
  else if (t < 3600) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  return buf;
}

std::string SweepProgress::status() const {
  const double elapsed = watch_.seconds();
  char head[160];
  std::snprintf(head, sizeof head, "[%d/%d] ok %d, failed %d, elapsed %s", finished_, total_, ok_, finished_ - ok_,
                clock(elapsed).c_str());
  std::string s = head;
  if (finished_ > 0 && finished_ < total_) {
    s += ", ETA ";
    s += clock(elapsed / finished_ * (total_ - finished_));
  }
  if (!last_.empty()) {
    s += " — ";
    s += last_;
  }
  return s;
}

void SweepProgress::print_status() {
  if (!out_) return;
  if (terminal_) *out_ << "\r\033[K" << status() << std::flush;
  else *out_ << status() << std::endl;
}

void SweepProgress::finished(const RunRecord& r) {
  ++finished_;
  ok_ += r.success;
  last_ = r.run_id + ": " + r.planner + ", physics " + r.physics + ", " + clock(r.t_wall);
  if (!r.message.empty()) {
    last_ += " (";
    last_ += r.message.substr(0, 160);
    last_ += ")";
  }
  print_status();
}

void SweepProgress::note(const std::string& line) {
  if (!out_) return;
  if (terminal_) {
    *out_ << "\r\033[K" << line << "\n";
    if (finished_ > 0) *out_ << status() << std::flush;
  } else {
    *out_ << line << std::endl;
  }
}

void SweepProgress::heartbeat(const std::string& what) { note("  ... " + what); }

void SweepProgress::done() {
  if (out_ && terminal_ && finished_ > 0) *out_ << "\n" << std::flush;
}

}  // namespace htamp::harness
