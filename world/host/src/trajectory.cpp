#include "pushbench/host/trajectory.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "pushbench/host/errors.hpp"
#include "pushbench/host/json.hpp"
#include "pushbench/host/run_log_files.hpp"
#include "pushbench/host/text_file.hpp"
#include "pushbench/host/scenario.hpp"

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

std::string vec3(const Eigen::Vector3d& v) {
  return "[" + JsonWriter::number(v.x()) + "," + JsonWriter::number(v.y()) + "," + JsonWriter::number(v.z()) + "]";
}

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

std::string encodeTrajectory(const LogReader& log, const std::string& run_json, double control_period,
                             const TrajectoryOptions& opt) {
  const long it = log.find("time");
  if (it < 0) throw HostError("log: no 'time' channel");
  const std::size_t rows = log.rows();
  if (rows == 0) throw HostError("log: no rows (the run wrote no tick)");
  if (!(opt.rate_hz > 0) || !std::isfinite(opt.rate_hz)) throw UsageError("--rate: must be a positive number of Hz");
  if (!(control_period > 0)) throw HostError("log: control period must be positive");
  const std::size_t stride =
      static_cast<std::size_t>(std::max(1.0, std::round(1.0 / (opt.rate_hz * control_period))));
  const std::vector<std::size_t> ticks = frameTicks(rows, stride);
  const std::size_t F = ticks.size();

  // The channels, plus the total disturbance force (what a force estimate is
  // compared with) as a derived plotted channel.
  const auto& names = log.channels();
  std::vector<double> total[3];
  bool any_dist = false;
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::string& n = names[c];
    if (startsWith(n, "dist.") && n.find(".force.") != std::string::npos) {
      const int axis = n.back() - 'x';
      if (axis >= 0 && axis < 3) {
        if (total[axis].empty()) total[axis].assign(rows, 0.0);
        const auto& col = log.column(c);
        for (std::size_t r = 0; r < rows; ++r) total[axis][r] += col[r];
        any_dist = true;
      }
    }
  }
  std::string arrays = "[";
  std::string payload;
  auto addArray = [&](const std::string& channel, const char* reduce, const char* type) {
    if (arrays.size() > 1) arrays += ",";
    arrays += "{\"channel\":" + JsonWriter::quote(channel) + ",\"reduce\":\"" + reduce + "\",\"type\":\"" + type +
              "\",\"offset\":" + std::to_string(payload.size()) + ",\"length\":" + std::to_string(F) + "}";
  };
  auto emit = [&](const std::string& name, const std::vector<double>& v) {
    std::vector<float> s(F), lo(F), hi(F);
    const bool extremes = isPlottedChannel(name);
    for (std::size_t f = 0; f < F; ++f) {
      s[f] = static_cast<float>(v[ticks[f]]);
      if (!extremes) continue;
      const std::size_t end = f + 1 < F ? ticks[f + 1] : rows;
      double mn = std::numeric_limits<double>::infinity(), mx = -mn;
      for (std::size_t k = ticks[f]; k < end; ++k) {
        if (std::isnan(v[k])) continue;
        mn = std::min(mn, v[k]);
        mx = std::max(mx, v[k]);
      }
      if (mn > mx) {  // NaN throughout the interval
        lo[f] = hi[f] = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      // Rounded outwards so that the f32 band still contains every f64 value.
      lo[f] = static_cast<float>(mn);
      hi[f] = static_cast<float>(mx);
      if (static_cast<double>(lo[f]) > mn) lo[f] = std::nextafter(lo[f], -std::numeric_limits<float>::infinity());
      if (static_cast<double>(hi[f]) < mx) hi[f] = std::nextafter(hi[f], std::numeric_limits<float>::infinity());
    }
    addArray(name, "sample", "f32");
    putArray(payload, s);
    if (!extremes) return;
    addArray(name, "min", "f32");
    putArray(payload, lo);
    addArray(name, "max", "f32");
    putArray(payload, hi);
  };
  {
    const auto& t = log.column(static_cast<std::size_t>(it));
    std::vector<double> tf(F);
    for (std::size_t f = 0; f < F; ++f) tf[f] = t[ticks[f]];
    addArray("time", "sample", "f64");
    putArray(payload, tf);
  }
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] != "time" && isExportedChannel(names[c])) emit(names[c], log.column(c));
  if (any_dist)
    for (int a = 0; a < 3; ++a)
      if (!total[a].empty()) emit(std::string("dist.total.force.") + static_cast<char>('x' + a), total[a]);
  arrays += "]";

  std::string header = "{\"format\":\"pushbench-trajectory\",\"version\":" + std::to_string(kTrajectoryVersion) +
                       ",\"frames\":" + std::to_string(F) + ",\"ticks\":" + std::to_string(rows) +
                       ",\"stride\":" + std::to_string(stride) + ",\"control_period\":" +
                       JsonWriter::number(control_period) + ",\"rate\":" + JsonWriter::number(opt.rate_hz) +
                       ",\"run\":" + (run_json.empty() ? std::string("{}") : run_json) + ",\"arrays\":" + arrays + "}";
  while (header.size() % 8) header += ' ';  // JSON allows trailing white space
  std::string out = "PBTR";
  putU32(out, kTrajectoryVersion);
  putU32(out, static_cast<std::uint32_t>(header.size()));
  putU32(out, 0);
  return out + header + payload;
}

