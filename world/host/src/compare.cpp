// compare / sweep: child processes, result collection, tables and plots.
#include "pushbench/host/compare.hpp"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "pushbench/host/plugin.hpp"
#include "pushbench/host/scenario.hpp"
#include "pushbench/host/svg_plot.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

const char* kCompareHelp =
    "usage: pushbench compare SCENARIO --controller A --controller B [...] [--set KEY=VALUE ...] [--out DIR] [-j N]\n"
    "\n"
    "Runs every controller on the identical scenario, each in its own child process\n"
    "(a crash fails that run only), prints a table and writes into DIR (default\n"
    "runs/compare-<scenario>/): <controller>/ run folders, compare.csv, compare.md,\n"
    "com_x.svg, com_y.svg, com_z.svg, gains_<controller>.svg, force_estimate.svg.\n"
    "  -j N   runs at once (default 2)\n";

const char* kSweepHelp =
    "usage: pushbench sweep SCENARIO --set KEY=V1,V2,... [--set ...] --controller A [...] [--out DIR] [-j N]\n"
    "\n"
    "Runs the grid (every combination of the listed values, per controller) in parallel\n"
    "child processes. A --set with one value is a fixed override. The first swept key is\n"
    "the amplitude: per controller, the largest |value| (norm, for a vector) whose run\n"
    "completed is reported. Writes DIR (default runs/sweep-<scenario>/): sweep.csv, sweep.md.\n"
    "  -j N   runs at once (default 2)\n";

