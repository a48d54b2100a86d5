// The run log: data logs repeat byte for byte (wall-clock channels apart), the
// host loop allocates nothing per tick, a log that cannot be written fails the
// run with the errno text, the HDF5 file carries its units and inputs, export
// to CSV, and a run folder's scenario.yaml reruns the run from anywhere.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "alloc_counter.hpp"
#include "pushbench/host/record/log_reader.hpp"
#include "pushbench/host/record/run_log.hpp"
#include "pushbench/host/run/runner.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;
using pb::host::RunResult;

namespace {

const std::string kSrc = PB_SOURCE_DIR;
const std::string kExe = PB_PUSHBENCH;
const std::string kHang = kSrc + "/scenarios/draco2_hang.yaml";
const std::string kStand = kSrc + "/scenarios/draco2_push_stand.yaml";
// Released at 0.2 s, pushed over [0.3, 0.5) s: every part of the WBLC (contacts, estimate, adaptation) acts.
const std::string kShortPush =
    " --set duration=0.6 --set harness.release_time=0.2 --set controller.reference.com.move.start=0.2"
    " --set controller.reference.com.move.duration=0.2 --set disturbances.0.start=0.3 --set disturbances.0.duration=0.2"
    " --set disturbances.0.force=[0,-40,0] --set metrics.window=[0.3,0.6]";

const pbtest::Scratch kScratch(fs::temp_directory_path(), "pb_test_log_");
fs::path outDir(const std::string& name) { return kScratch.fresh(name); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Proc {
  int status;
  std::string out;
};
Proc pushbench(const std::string& args, const std::string& cwd = "/") {
  const fs::path out = outDir("stdout_" + std::to_string(std::rand()));
  const std::string cmd = "cd '" + cwd + "' && '" + kExe + "' " + args + " > '" + out.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, slurp(out)};
}

RunResult runInProcess(const std::string& scenario, const std::string& controller, const fs::path& out,
                       const std::vector<std::string>& sets) {
  const pb::host::Scenario sc = pb::host::loadScenario(scenario, sets);
  pb::host::RunOptions o;
  o.controller = controller;
  o.out_dir = out.string();
  return pb::host::runScenario(sc, o);
}

// Every column of two logs equal (NaN equal to NaN), same channels and rows.
void expectSameData(const fs::path& a, const fs::path& b) {
  const auto la = pb::host::openRunLog(a), lb = pb::host::openRunLog(b);
  ASSERT_EQ(la->channels(), lb->channels());
  ASSERT_EQ(la->rows(), lb->rows());
  for (std::size_t c = 0; c < la->channels().size(); ++c)
    for (std::size_t r = 0; r < la->rows(); ++r) {
      const double x = la->column(c)[r], y = lb->column(c)[r];
      ASSERT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << la->channels()[c] << " row " << r;
    }
}

}  // namespace

// The WBLC plugins publish wall-clock channels (tick_us, qp.solve_us, adapt.us):
// they go to timing.h5, and log.h5 is the same file, byte for byte, whether the
// two controllers ran one after the other or at the same time.
TEST(RunLog, DataLogsRepeatByteForByteAcrossCompareJobs) {
  const fs::path a = outDir("j1"), b = outDir("j2");
  for (const auto& [dir, jobs] : {std::pair{a, "1"}, std::pair{b, "2"}}) {
    const Proc p = pushbench("compare " + kStand + " --controller wblc_fixed --controller wblc_adaptive -j " + jobs +
                             kShortPush + " --out " + dir.string());
    ASSERT_EQ(p.status, 0) << p.out;
  }
  for (const char* c : {"wblc_fixed", "wblc_adaptive"}) {
    const std::string la = slurp(a / c / "log.h5"), lb = slurp(b / c / "log.h5");
    EXPECT_GT(la.size(), 50000u) << c;
    EXPECT_TRUE(la == lb) << c << ": log.h5 differs between compare -j 1 and -j 2";
    const auto data = pb::host::openRunLog(a / c), timing = pb::host::readHdf5Log(a / c / "timing.h5");
    EXPECT_EQ(data->find("tm.tick_us"), -1) << c;
    EXPECT_GE(timing->find("tm.tick_us"), 0) << c;
    EXPECT_GE(data->find("tm.qp.status"), 0) << c;
    EXPECT_EQ(timing->rows(), data->rows());
  }
  EXPECT_GE(pb::host::readHdf5Log(a / "wblc_adaptive" / "timing.h5")->find("tm.adapt.us"), 0);
}

