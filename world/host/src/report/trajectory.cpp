#include "pushbench/host/report/trajectory.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/record/run_log_files.hpp"
#include "pushbench/host/record/run_record.hpp"
#include "pushbench/host/util/text_file.hpp"
#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

namespace fs = std::filesystem;

namespace {

bool startsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }
bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}
bool isForce(const std::string& s) {
  return s.find(".force.") != std::string::npos;
}

void putU32(std::string& o, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) o += static_cast<char>((v >> (8 * i)) & 0xff);
}

// The arrays are written in host byte order; the format is little-endian.
static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE-754 binary32/binary64 expected");
bool littleEndian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

template <typename T>
void putArray(std::string& o, const std::vector<T>& v) {
  const std::size_t at = o.size();
  o.resize(at + v.size() * sizeof(T));
  std::memcpy(&o[at], v.data(), v.size() * sizeof(T));
  if (!littleEndian())
    for (std::size_t i = 0; i < v.size(); ++i) std::reverse(&o[at + i * sizeof(T)], &o[at + (i + 1) * sizeof(T)]);
  while (o.size() % 8) o += '\0';
}

using Json = nlohmann::ordered_json;

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// Invalid UTF-8 (a label, a link name) is replaced rather than refused: the page must still load.
std::string dumpJson(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

}  // namespace

std::vector<std::size_t> frameTicks(std::size_t rows, std::size_t stride) {
  std::vector<std::size_t> k;
  for (std::size_t i = 0; i < rows; i += stride) k.push_back(i);
  if (rows > 0 && k.back() != rows - 1) k.push_back(rows - 1);
  return k;
}

bool isPlottedChannel(const std::string& n) {
  return startsWith(n, "com.") || startsWith(n, "tm.com.") || startsWith(n, "tm.est.") || startsWith(n, "tm.gain.") ||
         (startsWith(n, "dist.") && isForce(n)) || (startsWith(n, "contact.") && isForce(n)) ||
         startsWith(n, "harness.force.");
}

bool isExportedChannel(const std::string& n) {
  if (n == "time" || startsWith(n, "base.pos.") || startsWith(n, "base.quat.") || startsWith(n, "q.")) return true;
  if (startsWith(n, "contact."))
    return n.find(".pos.") != std::string::npos || isForce(n) || endsWith(n, ".active");
  return startsWith(n, "tm.") || isPlottedChannel(n);
}

namespace {

// The frame stride: S = max(1, round(1 / (rate * dt))).
std::size_t displayStride(double control_period, const TrajectoryOptions& opt) {
  if (!(opt.rate_hz > 0) || !std::isfinite(opt.rate_hz)) throw UsageError("--rate: must be a positive number of Hz");
  if (!(control_period > 0)) throw HostError("log: control period must be positive");
  return static_cast<std::size_t>(std::max(1.0, std::round(1.0 / (opt.rate_hz * control_period))));
}

// The total disturbance force per axis (what a force estimate is compared
// with), empty on an axis no disturbance channel has.
void totalDisturbanceForce(const LogReader& log, std::vector<double> (&total)[3]) {
  const auto& names = log.channels();
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::string& n = names[c];
    if (!startsWith(n, "dist.") || n.find(".force.") == std::string::npos) continue;
    const int axis = n.back() - 'x';
    if (axis < 0 || axis >= 3) continue;
    if (total[axis].empty()) total[axis].assign(log.rows(), 0.0);
    const auto& col = log.column(c);
    for (std::size_t r = 0; r < log.rows(); ++r) total[axis][r] += col[r];
  }
}

// The arrays of a trajectory: the header's "arrays" list and the payload bytes.
class TrajectoryArrays {
 public:
  TrajectoryArrays(const std::vector<std::size_t>& ticks, std::size_t rows) : ticks_(ticks), rows_(rows) {}

  // A channel's samples, and for a plotted channel its per-frame extremes.
  void addChannel(const std::string& name, const std::vector<double>& v) {
    const std::size_t F = ticks_.size();
    std::vector<float> s(F), lo(F), hi(F);
    const bool extremes = isPlottedChannel(name);
    for (std::size_t f = 0; f < F; ++f) {
      s[f] = static_cast<float>(v[ticks_[f]]);
      if (extremes) frameExtremes(v, f, lo[f], hi[f]);
    }
    add(name, "sample", "f32", s);
    if (!extremes) return;
    add(name, "min", "f32", lo);
    add(name, "max", "f32", hi);
  }

