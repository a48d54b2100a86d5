// End-to-end runs on Draco2: the hang scenario holds the pose with the harness
// carrying m g, the zero-torque scenario falls and says so, runs are
// bit-for-bit deterministic, and every way a run can end has a clear reason.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pushbench/host/batch/compare.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/record/log_reader.hpp"
#include "pushbench/host/run/plugin.hpp"
#include "pushbench/host/run/runner.hpp"
#include "pushbench/world/world.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;
using pb::host::RunResult;
using pb::host::Scenario;

namespace {

const std::string kSrc = PB_SOURCE_DIR;
const std::string kHang = kSrc + "/scenarios/draco2_hang.yaml";
const std::string kFall = kSrc + "/scenarios/draco2_fall.yaml";

const pbtest::Scratch kScratch(fs::temp_directory_path(), "pb_test_host_");
fs::path outDir(const std::string& name) { return kScratch.fresh(name); }

RunResult run(const std::string& scenario, const std::string& controller, const std::string& name,
              const std::vector<std::string>& sets = {}) {
  const Scenario sc = pb::host::loadScenario(scenario, sets);
  pb::host::RunOptions o;
  o.controller = controller;
  o.out_dir = outDir(name).string();
  return pb::host::runScenario(sc, o);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A run's data log (any format) as a header and rows of numbers.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const {
    auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
};

Csv readLog(const fs::path& run_dir) {
  Csv c;
  const auto log = pb::host::openRunLog(run_dir);
  c.header = log->channels();
  c.rows.assign(log->rows(), std::vector<double>(c.header.size()));
  for (std::size_t j = 0; j < c.header.size(); ++j)
    for (std::size_t i = 0; i < log->rows(); ++i) c.rows[i][j] = log->column(j)[i];
  return c;
}

std::string testPlugin(const std::string& kind) { return std::string(PB_TEST_PLUGIN_DIR) + "/pbtest_" + kind + ".so"; }

}  // namespace

// Harnessed and static, the harness carries the whole weight: F_z = m g (the
// feet touch nothing). joint_pd holds the pose within its gravity sag.
TEST(Host, HangHoldsThePostureAndTheHarnessCarriesTheWeight) {
  const RunResult r = run(kHang, "joint_pd", "hang");
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_NEAR(r.end_time, 5.0, 1e-9);
  EXPECT_EQ(r.ticks, 5000);
  const Csv c = readLog(fs::path(r.out_dir));
  ASSERT_EQ(c.rows.size(), 5000u);
  const auto& last = c.rows.back();
  const Scenario sc = pb::host::loadScenario(kHang);
  pb::world::World w(sc.robot, sc.physics, sc.harness);
  const double mg = w.totalMass() * 9.81;
  EXPECT_NEAR(last[c.col("harness.force.z")], mg, 1e-3 * mg);
  EXPECT_NEAR(last[c.col("harness.force.x")], 0.0, 1e-3 * mg);
  EXPECT_EQ(last[c.col("contact.lAnkle.active")], 0.0);
  for (const auto& j : w.jointNames()) {
    EXPECT_LT(std::abs(last[c.col("tm.pd.err." + j)]), 0.1) << j;   // gravity sag of a PD, < 0.1 rad
    EXPECT_LT(std::abs(last[c.col("qd." + j)]), 1e-3) << j;        // at rest
    // The PD law as logged: tau = kp e - kd qd must match the column (no clamping here).
    EXPECT_EQ(last[c.col("tau." + j)], last[c.col("tau_cmd." + j)]) << j;
  }
  // The CoM barely moves while hanging: well under a centimetre over [1, 5] s.
  EXPECT_LT(r.metrics.d_max, 0.005);
  EXPECT_TRUE(r.metrics.window_complete);
  const std::string summary = slurp(fs::path(r.out_dir) / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"completed\""), std::string::npos);
  EXPECT_EQ(summary.find("nan"), std::string::npos);
  EXPECT_EQ(summary.find("inf"), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::path(r.out_dir) / "scenario.yaml"));
  EXPECT_TRUE(fs::exists(fs::path(r.out_dir) / "controller.yaml"));
}

