#include "pushbench/host/job_pool.hpp"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "pushbench/host/errors.hpp"

namespace pb::host {

namespace {

pid_t spawn(const std::string& exe, const ChildJob& job) {
  std::vector<char*> argv;
  const std::string argv0 = "pushbench";
  argv.push_back(const_cast<char*>(argv0.c_str()));
  for (const auto& a : job.args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw HostError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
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

}  // namespace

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
  std::vector<pid_t> pids(jobs.size(), -1);
  std::size_t next = 0, running = 0, done = 0;
  while (done < jobs.size()) {
    while (running < static_cast<std::size_t>(parallel) && next < jobs.size()) {
      pids[next] = spawn(exe, jobs[next]);
      ++next;
      ++running;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw HostError(std::string("waitpid: ") + std::strerror(errno));
    }
    for (std::size_t i = 0; i < jobs.size(); ++i)
      if (pids[i] == pid) {
        jobs[i].status = status;
        pids[i] = -1;
        --running;
        ++done;
        if (on_done) on_done(done, jobs.size(), jobs[i]);
      }
  }
}

std::string signalName(int s) {
  switch (s) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(s);
  }
}

}  // namespace pb::host
