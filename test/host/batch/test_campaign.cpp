// `pushbench campaign`: reproducible bytes, resume after a kill, the per-run
// timeout, bad campaign files, and the statistics it reports; `sweep --resume`,
// which shares the campaign's run identity and finish markers.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "pushbench/host/batch/campaign.hpp"
#include "pushbench/host/report/campaign_report.hpp"
#include "pushbench/host/batch/compare.hpp"
#include "pushbench/host/report/reports.hpp"
#include "pushbench/host/batch/campaign_stats.hpp"
#include "campaign_test_util.hpp"

namespace fs = std::filesystem;
using namespace pb::host;
using namespace pb_test;


TEST(Campaign, SameSeedGivesTheSameCsvBytes) {
  const fs::path d = scratch("repro");
  const auto a = write(d, "a.yaml", campaignText(d / "out_a"));
  const auto b = write(d, "b.yaml", campaignText(d / "out_b"));
  std::string log;
  ASSERT_EQ(run({"campaign", a.string(), "-j", "2"}, &log), 0) << log;
  ASSERT_EQ(run({"campaign", b.string(), "-j", "1"}, &log), 0) << log;
  const std::string ca = slurp(d / "out_a" / "campaign.csv");
  EXPECT_EQ(std::count(ca.begin(), ca.end(), '\n'), 1 + 6 * 2);
  EXPECT_EQ(ca, slurp(d / "out_b" / "campaign.csv"));
  // A different seed draws different samples: the bytes must differ (the test can fail).
  std::string other = campaignText(d / "out_c");
  other.replace(other.find("seed: 11"), 8, "seed: 12");
  const auto c = write(d, "c.yaml", other);
  ASSERT_EQ(run({"campaign", c.string()}, &log), 0) << log;
  EXPECT_NE(ca, slurp(d / "out_c" / "campaign.csv"));
  // The second controller's override reached its runs: its hashes differ from the first's.
  const Campaign plan = planCampaign(loadCampaign(a.string()));
  ASSERT_EQ(plan.runs.size(), 12u);
  EXPECT_NE(plan.runs[0].hash, plan.runs[1].hash);
  for (const auto& r : plan.runs) EXPECT_TRUE(r.reused) << r.dir;
}

namespace {
// `pushbench campaign FILE` in a child process, its output discarded.
pid_t startQuietCampaign(const fs::path& f) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    dup2(null, STDOUT_FILENO);
    execl(kExe.c_str(), "pushbench", "campaign", f.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}
}  // namespace