  // "time" as exact f64 samples.
  void addTime(const std::vector<double>& t) {
    std::vector<double> tf(ticks_.size());
    for (std::size_t f = 0; f < ticks_.size(); ++f) tf[f] = t[ticks_[f]];
    add("time", "sample", "f64", tf);
  }

  const Json& list() const { return list_; }
  const std::string& payload() const { return payload_; }

 private:
  // Minimum and maximum over the ticks of frame f, rounded outwards so that
  // the f32 band still contains every f64 value; NaN if all are NaN.
  void frameExtremes(const std::vector<double>& v, std::size_t f, float& lo, float& hi) const {
    const std::size_t end = f + 1 < ticks_.size() ? ticks_[f + 1] : rows_;
    double mn = std::numeric_limits<double>::infinity(), mx = -mn;
    for (std::size_t k = ticks_[f]; k < end; ++k) {
      if (std::isnan(v[k])) continue;
      mn = std::min(mn, v[k]);
      mx = std::max(mx, v[k]);
    }
    if (mn > mx) {
      lo = hi = std::numeric_limits<float>::quiet_NaN();
      return;
    }
    lo = static_cast<float>(mn);
    hi = static_cast<float>(mx);
    if (static_cast<double>(lo) > mn) lo = std::nextafter(lo, -std::numeric_limits<float>::infinity());
    if (static_cast<double>(hi) < mx) hi = std::nextafter(hi, std::numeric_limits<float>::infinity());
  }

  template <typename T>
  void add(const std::string& channel, const char* reduce, const char* type, const std::vector<T>& v) {
    list_.push_back(Json{{"channel", channel}, {"reduce", reduce}, {"type", type}, {"offset", payload_.size()},
                         {"length", ticks_.size()}});
    putArray(payload_, v);
  }

  const std::vector<std::size_t>& ticks_;
  std::size_t rows_;
  Json list_ = Json::array();
  std::string payload_;
};

}  // namespace

std::string encodeTrajectory(const LogReader& log, const std::string& run_json, double control_period,
                             const TrajectoryOptions& opt) {
  const long it = log.find("time");
  if (it < 0) throw HostError("log: no 'time' channel");
  const std::size_t rows = log.rows();
  if (rows == 0) throw HostError("log: no rows (the run wrote no tick)");
  const std::size_t stride = displayStride(control_period, opt);
  const std::vector<std::size_t> ticks = frameTicks(rows, stride);

  TrajectoryArrays arrays(ticks, rows);
  arrays.addTime(log.column(static_cast<std::size_t>(it)));
  const auto& names = log.channels();
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] != "time" && isExportedChannel(names[c])) arrays.addChannel(names[c], log.column(c));
  std::vector<double> total[3];
  totalDisturbanceForce(log, total);
  for (int a = 0; a < 3; ++a)
    if (!total[a].empty()) arrays.addChannel(std::string("dist.total.force.") + static_cast<char>('x' + a), total[a]);

  Json run = Json::object();
  if (!run_json.empty()) {
    try {
      run = Json::parse(run_json);
    } catch (const nlohmann::json::exception& e) {
      throw HostError(std::string("trajectory: the run description is not JSON: ") + e.what());
    }
  }
  const Json head{{"format", "pushbench-trajectory"}, {"version", kTrajectoryVersion}, {"frames", ticks.size()},
                  {"ticks", rows}, {"stride", stride}, {"control_period", control_period}, {"rate", opt.rate_hz},
                  {"run", run}, {"arrays", arrays.list()}};
  std::string header = dumpJson(head);
  while (header.size() % 8) header += ' ';  // JSON allows trailing white space
  std::string out = "PBTR";
  putU32(out, kTrajectoryVersion);
  putU32(out, static_cast<std::uint32_t>(header.size()));
  putU32(out, 0);
  return out + header + arrays.payload();
}

namespace {

// The run's URDF: `robot_override` if given, else the first existing of the
// robot the record names, the scenario's robot against the original
// scenario's folder, then against the run folder.
std::string findRobot(const fs::path& dir, const fs::path& sc_file, const std::string& written,
                      const RunResult& record, const std::string& robot_override) {
  std::vector<fs::path> candidates;
  if (!robot_override.empty()) {
    candidates = {robot_override};
  } else {
    candidates.push_back(record.scenario.robot);
    if (!written.empty()) {
      candidates.push_back(fs::path(record.scenario.file).parent_path() / written);
      candidates.push_back(dir / written);
    }
  }
  std::string tried;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (c.empty()) continue;
    if (fs::is_regular_file(c, ec)) return fs::absolute(c).lexically_normal().string();
    tried += (tried.empty() ? "" : ", ") + c.string();
  }
  if (!robot_override.empty()) throw HostError(robot_override + ": --robot: no such URDF file");
  throw HostError(sc_file.string() + ": robot: URDF not found (tried " + tried + "); give it with --robot URDF");
}

