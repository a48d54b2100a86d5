// The display-rate trajectory export (docs/viewer.md): frame ticks, the
// per-interval extremes that keep a one-tick peak, f32 bands that contain the
// f64 values, the derived total disturbance force, the byte layout.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/record/log_reader.hpp"
#include "pushbench/host/report/trajectory.hpp"

namespace {

using pb::host::encodeTrajectory;
using pb::host::frameTicks;

class FakeLog final : public pb::host::LogReader {
 public:
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  const std::vector<std::string>& channels() const override { return names; }
  std::size_t rows() const override { return cols.empty() ? 0 : cols[0].size(); }
  const std::vector<double>& column(std::size_t c) const override { return cols.at(c); }
  void add(const std::string& n, std::vector<double> v) {
    names.push_back(n);
    cols.push_back(std::move(v));
  }
};

// A decoded file: the header (JSON read as YAML) and the arrays by channel/reduce.
struct Decoded {
  YAML::Node header;
  std::string payload;
  std::uint32_t version = 0;
  template <typename T>
  std::vector<T> array(const std::string& channel, const std::string& reduce) const {
    for (const auto& a : header["arrays"]) {
      if (a["channel"].as<std::string>() != channel || a["reduce"].as<std::string>() != reduce) continue;
      std::vector<T> v(a["length"].as<std::size_t>());
      std::memcpy(v.data(), payload.data() + a["offset"].as<std::size_t>(), v.size() * sizeof(T));
      return v;
    }
    return {};
  }
};

Decoded decode(const std::string& bytes) {
  Decoded d;
  EXPECT_EQ(bytes.substr(0, 4), "PBTR");
  std::uint32_t hlen = 0, reserved = 1;
  std::memcpy(&d.version, bytes.data() + 4, 4);
  std::memcpy(&hlen, bytes.data() + 8, 4);
  std::memcpy(&reserved, bytes.data() + 12, 4);
  EXPECT_EQ(reserved, 0u);
  EXPECT_EQ(hlen % 8, 0u);
  d.header = YAML::Load(bytes.substr(16, hlen));
  d.payload = bytes.substr(16 + hlen);
  return d;
}

// N ticks of 1 ms: a CoM with a one-tick spike between frames, a joint, a
// velocity (not exported) and two disturbances.
FakeLog makeLog(std::size_t n) {
  FakeLog log;
  std::vector<double> t(n), com(n), q(n), qd(n), d0(n), d1(n);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = 0.001 * static_cast<double>(k);
    com[k] = k == 437 ? -1496.0 : 0.1 + 1e-3 * std::sin(t[k]);
    q[k] = 0.5 * t[k];
    qd[k] = 0.5;
    d0[k] = (k >= 200 && k < 300) ? -12.0 : 0.0;
    d1[k] = (k == 437) ? -700.0 : 0.0;
  }
  log.add("time", t);
  log.add("com.y", com);
  log.add("q.knee", q);
  log.add("qd.knee", qd);
  log.add("dist.0.force.y", d0);
  log.add("dist.1.force.y", d1);
  return log;
}