TEST(Campaign, ResumeAfterKillRunsOnlyTheMissingRuns) {
  const fs::path d = scratch("resume");
  const auto f = write(d, "c.yaml", campaignText(d / "out", "executor: {jobs: 1}\n"));
  const pid_t pid = startQuietCampaign(f);
  // Kill the campaign once 3 of its 12 runs are finished.
  auto finished = [&] {
    std::size_t n = 0;
    if (fs::exists(d / "out" / "runs"))
      for (const auto& e : fs::recursive_directory_iterator(d / "out" / "runs")) n += e.path().filename() == "exit_status";
    return n;
  };
  const auto t0 = std::chrono::steady_clock::now();
  while (finished() < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // Stopped first, so that no child starts between listing its children and the kill.
  kill(pid, SIGSTOP);
  while (processState(pid) != 'T' && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const std::vector<pid_t> orphans = childrenOf(pid);
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  // An orphaned child run ends by itself; the resume must not share its folder with it.
  for (const pid_t o : orphans)
    while (processState(o) != '\0' && processState(o) != 'Z' && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(90))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const std::size_t before = finished();
  ASSERT_GE(before, 3u);
  ASSERT_LT(before, 12u);
  EXPECT_FALSE(fs::exists(d / "out" / "campaign.csv"));
  std::string log;
  ASSERT_EQ(run({"campaign", f.string()}, &log), 0) << log;
  EXPECT_NE(log.find("12 runs, " + std::to_string(12 - before) + " to run"), std::string::npos) << log;
  EXPECT_NE(log.find(std::to_string(before) + " runs already finished"), std::string::npos) << log;
  // The resumed campaign's table is the one an uninterrupted campaign writes.
  const auto g = write(d, "g.yaml", campaignText(d / "clean"));
  ASSERT_EQ(run({"campaign", g.string()}, &log), 0) << log;
  EXPECT_EQ(slurp(d / "out" / "campaign.csv"), slurp(d / "clean" / "campaign.csv"));
}

// Ctrl-C (SIGINT, forwarded to the running child run): the run it stopped is
// not finished, so the resumed campaign runs it again instead of reading it
// back as "crashed".
TEST(Campaign, RunStoppedByAnInterruptRunsAgainOnResume) {
  const fs::path d = scratch("interrupt");
  const auto f = write(d, "c.yaml", campaignText(d / "out", "executor: {jobs: 1}\n"));
  const pid_t pid = startQuietCampaign(f);
  // Run folders by state: finished (exit_status), or started and not finished (run.log only).
  auto count = [&](bool finished) {
    std::size_t n = 0;
    if (fs::exists(d / "out" / "runs"))
      for (const auto& e : fs::recursive_directory_iterator(d / "out" / "runs"))
        if (e.path().filename() == "run.log") n += fs::exists(e.path().parent_path() / "exit_status") == finished;
    return n;
  };
  const pid_t stopped = interruptDuringAChildRun(pid, [&] { return count(true) >= 3; });
  if (stopped < 0) kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  ASSERT_GT(stopped, 0) << "no child run seen in progress after 3 finished";
  EXPECT_GE(count(false), 1u);
  std::string log;
  ASSERT_EQ(run({"campaign", f.string()}, &log), 0) << log;
  const std::string csv = slurp(d / "out" / "campaign.csv");
  EXPECT_EQ(csv.find("crashed"), std::string::npos) << csv;
  const auto g = write(d, "g.yaml", campaignText(d / "clean"));
  ASSERT_EQ(run({"campaign", g.string()}, &log), 0) << log;
  EXPECT_EQ(csv, slurp(d / "clean" / "campaign.csv"));
}

// A record cut short after its run was marked finished (a full disk, the
// machine going down) is no result: the resumed campaign runs it again
// instead of counting it failed in the statistics.
TEST(Campaign, ATruncatedSummaryRunsAgainOnResume) {
  const fs::path d = scratch("truncated");
  const auto f = write(d, "c.yaml", campaignText(d / "out"));
  std::string log;
  ASSERT_EQ(run({"campaign", f.string()}, &log), 0) << log;
  const std::string clean = slurp(d / "out" / "campaign.csv");
  fs::path cut;
  for (const auto& e : fs::recursive_directory_iterator(d / "out" / "runs"))
    if (e.path().filename() == "summary.json") {
      cut = e.path();
      break;
    }
  ASSERT_FALSE(cut.empty());
  const std::string whole = slurp(cut);
  std::ofstream(cut, std::ios::trunc) << whole.substr(0, whole.size() / 2);
  ASSERT_EQ(run({"campaign", f.string()}, &log), 0) << log;
  EXPECT_EQ(slurp(d / "out" / "campaign.csv"), clean);
  EXPECT_NE(slurp(cut).find("\"outcome\": \"completed\""), std::string::npos) << slurp(cut);
}

TEST(Campaign, ChangedCampaignRemovesStaleRunsAndNeverReadsThem) {
  const fs::path d = scratch("stale");
  const auto f = write(d, "c.yaml", campaignText(d / "out"));
  std::string log;
  ASSERT_EQ(run({"campaign", f.string()}, &log), 0) << log;
  std::string changed = campaignText(d / "out");
  changed.replace(changed.find("values: [0.5, 1.0]"), 18, "values: [0.5, 0.8]");
  write(d, "c.yaml", changed);
  ASSERT_EQ(run({"campaign", f.string()}, &log), 0) << log;
  EXPECT_NE(log.find("12 runs, 6 to run"), std::string::npos) << log;
  EXPECT_NE(log.find("6 stale run folders removed"), std::string::npos) << log;
  const std::string csv = slurp(d / "out" / "campaign.csv");
  EXPECT_NE(csv.find(",0.8,"), std::string::npos);
  EXPECT_EQ(csv.find(",1.0,"), std::string::npos);
  std::size_t folders = 0;
  for (const auto& e : fs::directory_iterator(d / "out" / "runs" / "joint_pd")) folders += e.is_directory();
  EXPECT_EQ(folders, 6u);
}

TEST(Campaign, HangingPluginIsStoppedByTheTimeoutAndRecorded) {
  const fs::path d = scratch("timeout");
  const std::string text = "scenario: " + kSrc + "/scenarios/draco2_hang.yaml\nset: {duration: 0.5}\n"
                           "controllers:\n  - {plugin: " PB_TEST_PLUGIN_DIR "/pbtest_hang.so}\n  - {plugin: joint_pd}\n"
                           "timeout: 1\nout: " + (d / "out").string() + "\n";
  const auto f = write(d, "c.yaml", text);
  std::string log;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(run({"campaign", f.string()}, &log), 1) << log;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(30));
  const std::string csv = slurp(d / "out" / "campaign.csv");
  EXPECT_NE(csv.find(",pbtest_hang,,,timeout,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",joint_pd,,,completed,"), std::string::npos) << csv;
}

// Planning the campaign `text`, written as `file`, fails with one line holding `what`.
void expectCampaignError(const fs::path& file, const std::string& text, const std::string& what) {
  std::ofstream(file) << text;
  try {
    planCampaign(loadCampaign(file.string()));
    ADD_FAILURE() << "no error for: " << text;
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

// Every campaign the project ships loads and plans (each sample's scenario is
// checked by the plan), with every sample run by every controller.
TEST(Campaign, ShippedCampaignsPlan) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(kSrc) / "scenarios" / "campaigns")) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const Campaign c = planCampaign(loadCampaign(e.path().string()));
    EXPECT_GT(c.samples.size(), 0u) << e.path();
    EXPECT_EQ(c.runs.size(), c.samples.size() * c.spec.controllers.size()) << e.path();
  }
  EXPECT_GE(files, 3);
}

TEST(Campaign, BadFilesNameTheFileLineAndKey) {
  const fs::path d = scratch("bad");
  auto expectError = [&](const std::string& text, const std::string& what) { expectCampaignError(d / "bad.yaml", text, what); };
  const std::string head = "scenario: " + kSrc + "/scenarios/draco2_hang.yaml\ncontrollers: [joint_pd]\n";
  expectError(head + "grid:\n  - {key: physics.friction, valus: [1]}\n", "bad.yaml:4: grid.0.valus: unknown key");
  expectError(head + "random: {samples: 0, axes: [{key: a, uniform: [0, 1]}]}\n", "random.samples: must be in [1,");
  expectError(head + "grid:\n  - {key: physics.friction, values: [-1]}\n", "physics.friction: must be >= 0");
  expectError(head + "keep: everything\n", "bad.yaml:3: keep: must be summary or log");
  expectError(head + "repetitions: 3\n", "repetitions: more than one repetition needs keys");
  expectError("scenario: x.yaml\ncontrollers: [joint_pd, joint_pd]\n", "controllers.1.label: 'joint_pd' given twice");
  expectError(head + "grid:\n  - {key: physics.friction, values: [1, 1]}\n", "run the same scenario");
}

// A campaign path naming a device or a folder is refused before anything is read from it:
// /dev/zero, read as a file, would never end.
TEST(Campaign, DeviceOrFolderAsTheCampaignFileIsRefused) {
  for (const std::string& path : {std::string("/dev/zero"), scratch("folder").string()}) {
    SCOPED_TRACE(path);
    try {
      loadCampaign(path);
      ADD_FAILURE() << "no error";
    } catch (const std::exception& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot read the file: ", 0), 0u) << e.what();
    }
  }
}

// A key swept twice (two axes, or an axis and a controller's own `set:`):
// every run would take one value while the table showed the other's, so it
// is refused, naming the key and the line.
TEST(Campaign, KeySweptTwiceIsAnErrorNamingIt) {
  const fs::path d = scratch("twice");
  auto expectError = [&](const std::string& text, const std::string& what) { expectCampaignError(d / "twice.yaml", text, what); };
  const std::string head = "scenario: " + kSrc + "/scenarios/draco2_hang.yaml\n";
  expectError(head + "controllers: [joint_pd]\ngrid:\n  - {key: physics.friction, values: [0.5, 1]}\n"
                     "  - {key: physics.friction, values: [0.7, 0.9]}\n",
              "twice.yaml:5: physics.friction: swept by two axes");
  expectError(head + "controllers: [joint_pd]\ngrid:\n  - {key: physics.friction, values: [0.5, 1]}\n"
                     "random:\n  samples: 2\n  axes:\n    - {key: physics.friction, uniform: [0.2, 0.3]}\n",
              "twice.yaml:8: physics.friction: swept by two axes");
  expectError(head + "controllers:\n  - {plugin: joint_pd, set: {physics.friction: 0.3}}\n"
                     "grid:\n  - {key: physics.friction, values: [0.5, 1]}\n",
              "controllers.0.set: physics.friction is an axis");
  expectError(head + "controllers: [joint_pd]\nset: {physics.friction: 0.3}\n"
                     "grid:\n  - {key: physics.friction, values: [0.5, 1]}\n",
              "twice.yaml:3: set: physics.friction is an axis");
  expectError(head + "controllers: [joint_pd]\nset: {duration: 0.3, duration: 0.4}\n", "set: duration given twice");
}

// `sweep --resume` with the campaign's run identity and finish markers: a
// sweep interrupted by SIGINT (forwarded to the running child, which is then
// no result) resumes running only the points without a finished run, and
// its tables are those of an uninterrupted sweep; a smaller grid removes the
// folders of the points it no longer has; a changed fixed --set reruns all.
TEST(Sweep, ResumeAfterInterruptRunsOnlyTheMissingPoints) {
  const fs::path d = scratch("sweep_resume");
  const std::vector<std::string> base = {"sweep", kSrc + "/scenarios/draco2_hang.yaml", "--controller", "joint_pd",
                                         "--set", "duration=0.2", "--set", "metrics.window=[0.0, 0.2]"};
  const std::string axis = "harness.stiffness=20000,22000,24000,26000,28000,30000,32000,34000";
  auto args = [&](const fs::path& out, const std::string& a, std::vector<std::string> extra) {
    std::vector<std::string> v = base;
    v.insert(v.end(), {"--set", a, "-j", "1", "--out", out.string()});
    v.insert(v.end(), extra.begin(), extra.end());
    return v;
  };
  const fs::path out = d / "out";
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    dup2(null, STDOUT_FILENO);
    std::vector<std::string> a = args(out, axis, {});
    std::vector<char*> argv = {const_cast<char*>("pushbench")};
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    execv(kExe.c_str(), argv.data());
    _exit(127);
  }
  // Folders by state: finished (exit_status), or started and not finished (run.log only).
  auto count = [&](bool finished) {
    std::size_t n = 0;
    if (fs::exists(out / "joint_pd"))
      for (const auto& e : fs::directory_iterator(out / "joint_pd"))
        n += finished ? fs::exists(e.path() / "exit_status")
                      : fs::exists(e.path() / "run.log") && !fs::exists(e.path() / "exit_status");
    return n;
  };
  const pid_t stopped = interruptDuringAChildRun(pid, [&] { return count(true) >= 3; });
  if (stopped < 0) kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  ASSERT_GT(stopped, 0) << "no child run seen in progress after 3 finished";
  const std::size_t before = count(true);
  ASSERT_GE(before, 3u);
  ASSERT_LT(before, 8u);
  // The run the interrupt stopped is not marked finished (it would be read back as "crashed").
  EXPECT_GE(count(false), 1u);
  std::map<std::string, std::string> ids;  // finished folders and their run ids
  for (const auto& e : fs::directory_iterator(out / "joint_pd"))
    if (fs::exists(e.path() / "exit_status")) ids[e.path().string()] = slurp(e.path() / ".pushbench");
  std::string log;
  ASSERT_EQ(run(args(out, axis, {"--resume"}), &log), 0) << log;
  EXPECT_NE(log.find("8 runs, " + std::to_string(before) + " finished earlier (resumed), " + std::to_string(8 - before) +
                     " to run"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("[8/8]"), std::string::npos) << log;
  for (const auto& [dir, id] : ids) EXPECT_EQ(slurp(fs::path(dir) / ".pushbench"), id) << dir << " was run again";
  EXPECT_EQ(count(true), 8u);
  // The same tables as an uninterrupted sweep; tick_median_us is a wall-clock time and is left out.
  ASSERT_EQ(run(args(d / "clean", axis, {}), &log), 0) << log;
  auto withoutTickTime = [](const std::string& csv) {
    std::istringstream in(csv);
    std::string line, out;
    std::size_t col = std::string::npos;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream ls(line);
      for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
      if (col == std::string::npos) col = std::find(cells.begin(), cells.end(), "tick_median_us") - cells.begin();
      if (col < cells.size()) cells.erase(cells.begin() + static_cast<long>(col));
      for (const auto& c : cells) out += c + ",";
      out += "\n";
    }
    return out;
  };
  const std::string csv = slurp(out / "sweep.csv");
  EXPECT_EQ(withoutTickTime(csv), withoutTickTime(slurp(d / "clean" / "sweep.csv")));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
  EXPECT_EQ(csv.find("crashed"), std::string::npos) << csv;
  EXPECT_EQ(slurp(out / "sweep.md"), slurp(d / "clean" / "sweep.md"));
  // A smaller grid: nothing to run, the two dropped points' folders go.
  ASSERT_EQ(run(args(out, "harness.stiffness=20000,22000,24000,26000,28000,30000", {"--resume"}), &log), 0) << log;
  EXPECT_NE(log.find("6 runs, 6 finished earlier (resumed), 0 to run, 2 stale run folders removed"), std::string::npos) << log;
  std::size_t folders = 0;
  for (const auto& e : fs::directory_iterator(out / "joint_pd")) folders += e.is_directory();
  EXPECT_EQ(folders, 6u);
  // The dropped point's axis cell (a bare "32000" may also occur inside a printed number).
  EXPECT_EQ(slurp(out / "sweep.csv").find(",32000,"), std::string::npos);
  EXPECT_NE(slurp(out / "sweep.csv").find(",30000,"), std::string::npos);
  // A changed fixed override changes every run's identity: all run again.
  std::vector<std::string> longer = args(out, "harness.stiffness=20000,22000", {"--resume"});
  longer[5] = "duration=0.25";
  ASSERT_EQ(run(longer, &log), 0) << log;
  EXPECT_NE(log.find("2 runs, 0 finished earlier (resumed), 2 to run, 4 stale run folders removed"), std::string::npos) << log;
  EXPECT_NE(slurp(out / "sweep.md").find("| completed | 0.250 |"), std::string::npos) << slurp(out / "sweep.md");
}

