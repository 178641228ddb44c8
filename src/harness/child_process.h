// A piece of work in its own process, so that a crash, a hang or an exhausted memory ends that piece and
// not its caller: the child gets its own session and an address-space limit, dies with its parent and
// talks back through a pipe, one line per message; the parent enforces the wall-clock limit and learns
// how the child ended.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "core/sanitizer.h"
#include "core/stopwatch.h"

namespace htamp::harness {

// AddressSanitizer reserves terabytes of address space for its shadow memory: under it an address-space
// limit (RLIMIT_AS) leaves the child unable to start, so memory limits are not applied in such builds
// (kUnderAddressSanitizer, core/sanitizer.h).

struct ProcessLimits {
  double wall_seconds = 0;  // the parent kills the child after this long (0: no limit)
  long memory_mb = 0;       // RLIMIT_AS of the child (0: none; not applied under AddressSanitizer)
};

// Exit code of a child whose work ran out of memory (std::bad_alloc).
inline constexpr int kChildOutOfMemory = 3;
// Exit code of a child whose work threw anything else.
inline constexpr int kChildFailed = 4;

struct ProcessEnd {
  enum class How { Exited, Signalled, KilledAtLimit, KilledByParent };
  How how = How::Exited;
  int code = 0;                 // exit code, or the signal
  double wall_seconds = 0;
  double peak_rss_mb = 0;       // from the kernel's accounting of the child
};

// Writes one message line to the parent (from inside the child's work).
void send_to_parent(int fd, const std::string& line);

class ChildProcess {
 public:
  // Forks; the child runs work(fd) and exits 0 (kChildOutOfMemory / kChildFailed when it throws).
  // Call it from a single-threaded process. Throws std::runtime_error when fork or pipe fails.
  // Until restart_limit(), the wall-clock limit is `first_limit` s when positive.
  ChildProcess(const std::function<void(int fd)>& work, const ProcessLimits& limits, double first_limit = 0);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  int fd() const { return fd_; }           // read end of the pipe; -1 once the child closed it
  // Appends the complete lines that are available without blocking; false once the pipe is closed.
  bool read_lines(std::vector<std::string>& lines);
  double elapsed() const;
  // The wall-clock limit counts from now on (work before it, e.g. preparing the input, had `first_limit`).
  void restart_limit();
  bool over_limit() const;
  // Kills the child (and whatever it started), marking the end as at-limit or by the parent.
  void kill(bool at_limit);
  // Blocks until the child has ended.
  ProcessEnd wait();

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  ProcessLimits limits_;
  Stopwatch since_start_, since_limit_;
  double first_limit_ = 0;
  bool restarted_ = false;
  std::string partial_;
  ProcessEnd::How killed_ = ProcessEnd::How::Exited;
  bool reaped_ = false;
};

}  // namespace htamp::harness