TEST(Host, ZeroTorqueAfterReleaseFallsAndTheSummarySaysSo) {
  const RunResult r = run(kFall, "joint_pd", "fall");
  ASSERT_EQ(r.outcome, "fell") << r.reason;
  EXPECT_GT(r.fall_time, 1.0);  // not before the release
  EXPECT_LT(r.fall_time, 4.0);
  EXPECT_NEAR(r.end_time, r.fall_time, 1e-12);
  EXPECT_NE(r.reason.find("at t="), std::string::npos) << r.reason;
  const Csv c = readLog(fs::path(r.out_dir));
  EXPECT_EQ(static_cast<long>(c.rows.size()), r.ticks);
  for (const auto& row : c.rows) ASSERT_EQ(row[c.col("tau.lKnee")], 0.0);
  // After the release the harness pulls no more.
  EXPECT_EQ(c.rows.back()[c.col("harness.force.z")], 0.0);
  const std::string summary = slurp(fs::path(r.out_dir) / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"fell\""), std::string::npos);
  EXPECT_NE(summary.find(r.reason), std::string::npos);
}

TEST(Host, TwoRunsGiveIdenticalLogBytes) {
  const std::vector<std::string> sets = {"duration=1.5", "harness.release_time=0.5",
                                         "disturbances=[{link: Torso, force: [0, -40, 0], start: 0.2, duration: 0.2}]"};
  const RunResult a = run(kFall, "joint_pd", "det_a", sets);
  const RunResult b = run(kFall, "joint_pd", "det_b", sets);
  const std::string la = slurp(fs::path(a.out_dir) / "log.h5"), lb = slurp(fs::path(b.out_dir) / "log.h5");
  EXPECT_GT(la.size(), 100000u);
  EXPECT_TRUE(la == lb) << "log.h5 differs between two identical runs";
}

TEST(Host, DisturbanceIsLoggedAsApplied) {
  const RunResult r = run(kHang, "joint_pd", "dist",
                          {"duration=0.5", "disturbances=[{link: Torso, force: [0, -50, 0], torque: [0, 0, 2], "
                                           "start: 0.1, duration: 0.1}]"});
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  const Csv c = readLog(fs::path(r.out_dir));
  int pushed = 0;
  for (const auto& row : c.rows) {
    const double t = row[c.col("time")];
    const bool on = t >= 0.1 - 1e-9 && t < 0.2 - 1e-9;
    EXPECT_EQ(row[c.col("dist.0.force.y")], on ? -50.0 : 0.0) << t;
    EXPECT_EQ(row[c.col("dist.0.torque.z")], on ? 2.0 : 0.0) << t;
    pushed += on;
  }
  EXPECT_EQ(pushed, 100);
  // The harness spring resists the push: its lateral force rises towards +50 N.
  double peak = 0;
  for (const auto& row : c.rows) peak = std::max(peak, row[c.col("harness.force.y")]);
  EXPECT_GT(peak, 20.0);
}

TEST(Host, FallReasons) {
  // A non-foot body on the ground (no height threshold).
  RunResult r = run(kFall, "joint_pd", "nonfoot", {"termination.min_base_height=-.inf"});
  ASSERT_EQ(r.outcome, "fell");
  EXPECT_EQ(r.reason.rfind("link ", 0), 0u) << r.reason;
  EXPECT_NE(r.reason.find(" touched the ground at t="), std::string::npos) << r.reason;
  // A foot that must stay in contact but never touches (the robot hangs).
  r = run(kHang, "joint_pd", "contact", {"termination.must_stay_in_contact=[{links: [lFootFront], from: 0.5}]"});
  ASSERT_EQ(r.outcome, "fell");
  EXPECT_EQ(r.reason, "link lAnkle left contact at t=0.500 (must stay in contact from 0.500 s)");
  // end_on_fall: false keeps running to the end, but the outcome stays "fell".
  r = run(kFall, "joint_pd", "keepgoing", {"termination.end_on_fall=false", "duration=3"});
  ASSERT_EQ(r.outcome, "fell");
  EXPECT_NEAR(r.end_time, 3.0, 1e-9);
  EXPECT_LT(r.fall_time, 3.0);
}