// The same key swept twice, or swept and fixed: refused, naming the key, before anything runs.
TEST(Sweep, KeySweptTwiceIsAnErrorNamingIt) {
  const fs::path d = scratch("sweep_twice");
  const std::vector<std::string> base = {"sweep", kSrc + "/scenarios/draco2_hang.yaml", "--controller", "joint_pd",
                                         "--out", (d / "out").string()};
  auto expectError = [&](std::vector<std::string> sets, const std::string& what) {
    std::vector<std::string> a = base;
    for (const auto& s : sets) a.insert(a.end(), {"--set", s});
    std::string log;
    EXPECT_EQ(run(a, &log), 2) << log;
    EXPECT_NE(log.find(what), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(d / "out" / "joint_pd")) << "a run started";
  };
  expectError({"harness.stiffness=1000,2000", "harness.stiffness=3000,4000"},
              "--set harness.stiffness: swept twice; give all its values in one --set");
  expectError({"harness.stiffness=1000,2000", "harness.stiffness=3000"}, "--set harness.stiffness: swept and also given a fixed value");
  expectError({"harness.stiffness=3000", "harness.stiffness=1000,2000"}, "--set harness.stiffness: swept and also given a fixed value");
}

TEST(CampaignStats, WilsonIntervalMatchesPublishedValues) {
  // Newcombe (1998), Statistics in Medicine 17, table I: 81/263 -> [0.2553, 0.3662]; 0/10 -> [0, 0.2775].
  auto [lo, hi] = wilsonInterval(81, 263);
  EXPECT_NEAR(lo, 0.2553, 1e-4);
  EXPECT_NEAR(hi, 0.3662, 1e-4);
  std::tie(lo, hi) = wilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.2775, 1e-4);
  // Symmetric: k/n and (n-k)/n mirror each other.
  const auto a = wilsonInterval(3, 17), b = wilsonInterval(14, 17);
  EXPECT_NEAR(a.first, 1 - b.second, 1e-12);
  EXPECT_NEAR(a.second, 1 - b.first, 1e-12);
}