// The header's "run" object: what the page shows of the run and its scenario.
Json runDescription(const std::string& label, const Scenario& sc, const RunResult& record) {
  Json dist = Json::array();
  for (std::size_t i = 0; i < sc.disturbances.size(); ++i) {
    const auto& d = sc.disturbances[i];
    const char* shape = d.shape == DisturbanceShape::Ramp ? "ramp" : d.shape == DisturbanceShape::Impact ? "impact" : "constant";
    dist.push_back(Json{{"index", i}, {"link", d.link}, {"point", vec3(d.point)}, {"force", vec3(d.force)},
                        {"torque", vec3(d.torque)}, {"shape", shape}, {"start", d.start}, {"duration", d.duration}});
  }
  Json terrain = Json::array();
  for (const auto& b : sc.physics.terrain) {
    const auto& q = b.orientation;
    terrain.push_back(Json{{"name", b.name}, {"center", vec3(b.center)}, {"size", vec3(b.size)},
                           {"quat", Json::array({q.w(), q.x(), q.y(), q.z()})}});
  }
  return Json{{"label", label},
              {"scenario", record.scenario.name.empty() ? sc.name : record.scenario.name},
              {"description", sc.description},
              {"controller", record.controller_name.empty() ? label : record.controller_name},
              {"outcome", record.outcome},
              {"reason", record.reason},
              {"end_time", record.end_time},
              {"fall_time", record.fall_time},
              {"duration", sc.duration},
              {"control_period", sc.physics.control_period},
              {"robot_file", fs::path(sc.robot).filename().string()},
              {"ground_plane", sc.physics.ground_plane},
              {"contact_frames", sc.contact_frames},
              {"harness", Json{{"enabled", sc.harness.enabled}, {"release_time", sc.harness.release_time}}},
              {"metrics_window", Json::array({sc.metrics.t0, sc.metrics.t1})},
              {"disturbances", dist},
              {"terrain", terrain}};
}

}  // namespace

RunForView describeRun(const fs::path& dir, const std::string& robot_override, const std::string& label) {
  RunForView r;
  r.dir = dir;
  r.label = label;
  if (r.label.empty()) r.label = fs::absolute(dir).lexically_normal().filename().string();
  if (r.label.empty()) r.label = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  const fs::path sc_file = dir / "scenario.yaml";
  const std::string sc_text = readTextFile(sc_file.string());
  const RunResult record = readRunRecord((dir / "summary.json").string());
  // The scenario's robot path is relative to the scenario the run was made
  // from; the summary records the URDF the run used. The viewer needs no
  // controller configuration: it is dropped before validation.
  YAML::Node root;
  try {
    root = YAML::Load(sc_text);
  } catch (const std::exception& e) {
    throw HostError(sc_file.string() + ": cannot parse: " + e.what());
  }
  const std::string written = root["robot"].IsDefined() && root["robot"].IsScalar() ? root["robot"].as<std::string>() : "";
  root["robot"] = findRobot(dir, sc_file, written, record, robot_override);
  root.remove("controller_config");
  root.remove("controller_configs");
  YAML::Emitter em;
  em << root;
  const Scenario sc = parseScenario(em.c_str(), sc_file.string(), dir.string());
  r.urdf_path = sc.robot;
  r.control_period = sc.physics.control_period;
  r.run_json = dumpJson(runDescription(r.label, sc, record));
  return r;
}

std::vector<fs::path> runFoldersOf(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) throw HostError(path.string() + ": not a folder");
  if (!runLogFile(path).empty()) return {path};
  std::vector<fs::path> subs, out;
  for (const auto& e : fs::directory_iterator(path, ec))
    if (e.is_directory()) subs.push_back(e.path());
  std::sort(subs.begin(), subs.end());
  for (const auto& s : subs) {
    if (!runLogFile(s).empty()) {
      out.push_back(s);
    } else {
      std::vector<fs::path> inner;
      for (const auto& d : fs::directory_iterator(s, ec))
        if (d.is_directory() && !runLogFile(d.path()).empty()) inner.push_back(d.path());
      std::sort(inner.begin(), inner.end());
      out.insert(out.end(), inner.begin(), inner.end());
    }
  }
  if (out.empty()) throw HostError(path.string() + ": no run folder (with a log.h5 or log.csv) in it");
  return out;
}

}  // namespace pb::host