// Allocations of whole runs of 100 and 300 ticks are the same number: the
// setup allocates, the ticks do not. Every log format; the HDF5 chunk spans
// the run, so its one write is at the end of both (a chunk write does allocate).
// The summary's text grows by a few reallocations with its numbers' lengths:
// a difference of up to 3 is that, an allocation per tick would be >= 200.
TEST(RunLog, HostLoopAllocatesNothingPerTick) {
  for (const char* format : {"csv", "hdf5", "none"}) {
    std::size_t count[3];
    for (int i = 0; i < 3; ++i) {  // run 0 warms up (first plugin load, library set-up)
      const std::vector<std::string> sets = {i < 2 ? "duration=0.1" : "duration=0.3", std::string("log.format=") + format,
                                             "log.chunk_rows=1000",
                                             "disturbances=[{link: Torso, force: [0, -50, 0], start: 0.05, duration: 0.02}]"};
      const pb::host::Scenario sc = pb::host::loadScenario(kHang, sets);
      pb::host::RunOptions o;
      o.controller = "joint_pd";
      o.out_dir = outDir(std::string("alloc_") + format + std::to_string(i)).string();
      pbtest::startCountingAllocations();
      const RunResult r = pb::host::runScenario(sc, o);
      count[i] = pbtest::stopCountingAllocations();
      ASSERT_EQ(r.outcome, "completed") << r.reason;
    }
    const long more = static_cast<long>(count[2]) - static_cast<long>(count[1]);
    EXPECT_LE(std::abs(more), 3) << format << ": " << more << " allocations in 200 more ticks";
  }
}

// A full disk (a 200 KB tmpfs): the run ends non-zero and says why, with the errno text.
TEST(RunLog, AWriteFailureFailsTheRun) {
  const fs::path mnt = outDir("tmpfs");
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=200k") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  for (const char* format : {"hdf5", "csv"}) {
    const fs::path out = mnt / format;
    const Proc p = pushbench("run " + kHang + " --controller joint_pd --set log.format=" + format + " --out " + out.string());
    EXPECT_NE(p.status, 0) << format << "\n" << p.out;
    EXPECT_NE(p.out.find("No space left on device"), std::string::npos) << format << "\n" << p.out;
    EXPECT_NE(p.out.find("with joint_pd: failed at t="), std::string::npos) << format << "\n" << p.out;
    EXPECT_EQ(p.out.find("HDF5-DIAG"), std::string::npos) << format << "\n" << p.out;  // one line, not the library's stack
    fs::remove_all(out);
  }
  // The disk full before the run: nothing can be stored, and the run says so.
  {
    std::ofstream fill(mnt / "fill", std::ios::binary);
    const std::string block(4096, 'x');
    while (fill.write(block.data(), block.size())) {
    }
  }
  const Proc full = pushbench("run " + kHang + " --controller joint_pd --out " + (mnt / "full").string());
  EXPECT_NE(full.status, 0) << full.out;
  EXPECT_NE(full.out.find("No space left on device"), std::string::npos) << full.out;
  fs::remove_all(mnt / "full");
  fs::remove(mnt / "fill");
  // In process: the result says failed with the reason (or, with no room left for it, the error names it).
  try {
    const RunResult r = runInProcess(kHang, "joint_pd", mnt / "inproc", {});
    EXPECT_EQ(r.outcome, "failed");
    EXPECT_NE(r.reason.find("log.h5: cannot write the log: No space left on device"), std::string::npos) << r.reason;
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  ASSERT_EQ(::umount(mnt.c_str()), 0);
}