TEST(CampaignStats, SignTestIsTheExactBinomialTail) {
  EXPECT_DOUBLE_EQ(signTestP(0, 0), 1.0);
  EXPECT_NEAR(signTestP(10, 0), 2.0 / 1024.0, 1e-15);
  EXPECT_NEAR(signTestP(2, 8), 2 * (1 + 10 + 45) / 1024.0, 1e-12);
  EXPECT_DOUBLE_EQ(signTestP(5, 5), 1.0);
  EXPECT_DOUBLE_EQ(signTestP(2, 8), signTestP(8, 2));
}

TEST(CampaignStats, BootstrapRatioCoversTheTrueRatioAndIsSeeded) {
  std::vector<double> a, b;
  for (int i = 0; i < 200; ++i) {
    a.push_back(1.0 + 0.01 * i);
    b.push_back(0.8 * a.back() * (1 + 0.05 * std::sin(i)));
  }
  const RatioInterval r = bootstrapRatio(a, b, 2000, 3);
  EXPECT_EQ(r.pairs, 200);
  EXPECT_LT(r.lo, r.ratio);
  EXPECT_GT(r.hi, r.ratio);
  EXPECT_NEAR(r.ratio, 0.8, 0.01);
  EXPECT_LT(r.hi - r.lo, 0.02);
  const RatioInterval again = bootstrapRatio(a, b, 2000, 3);
  EXPECT_EQ(r.lo, again.lo);
  EXPECT_EQ(r.hi, again.hi);
  // Ratio of b/a is the inverse of a/b.
  EXPECT_NEAR(bootstrapRatio(b, a, 10, 3).ratio, 1 / r.ratio, 1e-12);
}