std::string selfExe() {
  char b[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", b, sizeof(b) - 1);
  if (n <= 0) throw HostError("/proc/self/exe: cannot find the pushbench executable");
  b[n] = '\0';
  return b;
}

std::string fmt(double v, const char* f = "%.4g") {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string sigName(int s) {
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

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

static pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw HostError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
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

void runChildren(std::vector<ChildRun>& jobs, const std::string& scenario, int parallel, bool verbose) {
  const std::string exe = selfExe();
  std::size_t next = 0, running = 0, done = 0;
  while (done < jobs.size()) {
    while (running < static_cast<std::size_t>(parallel) && next < jobs.size()) {
      ChildRun& j = jobs[next++];
      fs::create_directories(j.dir);
      std::vector<std::string> args = {"pushbench", "run", scenario, "--controller", j.controller,
                                       "--out", j.dir.string(), "--quiet"};
      for (const auto& s : j.sets) {
        args.push_back("--set");
        args.push_back(s);
      }
      j.pid = spawn(exe, args, j.dir / "run.log");
      ++running;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw HostError(std::string("waitpid: ") + std::strerror(errno));
    }
    for (auto& j : jobs)
      if (j.pid == pid) {
        j.status = status;
        j.pid = -1;
        --running;
        ++done;
        if (verbose) std::fprintf(stderr, "  [%zu/%zu] %s done\n", done, jobs.size(), j.label.c_str());
      }
  }
}

static double num(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return NAN;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return NAN;
  }
}

void collectChild(ChildRun& j) {
  const std::string log = slurp(j.dir / "run.log");
  auto lastLine = [&]() {
    std::string s = log;
    while (!s.empty() && s.back() == '\n') s.pop_back();
    const std::size_t nl = s.rfind('\n');
    return nl == std::string::npos ? s : s.substr(nl + 1);
  };
  try {
    const YAML::Node s = YAML::LoadFile((j.dir / "summary.json").string());
    j.outcome = s["outcome"].as<std::string>();
    j.reason = s["reason"].as<std::string>();
    j.name = s["controller"]["name"].as<std::string>();
    j.end_time = num(s["end_time"]);
    j.iae = num(s["metrics"]["iae"]);
    j.d_max = num(s["metrics"]["d_max_com"]);
    j.peak = num(s["metrics"]["peak_com_deviation"]);
    j.settling = num(s["metrics"]["settling_time"]);
    j.rms = num(s["metrics"]["com_error_rms"]);
    j.tick_median = num(s["timings"]["controller_tick_median_us"]);
    j.tick_p99 = num(s["timings"]["controller_tick_p99_us"]);
    j.clamps = static_cast<long>(num(s["clamps_total"]));
  } catch (const std::exception&) {
    j.outcome = "failed";
    j.reason = lastLine();  // bad input: the child's one-line error
  }
  if (WIFSIGNALED(j.status)) {
    // The child's crash handler printed the time; fall back to the last log row.
    j.outcome = "crashed";
    const std::string line = lastLine();
    std::string when;
    const std::size_t at = line.find(" at t=");
    if (at != std::string::npos) when = line.substr(at + 1, line.find(' ', at + 6) - at - 1);
    j.reason = "killed by " + sigName(WTERMSIG(j.status)) + (when.empty() ? "" : " " + when + " s");
    j.end_time = when.empty() ? NAN : std::strtod(line.c_str() + at + 6, nullptr);  // after " at t="
  } else if (WIFEXITED(j.status) && WEXITSTATUS(j.status) == 2 && j.reason.find("did not finish") != std::string::npos) {
    j.reason = lastLine();
  }
}

namespace {

struct Log {
  std::vector<std::string> header;
  std::vector<std::vector<double>> cols;
  const std::vector<double>* col(const std::string& name) const {
    auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? nullptr : &cols[static_cast<std::size_t>(it - header.begin())];
  }
};

Log readLog(const fs::path& p) {
  Log l;
  std::ifstream in(p);
  std::string line, cell;
  if (!std::getline(in, line)) return l;
  std::stringstream hs(line);
  while (std::getline(hs, cell, ',')) l.header.push_back(cell);
  l.cols.resize(l.header.size());
  while (std::getline(in, line)) {
    std::size_t i = 0;
    const char* p = line.c_str();
    while (*p && i < l.cols.size()) {
      char* end = nullptr;
      l.cols[i++].push_back(std::strtod(p, &end));
      p = *end == ',' ? end + 1 : end;
    }
    for (; i < l.cols.size(); ++i) l.cols[i].push_back(NAN);  // a truncated last row
  }
  return l;
}

void writeText(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  if (!out) throw HostError(p.string() + ": cannot write");
  out << s;
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

struct Common {
  std::string scenario, out;
  std::vector<std::string> controllers, sets;
  int parallel = 2;
};

Common parseArgs(int argc, char** argv, const char* help, bool& show_help) {
  Common c;
  show_help = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + ": needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(help, stdout);
      show_help = true;
      return c;
    } else if (a == "--controller") {
      c.controllers.push_back(value());
    } else if (a == "--set") {
      c.sets.push_back(value());
    } else if (a == "--out") {
      c.out = value();
    } else if (a == "-j") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end || n < 1 || n > 64) throw UsageError("-j: must be an integer in [1, 64], got '" + v + "'");
      c.parallel = static_cast<int>(n);
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "'");
    } else if (c.scenario.empty()) {
      c.scenario = a;
    } else {
      throw UsageError("unexpected argument '" + a + "'");
    }
  }
  if (c.scenario.empty()) throw UsageError("missing SCENARIO");
  if (c.controllers.empty()) throw UsageError("missing --controller");
  return c;
}

}  // namespace

std::string controllerLabel(const std::string& controller) {
  std::string s = fs::path(controller).stem().string();
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
  return s.empty() ? "controller" : s;
}

std::vector<std::string> splitValues(const std::string& list) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char ch : list) {
    if (quote) {
      if (ch == quote) quote = 0;
    } else if (ch == '"' || ch == '\'') {
      quote = ch;
    } else if (ch == '[' || ch == '{') {
      ++depth;
    } else if (ch == ']' || ch == '}') {
      --depth;
    } else if (ch == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += ch;
  }
  out.push_back(cur);
  return out;
}

