#include "pushbench/host/batch/job_pool.hpp"

#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "pushbench/host/util/errors.hpp"

namespace pb::host {

namespace {

using Clock = std::chrono::steady_clock;

pid_t spawn(const std::string& exe, const ChildJob& job, const sigset_t& child_mask) {
  std::vector<char*> argv;
  const std::string argv0 = "pushbench";
  argv.push_back(const_cast<char*>(argv0.c_str()));
  for (const auto& a : job.args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t parent = ::getpid();
  const pid_t pid = fork();
  if (pid < 0) throw HostError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    // The child ends with the batch, however the batch ends (SIGKILL included):
    // no run goes on writing a folder nobody collects.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) _exit(127);  // the parent died before the line above
    pthread_sigmask(SIG_SETMASK, &child_mask, nullptr);
    const int fd = ::open(job.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// One running child.
struct Slot {
  pid_t pid = -1;
  Clock::time_point deadline = Clock::time_point::max();
  bool killed = false;
};

// Blocks the watched signals for the pool's lifetime and restores the mask.
class SignalScope {
 public:
  SignalScope() {
    sigemptyset(&watched_);
    for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&watched_, s);
    pthread_sigmask(SIG_BLOCK, &watched_, &old_);
  }
  ~SignalScope() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  const sigset_t& watched() const { return watched_; }
  const sigset_t& old() const { return old_; }

 private:
  sigset_t watched_, old_;
};

}  // namespace

Interrupted::Interrupted(int sig) : std::runtime_error("interrupted by " + signalName(sig)), signal(sig) {}

std::string selfExecutable() {
  char b[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", b, sizeof(b) - 1);
  if (n <= 0) throw HostError("/proc/self/exe: cannot find the pushbench executable");
  b[n] = '\0';
  return b;
}

namespace {

Clock::time_point deadlineIn(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// The jobs of one runChildren() call and their slots: start, reap, kill the overdue, wait, forward a signal.
class ChildPool {
 public:
  ChildPool(std::vector<ChildJob>& jobs, int parallel, const std::function<void(std::size_t, std::size_t, const ChildJob&)>& on_done)
      : jobs_(jobs), slots_(jobs.size()), parallel_(static_cast<std::size_t>(std::max(parallel, 1))), on_done_(on_done),
        exe_(selfExecutable()) {}

  // Runs every job (or, after a signal, the ones started); returns the signal, or 0.
  int run() {
    while (done_ < jobs_.size()) {
      startJobs();
      if (running_ == 0) break;  // interrupted before the rest started
      if (reap()) continue;
      waitForEvent(killOverdue());
    }
    return interrupted_;
  }

 private:
  void startJobs() {
    while (!interrupted_ && running_ < parallel_ && next_ < jobs_.size()) {
      ChildJob& job = jobs_[next_];
      job.timed_out = job.interrupted = false;
      slots_[next_].deadline = std::isnan(job.time_limit_s) ? Clock::time_point::max() : deadlineIn(job.time_limit_s);
      slots_[next_].pid = spawn(exe_, job, signals_.old());
      ++next_;
      ++running_;
    }
  }

  // Reaps whatever has ended; true if any.
  bool reap() {
    bool reaped = false;
    for (;;) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid == 0) break;
      if (pid < 0) {
        if (errno == EINTR) continue;
        if (errno == ECHILD) break;
        throw HostError(std::string("waitpid: ") + std::strerror(errno));
      }
      for (std::size_t i = 0; i < jobs_.size(); ++i)
        if (slots_[i].pid == pid) {
          jobs_[i].status = status;
          slots_[i].pid = -1;
          --running_;
          ++done_;
          reaped = true;
          if (on_done_) on_done_(done_, jobs_.size(), jobs_[i]);
        }
    }
    return reaped;
  }

  // Kills the overdue; returns when to wake at the latest (the next deadline, or 200 ms).
  Clock::time_point killOverdue() {
    const auto now = Clock::now();
    auto wake = now + std::chrono::milliseconds(200);
    for (std::size_t i = 0; i < jobs_.size(); ++i) {
      Slot& s = slots_[i];
      if (s.pid < 0) continue;
      if (now >= s.deadline && !s.killed) {
        ::kill(s.pid, SIGKILL);
        s.killed = true;
        jobs_[i].timed_out = !interrupted_;
      }
      if (!s.killed) wake = std::min(wake, s.deadline);
    }
    return wake;
  }

  // Sleeps until a child ends, a signal comes or `wake`; forwards SIGINT/SIGTERM/SIGHUP.
  void waitForEvent(Clock::time_point wake) {
    const auto wait = std::max(wake - Clock::now(), Clock::duration(std::chrono::milliseconds(1)));
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count();
    timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    siginfo_t info{};
    const int sig = sigtimedwait(&signals_.watched(), &info, &ts);
    if ((sig == SIGINT || sig == SIGTERM || sig == SIGHUP) && !interrupted_) forward(sig);
  }

  // The first stop signal goes to every running child, each then given kInterruptGrace to end.
  void forward(int sig) {
    interrupted_ = sig;
    const auto grace = deadlineIn(kInterruptGrace);
    for (std::size_t i = 0; i < slots_.size(); ++i)
      if (slots_[i].pid > 0) {
        ::kill(slots_[i].pid, sig);
        slots_[i].deadline = std::min(slots_[i].deadline, grace);
        jobs_[i].interrupted = true;
      }
  }

  std::vector<ChildJob>& jobs_;
  std::vector<Slot> slots_;
  const std::size_t parallel_;
  const std::function<void(std::size_t, std::size_t, const ChildJob&)>& on_done_;
  const std::string exe_;
  const SignalScope signals_;
  std::size_t next_ = 0, running_ = 0, done_ = 0;
  int interrupted_ = 0;
};

}  // namespace

void runChildren(std::vector<ChildJob>& jobs, int parallel,
                 const std::function<void(std::size_t, std::size_t, const ChildJob&)>& on_done) {
  if (const int sig = ChildPool(jobs, parallel, on_done).run(); sig != 0) throw Interrupted(sig);
}

}  // namespace pb::host