TEST(Campaign, StableHashIsFnv1a) {
  // FNV-1a 64 reference values: "" and "a".
  EXPECT_EQ(stableHash(""), "cbf29ce484222325");
  EXPECT_EQ(stableHash("a"), "af63dc4c8601ec8c");
}

#include "pushbench/host/run/model_mismatch.hpp"
#include "pushbench/host/scenario/scenario.hpp"
#include "pushbench/host/run/sensor_model.hpp"
#include "pushbench/host/util/text_file.hpp"
#include "pushbench/world/world.hpp"

TEST(SensorModel, DelayQuantisationAndNoiseLevel) {
  constexpr std::size_t nj = 2;
  SensorSettings s;
  s.delay_ticks = 3;
  s.encoder_resolution = 0.01;
  SensorModel m(s, nj);
  double q[nj], qd[nj] = {0, 0};
  pb_state truth{};
  truth.struct_size = sizeof truth;
  truth.num_joints = nj;
  truth.q = q;
  truth.qd = qd;
  truth.base_orientation[0] = 1;
  for (long k = 0; k < 10; ++k) {
    q[0] = 0.1 * k + 0.003;  // rounds to 0.1 k
    q[1] = -0.2;
    const pb_state& seen = m.measure(truth, k);
    const long from = std::max(0L, k - 3);
    EXPECT_NEAR(seen.q[0], 0.1 * from, 1e-12) << k;
    EXPECT_NEAR(std::remainder(seen.q[1], 0.01), 0.0, 1e-12);
  }
  // Noise: sample standard deviation of the error over many ticks, and the same seed, same draws.
  SensorSettings n;
  n.seed = 7;
  n.q_std = 0.002;
  n.base_angular_velocity_std = 0.5;
  SensorModel a(n, nj), b(n, nj);
  q[0] = q[1] = 0;
  double sum = 0, sum2 = 0, w2 = 0;
  const long N = 20000;
  for (long k = 0; k < N; ++k) {
    const double e = a.measure(truth, k).q[0];
    EXPECT_EQ(e, b.measure(truth, k).q[0]);
    sum += e;
    sum2 += e * e;
    w2 += std::pow(a.measure(truth, k).base_angular_velocity[2], 2);
  }
  EXPECT_NEAR(sum / N, 0.0, 4 * 0.002 / std::sqrt(double(N)));
  EXPECT_NEAR(std::sqrt(sum2 / N), 0.002, 0.002 * 0.03);
  EXPECT_NEAR(std::sqrt(w2 / N), 0.5, 0.5 * 0.03);
  // Without settings the truth itself is handed on.
  SensorModel off(SensorSettings{}, nj);
  EXPECT_EQ(&off.measure(truth, 0), &truth);
}