TEST(Trajectory, FrameTicksSampleEveryStrideAndTheLastTick) {
  const auto k = frameTicks(3000, 10);
  ASSERT_EQ(k.size(), 301u);
  EXPECT_EQ(k[0], 0u);
  EXPECT_EQ(k[299], 2990u);
  EXPECT_EQ(k[300], 2999u);
  EXPECT_EQ(frameTicks(3001, 10).size(), 301u);  // tick 3000 is a multiple of the stride
  EXPECT_EQ(frameTicks(5, 1), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(frameTicks(1, 10), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(frameTicks(0, 10).empty());
}

TEST(Trajectory, OneTickPeakSurvivesInTheIntervalExtremes) {
  const FakeLog log = makeLog(1000);
  const Decoded d = decode(encodeTrajectory(log, "{\"label\":\"x\"}", 0.001, {100.0}));
  EXPECT_EQ(d.version, 1u);
  EXPECT_EQ(d.header["format"].as<std::string>(), "pushbench-trajectory");
  EXPECT_EQ(d.header["stride"].as<int>(), 10);
  EXPECT_EQ(d.header["ticks"].as<int>(), 1000);
  EXPECT_EQ(d.header["frames"].as<int>(), 101);
  EXPECT_EQ(d.header["run"]["label"].as<std::string>(), "x");
  const auto time = d.array<double>("time", "sample");
  ASSERT_EQ(time.size(), 101u);
  EXPECT_EQ(time[43], 0.43);
  EXPECT_EQ(time[100], 0.999);
  const auto s = d.array<float>("com.y", "sample"), lo = d.array<float>("com.y", "min"), hi = d.array<float>("com.y", "max");
  ASSERT_EQ(lo.size(), 101u);
  // Tick 437 lies in frame 43's interval [430, 440): the sample misses it, the minimum keeps it.
  EXPECT_GT(s[43], 0.09f);
  EXPECT_EQ(lo[43], -1496.0f);
  EXPECT_GT(lo[42], 0.09f);
  EXPECT_GT(lo[44], 0.09f);
  // Every f64 value lies inside its frame's f32 band.
  const auto& com = log.cols[1];
  for (std::size_t k = 0; k < com.size(); ++k) {
    const std::size_t f = k == 999 ? 100 : k / 10;
    EXPECT_LE(static_cast<double>(lo[f]), com[k]) << k;
    EXPECT_GE(static_cast<double>(hi[f]), com[k]) << k;
  }
  // Joints are drawn, not plotted: a sample only. Velocities are not exported.
  EXPECT_EQ(d.array<float>("q.knee", "sample").size(), 101u);
  EXPECT_TRUE(d.array<float>("q.knee", "min").empty());
  EXPECT_TRUE(d.array<float>("qd.knee", "sample").empty());
  // The total disturbance force is the sum of the disturbances, extremes kept.
  const auto tl = d.array<float>("dist.total.force.y", "min");
  ASSERT_EQ(tl.size(), 101u);
  EXPECT_EQ(tl[25], -12.0f);
  EXPECT_EQ(tl[43], -700.0f);
  EXPECT_EQ(tl[10], 0.0f);
  EXPECT_EQ(d.array<float>("dist.1.force.y", "sample")[43], 0.0f);
  EXPECT_EQ(d.array<float>("dist.1.force.y", "min")[43], -700.0f);
}

TEST(Trajectory, LayoutIsAlignedAndDeterministic) {
  const FakeLog log = makeLog(333);
  const std::string a = encodeTrajectory(log, "{}", 0.001, {60.0});
  EXPECT_EQ(a, encodeTrajectory(log, "{}", 0.001, {60.0}));
  const Decoded d = decode(a);
  EXPECT_EQ(d.header["stride"].as<int>(), 17);  // round(1000 / 60)
  std::size_t end = 0;
  for (const auto& arr : d.header["arrays"]) {
    const auto off = arr["offset"].as<std::size_t>();
    EXPECT_EQ(off % 8, 0u);
    EXPECT_EQ(arr["length"].as<int>(), d.header["frames"].as<int>());
    end = std::max(end, off + arr["length"].as<std::size_t>() * (arr["type"].as<std::string>() == "f64" ? 8 : 4));
  }
  EXPECT_LE(end, d.payload.size());
  EXPECT_LT(d.payload.size() - end, 8u);
  // A display rate above the tick rate keeps every tick.
  EXPECT_EQ(decode(encodeTrajectory(log, "{}", 0.001, {5000.0})).header["frames"].as<int>(), 333);
}

TEST(Trajectory, BadInputIsReported) {
  FakeLog empty;
  empty.add("time", {});
  EXPECT_THROW(encodeTrajectory(empty, "{}", 0.001), pb::host::HostError);
  FakeLog notime;
  notime.add("com.y", {1.0});
  EXPECT_THROW(encodeTrajectory(notime, "{}", 0.001), pb::host::HostError);
  EXPECT_THROW(encodeTrajectory(makeLog(10), "{}", 0.001, {-1.0}), pb::host::UsageError);
}

}  // namespace

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string p = ::testing::TempDir() + name;
  std::FILE* f = std::fopen(p.c_str(), "wb");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return p;
}

TEST(CsvLogReader, ReadsColumnsAndDropsACutLastRow) {
  const auto log = pb::host::readCsvLog(writeTemp("pb_log_ok.csv", "time,com.y\n0,1.5\n0.001,-1496\n0.002,2"));
  EXPECT_EQ(log->rows(), 3u);
  ASSERT_EQ(log->find("com.y"), 1);
  EXPECT_EQ(log->find("nope"), -1);
  EXPECT_EQ(log->column(1)[1], -1496.0);
  // A run killed mid-write leaves a short last row: dropped, not an error.
  EXPECT_EQ(pb::host::readCsvLog(writeTemp("pb_log_cut.csv", "time,a,b\n0,1,2\n0.001,1"))->rows(), 1u);
}

TEST(CsvLogReader, MalformedLogsAreReportedWithTheLine) {
  auto message = [](const std::string& text) {
    try {
      pb::host::readCsvLog(writeTemp("pb_log_bad.csv", text));
    } catch (const pb::host::HostError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("time,a\n0,1\n0.001\n0.002,3\n").find("line 3: expected 2 values"), std::string::npos);
  EXPECT_NE(message("time,a\n0,x\n").find("line 2: column 'a': not a number"), std::string::npos);
  EXPECT_NE(message("a,time\n1,0\n").find("line 1: the first column must be 'time'"), std::string::npos);
  EXPECT_NE(message("").find("line 1: no header row"), std::string::npos);
}

}  // namespace