RunForView describeRun(const fs::path& dir, const std::string& robot_override, const std::string& label) {
  RunForView r;
  r.dir = dir;
  r.label = label;
  if (r.label.empty()) r.label = fs::absolute(dir).lexically_normal().filename().string();
  if (r.label.empty()) r.label = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  const fs::path sc_file = dir / "scenario.yaml", sum_file = dir / "summary.json";
  const std::string sc_text = readTextFile(sc_file.string());
  YAML::Node sum;
  try {
    sum = YAML::LoadFile(sum_file.string());  // JSON is YAML
  } catch (const std::exception& e) {
    throw HostError(sum_file.string() + ": cannot read the run summary: " + e.what());
  }
  auto str = [&](const YAML::Node& n, const std::string& def = "") {
    return n.IsDefined() && n.IsScalar() ? n.as<std::string>() : def;
  };
  auto num = [&](const YAML::Node& n) {
    if (!n.IsDefined() || !n.IsScalar()) return std::numeric_limits<double>::quiet_NaN();
    try {
      return n.as<double>();
    } catch (...) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  };
  // The scenario's robot path is relative to the scenario the run was made
  // from; the summary records the URDF the run used. The viewer needs no
  // controller configuration: it is dropped before validation.
  YAML::Node root;
  try {
    root = YAML::Load(sc_text);
  } catch (const std::exception& e) {
    throw HostError(sc_file.string() + ": cannot parse: " + e.what());
  }
  const std::string orig = str(sum["scenario"]["file"]), written = str(root["robot"]);
  std::vector<fs::path> candidates;
  if (!robot_override.empty()) {
    candidates = {robot_override};
  } else {
    candidates.push_back(str(sum["scenario"]["robot"]));
    if (!written.empty()) {
      candidates.push_back(fs::path(orig).parent_path() / written);
      candidates.push_back(dir / written);
    }
  }
  std::string robot, tried;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (c.empty()) continue;
    if (fs::is_regular_file(c, ec)) {
      robot = fs::absolute(c).lexically_normal().string();
      break;
    }
    tried += (tried.empty() ? "" : ", ") + c.string();
  }
  if (robot.empty() && !robot_override.empty()) throw HostError(robot_override + ": --robot: no such URDF file");
  if (robot.empty())
    throw HostError(sc_file.string() + ": robot: URDF not found (tried " + tried + "); give it with --robot URDF");
  root["robot"] = robot;
  root.remove("controller_config");
  root.remove("controller_configs");
  YAML::Emitter em;
  em << root;
  const Scenario sc = parseScenario(em.c_str(), sc_file.string(), dir.string());
  r.urdf_path = sc.robot;
  r.control_period = sc.physics.control_period;

  JsonWriter j;
  j.beginObject();
  j.value("label", r.label);
  j.value("scenario", sc.name.empty() ? str(sum["scenario"]["name"]) : str(sum["scenario"]["name"], sc.name));
  j.value("description", sc.description);
  j.value("controller", str(sum["controller"]["name"], r.label));
  j.value("outcome", str(sum["outcome"], "unknown"));
  j.value("reason", str(sum["reason"]));
  j.value("end_time", num(sum["end_time"]));
  j.value("fall_time", num(sum["fall_time"]));
  j.value("duration", sc.duration);
  j.value("control_period", sc.physics.control_period);
  j.value("robot_file", fs::path(sc.robot).filename().string());
  j.value("ground_plane", sc.physics.ground_plane);
  j.beginArray("contact_frames");
  for (const auto& f : sc.contact_frames) j.value(nullptr, f);
  j.endArray();
  j.beginObject("harness").value("enabled", sc.harness.enabled).value("release_time", sc.harness.release_time).endObject();
  j.beginArray("metrics_window").value(nullptr, sc.metrics.t0).value(nullptr, sc.metrics.t1).endArray();
  j.endObject();
  std::string o = j.str();
  // Vectors as arrays of numbers: written by hand (JsonWriter has no raw insert).
  std::string dist = "[";
  for (std::size_t i = 0; i < sc.disturbances.size(); ++i) {
    const auto& d = sc.disturbances[i];
    const char* shape = d.shape == DisturbanceShape::Ramp ? "ramp" : d.shape == DisturbanceShape::Impact ? "impact" : "constant";
    dist += std::string(i ? "," : "") + "{\"index\":" + std::to_string(i) + ",\"link\":" + JsonWriter::quote(d.link) +
            ",\"point\":" + vec3(d.point) + ",\"force\":" + vec3(d.force) + ",\"torque\":" + vec3(d.torque) +
            ",\"shape\":\"" + shape + "\",\"start\":" + JsonWriter::number(d.start) +
            ",\"duration\":" + JsonWriter::number(d.duration) + "}";
  }
  dist += "]";
  std::string terrain = "[";
  for (std::size_t i = 0; i < sc.physics.terrain.size(); ++i) {
    const auto& b = sc.physics.terrain[i];
    const auto& q = b.orientation;
    terrain += std::string(i ? "," : "") + "{\"name\":" + JsonWriter::quote(b.name) + ",\"center\":" + vec3(b.center) +
               ",\"size\":" + vec3(b.size) + ",\"quat\":[" + JsonWriter::number(q.w()) + "," + JsonWriter::number(q.x()) +
               "," + JsonWriter::number(q.y()) + "," + JsonWriter::number(q.z()) + "]}";
  }
  terrain += "]";
  // Replace the closing brace of the object with the two hand-written members.
  while (!o.empty() && o.back() != '}') o.pop_back();
  o.pop_back();
  r.run_json = o + ",\"disturbances\":" + dist + ",\"terrain\":" + terrain + "}";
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