TEST(ModelMismatch, PayloadAndMassScaleReachTheWorldUrdf) {
  const std::string urdf = kSrc + "/robots/draco2/draco2.urdf";
  ModelMismatchSettings m;
  m.links.push_back({"Torso", 1.2, Eigen::Vector3d(0.02, 0, 0), 1.0});
  m.payloads.push_back({"Torso", 2.0, Eigen::Vector3d(0, 0, 0.2)});
  const fs::path d = scratch("mismatch");
  std::ofstream(d / "robot.urdf") << perturbUrdf(readTextFile(urdf), kSrc + "/robots/draco2", m, "test");
  pb::world::PhysicsSettings physics;
  pb::world::HarnessSettings harness;
  pb::world::World nominal(urdf, physics, harness), perturbed((d / "robot.urdf").string(), physics, harness);
  // Torso 9.67 kg in the URDF: +20 % is +1.934 kg, and the payload 2 kg.
  EXPECT_NEAR(perturbed.totalMass() - nominal.totalMass(), 0.2 * 9.67 + 2.0, 1e-9);
  // An unknown link is an error naming the key.
  ModelMismatchSettings bad;
  bad.links.push_back({"Tail", 2.0, Eigen::Vector3d::Zero(), 1.0});
  try {
    perturbUrdf(readTextFile(urdf), "", bad, "f.yaml");
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("f.yaml: model_mismatch.links.Tail: no link 'Tail'"), std::string::npos) << e.what();
  }
}