// The HDF5 file says what its numbers are and what produced them.
TEST(RunLog, Hdf5CarriesUnitsDescriptionsAndInputs) {
  const fs::path out = outDir("attrs");
  const RunResult r = runInProcess(kHang, "joint_pd", out, {"duration=0.05"});
  ASSERT_EQ(r.outcome, "completed");
  const hid_t f = H5Fopen((out / "log.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  auto attr = [](hid_t obj, const char* name, std::size_t i) {
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    const hid_t space = H5Aget_space(a);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    std::vector<char*> raw(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Aread(a, type, raw.data());
    const std::string v = i < raw.size() && raw[i] ? raw[i] : "";
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
    H5Tclose(type), H5Sclose(space), H5Aclose(a);
    return v;
  };
  EXPECT_EQ(attr(f, "controller", 0), "joint_pd");
  EXPECT_EQ(attr(f, "scenario_yaml", 0), slurp(out / "scenario.yaml"));
  EXPECT_EQ(attr(f, "controller_yaml", 0), slurp(out / "controller.yaml"));
  const hid_t joints = H5Dopen2(f, "joints", H5P_DEFAULT);
  ASSERT_GE(joints, 0);
  EXPECT_EQ(attr(joints, "channels", 0), "q.lHipYaw");
  EXPECT_EQ(attr(joints, "units", 0), "rad");
  EXPECT_NE(attr(joints, "description", 0).find("torque"), std::string::npos);
  H5Dclose(joints);
  H5Fclose(f);
}

// export --csv: a quoted header, the selected channels, rows and times; values exact.
TEST(RunLog, ExportCsvSelectsChannelsRowsAndTimes) {
  const fs::path out = outDir("export");
  ASSERT_EQ(runInProcess(kHang, "joint_pd", out, {"duration=0.5"}).outcome, "completed");
  const Proc p = pushbench("export " + out.string() + " --csv --every 10 --channels 'base.pos.*,q.lKnee' --from 0.1 --to 0.2");
  ASSERT_EQ(p.status, 0) << p.out;
  const std::string csv = slurp(out / "export.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), R"("time","base.pos.x","base.pos.y","base.pos.z","q.lKnee")");
  const auto e = pb::host::readCsvLog(out / "export.csv"), l = pb::host::openRunLog(out);
  ASSERT_EQ(e->rows(), 11u);  // t = 0.10, 0.11, ..., 0.20
  EXPECT_EQ(e->column(0)[1], l->column(0)[110]);
  EXPECT_EQ(e->column(4)[10], l->column(static_cast<std::size_t>(l->find("q.lKnee")))[200]);
  EXPECT_NE(pushbench("export " + out.string() + " --csv --channels 'nope*'").status, 0);
  EXPECT_NE(pushbench("export " + out.string() + " --csv --every 0").status, 0);
}

// `none` stores no log, but the run still has its summary.
TEST(RunLog, FormatNoneStillWritesTheSummary) {
  const fs::path out = outDir("none");
  const RunResult r = runInProcess(kHang, "joint_pd", out, {"duration=0.05", "log.format=none"});
  ASSERT_EQ(r.outcome, "completed");
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "log.h5"));
  EXPECT_FALSE(fs::exists(out / "log.csv"));
  // Groups: only the selected ones are stored.
  const fs::path g = outDir("groups");
  ASSERT_EQ(runInProcess(kHang, "joint_pd", g, {"duration=0.05", "log.groups=[base, com]"}).outcome, "completed");
  const auto log = pb::host::openRunLog(g);
  EXPECT_EQ(log->channels().size(), 17u);  // time, base 13, com 3
}

TEST(RunLog, ChannelNamesThatCannotBeACsvCellAreRefused) {
  pb::host::RunLog log;
  double x = 0;
  log.group("g", "");
  EXPECT_THROW(log.add("a,b", &x), pb::host::HostError);
  EXPECT_THROW(log.add("say \"hi\"", &x), pb::host::HostError);
  EXPECT_THROW(log.add("line\nbreak", &x), pb::host::HostError);
  EXPECT_NO_THROW(log.add("tm.gain.kp_h.lKnee", &x));
  // Wall-clock channels by name.
  EXPECT_TRUE(pb::host::isTimingChannel("qp.solve_us"));
  EXPECT_TRUE(pb::host::isTimingChannel("adapt.us"));
  EXPECT_FALSE(pb::host::isTimingChannel("bus"));
}

// The scenario.yaml a run writes names every file by absolute path: run from
// another folder, it gives the same data.
TEST(RunLog, RunFolderScenarioReruns) {
  const fs::path a = outDir("rerun_a"), b = outDir("rerun_b");
  Proc p = pushbench("run scenarios/draco2_hang.yaml --controller joint_pd --set duration=0.2 --out " + a.string(), kSrc);
  ASSERT_EQ(p.status, 0) << p.out;
  p = pushbench("run " + (a / "scenario.yaml").string() + " --controller joint_pd --out " + b.string(), "/");
  ASSERT_EQ(p.status, 0) << p.out;
  expectSameData(a, b);
  EXPECT_EQ(slurp(a / "scenario.yaml"), slurp(b / "scenario.yaml"));
  EXPECT_EQ(slurp(a / "controller.yaml"), slurp(b / "controller.yaml"));
}

// Chunks of one row reach the log's writer thread faster than it stores them:
// the run waits for free buffers, and the file holds every row in order (the
// CSV log of the same run, value for value).
TEST(RunLog, TheWriterThreadStoresEveryChunkInOrder) {
  const fs::path h = outDir("writer_h5"), c = outDir("writer_csv");
  ASSERT_EQ(runInProcess(kHang, "joint_pd", h, {"duration=0.3", "log.chunk_rows=1", "log.compression=9"}).outcome, "completed");
  ASSERT_EQ(runInProcess(kHang, "joint_pd", c, {"duration=0.3", "log.format=csv"}).outcome, "completed");
  ASSERT_EQ(pb::host::openRunLog(h)->rows(), 300u);
  expectSameData(h, c);
}

// log.precision: float32 rounds each value to the nearest float and changes
// nothing else; a map rounds only the groups it names; the default keeps doubles.
TEST(RunLog, Float32PrecisionRoundsEachValueToTheNearestFloat) {
  const fs::path d = outDir("p64"), s = outDir("p32"), m = outDir("pmap");
  ASSERT_EQ(runInProcess(kHang, "joint_pd", d, {"duration=0.3"}).outcome, "completed");
  ASSERT_EQ(runInProcess(kHang, "joint_pd", s, {"duration=0.3", "log.precision=float32"}).outcome, "completed");
  ASSERT_EQ(runInProcess(kHang, "joint_pd", m, {"duration=0.3", "log.precision={joints: float32}"}).outcome, "completed");
  const auto ld = pb::host::openRunLog(d), ls = pb::host::openRunLog(s), lm = pb::host::openRunLog(m);
  ASSERT_EQ(ld->channels(), ls->channels());
  ASSERT_EQ(ld->channels(), lm->channels());
  ASSERT_EQ(ld->rows(), ls->rows());
  auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  std::size_t rounded = 0;
  for (std::size_t c = 0; c < ld->channels().size(); ++c) {
    const std::string& n = ld->channels()[c];
    const bool joint = n.rfind("q.", 0) == 0 || n.rfind("qd.", 0) == 0 || n.rfind("tau_cmd.", 0) == 0 || n.rfind("tau.", 0) == 0;
    for (std::size_t r = 0; r < ld->rows(); ++r) {
      const double x = ld->column(c)[r], f = static_cast<double>(static_cast<float>(x));
      ASSERT_TRUE(same(ls->column(c)[r], f)) << n << " row " << r;
      ASSERT_TRUE(same(lm->column(c)[r], joint ? f : x)) << n << " row " << r;
      rounded += ls->column(c)[r] != x;
    }
  }
  EXPECT_GT(rounded, ld->rows());  // the option did round
  EXPECT_LT(fs::file_size(s / "log.h5"), fs::file_size(d / "log.h5"));
  // Bad values name the key.
  auto problem = [](const std::vector<std::string>& sets) {
    try {
      pb::host::loadScenario(kHang, sets);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(problem({"log.precision=float16"}).find("--set log.precision: must be float64 or float32, got 'float16'"), std::string::npos)
      << problem({"log.precision=float16"});
  EXPECT_NE(problem({"log.precision={nope: float32}"}).find("unknown channel group 'nope'"), std::string::npos);
  EXPECT_NE(problem({"log.format=csv", "log.precision=float32"}).find("float32 is stored by format hdf5 only"), std::string::npos);
}