int compareCommand(int argc, char** argv) {
  bool help = false;
  Common c = parseArgs(argc, argv, kCompareHelp, help);
  if (help) return 0;
  // Validate once here: bad input is reported once, not per child.
  const Scenario sc = loadScenario(c.scenario, c.sets);
  for (const auto& ctrl : c.controllers) Plugin::load(resolveController(ctrl));
  const fs::path out = c.out.empty() ? fs::path("runs") / ("compare-" + sc.name) : fs::path(c.out);
  fs::create_directories(out);

  std::vector<ChildRun> jobs;
  std::map<std::string, int> seen;
  for (const auto& ctrl : c.controllers) {
    ChildRun j;
    j.controller = ctrl;
    j.label = controllerLabel(ctrl);
    if (seen[j.label]++) j.label += "_" + std::to_string(seen[j.label]);
    j.sets = c.sets;
    j.dir = out / j.label;
    jobs.push_back(j);
  }
  runChildren(jobs, c.scenario, c.parallel, false);
  for (auto& j : jobs) collectChild(j);

  // Table: stdout, compare.md, compare.csv.
  std::string md = "# " + sc.name + ": " + std::to_string(jobs.size()) + " controllers\n\n";
  md += "Metrics window [" + fmt(sc.metrics.t0) + ", " + fmt(sc.metrics.t1) + "] s, settling band " +
        fmt(sc.metrics.settling_band) + " m.\n\n";
  md += "| controller | outcome | end [s] | IAE [m s] | d_max CoM [m] | peak dev [m] | settling [s] | CoM RMS [m] | tick median [us] | tick p99 [us] | clamps | reason |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string csv = "controller,outcome,end_time,iae,d_max_com,peak_com_deviation,settling_time,com_error_rms,tick_median_us,tick_p99_us,clamps,reason\n";
  std::printf("%-16s %-9s %8s %11s %11s %11s %9s %9s  %s\n", "controller", "outcome", "end[s]", "IAE[m s]", "d_max[m]",
              "peak[m]", "settle[s]", "tick[us]", "reason");
  bool any_failed = false;
  for (const auto& j : jobs) {
    any_failed |= j.outcome == "failed" || j.outcome == "crashed";
    std::printf("%-16s %-9s %8s %11s %11s %11s %9s %9s  %s\n", j.label.c_str(), j.outcome.c_str(), fmt(j.end_time, "%.3f").c_str(),
                fmt(j.iae).c_str(), fmt(j.d_max).c_str(), fmt(j.peak).c_str(), fmt(j.settling).c_str(),
                fmt(j.tick_median).c_str(), j.reason.c_str());
    md += "| " + j.label + " | " + j.outcome + " | " + fmt(j.end_time, "%.3f") + " | " + fmt(j.iae) + " | " + fmt(j.d_max) +
          " | " + fmt(j.peak) + " | " + fmt(j.settling) + " | " + fmt(j.rms) + " | " + fmt(j.tick_median) + " | " +
          fmt(j.tick_p99) + " | " + std::to_string(j.clamps) + " | " + j.reason + " |\n";
    csv += csvCell(j.label) + "," + j.outcome + "," + fmt(j.end_time, "%.17g") + "," + fmt(j.iae, "%.17g") + "," +
           fmt(j.d_max, "%.17g") + "," + fmt(j.peak, "%.17g") + "," + fmt(j.settling, "%.17g") + "," + fmt(j.rms, "%.17g") +
           "," + fmt(j.tick_median, "%.17g") + "," + fmt(j.tick_p99, "%.17g") + "," + std::to_string(j.clamps) + "," +
           csvCell(j.reason) + "\n";
  }

  // Plots from the logs: CoM per axis, gains per controller, estimated vs true force.
  std::vector<Log> logs;
  for (const auto& j : jobs) logs.push_back(readLog(j.dir / "log.csv"));
  md += "\n";
  std::vector<Band> pushes;
  for (const auto& d : sc.disturbances) pushes.push_back({d.start, d.start + d.duration});
  for (const char* axis : {"y", "x", "z"}) {
    std::vector<Series> ss;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const auto* t = logs[i].col("time");
      const auto* v = logs[i].col(std::string("com.") + axis);
      if (t && v) ss.push_back({jobs[i].label, *t, *v, false});
      const auto* d = logs[i].col(std::string("tm.com.des.") + axis);
      if (t && d) ss.push_back({jobs[i].label + " desired", *t, *d, true});
    }
    const std::string file = std::string("com_") + axis + ".svg";
    const std::string svg = svgPlot("CoM " + std::string(axis) + " - " + sc.name, "time [s]", std::string("CoM ") + axis + " [m]", ss, pushes);
    if (svg.empty()) continue;
    writeText(out / file, svg);
    md += "![CoM " + std::string(axis) + "](" + file + ")\n\n";
  }
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    std::vector<Series> ss;
    const auto* t = logs[i].col("time");
    for (std::size_t k = 0; t && k < logs[i].header.size(); ++k)
      if (logs[i].header[k].rfind("tm.gain.", 0) == 0) ss.push_back({logs[i].header[k].substr(3), *t, logs[i].cols[k], false});
    const std::string file = "gains_" + jobs[i].label + ".svg";
    const std::string svg = svgPlot("gains - " + jobs[i].label, "time [s]", "gain", ss, pushes);
    if (svg.empty()) continue;
    writeText(out / file, svg);
    md += "![gains " + jobs[i].label + "](" + file + ")\n\n";
  }
  {
    std::vector<Series> ss;
    bool any_est = false;  // without an estimate there is nothing to compare
    for (const char* axis : {"x", "y", "z"}) {
      // True applied force: the sum of the disturbance columns (same in every run).
      for (std::size_t i = 0; i < jobs.size(); ++i) {
        const auto* t = logs[i].col("time");
        if (!t) continue;
        std::vector<double> sum(t->size(), 0.0);
        bool any = false;
        for (std::size_t k = 0; k < logs[i].header.size(); ++k) {
          const std::string& h = logs[i].header[k];
          if (h.rfind("dist.", 0) == 0 && h.size() > 8 && h.compare(h.size() - 8, 8, std::string(".force.") + axis) == 0) {
            for (std::size_t r = 0; r < sum.size(); ++r) sum[r] += logs[i].cols[k][r];
            any = true;
          }
        }
        const auto* est = logs[i].col(std::string("tm.est.force.") + axis);
        if (est) ss.push_back({jobs[i].label + " est " + axis, *t, *est, false});
        any_est |= est != nullptr;
        if (any && i == 0) ss.push_back({std::string("true ") + axis, *t, sum, true});
      }
    }
    // While the harness holds the robot the estimate contains the harness force (it is an
    // external force too): plot from half a second after the release.
    const double t_from = sc.harness.enabled && std::isfinite(sc.harness.release_time) ? sc.harness.release_time + 0.5 : 0.0;
    for (Series& s : ss) {
      std::size_t k = 0;
      while (k < s.x.size() && s.x[k] < t_from) ++k;
      s.x.erase(s.x.begin(), s.x.begin() + k);
      s.y.erase(s.y.begin(), s.y.begin() + k);
    }
    const std::string svg =
        any_est ? svgPlot("external force: estimated vs true - " + sc.name, "time [s]", "force [N]", ss, pushes) : "";
    if (!svg.empty()) {
      writeText(out / "force_estimate.svg", svg);
      md += "![force estimate](force_estimate.svg)\n";
    }
  }
  writeText(out / "compare.md", md);
  writeText(out / "compare.csv", csv);
  std::printf("written: %s/{compare.md, compare.csv, *.svg}\n", out.string().c_str());
  return any_failed ? 1 : 0;
}