TEST(RandomPushes, SeededAndAppendedToTheTimeline) {
  const std::string base = kSrc + "/scenarios/draco2_push_stand.yaml";
  const std::string rp = "random_pushes={count: 4, seed: 9, links: [Torso], magnitude: [10, 20], start: [11, 12], duration: [0.1, 0.2]}";
  const Scenario a = loadScenario(base, {rp}), b = loadScenario(base, {rp});
  ASSERT_EQ(a.disturbances.size(), 5u);
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_EQ(a.disturbances[i].force, b.disturbances[i].force);
    const double f = a.disturbances[i].force.norm();
    EXPECT_GE(f, 10.0);
    EXPECT_LE(f, 20.0);
    EXPECT_GE(a.disturbances[i].start, 11.0);
    EXPECT_LT(a.disturbances[i].start, 12.0);
  }
  std::string other = rp;
  other.replace(other.find("seed: 9"), 7, "seed: 8");
  EXPECT_NE(loadScenario(base, {other}).disturbances[1].force, a.disturbances[1].force);
  try {
    loadScenario(base, {"random_pushes={count: 1, links: [Torso], magnitude: [10, 5], start: [1, 2], duration: [1, 2]}"});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("random_pushes.magnitude"), std::string::npos) << e.what();
  }
}

namespace {

// A finished campaign made up in memory: wblc_fixed and wblc_adaptive on pushes of 10 and 20 N at 0 and
// 90 degrees; `survive` says whether every run completed (else every run fell).
Campaign syntheticCampaign(const fs::path& out, bool survive) {
  Campaign c;
  c.spec.file = (out / "synthetic.yaml").string();
  c.spec.scenario = "draco2_push_stand.yaml";
  c.spec.magnitude_key = "disturbances.0.force";
  c.spec.controllers = {{"wblc_fixed", "wblc_fixed", {}}, {"wblc_adaptive", "wblc_adaptive", {}}};
  c.axis_keys = {"disturbances.0.force"};
  c.out_dir = out.string();
  for (double magnitude : {10.0, 20.0})
    for (double direction : {0.0, 90.0}) {
      CampaignSample s;
      s.index = c.samples.size();
      s.values = {"[...]"};
      s.magnitude = magnitude;
      s.direction_deg = direction;
      c.samples.push_back(s);
      for (std::size_t k = 0; k < 2; ++k) {
        CampaignRun r;
        r.sample = s.index;
        r.controller = k;
        r.hash = std::to_string(s.index) + std::to_string(k);
        r.outcome = survive ? "completed" : "fell";
        r.result.outcome = r.outcome;
        r.result.metrics.iae = survive ? 0.001 * (1 + s.index + k) : NAN;
        c.runs.push_back(r);
      }
    }
  return c;
}

}  // namespace

