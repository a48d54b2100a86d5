// Fault injection: every way a plugin can misbehave ends as a result with the
// right exit code, a message naming the fault, the log rows before it kept,
// and a summary.json that says what happened; compare/sweep around such
// plugins finish in bounded time and never report a stale or foreign record.
// Also the bounds on scenarios and input files (docs/reliability.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "pushbench/host/record/log_reader.hpp"
#include "pushbench/host/batch/compare.hpp"
#include "pushbench/host/record/run_folder.hpp"
#include "pushbench/host/record/run_record.hpp"
#include "pushbench/host/run/runner.hpp"
#include "pushbench/host/util/sanitizers.hpp"
#include "pushbench/host/scenario/scenario.hpp"
#include "pushbench/world/input_file.hpp"
#include "pushbench/world/world.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kHang = std::string(PB_SOURCE_DIR) + "/scenarios/draco2_hang.yaml";

const pbtest::Scratch kScratch(PB_FAULT_WORK_DIR, "");
fs::path outDir(const std::string& name) { return kScratch.fresh(name); }

std::string fault(const std::string& kind) { return std::string(PB_FAULT_PLUGIN_DIR) + "/fault_" + kind + ".so"; }
std::string testPlugin(const std::string& kind) { return std::string(PB_TEST_PLUGIN_DIR) + "/pbtest_" + kind + ".so"; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Rows of the run folder's log (0 if it has none or it cannot be read).
std::size_t logRows(const fs::path& run_dir) {
  try {
    return pb::host::openRunLog(run_dir)->rows();
  } catch (const std::exception&) {
    return 0;
  }
}

struct Proc {
  pid_t pid = -1;
  int status = -1;
  double seconds = 0;
  std::string err, out;
  fs::path err_file, out_file;
  Clock::time_point t0;
  int code() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
};

// Starts `pushbench ARGS...` without a shell, in `cwd` if given; stdout and stderr to files.
Proc start(const std::vector<std::string>& args, const std::string& name, const fs::path& cwd = {}) {
  Proc p;
  p.err_file = outDir(name + ".stderr");
  p.out_file = outDir(name + ".stdout");
  p.t0 = Clock::now();
  p.pid = fork();
  if (p.pid == 0) {
    const rlimit no_core{0, 0};  // a crash test must not leave a core file behind
    setrlimit(RLIMIT_CORE, &no_core);
    const int err = ::open(p.err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int out = ::open(p.out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(err, STDERR_FILENO);
    dup2(out, STDOUT_FILENO);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) _exit(126);
    std::vector<char*> argv{const_cast<char*>(PB_PUSHBENCH)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(PB_PUSHBENCH, argv.data());
    _exit(127);
  }
  return p;
}

// Waits at most `limit` s (then kills it: the test fails on the time anyway).
void finish(Proc& p, double limit = 60) {
  while (true) {
    const pid_t r = waitpid(p.pid, &p.status, WNOHANG);
    if (r == p.pid) break;
    if (std::chrono::duration<double>(Clock::now() - p.t0).count() > limit) {
      ::kill(p.pid, SIGKILL);
      waitpid(p.pid, &p.status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  p.seconds = std::chrono::duration<double>(Clock::now() - p.t0).count();
  p.err = slurp(p.err_file);
  p.out = slurp(p.out_file);
}

Proc pushbench(const std::vector<std::string>& args, const std::string& name, double limit = 60, const fs::path& cwd = {}) {
  Proc p = start(args, name, cwd);
  finish(p, limit);
  return p;
}

std::vector<std::string> runArgs(const std::string& controller, const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {"run", kHang, "--controller", controller, "--out", out.string(), "--quiet",
                                "--set", "duration=0.05"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

pb::host::RunResult record(const fs::path& out) { return pb::host::readRunRecord((out / "summary.json").string()); }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Processes whose command line mentions `needle` (to find leftover children).
std::vector<pid_t> pidsMentioning(const std::string& needle) {
  std::vector<pid_t> pids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = slurp(e.path() / "cmdline");
    for (char& c : cmd)
      if (c == '\0') c = ' ';
    if (contains(cmd, needle) && std::to_string(::getpid()) != pid) pids.push_back(static_cast<pid_t>(std::stol(pid)));
  }
  return pids;
}
int processesMentioning(const std::string& needle) { return static_cast<int>(pidsMentioning(needle).size()); }

// On a failed check: the processes a test left behind, ended by their pids.
void killLeftovers(const std::string& needle) {
  for (int i = 0; i < 100 && processesMentioning(needle) > 0; ++i) {
    for (pid_t pid : pidsMentioning(needle)) ::kill(pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

// ---- D3: runs that never end, or end too slowly -------------------------

TEST(Fault, EndlessStepEndsAtTheWallClockLimitWithItsLogAndSummary) {
  const fs::path out = outDir("loop");
  const Proc p = pushbench(runArgs(fault("loop"), out, {"--time-limit", "1"}), "loop");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_LT(p.seconds, 15.0);
  EXPECT_TRUE(contains(p.err, "pushbench: run failed: wall-clock limit of 1 s exceeded (--time-limit) at t=0.010 s")) << p.err;
  const auto r = record(out);
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_TRUE(contains(r.reason, "wall-clock limit of 1 s exceeded")) << r.reason;
  EXPECT_EQ(r.limits.wall_clock_s, 1.0);
  EXPECT_EQ(logRows(out), 10u);  // ticks 0..9 before the step that never returned
}

TEST(Fault, TheDefaultWallClockLimitFollowsTheDuration) {
  const auto a = pb::host::resolveLimits({}, 0.5);
  EXPECT_EQ(a.wall_clock_s, 60.0);
  EXPECT_EQ(pb::host::resolveLimits({}, 10.0).wall_clock_s, 500.0);
  EXPECT_TRUE(std::isnan(pb::host::resolveLimits({0.0, NAN, NAN}, 10.0).wall_clock_s));  // 0: none
  EXPECT_EQ(a.tick_s, pb::host::kDefaultTickLimit);
}

TEST(Fault, SlowStepsAreWarnedAboutAndCounted) {
  const fs::path out = outDir("sleep");
  const Proc p = pushbench(runArgs(fault("sleep"), out, {"--set", "duration=0.015", "--tick-limit", "0.03"}), "sleep");
  EXPECT_EQ(p.code(), 0) << p.err;
  EXPECT_TRUE(contains(p.err, "pushbench: warning: controller step took ")) << p.err;
  EXPECT_TRUE(contains(p.err, " ms at t=0.010 s, over the per-tick limit of 30 ms (--tick-limit)")) << p.err;
  const auto r = record(out);
  EXPECT_EQ(r.outcome, "completed");
  EXPECT_EQ(r.slow_ticks, 5);  // ticks 10..14
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(contains(r.warnings[0], "5 controller steps over the per-tick limit of 30 ms")) << r.warnings[0];
}

TEST(Fault, ALeakEndsAtTheMemoryLimitAsAFailure) {
#if PB_HAVE_SHADOW_MEMORY
  GTEST_SKIP() << "no memory limit under AddressSanitizer or ThreadSanitizer";
#endif
  const fs::path out = outDir("leak");
  const Proc p = pushbench(runArgs(fault("leak"), out, {"--set", "duration=2", "--memory-limit", "160"}), "leak");
  EXPECT_EQ(p.code(), 1) << p.err;
  const auto r = record(out);
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_TRUE(contains(r.reason, "controller step threw std::bad_alloc (out of memory: see --memory-limit) at t=")) << r.reason;
  EXPECT_EQ(r.limits.memory_mib, 160.0);
  EXPECT_GT(logRows(out), 10u);
  EXPECT_LT(r.end_time, 0.05);  // 8 MiB a tick: the limit is reached within ~20 ticks of the fault
}

// ---- D5-D8: plugin faults ------------------------------------------------

TEST(Fault, AnExceptionFromStepIsAControllerFailure) {
  const fs::path out = outDir("throw");
  const Proc p = pushbench(runArgs(fault("throw"), out), "throw");
  EXPECT_EQ(p.code(), 1) << p.err;
  const std::string why = "controller step threw an exception: fault_plugin: step throws on purpose at t=0.010";
  EXPECT_TRUE(contains(p.err, why)) << p.err;
  EXPECT_EQ(record(out).reason, why);
  EXPECT_EQ(logRows(out), 10u);
}

TEST(Fault, AnExceptionFromCreateIsAControllerFailure) {
  const fs::path out = outDir("throw_create");
  const Proc p = pushbench(runArgs(fault("throw_create"), out), "throw_create");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_EQ(record(out).reason, "controller create threw an exception: fault_plugin: create throws on purpose");
}

TEST(Fault, ExitInsideThePluginIsAFailureNotASuccess) {
  const fs::path out = outDir("exit0");
  const Proc p = pushbench(runArgs(fault("exit0"), out), "exit0");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_TRUE(contains(p.err, "pushbench: run failed: the controller called exit() during the run at t=0.010 s")) << p.err;
  EXPECT_EQ(record(out).outcome, "failed");
  EXPECT_EQ(logRows(out), 10u);
}

TEST(Fault, WritingPastTauFailsTheRunNamingIt) {
  const fs::path out = outDir("tau");
  const Proc p = pushbench(runArgs(fault("tau_overflow"), out), "tau");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_TRUE(contains(record(out).reason, "controller wrote past the end of tau (num_joints = ")) << record(out).reason;
}

TEST(Fault, StackOverflowGetsTheCrashMessage) {
  const fs::path out = outDir("stack");
  const Proc p = pushbench(runArgs(fault("stack"), out), "stack");
  ASSERT_TRUE(WIFSIGNALED(p.status)) << p.status << " " << p.err;
  EXPECT_EQ(WTERMSIG(p.status), SIGSEGV);
  EXPECT_EQ(p.err, "pushbench: run crashed with SIGSEGV at t=0.010 s; log kept in " + out.string() + "\n");
  EXPECT_EQ(logRows(out), 10u);
}

// With chunks of 3 rows, ticks 0..9 are three chunks handed to the log's
// writer thread and one row still in the run's buffer: the time limit, exit()
// and a crash each store all of them.
TEST(Fault, RowsHandedToTheLogWriterAndStillBufferedAreKept) {
  for (const char* kind : {"loop", "exit0", "stack"}) {
    const fs::path out = outDir(std::string("chunks_") + kind);
    const Proc p = pushbench(runArgs(fault(kind), out, {"--set", "log.chunk_rows=3", "--time-limit", "1"}), kind);
    EXPECT_TRUE(p.code() == 1 || WIFSIGNALED(p.status)) << kind << ": " << p.err;
    EXPECT_EQ(logRows(out), 10u) << kind;
  }
}

TEST(Fault, AllocationInStepIsCountedAndWarnedAbout) {
  const fs::path out = outDir("alloc");
  const Proc p = pushbench(runArgs(fault("alloc"), out, {"--set", "duration=0.02"}), "alloc");
  EXPECT_EQ(p.code(), 0) << p.err;
  const auto r = record(out);
  if (r.step_allocations < 0) GTEST_SKIP() << "this build does not count allocations (sanitizer)";
  EXPECT_EQ(r.step_allocations, 10);  // one vector per tick from tick 10
  EXPECT_TRUE(contains(p.err, "pushbench: warning: controller step allocated on the heap at t=0.010 s (1 allocations")) << p.err;
  ASSERT_EQ(r.warnings.size(), 1u);
  // A correct plugin allocates nothing in step.
  const fs::path good = outDir("alloc_good");
  EXPECT_EQ(pushbench(runArgs("joint_pd", good), "alloc_good").code(), 0);
  EXPECT_EQ(record(good).step_allocations, 0);
  EXPECT_TRUE(record(good).warnings.empty());
}

// ---- compare / sweep around faulty plugins ------------------------------

TEST(Fault, CompareFinishesInBoundedTimeAndReportsEachFault) {
  const fs::path out = outDir("compare");
  const Proc p = pushbench({"compare", kHang, "--controller", "joint_pd", "--controller", fault("loop"), "--controller",
                            fault("exit0"), "--controller", fault("throw"), "--controller", fault("stack"), "--set",
                            "duration=0.05", "--time-limit", "1", "-j", "2", "--out", out.string()},
                           "compare");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_LT(p.seconds, 30.0);
  const std::string csv = slurp(out / "compare.csv");
  EXPECT_TRUE(contains(csv, "\njoint_pd,completed,")) << csv;
  EXPECT_TRUE(contains(csv, "\nfault_loop,failed,0.01,")) << csv;
  EXPECT_TRUE(contains(csv, "wall-clock limit of 1 s exceeded")) << csv;
  EXPECT_TRUE(contains(csv, "\nfault_exit0,failed,0.01,")) << csv;
  EXPECT_TRUE(contains(csv, "\nfault_throw,failed,")) << csv;
  EXPECT_TRUE(contains(csv, "\nfault_stack,crashed,0.01,")) << csv;
  EXPECT_EQ(logRows(out / "fault_loop"), 10u);
}

TEST(Fault, SweepWithAnEndlessPluginFinishes) {
  const fs::path out = outDir("sweep");
  const Proc p = pushbench({"sweep", kHang, "--controller", fault("loop"), "--set", "duration=0.03,0.04", "--time-limit",
                            "1", "-j", "2", "--out", out.string()},
                           "sweep");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_LT(p.seconds, 20.0);
  EXPECT_TRUE(contains(slurp(out / "sweep.csv"), "wall-clock limit")) << slurp(out / "sweep.csv");
}

// SIGTERM to compare reaches the hung children; compare ends by the signal
// and leaves no process behind.
TEST(Fault, SigtermToCompareStopsAndReapsItsChildren) {
  const fs::path out = outDir("sigterm");
  Proc p = start({"compare", kHang, "--controller", fault("loop"), "--controller", fault("loop"), "--set", "duration=0.05",
                  "--time-limit", "0", "--out", out.string()},
                 "sigterm");
  // Both children are running; the endless step starts at their 11th tick, a
  // few milliseconds in (their rows sit in the log writer's buffer until the
  // run ends, so the log cannot tell).
  for (int i = 0; i < 500 && processesMentioning(out.string()) < 3; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(processesMentioning(out.string()), 3);  // compare and its two runs
  ::kill(p.pid, SIGTERM);
  finish(p, 30);
  ASSERT_TRUE(WIFSIGNALED(p.status)) << p.status << " " << p.err;
  EXPECT_EQ(WTERMSIG(p.status), SIGTERM);
  EXPECT_LT(p.seconds, 20.0);
  EXPECT_TRUE(contains(p.err, "interrupted by SIGTERM; the child runs were stopped")) << p.err;
  EXPECT_EQ(processesMentioning(out.string()), 0);
}

// ---- D1, D13, D15, D17: fresh folders, run ids, unique and safe names -----

// A child that fails before writing its summary must not be reported with the
// summary an earlier compare left in the same folder.
TEST(Fault, CompareNeverReadsAStaleSummary) {
  const fs::path out = outDir("stale");
  const std::vector<std::string> base = {"compare", kHang, "--controller", "joint_pd", "--set", "duration=0.05", "--out",
                                         out.string()};
  ASSERT_EQ(pushbench(base, "stale1").code(), 0);
  ASSERT_TRUE(fs::exists(out / "joint_pd" / "summary.json"));
  auto bad = base;
  bad.insert(bad.end(), {"--set", "initial.q.no_such_joint=0.1"});  // found by the child only, before any summary
  const Proc p = pushbench(bad, "stale2");
  EXPECT_EQ(p.code(), 2) << p.err;  // the child refused its input: bad input (docs/cli.md), its run `failed`
  const std::string csv = slurp(out / "compare.csv");
  EXPECT_TRUE(contains(csv, "\njoint_pd,failed,")) << csv;
  EXPECT_TRUE(contains(csv, "initial.q.no_such_joint: no actuated joint")) << csv;
  EXPECT_FALSE(fs::exists(out / "joint_pd" / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "joint_pd" / "log.h5"));
}

// The id a batch gives its child is the one the record carries; a folder
// prepared for one id is left alone by the run with that id only.
TEST(Fault, TheRunIdIsRecordedAndOwnsItsFolder) {
  const fs::path out = outDir("run_id");
  pb::host::prepareOutputFolder(out.string(), "run", "id-one", false, false);  // as a batch does for its child
  pb::host::claimOutputFile((out / "run.log").string());
  std::ofstream(out / "run.log") << "captured by the batch\n";
  ASSERT_EQ(pushbench(runArgs("joint_pd", out, {"--run-id", "id-one"}), "run_id1").code(), 0);
  EXPECT_EQ(record(out).run_id, "id-one");
  EXPECT_TRUE(fs::exists(out / "run.log"));  // the batch's capture of this very run stays
  ASSERT_EQ(pushbench(runArgs("joint_pd", out), "run_id2").code(), 0);
  EXPECT_NE(record(out).run_id, "id-one");
  EXPECT_FALSE(fs::exists(out / "run.log"));  // another run: everything stale goes
  EXPECT_EQ(pb::host::folderRunId(out.string()), record(out).run_id);
}

TEST(Fault, StaleFilesOfAnEarlierRunAreRemoved) {
  const fs::path out = outDir("stale_files");
  ASSERT_EQ(pushbench(runArgs("joint_pd", out), "stale_files1").code(), 0);
  ASSERT_TRUE(fs::exists(out / "log.h5"));
  const Proc p = pushbench(runArgs(testPlugin("create_fails"), out), "stale_files2");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_EQ(record(out).outcome, "failed");
  EXPECT_FALSE(fs::exists(out / "log.h5"));  // not the first run's log next to the second run's summary
}

TEST(Fault, AForeignNonEmptyFolderIsRefusedUnlessForced) {
  const fs::path out = outDir("foreign");
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine\n";
  const Proc p = pushbench(runArgs("joint_pd", out), "foreign1");
  EXPECT_EQ(p.code(), 2);
  EXPECT_EQ(p.err, "pushbench: " + out.string() +
                       ": the output folder holds files pushbench did not write (notes.txt); choose another --out, empty "
                       "it, or pass --force (which replaces only pushbench's own files)\n");
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_EQ(pushbench(runArgs("joint_pd", out, {"--force"}), "foreign2").code(), 0);
  EXPECT_EQ(slurp(out / "notes.txt"), "mine\n");
  EXPECT_EQ(record(out).outcome, "completed");
}

TEST(Fault, SameNamedControllersGetTheirOwnFolders) {
  EXPECT_EQ(pb::host::controllerLabels({"/x/a_2.so", "/y/a.so", "/z/a.so"}),
            (std::vector<std::string>{"a_2", "a", "a_3"}));
  EXPECT_EQ(pb::host::controllerLabels({"a", "a", "a"}), (std::vector<std::string>{"a", "a_2", "a_3"}));
}

TEST(Fault, APluginNameCannotLeaveTheRunsFolder) {
  pb::host::Scenario sc;
  sc.name = "hang";
  const fs::path p = pb::host::defaultRunFolder(sc, "x/../../../pb_escape");
  EXPECT_EQ(p, fs::path("runs/hang-x_.._.._.._pb_escape"));
  EXPECT_EQ(pb::host::safeFolderName(".."), "_.");
  EXPECT_EQ(pb::host::safeFolderName(""), "controller");
}

// ---- D4: bounds, named by key --------------------------------------------

namespace {
std::string scenarioError(const std::vector<std::string>& sets) {
  try {
    pb::host::loadScenario(kHang, sets);
  } catch (const pb::host::ScenarioError& e) {
    return e.what();
  }
  return "(accepted)";
}

// The error building the ODE world from `urdf` gives, or "(accepted)".
std::string worldError(const fs::path& urdf) {
  try {
    pb::world::World w(urdf.string(), pb::world::PhysicsSettings{}, pb::world::HarnessSettings{});
  } catch (const pb::world::WorldError& e) {
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

TEST(Fault, ScenarioSizesAndPhysicalRangesAreBounded) {
  EXPECT_EQ(scenarioError({"duration=1e6"}),
            kHang + ": --set duration: 1e+06 s at physics.control_period 0.001 s is 1e+09 ticks, beyond the limit of 5000000");
  EXPECT_TRUE(contains(scenarioError({"physics.control_period=1e-9"}),
                       ": duration: 5 s at physics.control_period 1e-09 s is 5e+09 ticks, beyond the limit of 5000000"))
      << scenarioError({"physics.control_period=1e-9"});
  EXPECT_EQ(scenarioError({"physics.gravity=[0,0,-1e308]"}),
            kHang + ": --set physics.gravity: |-1e+308| m/s^2 is beyond the limit of 100 m/s^2");
  EXPECT_EQ(scenarioError({"harness.stiffness=1e308"}),
            kHang + ": --set harness.stiffness: |1e+308| N/m is beyond the limit of 1e+09 N/m");
  EXPECT_EQ(scenarioError({"initial.base_position=[1e308,0,1]"}),
            kHang + ": --set initial.base_position: |1e+308| m is beyond the limit of 10000 m");
  EXPECT_EQ(scenarioError({"disturbances=[{link: Torso, point: [1e308, 0, 0], force: [1, 0, 0], start: 0, duration: 1}]"}),
            kHang + ": --set disturbances.0.point: |1e+308| m is beyond the limit of 100 m");
  std::string many = "disturbances=[";
  for (int i = 0; i < 1001; ++i) many += std::string(i ? "," : "") + "{link: Torso, force: [1, 0, 0], start: 0, duration: 1}";
  EXPECT_EQ(scenarioError({many + "]"}), kHang + ": --set disturbances: 1001 disturbances, beyond the limit of 1000");
}

TEST(Fault, TheLineOfABadValueInTheFileIsNamed) {
  const fs::path dir = outDir("line");
  fs::create_directories(dir);
  const fs::path sc = dir / "s.yaml";
  std::ofstream(sc) << "robot: " << PB_SOURCE_DIR << "/robots/draco2/draco2.urdf\nduration: 1\nphysics:\n  gravity: [0, 0, 1e300]\n";
  try {
    pb::host::loadScenario(sc.string());
    FAIL() << "accepted";
  } catch (const pb::host::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), sc.string() + ":4: physics.gravity: |1e+300| m/s^2 is beyond the limit of 100 m/s^2");
  }
}

TEST(Fault, ALogOverTheSizeLimitIsRefusedBeforeTheRun) {
  const pb::host::Scenario sc = pb::host::loadScenario(kHang, {"duration=4000"});
  pb::host::RunOptions o;
  o.controller = "joint_pd";
  o.out_dir = outDir("huge").string();
  try {
    pb::host::runScenario(sc, o);
    FAIL() << "accepted";
  } catch (const pb::host::ScenarioError& e) {
    EXPECT_TRUE(contains(e.what(), kHang + ": duration: the log would hold about ")) << e.what();
    EXPECT_TRUE(contains(e.what(), "over the limit of 2.15 GB; shorten the run or pass --force")) << e.what();
  }
  EXPECT_FALSE(fs::exists(o.out_dir));
}

TEST(Fault, OnlyRegularFilesAreRead) {
  const fs::path dir = outDir("fifo");
  fs::create_directories(dir);
  const fs::path fifo = dir / "robot.urdf";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  // A FIFO as robot: refused at once instead of waiting for a writer.
  const Proc p = pushbench(runArgs("joint_pd", dir / "out", {"--set", "robot=" + fifo.string()}), "fifo", 20);
  EXPECT_EQ(p.code(), 2) << p.err;
  EXPECT_TRUE(contains(p.err, fifo.string() + ": urdf: cannot read the file: not a regular file (a device, FIFO or socket)")) << p.err;
  // /dev/zero as a controller configuration: refused instead of read for ever.
  EXPECT_TRUE(contains(scenarioError({"controller_config=/dev/zero"}),
                       "--set controller_config: cannot read '/dev/zero': not a regular file (a device, FIFO or socket)"))
      << scenarioError({"controller_config=/dev/zero"});
  EXPECT_TRUE(contains(scenarioError({"controller_config=/"}), "cannot read '/': a folder, not a file"));
}

TEST(Fault, DeeplyNestedXmlIsRefusedNotACrash) {
  const fs::path dir = outDir("deep");
  fs::create_directories(dir);
  const fs::path urdf = dir / "deep.urdf";
  {
    std::ofstream f(urdf);
    f << "<robot name=\"r\">\n<link name=\"a\">";
    for (int i = 0; i < 40000; ++i) f << "<x>";
    for (int i = 0; i < 40000; ++i) f << "</x>";
    f << "</link>\n</robot>\n";
  }
  EXPECT_EQ(worldError(urdf), urdf.string() + ": line 2: XML nested deeper than 32 elements");
}

// D12: a 1,000-link chain took ~9 s per tick and 10,000 links failed inside ODE;
// beyond kMaxLinks (the bound the controller model shares) the world refuses it.
TEST(Fault, AChainOverTheLinkLimitIsRefused) {
  const fs::path dir = outDir("chain");
  fs::create_directories(dir);
  const fs::path urdf = dir / "chain.urdf";
  {
    const char* inertial = "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
    std::ofstream f(urdf);
    f << "<robot name=\"chain\">\n<link name=\"l0\">" << inertial << "</link>\n";
    for (std::size_t i = 1; i <= pb::world::kMaxLinks; ++i)
      f << "<link name=\"l" << i << "\">" << inertial << "</link><joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l"
        << i - 1 << "\"/><child link=\"l" << i << "\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>\n";
    f << "</robot>\n";
  }
  EXPECT_EQ(worldError(urdf), urdf.string() + ": urdf: 257 links, beyond the limit of 256");
}

// Joint and link names become log.csv headers: a comma or newline is refused.
TEST(Fault, NamesThatWouldBreakTheLogHeaderAreRefused) {
  const fs::path dir = outDir("names");
  fs::create_directories(dir);
  const fs::path urdf = dir / "comma.urdf";
  std::ofstream(urdf) << "<robot name=\"r\"><link name=\"base\"><inertial><mass value=\"1\"/>"
                         "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
                         "<link name=\"a,b\"><inertial><mass value=\"1\"/>"
                         "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link></robot>\n";
  EXPECT_EQ(worldError(urdf), urdf.string() + ": link 'a,b': a name may not hold a comma, a quote or a control character");
}

// ---- D18: a bad file on the plugin path ------------------------------------

// Each candidate is loaded in a child: files that crash, hang or exit while
// being loaded are listed as broken with the reason, the good ones as usual,
// and the listing ends (exit 0) within the probe's time limit.
TEST(Fault, ABadFileOnThePluginPathIsListedAsBroken) {
  const fs::path dir = outDir("plugin-path");
  fs::create_directories(dir);
  for (const std::string kind : {"load_segv", "load_hang", "load_exit", "throw"})
    fs::create_symlink(fault(kind), dir / ("fault_" + kind + ".so"));
  fs::create_symlink(testPlugin("wrong_major"), dir / "pbtest_wrong_major.so");
  ::setenv("PUSHBENCH_PLUGIN_PATH", dir.c_str(), 1);
  const Proc p = pushbench({"list"}, "list", 60);
  ::unsetenv("PUSHBENCH_PLUGIN_PATH");
  EXPECT_EQ(p.code(), 0) << p.err;
  EXPECT_LT(p.seconds, 30.0);  // the hanging file is given 5 s, the others load beside it
  auto line = [&](const std::string& stem) {
    const std::size_t at = p.out.find("\n  " + stem + " ");
    if (at == std::string::npos) return std::string("(no line for " + stem + ")");
    return p.out.substr(at + 1, p.out.find('\n', at + 1) - at - 1);
  };
  EXPECT_TRUE(contains(p.out, dir.string() + ":\n")) << p.out;
  EXPECT_TRUE(contains(line("fault_throw"), "fault_throw      0.0.1    fault-injection test plugin")) << p.out;
  EXPECT_TRUE(contains(line("pbtest_wrong_major"), "(refused) " + (dir / "pbtest_wrong_major.so").string() +
                                                      ": ABI major 2, host speaks 1"))
      << p.out;
  const std::string segv = line("fault_load_segv");
  EXPECT_TRUE(contains(segv, "(broken) " + (dir / "fault_load_segv.so").string() + ": ")) << p.out;
#if !PB_HAVE_SHADOW_MEMORY  // the sanitizer reports the crash itself and exits 1
  EXPECT_TRUE(contains(segv, "crashed with SIGSEGV while loading")) << p.out;
#endif
  EXPECT_TRUE(contains(line("fault_load_hang"), "(broken) " + (dir / "fault_load_hang.so").string() +
                                                  ": loading did not finish within 5 s"))
      << p.out;
  // ThreadSanitizer ends a process that exits inside dlopen with its own code (66,
  // "main thread finished with ignores enabled"): there, only "broken" is checked.
  const std::string exit_reason = PB_HAVE_TSAN ? ": the process exited with code " : ": the process exited with code 3 while loading";
  EXPECT_TRUE(contains(line("fault_load_exit"), "(broken) " + (dir / "fault_load_exit.so").string() + exit_reason))
      << p.out;
  // The build's own plugins are still listed.
  EXPECT_TRUE(contains(p.out, "  joint_pd         1.0.0    joint-space PD")) << p.out;
  EXPECT_EQ(processesMentioning(dir.string()), 0);
}

// ---- issue 24: folder ownership, locking, a protected state, faults outside step() ----

namespace {

// The values of one log channel of a run folder (empty if the log or the channel is missing).
std::vector<double> logColumn(const fs::path& run_dir, const std::string& channel) {
  try {
    const auto log = pb::host::openRunLog(run_dir);
    const long c = log->find(channel);
    return c < 0 ? std::vector<double>{} : log->column(static_cast<std::size_t>(c));
  } catch (const std::exception&) {
    return {};
  }
}

std::string refusal(const fs::path& dir, const std::string& what) {
  return "pushbench: " + dir.string() + ": the output folder holds files pushbench did not write (" + what +
         "); choose another --out, empty it, or pass --force (which replaces only pushbench's own files)\n";
}

}  // namespace

// 1: only what a manifest lists is pushbench's. A user's *.h5, the run folders
// of a pushbench without manifests, and a user's file or folder inside an old
// run folder are all refused before anything is removed, and kept with --force.
TEST(Fault, OnlyWhatPushbenchWroteIsEverRemoved) {
  const fs::path user = outDir("own_user");
  fs::create_directories(user);
  const std::string data(5000, '\x7f');
  std::ofstream(user / "exp.h5", std::ios::binary) << data;
  Proc p = pushbench(runArgs("joint_pd", user), "own_user");
  EXPECT_EQ(p.code(), 2) << p.err;
  EXPECT_EQ(p.err, refusal(user, "exp.h5"));
  EXPECT_EQ(slurp(user / "exp.h5"), data);
  EXPECT_FALSE(fs::exists(user / "summary.json"));

  // Two run folders as a pushbench before manifests left them: a marker, no manifest.
  const fs::path parent = outDir("own_parent");
  for (const char* run : {"a", "b"}) {
    fs::create_directories(parent / run);
    std::ofstream(parent / run / ".pushbench") << "pushbench run old-" << run << "\n";
    std::ofstream(parent / run / "log.h5") << "an old log\n";
  }
  p = pushbench(runArgs("joint_pd", parent), "own_parent");
  EXPECT_EQ(p.code(), 2) << p.err;
  EXPECT_EQ(p.err, refusal(parent, "a and 1 more"));
  EXPECT_EQ(slurp(parent / "a" / "log.h5"), "an old log\n");
  EXPECT_EQ(slurp(parent / "b" / "log.h5"), "an old log\n");

  // A compare folder pushbench wrote, then a note and a folder of the user's inside one of its runs.
  const fs::path cmp = outDir("own_compare");
  ASSERT_EQ(pushbench({"compare", kHang, "--controller", "joint_pd", "--set", "duration=0.05", "--out", cmp.string()}, "own_c1").code(), 0);
  std::ofstream(cmp / "joint_pd" / "notes.txt") << "mine\n";
  fs::create_directories(cmp / "joint_pd" / "mine");
  std::ofstream(cmp / "joint_pd" / "mine" / "x.csv") << "1\n";
  p = pushbench({"compare", kHang, "--controller", "joint_pd", "--set", "duration=0.05", "--out", cmp.string()}, "own_c2");
  EXPECT_EQ(p.code(), 2) << p.err;
  EXPECT_EQ(p.err, refusal(cmp, "joint_pd/mine and 1 more"));
  EXPECT_TRUE(fs::exists(cmp / "joint_pd" / "log.h5"));  // refused before anything was removed
  p = pushbench({"compare", kHang, "--controller", "joint_pd", "--set", "duration=0.05", "--out", cmp.string(), "--force"}, "own_c3");
  EXPECT_EQ(p.code(), 0) << p.err;
  EXPECT_EQ(slurp(cmp / "joint_pd" / "notes.txt"), "mine\n");
  EXPECT_EQ(slurp(cmp / "joint_pd" / "mine" / "x.csv"), "1\n");
  EXPECT_EQ(record(cmp / "joint_pd").outcome, "completed");
  // A run folder pushbench wrote, and nothing else in it (an export and a page of the run included),
  // is replaced without --force.
  const fs::path again = outDir("own_again");
  ASSERT_EQ(pushbench(runArgs("joint_pd", again), "own_a1").code(), 0);
  ASSERT_EQ(pushbench({"export", again.string(), "--csv"}, "own_export").code(), 0);
  // A build without the viewer's page (the sanitizer builds do not bundle it) writes no view.html.
  const auto view = pushbench({"view", again.string(), "--static"}, "own_view");
  if (view.err.find("the viewer page was not built") == std::string::npos) {
    ASSERT_EQ(view.code(), 0) << view.err;
    ASSERT_TRUE(fs::exists(again / "view.html"));
  }
  ASSERT_TRUE(fs::exists(again / "export.csv"));
  const std::string first_id = record(again).run_id;
  ASSERT_EQ(pushbench(runArgs("joint_pd", again), "own_a2").code(), 0);
  EXPECT_NE(record(again).run_id, first_id);
}

// 2: a folder is written by one process at a time (flock on .pushbench.lock).
TEST(Fault, ASecondWriterOfAFolderIsRefused) {
  const fs::path out = outDir("lock");
  // fault_sleep: ticks 10..49 take 60 ms each, about 2.4 s in all.
  Proc a = start(runArgs(fault("sleep"), out, {"--tick-limit", "0"}), "lock_a");
  for (int i = 0; i < 500 && !fs::exists(out / "summary.json"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const Proc b = pushbench(runArgs("joint_pd", out), "lock_b");
  const Proc c = pushbench({"compare", kHang, "--controller", "joint_pd", "--set", "duration=0.05", "--out", out.string(), "--force"}, "lock_c");
  finish(a);
  EXPECT_EQ(b.code(), 2) << b.err;
  EXPECT_EQ(b.err, "pushbench: " + out.string() +
                       ": another pushbench process is writing this folder (it holds .pushbench.lock); wait for it to end "
                       "or choose another --out\n");
  EXPECT_EQ(c.code(), 2) << c.err;  // --force does not take a locked folder
  EXPECT_EQ(a.code(), 0) << a.err;
  const auto r = record(out);
  EXPECT_EQ(r.outcome, "completed");
  EXPECT_EQ(r.controller_name, "fault_sleep");
  EXPECT_EQ(pb::host::folderRunId(out.string()), r.run_id);
  EXPECT_EQ(logRows(out), 50u);
}

// 3: the log records the host's own state, and a plugin writing its const input fails its run.
TEST(Fault, AForgedInputStateIsAFailureAndNeverLogged) {
  const fs::path out = outDir("forge");
  const Proc p = pushbench(runArgs(fault("forge_state"), out), "forge");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_EQ(record(out).reason, "controller step wrote into its input state (const pb_state) at t=0.010");
  const auto time = logColumn(out, "time");
  ASSERT_EQ(time.size(), 10u);
  EXPECT_DOUBLE_EQ(time.back(), 0.009);
  for (double z : logColumn(out, "base.pos.z")) EXPECT_GT(z, 0.0);
  // create() writing its const input (a joint name, the configuration) writes only a copy, and fails the run.
  const fs::path info = outDir("write_info");
  const Proc w = pushbench(runArgs(fault("write_info"), info), "write_info");
  EXPECT_EQ(w.code(), 1) << w.err;
  EXPECT_EQ(record(info).reason, "controller create wrote into its input (const pb_create_info)");
  EXPECT_EQ(record(info).joint_names.at(0)[0], 'l') << record(info).joint_names.at(0);
}

// 4: a plugin changing the working folder (in create and in step) moves no output.
TEST(Fault, AChdirInThePluginMovesNoOutput) {
  const fs::path top = outDir("chdir");
  const fs::path cwd = top / "a" / "b";
  fs::create_directories(cwd);
  const Proc p = pushbench(runArgs(fault("chdir"), "rel", {}), "chdir", 60, cwd);
  EXPECT_EQ(p.code(), 0) << p.err;
  EXPECT_EQ(record(cwd / "rel").outcome, "completed");
  EXPECT_EQ(logRows(cwd / "rel"), 50u);
  EXPECT_FALSE(fs::exists(top / "a" / "rel"));
  EXPECT_FALSE(fs::exists(top / "rel"));
  // The default folder too (runs/<scenario>-<controller>, named after loading).
  std::vector<std::string> def = runArgs(fault("chdir"), "x");
  def.erase(def.begin() + 4, def.begin() + 6);  // no --out
  const Proc d = pushbench(def, "chdir_default", 60, cwd);
  EXPECT_EQ(d.code(), 0) << d.err;
  EXPECT_EQ(record(cwd / "runs" / "draco2_hang-fault_chdir").outcome, "completed");
  EXPECT_FALSE(fs::exists(top / "a" / "runs"));
}

// 5: the exit code is settled with the record, before destroy(): exit(0) there cannot turn a failure into success.
TEST(Fault, ExitInDestroyCannotChangeTheResult) {
  const fs::path out = outDir("destroy_exit0");
  const Proc p = pushbench(runArgs(fault("destroy_exit0"), out, {"--tick-limit", "0"}), "destroy_exit0");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_EQ(p.err,
            "pushbench: run failed: controller step failed at t=0.010: fault_plugin: step fails on purpose\n"
            "pushbench: warning: the controller called exit() in destroy(); the run's result stands\n");
  EXPECT_EQ(record(out).outcome, "failed");
  EXPECT_EQ(logRows(out), 10u);
}

// 6: both ends of every buffer the plugin writes are guarded: tau, and create's error text.
TEST(Fault, WritingBeforeTauOrOutsideTheErrorBufferFailsTheRun) {
  const fs::path out = outDir("tau_under");
  const Proc p = pushbench(runArgs(fault("tau_underflow"), out), "tau_under");
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_TRUE(contains(record(out).reason, "controller wrote before the start of tau (num_joints = ")) << record(out).reason;
  EXPECT_TRUE(contains(record(out).reason, ") at t=0.010")) << record(out).reason;
  EXPECT_EQ(logRows(out), 10u);
  const fs::path err = outDir("error_overrun");
  const Proc e = pushbench(runArgs(fault("error_overrun"), err), "error_overrun");
  EXPECT_EQ(e.code(), 1) << e.err;
  EXPECT_TRUE(contains(record(err).reason, "fault_error_overrun.so: create wrote outside its error buffer (512 bytes")) << record(err).reason;
}

// 7: telemetry names are copied and checked before destroy() may free them
// (here: unmap them); a name used twice is refused as well.
TEST(Fault, BadTelemetryNamesAreRefusedWithoutReadingFreedMemory) {
  const fs::path out = outDir("name_uaf");
  const Proc p = pushbench(runArgs(fault("name_uaf"), out), "name_uaf");
  EXPECT_EQ(p.code(), 1) << p.status << " " << p.err;
  EXPECT_TRUE(contains(record(out).reason, "telemetry(): channel 'a,b' holds a comma, a quote or a control character")) << record(out).reason;
  const fs::path dup = outDir("dup_names");
  const Proc d = pushbench(runArgs(fault("dup_names"), dup), "dup_names");
  EXPECT_EQ(d.code(), 1) << d.err;
  EXPECT_TRUE(contains(record(dup).reason, "telemetry(): channel 'tick' is named twice")) << record(dup).reason;
  // More channels than the log can hold: refused by count, not by the log's writer with a stale errno.
  const fs::path many = outDir("many_names");
  const Proc m = pushbench(runArgs(fault("many_names"), many), "many_names");
  EXPECT_EQ(m.code(), 1) << m.err;
  EXPECT_TRUE(contains(record(many).reason, "telemetry(): 2001 channels, beyond the limit of 2000")) << record(many).reason;
}

// 8: destroy() and the loading of the file are under the limits too.
TEST(Fault, AnEndlessDestroyOrConstructorEndsAtTheLimits) {
  const fs::path out = outDir("destroy_hang");
  Proc p = pushbench(runArgs(fault("destroy_hang"), out, {"--time-limit", "2"}), "destroy_hang", 30);
  EXPECT_EQ(p.code(), 0) << p.status << " " << p.err;
  EXPECT_LT(p.seconds, 10.0);
  EXPECT_TRUE(contains(p.err, "pushbench: warning: the controller did not return in destroy() (wall-clock limit of 2 s exceeded "
                              "(--time-limit)); the run's result stands\n"))
      << p.err;
  EXPECT_EQ(record(out).outcome, "completed");
  const fs::path hang = outDir("destroy_hang_limit");
  p = pushbench(runArgs(fault("destroy_hang"), hang, {"--time-limit", "0", "--hang-limit", "1"}), "destroy_hang_limit", 30);
  EXPECT_EQ(p.code(), 0) << p.status << " " << p.err;
  EXPECT_LT(p.seconds, 10.0);
  EXPECT_TRUE(contains(p.err, "(the controller hung in destroy(): no return within 1 s (--hang-limit))")) << p.err;
  // The constructor of the file never returns: no folder is made, exit 1 at the limit.
  const fs::path load = outDir("load_hang");
  p = pushbench(runArgs(fault("load_hang"), load, {"--time-limit", "1"}), "load_hang", 30);
  EXPECT_EQ(p.code(), 1) << p.status << " " << p.err;
  EXPECT_LT(p.seconds, 10.0);
  EXPECT_EQ(p.err, "pushbench: run failed: wall-clock limit of 1 s exceeded (--time-limit)\n");
  EXPECT_FALSE(fs::exists(load));
}

// The hang limit: a step that has not returned for --hang-limit s fails the run
// long before the wall-clock limit, with the log of the ticks before.
TEST(Fault, AHungStepEndsAtTheHangLimit) {
  const fs::path out = outDir("hang_limit");
  const Proc p = pushbench(runArgs(fault("loop"), out, {"--hang-limit", "1"}), "hang_limit", 30);
  EXPECT_EQ(p.code(), 1) << p.err;
  EXPECT_LT(p.seconds, 10.0);
  EXPECT_EQ(record(out).reason, "the controller hung in step(): no return within 1 s (--hang-limit) at t=0.010 s");
  EXPECT_EQ(record(out).limits.hang_s, 1.0);
  EXPECT_EQ(logRows(out), 10u);
  EXPECT_EQ(pb::host::resolveLimits({}, 5.0).hang_s, pb::host::kDefaultHangLimit);
}

// One truth: a crash in destroy() after the record is final ends with the record's exit code.
TEST(Fault, ACrashInDestroyKeepsTheRecordedResult) {
  const fs::path out = outDir("destroy_segv");
  const Proc p = pushbench(runArgs(fault("destroy_segv"), out), "destroy_segv");
  EXPECT_EQ(p.code(), 0) << p.status << " " << p.err;
  EXPECT_TRUE(contains(p.err, "pushbench: warning: the controller crashed with SIGSEGV after the run's record was final (in "
                              "destroy()); the run's result stands\n"))
      << p.err;
  EXPECT_EQ(record(out).outcome, "completed");
}

// 10: text that is not UTF-8 from a plugin is written into summary.json all the same.
TEST(Fault, ALastErrorThatIsNotUtf8IsAControllerFailure) {
  const fs::path out = outDir("bad_utf8");
  const Proc p = pushbench(runArgs(fault("bad_utf8"), out), "bad_utf8");
  EXPECT_EQ(p.code(), 1) << p.err;
  const auto r = record(out);
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_EQ(r.reason, "controller step failed at t=0.010: fault_plugin: \xEF\xBF\xBD\xEF\xBF\xBD not UTF-8");
}

// 9: processes a plugin forks end with the run: a copy that returns into the
// host ends there, one that calls exit() ends without a word or a write, one
// that never returns is killed when the run ends.
TEST(Fault, ProcessesThePluginForksEndWithTheRun) {
  const fs::path out = outDir("fork");
  // --tick-limit 0: fork() itself can take longer than a tick on a loaded machine.
  const Proc p = pushbench(runArgs(fault("fork"), out, {"--tick-limit", "0"}), "fork");
  EXPECT_EQ(p.code(), 0) << p.err;
  EXPECT_EQ(p.err, "");
  EXPECT_EQ(record(out).outcome, "completed");
  EXPECT_EQ(logRows(out), 50u);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(processesMentioning(out.string()), 0);
  killLeftovers(out.string());  // on failure: leave nothing behind
}

// 12: the children of a batch end with it, SIGKILL included (PR_SET_PDEATHSIG).
TEST(Fault, ChildrenOfAKilledSweepEndWithIt) {
  const fs::path out = outDir("sweep_kill");
  Proc p = start({"sweep", kHang, "--controller", fault("loop"), "--set", "duration=0.03,0.04", "--time-limit", "0", "-j", "2",
                  "--out", out.string()},
                 "sweep_kill");
  // The sweep and its two runs, each past its exec (a copy not yet exec'd still has the sweep's pid as parent too).
  auto runsStarted = [&] { return fs::exists(out / "fault_loop" / "duration_0.03" / "summary.json") &&
                                  fs::exists(out / "fault_loop" / "duration_0.04" / "summary.json"); };
  for (int i = 0; i < 500 && !runsStarted(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const int before = processesMentioning(out.string());
  ::kill(p.pid, SIGKILL);
  finish(p, 10);
  int left = 0;
  for (int i = 0; i < 100 && (left = processesMentioning(out.string())) > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  killLeftovers(out.string());  // whatever the checks below say, nothing stays behind
  EXPECT_EQ(before, 3);
  EXPECT_EQ(left, 0);
}

// SIGINT to a run: the tick ends, every row handed to the log is kept, the
// record says so, and the process ends by the signal.
TEST(Fault, SigintToARunKeepsItsLogAndSaysSo) {
  const fs::path out = outDir("sigint");
  Proc p = start(runArgs(fault("sleep"), out, {"--tick-limit", "0", "--set", "duration=2"}), "sigint");
  for (int i = 0; i < 500 && !fs::exists(out / "summary.json"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  ::kill(p.pid, SIGINT);
  finish(p, 30);
  ASSERT_TRUE(WIFSIGNALED(p.status)) << p.status << " " << p.err;
  EXPECT_EQ(WTERMSIG(p.status), SIGINT);
  const auto r = record(out);
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_TRUE(contains(r.reason, "interrupted by SIGINT at t=0.0")) << r.reason;
  EXPECT_GT(r.ticks, 10);
  EXPECT_EQ(logRows(out), static_cast<std::size_t>(r.ticks));
}

// `export` of a log that is cut short or not a log says so (not a stale errno).
TEST(Fault, ExportOfAJunkLogSaysWhatItIs) {
  const fs::path out = outDir("junk_log");
  fs::create_directories(out);
  std::ofstream(out / "log.h5", std::ios::binary) << std::string(3000, '\x42');
  const Proc p = pushbench({"export", out.string(), "--csv"}, "junk_log");
  EXPECT_EQ(p.code(), 2) << p.err;
  EXPECT_EQ(p.err, (out / "log.h5").string() + ": cannot read the log: not a readable HDF5 file (truncated, or not a log)\n");
}

// 11: a plugin that takes every byte under --memory-limit and goes on: the log's
// writer and the record get the host's reserve (its own allocations fail as before).
TEST(Fault, APluginTakingAllMemoryLeavesTheLogWhole) {
#if PB_HAVE_SHADOW_MEMORY
  GTEST_SKIP() << "no memory limit under AddressSanitizer or ThreadSanitizer";
#endif
  const fs::path out = outDir("fill");
  const Proc p = pushbench(runArgs(fault("fill"), out, {"--set", "duration=5", "--set", "log.chunk_rows=50", "--memory-limit",
                                                        "1024", "--tick-limit", "0"}),
                           "fill");
  EXPECT_EQ(p.code(), 0) << p.status << " " << p.err;
  EXPECT_FALSE(contains(p.err, "HDF5-DIAG")) << p.err;
  EXPECT_EQ(record(out).outcome, "completed");
  EXPECT_EQ(logRows(out), 5000u);
}

// `sweep --resume` runs a crashed child again (a crash need not repeat) and keeps the others.
TEST(Fault, SweepResumeRunsACrashedChildAgain) {
  const fs::path out = outDir("resume_crashed");
  const std::vector<std::string> args = {"sweep", kHang, "--controller", fault("stack"), "--controller", "joint_pd", "--set",
                                         "duration=0.03,0.04", "-j", "2", "--out", out.string()};
  ASSERT_EQ(pushbench(args, "resume_crashed1").code(), 1);
  std::map<std::string, std::string> ids;
  for (const char* label : {"fault_stack", "joint_pd"})
    for (const auto& e : fs::directory_iterator(out / label))
      if (e.is_directory()) ids[e.path().string()] = pb::host::folderRunId(e.path().string());
  ASSERT_EQ(ids.size(), 4u);
  auto resume = args;
  resume.push_back("--resume");
  const Proc p = pushbench(resume, "resume_crashed2");
  EXPECT_EQ(p.code(), 1) << p.err;
  for (const auto& [dir, id] : ids) {
    const bool crashed = contains(dir, "fault_stack");
    EXPECT_EQ(pb::host::folderRunId(dir) != id, crashed) << dir << (crashed ? " was not run again" : " was run again");
  }
}

// A crash while the file is loaded (its constructor) names no folder: there is none yet.
TEST(Fault, ACrashWhileLoadingNamesNoFolder) {
  const fs::path out = outDir("load_segv");
  const Proc p = pushbench(runArgs(fault("load_segv"), out), "load_segv");
  EXPECT_FALSE(fs::exists(out));
#if !PB_HAVE_SHADOW_MEMORY  // the sanitizer may report the crash itself
  ASSERT_TRUE(WIFSIGNALED(p.status)) << p.status << " " << p.err;
  EXPECT_EQ(p.err, "pushbench: run crashed with SIGSEGV before the run folder was made\n");
#endif
}