int sweepCommand(int argc, char** argv) {
  bool help = false;
  Common c = parseArgs(argc, argv, kSweepHelp, help);
  if (help) return 0;
  // Split the --set lists; fixed (single-value) ones apply to every run.
  std::vector<std::string> keys, fixed;
  std::vector<std::vector<std::string>> values;
  for (const auto& s : c.sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set " + s + ": expected KEY=V1,V2,...");
    const auto vals = splitValues(s.substr(eq + 1));
    if (vals.size() == 1) {
      fixed.push_back(s);
    } else {
      keys.push_back(s.substr(0, eq));
      values.push_back(vals);
    }
  }
  if (keys.empty()) throw UsageError("sweep: no --set KEY=V1,V2,... with more than one value");
  // The grid, validated point by point before anything runs.
  std::vector<std::vector<std::size_t>> grid = {{}};
  for (const auto& v : values) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& g : grid)
      for (std::size_t i = 0; i < v.size(); ++i) {
        auto h = g;
        h.push_back(i);
        next.push_back(h);
      }
    grid = next;
  }
  auto setsOf = [&](const std::vector<std::size_t>& g) {
    std::vector<std::string> s = fixed;
    for (std::size_t k = 0; k < keys.size(); ++k) s.push_back(keys[k] + "=" + values[k][g[k]]);
    return s;
  };
  const Scenario sc = loadScenario(c.scenario, fixed);
  for (const auto& g : grid) loadScenario(c.scenario, setsOf(g));
  for (const auto& ctrl : c.controllers) Plugin::load(resolveController(ctrl));
  const fs::path out = c.out.empty() ? fs::path("runs") / ("sweep-" + sc.name) : fs::path(c.out);
  fs::create_directories(out);

  // Amplitude of a grid point: |value| of the first swept key (norm of a vector).
  auto amplitude = [&](const std::vector<std::size_t>& g) {
    try {
      const YAML::Node n = YAML::Load(values[0][g[0]]);
      if (n.IsScalar()) return std::abs(n.as<double>());
      if (n.IsSequence()) {
        double s = 0;
        for (const auto& e : n) s += e.as<double>() * e.as<double>();
        return std::sqrt(s);
      }
    } catch (const YAML::Exception&) {
    }
    return static_cast<double>(NAN);
  };

  std::vector<ChildRun> jobs;
  std::vector<std::size_t> point_of;
  std::map<std::string, int> seen;
  for (const auto& ctrl : c.controllers) {
    std::string label = controllerLabel(ctrl);
    if (seen[label]++) label += "_" + std::to_string(seen[label]);
    for (std::size_t p = 0; p < grid.size(); ++p) {
      ChildRun j;
      j.controller = ctrl;
      j.label = label;
      j.sets = setsOf(grid[p]);
      j.dir = out / label / ("run" + std::to_string(p));
      jobs.push_back(j);
      point_of.push_back(p);
    }
  }
  std::fprintf(stderr, "sweep: %zu runs (%zu points x %zu controllers), %d at once\n", jobs.size(), grid.size(),
               c.controllers.size(), c.parallel);
  runChildren(jobs, c.scenario, c.parallel, true);
  for (auto& j : jobs) collectChild(j);

  std::string csv = "controller,run";
  for (const auto& k : keys) csv += "," + csvCell(k);
  csv += ",amplitude,outcome,end_time,iae,d_max_com,peak_com_deviation,settling_time,com_error_rms,tick_median_us,clamps,reason\n";
  std::string md = "# sweep of " + sc.name + "\n\nSwept: ";
  for (std::size_t k = 0; k < keys.size(); ++k) md += (k ? ", " : "") + std::string("`") + keys[k] + "`";
  md += " (amplitude = |" + keys[0] + "|).\n\n| controller | largest amplitude survived | runs survived |\n|---|---|---|\n";
  std::map<std::string, std::pair<double, int>> best;  // label -> (max amplitude completed, count)
  std::vector<std::string> order;
  bool any_failed = false;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const ChildRun& j = jobs[i];
    const double a = amplitude(grid[point_of[i]]);
    if (!best.count(j.label)) {
      best[j.label] = {NAN, 0};
      order.push_back(j.label);
    }
    if (j.outcome == "completed") {
      auto& b = best[j.label];
      b.first = std::isnan(b.first) ? a : std::max(b.first, a);
      ++b.second;
    }
    any_failed |= j.outcome == "failed" || j.outcome == "crashed";
    csv += csvCell(j.label) + ",run" + std::to_string(point_of[i]);
    for (std::size_t k = 0; k < keys.size(); ++k) csv += "," + csvCell(values[k][grid[point_of[i]][k]]);
    csv += "," + fmt(a, "%.17g") + "," + j.outcome + "," + fmt(j.end_time, "%.17g") + "," + fmt(j.iae, "%.17g") + "," +
           fmt(j.d_max, "%.17g") + "," + fmt(j.peak, "%.17g") + "," + fmt(j.settling, "%.17g") + "," + fmt(j.rms, "%.17g") +
           "," + fmt(j.tick_median, "%.17g") + "," + std::to_string(j.clamps) + "," + csvCell(j.reason) + "\n";
  }
  std::printf("%-16s %28s %14s\n", "controller", "largest amplitude survived", "runs survived");
  for (const auto& l : order) {
    const auto& b = best[l];
    const std::string runs = std::to_string(b.second) + "/" + std::to_string(grid.size());
    std::printf("%-16s %28s %14s\n", l.c_str(), fmt(b.first).c_str(), runs.c_str());
    md += "| " + l + " | " + fmt(b.first) + " | " + runs + " |\n";
  }
  md += "\n| controller | run |";
  for (const auto& k : keys) md += " " + k + " |";
  md += " outcome | end [s] | IAE [m s] | d_max [m] | settling [s] | reason |\n|---|---|";
  for (std::size_t k = 0; k < keys.size(); ++k) md += "---|";
  md += "---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const ChildRun& j = jobs[i];
    md += "| " + j.label + " | run" + std::to_string(point_of[i]) + " |";
    for (std::size_t k = 0; k < keys.size(); ++k) md += " `" + values[k][grid[point_of[i]][k]] + "` |";
    md += " " + j.outcome + " | " + fmt(j.end_time, "%.3f") + " | " + fmt(j.iae) + " | " + fmt(j.d_max) + " | " +
          fmt(j.settling) + " | " + j.reason + " |\n";
  }
  // Plots over the amplitude: peak CoM deviation and end time (a fall ends early), per controller.
  md += "\n";
  for (const auto& [file, metric] : {std::pair<std::string, std::string>{"sweep_peak_deviation.svg", "peak CoM deviation [m]"},
                                     {"sweep_end_time.svg", "end time [s]"}}) {
    std::vector<Series> ss;
    for (const auto& l : order) {
      std::vector<std::pair<double, double>> pts;
      for (std::size_t i = 0; i < jobs.size(); ++i)
        if (jobs[i].label == l)
          pts.push_back({amplitude(grid[point_of[i]]), file == "sweep_end_time.svg" ? jobs[i].end_time : jobs[i].peak});
      std::sort(pts.begin(), pts.end());
      Series s{l, {}, {}, false, true};
      for (const auto& p : pts) {
        s.x.push_back(p.first);
        s.y.push_back(p.second);
      }
      ss.push_back(s);
    }
    const std::string svg = svgPlot(metric + " - " + sc.name, "amplitude |" + keys[0] + "|", metric, ss);
    if (svg.empty()) continue;
    writeText(out / file, svg);
    md += "![" + metric + "](" + file + ")\n\n";
  }
  writeText(out / "sweep.csv", csv);
  writeText(out / "sweep.md", md);
  std::printf("written: %s/{sweep.md, sweep.csv, *.svg}\n", out.string().c_str());
  return any_failed ? 1 : 0;
}

}  // namespace pb::host