// The campaign's figures as they come: the direction plot shows two controllers that both survive
// every push (drawn wide, then thin and dashed, each in its colour), with its caption inside the
// figure; the IAE CDF is a step function on a y axis from 0 to 1; campaign.md lists only the plots
// that were written.
TEST(CampaignReport, FiguresAreUsableAsTheyCome) {
  const fs::path d = scratch("report_figures");
  writeCampaignReport(syntheticCampaign(d, true));
  const std::string polar = slurp(d / "survival_direction.svg");
  EXPECT_NE(polar.find("stroke=\"#1f77b4\" stroke-width=\"6\""), std::string::npos) << polar;
  EXPECT_NE(polar.find("stroke=\"#d62728\" stroke-width=\"4\" stroke-opacity=\"0.85\" stroke-dasharray"), std::string::npos);
  // The caption in two lines, each short enough for the 700 px figure at 12 px (about 7 px a character).
  const std::size_t width = std::stoul(polar.substr(polar.find("width=\"") + 7));
  for (const char* caption : {"survival rate per 30° sector", "(world xy seen from above"}) {
    const std::size_t at = polar.find(caption);
    ASSERT_NE(at, std::string::npos) << caption;
    const std::size_t end = polar.find("</text>", at);
    const std::size_t x_at = polar.rfind("x=\"", at) + 3;
    const double x = std::stod(polar.substr(x_at));
    EXPECT_LT(x + 3.5 * static_cast<double>(end - at), static_cast<double>(width)) << caption;
    EXPECT_GT(x - 3.5 * static_cast<double>(end - at), 0.0) << caption;
  }
  const std::string cdf = slurp(d / "iae_cdf.svg");
  EXPECT_NE(cdf.find("stroke=\"#d62728\""), std::string::npos);
  EXPECT_NE(cdf.find(">0</text>"), std::string::npos) << "the y axis starts at 0";
  const std::string md = slurp(d / "campaign.md");
  for (const char* f : {"survival_magnitude.svg", "survival_direction.svg", "iae_cdf.svg"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
    EXPECT_NE(md.find(f), std::string::npos) << f;
  }
  EXPECT_NE(slurp(d / "survival_magnitude.svg").find("disturbances.0.force [N]"), std::string::npos);

  // No run survived: no IAE to plot, and campaign.md does not name the plot (an earlier one is gone).
  writeCampaignReport(syntheticCampaign(d, false));
  EXPECT_FALSE(fs::exists(d / "iae_cdf.svg"));
  EXPECT_EQ(slurp(d / "campaign.md").find("iae_cdf.svg"), std::string::npos) << slurp(d / "campaign.md");
  EXPECT_NE(slurp(d / "campaign.md").find("survival_direction.svg"), std::string::npos);
}

// The sweep plot's x axis names the swept key and its unit; each controller keeps its palette colour.
TEST(SweepReport, AmplitudeAxisHasItsUnitAndControllersTheirColour) {
  const fs::path d = scratch("sweep_report");
  fs::create_directories(d);
  SweepResult s;
  s.scenario.name = "synthetic";
  s.out_dir = d.string();
  s.keys = {"disturbances.0.force"};
  s.values = {{"[0,-10,0]", "[0,-20,0]"}};
  s.grid = {{0}, {1}};
  s.amplitude = {10, 20};
  s.point_name = {"force_0_-10_0", "force_0_-20_0"};
  for (const char* label : {"wblc_adaptive", "wblc_fixed"})
    for (std::size_t p = 0; p < 2; ++p) {
      ChildRun r;
      r.label = label;
      r.controller = label;
      r.configuration = "x.yaml";
      r.reused = true;  // a result already: nothing is run
      r.result.outcome = "completed";
      r.result.end_time = 1.0;
      r.result.metrics.peak_deviation = 0.01 * static_cast<double>(p + 1);
      s.runs.push_back(r);
      s.point_of.push_back(p);
    }
  runSweep(s, BatchOptions{});  // every run reused: ranks only
  writeSweepReport(s);
  const std::string svg = slurp(d / "sweep_peak_deviation.svg");
  EXPECT_NE(svg.find("amplitude |disturbances.0.force| [N]"), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#d62728\""), std::string::npos);  // wblc_adaptive, listed first
  EXPECT_NE(svg.find("stroke=\"#1f77b4\""), std::string::npos);
  EXPECT_NE(slurp(d / "sweep.md").find("| wblc_adaptive | wblc_adaptive | x.yaml |"), std::string::npos);
}
