// What the campaign tests share: a scratch folder, the pushbench executable
// run with its output captured, a short campaign on the hanging Draco2, and
// interrupting a sweep or campaign while one of its child runs is in progress.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <thread>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pb_test {

namespace fs = std::filesystem;

inline const std::string kSrc = PB_SOURCE_DIR;
inline const std::string kExe = PB_PUSHBENCH;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("pb_campaign_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A short hanging-robot campaign with joint_pd: 2 grid values x 3 random draws.
inline std::string campaignText(const fs::path& out, const std::string& extra = "") {
  return "scenario: " + kSrc + "/scenarios/draco2_hang.yaml\n"
         "set: {duration: 0.2, metrics.window: [0.0, 0.2]}\n"
         "controllers:\n  - {plugin: joint_pd}\n  - {plugin: joint_pd, label: pd_soft, set: {controller.kp.lKnee: 100}}\n"
         "grid:\n  - {key: physics.friction, values: [0.5, 1.0]}\n"
         "random:\n  samples: 3\n  seed: 11\n  axes:\n"
         "    - {key: harness.stiffness, uniform: [20000, 40000]}\n"
         "timeout: 60\nout: " + out.string() + "\n" + extra;
}

inline int run(const std::vector<std::string>& args, std::string* output = nullptr) {
  std::string cmd = "'" + kExe + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char b[4096];
  while (std::fgets(b, sizeof b, p)) out += b;
  const int st = pclose(p);
  if (output) *output = out;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

// ---- child processes, read from /proc -------------------------------------------------------------

// The fields of /proc/PID/stat after the command name: state first, then the parent's pid. "" if gone.
inline std::string statFields(pid_t pid) {
  const std::string s = slurp("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t close = s.rfind(')');  // the command name may hold spaces and parentheses
  return close == std::string::npos || close + 2 >= s.size() ? std::string() : s.substr(close + 2);
}

// 'R', 'S', 'T' (stopped), 'Z' (ended, not reaped), ...; '\0' once the process is gone.
inline char processState(pid_t pid) {
  const std::string f = statFields(pid);
  return f.empty() ? '\0' : f[0];
}

inline std::vector<pid_t> childrenOf(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream f(statFields(static_cast<pid_t>(std::stol(name))));
    char state = 0;
    long ppid = 0;
    if (f >> state >> ppid && ppid == parent) out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

// The process has exec'd `pushbench run` (so its run.log, opened before the exec, exists).
inline bool isChildRun(pid_t pid) {
  const std::string cmd = slurp("/proc/" + std::to_string(pid) + "/cmdline");
  const std::size_t first = cmd.find('\0');
  return first != std::string::npos && cmd.compare(first + 1, 4, std::string("run\0", 4)) == 0;
}

// Signal `sig` is pending in the process (queued while it is stopped).
inline bool signalPending(pid_t pid, int sig) {
  std::istringstream in(slurp("/proc/" + std::to_string(pid) + "/status"));
  for (std::string line; std::getline(in, line);)
    if (line.rfind("ShdPnd:", 0) == 0 || line.rfind("SigPnd:", 0) == 0)
      if ((std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1u) return true;
  return false;
}

// Sends SIGINT to `parent` (a sweep or campaign, -j 1) once `ready()` holds, while
// one of its child runs is certainly in progress: a child that has started
// `pushbench run` is stopped first, so it cannot end on its own before the parent
// forwards the interrupt to it, and is continued once the forwarded signal is
// pending in it (a stopped process without a handler is ended by it at once).
// Polling the run folders alone cannot do this: the run seen in progress may end
// just before the signal, and the child started next may then be killed before it
// opened its run.log, leaving no interrupted run. Returns the interrupted child,
// -1 if none was found within 60 s (the parent is then not signalled).
inline pid_t interruptDuringAChildRun(pid_t parent, const std::function<bool()>& ready) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  auto pause = [] { std::this_thread::sleep_for(std::chrono::milliseconds(2)); };
  while (Clock::now() < deadline) {
    if (!ready()) {
      pause();
      continue;
    }
    for (const pid_t c : childrenOf(parent)) {
      if (!isChildRun(c) || ::kill(c, SIGSTOP) != 0) continue;
      char s;
      while ((s = processState(c)) != 'T' && s != 'Z' && s != '\0' && Clock::now() < deadline) pause();
      if (s != 'T') continue;  // it ended before the stop took hold
      ::kill(parent, SIGINT);
      while ((s = processState(c)) == 'T' && !signalPending(c, SIGINT) && Clock::now() < deadline) pause();
      ::kill(c, SIGCONT);
      return c;
    }
    pause();
  }
  return -1;
}

}  // namespace pb_test