TEST(Host, ControllerFailuresAreResults) {
  RunResult r = run(kHang, testPlugin("nan"), "nan", {"duration=0.1"});
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_EQ(r.reason, "controller returned non-finite torque on joint lHipRoll at t=0.010");
  EXPECT_EQ(readLog(fs::path(r.out_dir)).rows.size(), 10u);  // ticks 0..9 logged
  EXPECT_NE(slurp(fs::path(r.out_dir) / "summary.json").find("\"outcome\": \"failed\""), std::string::npos);

  r = run(kHang, testPlugin("step_error"), "steperr", {"duration=0.1"});
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_EQ(r.reason, "controller step failed at t=0.010: test_plugin: step failed on purpose");

  r = run(kHang, testPlugin("create_fails"), "createfail", {"duration=0.1"});
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_EQ(r.reason, testPlugin("create_fails") + ": create failed: test_plugin: refusing to start on purpose");
}

TEST(Host, BadNamesAreScenarioErrors) {
  auto error = [](const std::vector<std::string>& sets) -> std::string {
    try {
      run(kHang, "joint_pd", "badname", sets);
    } catch (const pb::host::ScenarioError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_EQ(error({"initial.q.lFoo=0.1"}), kHang + ": initial.q.lFoo: no actuated joint 'lFoo' in " + kSrc + "/robots/draco2/draco2.urdf");
  EXPECT_EQ(error({"contacts.frames=[lFootFront, nose]"}),
            kHang + ": contacts.frames.1: no link 'nose' with a body in " + kSrc + "/robots/draco2/draco2.urdf");
  EXPECT_EQ(error({"disturbances=[{link: Tail, duration: 1}]"}),
            kHang + ": disturbances.0.link: no link 'Tail' in " + kSrc + "/robots/draco2/draco2.urdf");
}

// The CLI: exit codes, and a segfaulting plugin in its own process.
namespace {
struct Proc {
  int status = -1;
  std::string err;
};
Proc shell(const std::string& args, const std::string& name) {
  const fs::path err = outDir(name + "_stderr");
  const std::string cmd = std::string(PB_PUSHBENCH) + " " + args + " >/dev/null 2>" + err.string();
  Proc p;
  // system() runs /bin/sh -c: the shell reports a signal death as 128 + signal.
  p.status = std::system(cmd.c_str());
  p.err = slurp(err);
  return p;
}
}  // namespace

TEST(Cli, ExitCodes) {
  EXPECT_EQ(WEXITSTATUS(shell("--version", "v").status), 0);
  EXPECT_EQ(WEXITSTATUS(shell("run --help", "h").status), 0);
  EXPECT_EQ(WEXITSTATUS(shell("run " + kHang + " --controller joint_pd --set duration=0.05 --out " + outDir("cli0").string(), "ok").status), 0);
  const Proc bad = shell("run " + kHang + " --controller joint_pd --set physics.friction=-1", "bad");
  EXPECT_EQ(WEXITSTATUS(bad.status), 2);
  EXPECT_EQ(bad.err, kHang + ": --set physics.friction: must be >= 0, got -1\n");
  const Proc notplugin = shell("run " + kHang + " --controller " + testPlugin("wrong_major"), "major");
  EXPECT_EQ(WEXITSTATUS(notplugin.status), 2);
  EXPECT_EQ(notplugin.err, testPlugin("wrong_major") + ": ABI major 2, host speaks 1\n");
  const Proc nan = shell("run " + kHang + " --controller " + testPlugin("nan") + " --out " + outDir("clinan").string(), "nan");
  EXPECT_EQ(WEXITSTATUS(nan.status), 1);
  EXPECT_NE(nan.err.find("non-finite torque on joint lHipRoll"), std::string::npos) << nan.err;
  EXPECT_EQ(WEXITSTATUS(shell("frobnicate", "unk").status), 2);
  for (const char* help : {"--help", "list --help", "compare --help", "sweep --help", "model --help"})
    EXPECT_EQ(WEXITSTATUS(shell(help, "help").status), 0) << help;
  EXPECT_EQ(WEXITSTATUS(shell("run " + kHang + " --controller joint_pd --bogus", "bogus").status), 2);
  // `list` shows joint_pd with its description (stdout captured here).
  const std::string listing = outDir("list").string();
  ASSERT_EQ(std::system((std::string(PB_PUSHBENCH) + " list > " + listing).c_str()), 0);
  EXPECT_NE(slurp(listing).find("joint_pd         1.0.0    joint-space PD"), std::string::npos) << slurp(listing);
}

TEST(Cli, SegfaultingPluginDiesWithAClearReasonAndKeepsTheLog) {
  const fs::path out = outDir("segv");
  const std::string cmd = std::string("exec ") + PB_PUSHBENCH + " run " + kHang + " --controller " + testPlugin("segfault") +
                          " --out " + out.string();
  // In a child process: the crash must not take the test down.
  const fs::path err = outDir("segv_stderr");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const rlimit no_core{0, 0};  // a crash test must not leave a core file behind
    setrlimit(RLIMIT_CORE, &no_core);
    std::freopen(err.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGSEGV);
  EXPECT_EQ(slurp(err), "pushbench: run crashed with SIGSEGV at t=0.020 s; log kept in " + out.string() + "\n");
  // Flushed every tick: ticks 0..19 are on disk.
  EXPECT_EQ(readLog(out).rows.size(), 20u);
  EXPECT_NE(slurp(out / "summary.json").find("did not finish"), std::string::npos);
}

TEST(Compare, SplitValuesRespectsBrackets) {
  EXPECT_EQ(pb::host::splitValues("1,2.5,-3"), (std::vector<std::string>{"1", "2.5", "-3"}));
  EXPECT_EQ(pb::host::splitValues("[0,-10,0],[0,-20,0]"), (std::vector<std::string>{"[0,-10,0]", "[0,-20,0]"}));
  EXPECT_EQ(pb::host::splitValues("{a: 1, b: 2},'x,y'"), (std::vector<std::string>{"{a: 1, b: 2}", "'x,y'"}));
  EXPECT_EQ(pb::host::splitValues("5"), (std::vector<std::string>{"5"}));
}

// A crashing and a NaN-producing plugin fail their own runs; the good one finishes.
TEST(Compare, EachControllerInItsOwnProcess) {
  const fs::path out = outDir("compare");
  const Proc p = shell("compare " + kHang + " --controller joint_pd --controller " + testPlugin("segfault") +
                           " --controller " + testPlugin("nan") + " --set duration=0.3 --set metrics.window=[0,0.3] --out " +
                           out.string(),
                       "compare");
  EXPECT_EQ(WEXITSTATUS(p.status), 1) << p.err;  // some run failed
  const std::string csv = slurp(out / "compare.csv");
  EXPECT_NE(csv.find("\njoint_pd,completed,0.29999999999999999,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\npbtest_segfault,crashed,0.02,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("killed by SIGSEGV at t=0.020 s"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\npbtest_nan,failed,"), std::string::npos) << csv;
  for (const char* f : {"com_x.svg", "com_y.svg", "com_z.svg"}) EXPECT_EQ(slurp(out / f).rfind("<svg ", 0), 0u) << f;
  // No controller here publishes a force estimate: no (empty) estimate plot, and no link to one.
  EXPECT_FALSE(fs::exists(out / "force_estimate.svg"));
  EXPECT_EQ(slurp(out / "compare.md").find("force_estimate.svg"), std::string::npos);
  EXPECT_NE(slurp(out / "compare.md").find("| joint_pd | completed |"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "joint_pd" / "log.h5"));
}

// The largest push survived: a hanging robot with a harness "survives" any
// push unless the base-height rule catches the swing; 0 N and 20 N stay up,
// 3000 N knocks the base below 1.05 m.
TEST(Compare, SweepFindsTheLargestAmplitudeSurvived) {
  const fs::path out = outDir("sweep");
  const Proc p = shell("sweep " + kHang +
                           " --controller joint_pd --set duration=0.4 --set termination.min_base_height=1.05"
                           " --set 'disturbances=[{link: Torso, force: [0, 0, 0], start: 0.1, duration: 0.2}]'"
                           " --set 'disturbances.0.force=[0,0,0],[0,0,-20],[0,0,-3000]' -j 2 --out " +
                           out.string(),
                       "sweep");
  EXPECT_EQ(WEXITSTATUS(p.status), 0) << p.err;
  const std::string md = slurp(out / "sweep.md");
  EXPECT_NE(md.find("| joint_pd | 20 | 2/3 |"), std::string::npos) << md;
  const std::string csv = slurp(out / "sweep.csv");
  EXPECT_NE(csv.find("joint_pd,force_0_0_-3000,\"[0,0,-3000]\",3000,fell,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out / "joint_pd" / "force_0_0_-3000" / "summary.json"));
  // Plots over the amplitude: the end time (the fall at 3000 N ends that run
  // early); joint_pd publishes no CoM reference, so there is no peak-deviation
  // data and no (empty) plot of it.
  EXPECT_TRUE(fs::exists(out / "sweep_end_time.svg"));
  EXPECT_NE(md.find("(sweep_end_time.svg)"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(out / "sweep_peak_deviation.svg"));
  EXPECT_EQ(md.find("sweep_peak_deviation.svg"), std::string::npos) << md;
}

// On a 2-D grid the threshold is per value of the other axis: a 3000 N push
// for 0.15 s knocks the hanging robot down, one of 5 ms does not, so the
// largest amplitude survived is 20 at the long push and 3000 at the short one
// (the best over both axes would say 3000 for both). Progress lines name the
// point and how it ended. A smaller re-sweep into the same folder leaves none
// of the earlier run folders behind.
TEST(Compare, SweepThresholdIsPerValueOfTheOtherAxis) {
  const fs::path out = outDir("sweep2d");
  const std::string base = "sweep " + kHang +
                           " --controller joint_pd --set duration=0.25 --set termination.min_base_height=1.05"
                           " --set 'disturbances=[{link: Torso, force: [0, 0, 0], start: 0.05, duration: 0.15}]' -j 2"
                           " --out " + out.string();
  const Proc p = shell(base + " --set 'disturbances.0.force=[0,0,0],[0,0,-20],[0,0,-3000]'"
                              " --set disturbances.0.duration=0.15,0.005",
                       "sweep2d");
  EXPECT_EQ(WEXITSTATUS(p.status), 0) << p.err;
  const std::string md = slurp(out / "sweep.md");
  EXPECT_NE(md.find("| joint_pd | `disturbances.0.duration=0.15` | 20 | 2/3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| joint_pd | `disturbances.0.duration=0.005` | 3000 | 3/3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("never the best over them"), std::string::npos) << md;
  EXPECT_NE(p.err.find("] joint_pd disturbances.0.force=[0,0,-3000] disturbances.0.duration=0.15: fell at t="),
            std::string::npos)
      << p.err;
  EXPECT_NE(p.err.find("] joint_pd disturbances.0.force=[0,0,-3000] disturbances.0.duration=0.005: completed at t=0.250 s"),
            std::string::npos)
      << p.err;
  EXPECT_TRUE(fs::exists(out / "joint_pd" / "force_0_0_-3000__duration_0.15" / "summary.json"));
  const Proc again = shell(base + " --set 'disturbances.0.force=[0,0,0],[0,0,-20]'", "sweep2d_again");
  EXPECT_EQ(WEXITSTATUS(again.status), 0) << again.err;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(out / "joint_pd"))
    if (e.path().filename().string()[0] != '.') left.push_back(e.path().filename().string());  // not the marker and lock
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"force_0_0_-20", "force_0_0_0"}));
  EXPECT_EQ(slurp(out / "sweep.csv").find("duration"), std::string::npos);
}

// Run folder names show the values, are safe (no separator, no leading dot)
// and unique even when two values sanitise alike.
TEST(Compare, SweepPointNamesAreReadableSafeAndUnique) {
  const std::vector<std::string> keys = {"disturbances.0.force", "controller_config.kp"};
  const std::vector<std::vector<std::string>> values = {{"[0,-10,0]", "[0, -10, 0]", "../etc/x"}, {"1.5"}};
  const std::vector<std::vector<std::size_t>> grid = {{0, 0}, {1, 0}, {2, 0}};
  const auto names = pb::host::sweepPointNames(keys, values, grid);
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names[0], "force_0_-10_0__kp_1.5");
  EXPECT_EQ(names[1], "force_0_-10_0__kp_1.5_2");
  EXPECT_EQ(names[2], "force_.._etc_x__kp_1.5");
  const std::string long_value(200, '7');
  const auto cut = pb::host::sweepPointNames({"a"}, {{long_value}}, {{0}});
  EXPECT_EQ(cut[0].size(), 80u);
}

// Newton through the whole pipeline: a free robot (no gravity, no ground, no
// harness, zero joint torques) pushed on the torso gains exactly the applied
// impulse; internal joint forces cannot change its total momentum. After the
// push the CoM moves at v = impulse / m (semi-implicit Euler: the position
// difference of two ticks is h times the new velocity).
TEST(Host, PushOnAFreeRobotChangesMomentumByTheImpulse) {
  const Eigen::Vector3d F(3, -12, 5);
  const double start = 0.05, T = 0.1, dt = 1e-3;
  for (const std::string shape : {"constant", "impact"}) {
    const RunResult r = run(kFall, "joint_pd", "newton_" + shape,
                            {"duration=0.3", "physics.gravity=[0,0,0]", "physics.ground_plane=false",
                             "harness.enabled=false", "termination.min_base_height=-.inf",
                             "disturbances=[{link: Torso, point: [0.05, 0.02, 0.1], force: [3, -12, 5], shape: " + shape +
                                 ", start: 0.05, duration: 0.1}]"});
    ASSERT_EQ(r.outcome, "completed") << r.reason;
    const Scenario sc = pb::host::loadScenario(kFall);
    const double m = pb::world::World(sc.robot, sc.physics, sc.harness).totalMass();
    // Impulse of the tick-sampled profile, from the shape's definition.
    double s_sum = 0;
    for (long k = 0; k < 300; ++k) {
      const double t = k * dt;
      if (t < start - 1e-9 || t >= start + T - 1e-9) continue;
      s_sum += (shape == "constant" ? 1.0 : std::sin(M_PI * (t - start) / T)) * dt;
    }
    const Eigen::Vector3d v_expected = F * s_sum / m;
    const Csv c = readLog(fs::path(r.out_dir));
    const std::size_t cx = c.col("com.x");
    for (std::size_t k = 200; k + 1 < c.rows.size(); k += 20) {
      const Eigen::Vector3d v((c.rows[k + 1][cx] - c.rows[k][cx]) / dt, (c.rows[k + 1][cx + 1] - c.rows[k][cx + 1]) / dt,
                              (c.rows[k + 1][cx + 2] - c.rows[k][cx + 2]) / dt);
      EXPECT_NEAR((v - v_expected).norm(), 0.0, 1e-6 * v_expected.norm()) << shape << " t=" << c.rows[k][0]
                                                                            << " v=" << v.transpose()
                                                                            << " expected " << v_expected.transpose();
    }
  }
}

namespace {

// A 10 kg, 0.2 m box on the ground, its link the one contact frame, driven by pbtest_minor2,
// which echoes the wrench it is handed (w0.*) as telemetry.
RunResult restingBox(const std::string& name, const std::string& sensors) {
  const fs::path dir = outDir(name + "_in");
  fs::create_directories(dir);
  std::ofstream(dir / "box.urdf") << R"(<robot name="box"><link name="box"><inertial><mass value="10"/>
  <origin xyz="0 0 0"/><inertia ixx="0.0666666666666667" iyy="0.0666666666666667" izz="0.0666666666666667" ixy="0" ixz="0" iyz="0"/>
  </inertial><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link></robot>)";
  std::ofstream(dir / "box.yaml") << "description: a resting box\nrobot: box.urdf\nduration: 1.0\n"
                                     "initial: {base_position: [0, 0, 0.1]}\ncontacts: {frames: [box]}\n" + sensors;
  const Scenario sc = pb::host::loadScenario((dir / "box.yaml").string());
  pb::host::RunOptions o;
  o.controller = testPlugin("minor2");
  o.out_dir = outDir(name).string();
  return pb::host::runScenario(sc, o);
}

}  // namespace

// pb_state.contact_wrench is ODE's contact feedback: at tick k+1 the plugin is handed the wrench
// the log records (contact.box.*, the summed feedback, world axes) for the step of tick k, turned
// into the box frame; resting, its normal force is m g. With force noise it is the measured
// column (meas.wrench.*), off the feedback by about force_std.
TEST(Host, TheMeasuredContactWrenchIsOdesContactFeedback) {
  const double mg = 10 * 9.81;
  for (const bool noisy : {false, true}) {
    const RunResult r = restingBox(noisy ? "wrench_noisy" : "wrench", noisy ? "sensors: {seed: 3, force_std: 5, torque_std: 0.5}\n" : "");
    ASSERT_EQ(r.outcome, "completed") << r.reason;
    const Csv c = readLog(fs::path(r.out_dir));
    const char* const axes[] = {"x", "y", "z"};
    double worst = 0.0, noise2 = 0.0, fz_last = NAN;
    int n = 0;
    for (std::size_t k = 0; k + 1 < c.rows.size(); ++k) {
      const auto& row = c.rows[k];
      const auto& next = c.rows[k + 1];
      const Eigen::Quaterniond q(next[c.col("contact.box.quat.w")], next[c.col("contact.box.quat.x")],
                                 next[c.col("contact.box.quat.y")], next[c.col("contact.box.quat.z")]);
      Eigen::Vector3d f, t, hf, ht, mf;
      for (int a = 0; a < 3; ++a) {
        f[a] = row[c.col(std::string("contact.box.force.") + axes[a])];
        t[a] = row[c.col(std::string("contact.box.torque.") + axes[a])];
        hf[a] = next[c.col(std::string("tm.w0.f") + axes[a])];
        ht[a] = next[c.col(std::string("tm.w0.t") + axes[a])];
        if (noisy) mf[a] = next[c.col(std::string("meas.wrench.box.force.") + axes[a])];
      }
      const Eigen::Matrix3d Rt = q.toRotationMatrix().transpose();
      if (noisy) {
        EXPECT_EQ(mf, hf) << "the plugin is handed the measured column, t=" << next[0];
        noise2 += (hf - Rt * f).squaredNorm();
        n += 3;
      } else {
        worst = std::max({worst, (hf - Rt * f).norm(), (ht - Rt * t).norm()});
      }
      fz_last = hf.z();
    }
    if (noisy) {
      EXPECT_NEAR(std::sqrt(noise2 / n), 5.0, 0.25) << "rms force noise";
    } else {
      EXPECT_LT(worst, 1e-9 * mg) << "the handed wrench is the feedback in the box frame";
      EXPECT_NEAR(fz_last, mg, 1e-3 * mg) << "resting: the normal force carries the weight";
      EXPECT_EQ(c.rows[0][c.col("tm.w0.fz")], 0.0) << "before the first step nothing has been measured";
    }
  }
}

// A key that came from --set is named as such in the controller's create error, not as a key of the file.
TEST(Host, SetKeysAreNamedAsTheSourceOfAControllerError) {
  const RunResult r = run(kHang, "joint_pd", "set_source", {"controller.kd.lFoo=1", "duration=0.01"});
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_EQ(r.reason, pb::host::resolveController("joint_pd") + ": create failed: " + kHang +
                          ": --set controller.kd.lFoo: no joint 'lFoo' in the robot");
  EXPECT_TRUE(r.bad_config);  // the plugin said so (pb_create_info.config_refused)
}

// The hang scenario configures joint_pd by name: another controller does not receive its gains.
TEST(Host, PerControllerConfigurations) {
  const Scenario sc = pb::host::loadScenario(kHang);
  EXPECT_EQ(sc.configFor("joint_pd").path, kSrc + "/robots/draco2/joint_pd.yaml");
  EXPECT_NE(sc.configFor("joint_pd").text.find("kp"), std::string::npos);
  EXPECT_EQ(sc.configFor("wblc_fixed").path, "");
  EXPECT_EQ(sc.configFor("wblc_fixed").text, "{}\n");
  const RunResult r = run(kHang, testPlugin("good"), "other_controller", {"duration=0.01"});
  EXPECT_EQ(slurp(fs::path(r.out_dir) / "controller.yaml"), "{}\n");
}

// summary.json is written and read by one definition: a record survives the round trip.
TEST(Host, RunRecordRoundTrip) {
  const RunResult r = run(kFall, "joint_pd", "record", {"duration=1.2", "harness.release_time=1.0"});
  const std::string file = (fs::path(r.out_dir) / "summary.json").string();
  const RunResult back = pb::host::readRunRecord(file);
  EXPECT_EQ(pb::host::summaryJson(back), slurp(file));
  EXPECT_EQ(back.outcome, r.outcome);
  EXPECT_EQ(back.ticks, r.ticks);
  EXPECT_EQ(back.clamps, r.clamps);
  EXPECT_EQ(back.joint_names, r.joint_names);
  EXPECT_EQ(back.metrics.d_max, r.metrics.d_max);
  std::string text = slurp(file);
  text.replace(text.find("\"schema_version\": 2"), 19, "\"schema_version\": 0");
  std::ofstream(file) << text;
  try {
    pb::host::readRunRecord(file);
    FAIL() << "an old schema_version must be refused";
  } catch (const pb::host::HostError& e) {
    EXPECT_EQ(std::string(e.what()), file + ": schema_version: 0, this pushbench reads 2");
  }
}

// A fall reason never prints two equal numbers as "a < b".
TEST(Host, FallReasonNumbersReadDifferently) {
  EXPECT_EQ(pb::host::formatDistinct(0.4996, 0.5), (std::pair<std::string, std::string>{"0.4996", "0.5000"}));
  EXPECT_EQ(pb::host::formatDistinct(0.498, 0.5), (std::pair<std::string, std::string>{"0.498", "0.500"}));
  const auto tiny = pb::host::formatDistinct(0.5 - 1e-12, 0.5);
  EXPECT_NE(tiny.first, tiny.second);
}
