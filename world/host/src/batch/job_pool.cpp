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

void runChildren(std::vector<ChildJob>& jobs, int parallel,
                 const std::function<void(std::size_t, std::size_t, const ChildJob&)>& on_done) {
  const std::string exe = selfExecutable();
  const SignalScope signals;
  std::vector<Slot> slots(jobs.size());
  std::size_t next = 0, running = 0, done = 0;
  int interrupted = 0;
  auto limitOf = [](const ChildJob& j) {
    return std::isnan(j.time_limit_s) ? Clock::time_point::max()
                                      : Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                           std::chrono::duration<double>(j.time_limit_s));
  };
  while (done < jobs.size()) {
    while (!interrupted && running < static_cast<std::size_t>(std::max(parallel, 1)) && next < jobs.size()) {
      jobs[next].timed_out = jobs[next].interrupted = false;
      slots[next].deadline = limitOf(jobs[next]);
      slots[next].pid = spawn(exe, jobs[next], signals.old());
      ++next;
      ++running;
    }
    if (running == 0) break;  // interrupted before the rest started
    // Reap whatever has ended.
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
      for (std::size_t i = 0; i < jobs.size(); ++i)
        if (slots[i].pid == pid) {
          jobs[i].status = status;
          slots[i].pid = -1;
          --running;
          ++done;
          reaped = true;
          if (on_done) on_done(done, jobs.size(), jobs[i]);
        }
    }
    if (reaped) continue;
    // Kill the overdue; sleep until a child ends, a signal comes or the next deadline.
    const auto now = Clock::now();
    auto wake = now + std::chrono::milliseconds(200);
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      Slot& s = slots[i];
      if (s.pid < 0) continue;
      if (now >= s.deadline && !s.killed) {
        ::kill(s.pid, SIGKILL);
        s.killed = true;
        jobs[i].timed_out = !interrupted;
      }
      if (!s.killed) wake = std::min(wake, s.deadline);
    }
    const auto wait = std::max(wake - now, Clock::duration(std::chrono::milliseconds(1)));
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count();
    timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    siginfo_t info{};
    const int sig = sigtimedwait(&signals.watched(), &info, &ts);
    if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) {
      if (!interrupted) {
        interrupted = sig;
        const auto grace = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(kInterruptGrace));
        for (std::size_t i = 0; i < slots.size(); ++i)
          if (slots[i].pid > 0) {
            ::kill(slots[i].pid, sig);
            slots[i].deadline = std::min(slots[i].deadline, grace);
            jobs[i].interrupted = true;
          }
      }
    }
  }
  if (interrupted) throw Interrupted(interrupted);
}

}  // namespace pb::host
