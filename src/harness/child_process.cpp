#include "harness/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <stdexcept>

namespace htamp::harness {

void send_to_parent(int fd, const std::string& line) {
  std::string text = line;
  if (text.empty() || text.back() != '\n') text += '\n';
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(kChildFailed);  // the parent is gone
    done += static_cast<size_t>(n);
  }
}

ChildProcess::ChildProcess(const std::function<void(int fd)>& work, const ProcessLimits& limits, double first_limit)
    : limits_(limits), first_limit_(first_limit) {
  int p[2];
  if (::pipe(p) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t parent = ::getpid();
  since_start_.restart();
  since_limit_.restart();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(p[0]);
    ::close(p[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid_ == 0) {
    ::close(p[0]);
    // Its own session: no terminal signals (the sweep decides what Ctrl-C means), one process group to kill,
    // and, where the kernel groups scheduling by session (autogroup), a share of the CPU of its own, as a
    // run started from its own shell would have. Killed with the parent.
    ::setsid();
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) _exit(kChildFailed);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    if (limits.memory_mb > 0 && !kUnderAddressSanitizer) {
      rlimit r{};
      r.rlim_cur = r.rlim_max = static_cast<rlim_t>(limits.memory_mb) * 1024 * 1024;
      ::setrlimit(RLIMIT_AS, &r);
    }
    int code = 0;
    try {
      work(p[1]);
    } catch (const std::bad_alloc&) {
      code = kChildOutOfMemory;
    } catch (...) {
      code = kChildFailed;
    }
    ::close(p[1]);
    _exit(code);  // no atexit handlers or static destructors of the parent's state
  }
  ::close(p[1]);
  fd_ = p[0];
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
}

ChildProcess::~ChildProcess() {
  if (!reaped_) {
    kill(false);
    wait();
  }
  if (fd_ >= 0) ::close(fd_);
}

bool ChildProcess::read_lines(std::vector<std::string>& lines) {
  if (fd_ < 0) return false;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      partial_.append(buf, static_cast<size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    ::close(fd_);  // end of file (or an error): the child is done writing
    fd_ = -1;
    break;
  }
  size_t at;
  while ((at = partial_.find('\n')) != std::string::npos) {
    lines.push_back(partial_.substr(0, at));
    partial_.erase(0, at + 1);
  }
  return fd_ >= 0;
}

double ChildProcess::elapsed() const {
  return since_start_.seconds();
}

void ChildProcess::restart_limit() {
  since_limit_.restart();
  restarted_ = true;
}

bool ChildProcess::over_limit() const {
  const double limit = restarted_ || first_limit_ <= 0 ? limits_.wall_seconds : first_limit_;
  return limit > 0 && since_limit_.seconds() > limit;
}

void ChildProcess::kill(bool at_limit) {
  if (reaped_) return;
  if (killed_ == ProcessEnd::How::Exited)
    killed_ = at_limit ? ProcessEnd::How::KilledAtLimit : ProcessEnd::How::KilledByParent;
  ::kill(-pid_, SIGKILL);
  ::kill(pid_, SIGKILL);
}

ProcessEnd ChildProcess::wait() {
  ProcessEnd end;
  int status = 0;
  rusage usage{};
  while (::wait4(pid_, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  reaped_ = true;
  end.wall_seconds = elapsed();
  end.peak_rss_mb = usage.ru_maxrss / 1024.0;
  if (killed_ != ProcessEnd::How::Exited) {
    end.how = killed_;
    end.code = SIGKILL;
  } else if (WIFSIGNALED(status)) {
    end.how = ProcessEnd::How::Signalled;
    end.code = WTERMSIG(status);
  } else {
    end.code = WEXITSTATUS(status);
  }
  return end;
}

}  // namespace htamp::harness
