// summary.json: the one definition of its keys (run_record.hpp).
#include "pushbench/host/record/run_record.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/record/run_folder.hpp"

namespace pb::host {

using Json = nlohmann::ordered_json;

namespace {

Json num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json vec3(const Eigen::Vector3d& v) { return Json::array({num(v.x()), num(v.y()), num(v.z())}); }
Json window(double t0, double t1) { return Json::array({num(t0), num(t1)}); }

// Reading: every key is required, so a renamed key is an error, not a silent NaN.
const Json& at(const Json& j, const char* key, const std::string& where) {
  if (!j.is_object()) throw HostError(where + ": must be an object");
  auto it = j.find(key);
  if (it == j.end()) throw HostError(where + (where.empty() ? "" : ".") + key + ": missing");
  return *it;
}
std::string path(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

double getNum(const Json& j, const char* key, const std::string& where = "") {
  const Json& v = at(j, key, where);
  if (v.is_null()) return NAN;
  if (!v.is_number()) throw HostError(path(where, key) + ": must be a number or null");
  return v.get<double>();
}
long getInt(const Json& j, const char* key, const std::string& where = "") {
  const Json& v = at(j, key, where);
  if (!v.is_number_integer()) throw HostError(path(where, key) + ": must be an integer");
  return v.get<long>();
}
bool getBool(const Json& j, const char* key, const std::string& where = "") {
  const Json& v = at(j, key, where);
  if (!v.is_boolean()) throw HostError(path(where, key) + ": must be true or false");
  return v.get<bool>();
}
std::string getStr(const Json& j, const char* key, const std::string& where = "") {
  const Json& v = at(j, key, where);
  if (!v.is_string()) throw HostError(path(where, key) + ": must be a string");
  return v.get<std::string>();
}
const Json& getArray(const Json& j, const char* key, std::size_t n, const std::string& where) {
  const Json& v = at(j, key, where);
  if (!v.is_array() || v.size() != n) throw HostError(path(where, key) + ": must be a list of " + std::to_string(n));
  for (const auto& e : v)
    if (!e.is_null() && !e.is_number()) throw HostError(path(where, key) + ": must hold numbers or null");
  return v;
}
double elem(const Json& e) { return e.is_null() ? NAN : e.get<double>(); }
Eigen::Vector3d getVec3(const Json& j, const char* key, const std::string& where) {
  const Json& v = getArray(j, key, 3, where);
  return {elem(v[0]), elem(v[1]), elem(v[2])};
}
void getWindow(const Json& j, const char* key, const std::string& where, double& t0, double& t1) {
  const Json& v = getArray(j, key, 2, where);
  t0 = elem(v[0]);
  t1 = elem(v[1]);
}

constexpr const char* kControllerDes = "controller com.des";
constexpr const char* kWindowStart = "com at window start";

Json metricsJson(const RunResult& r) {
  const Metrics& m = r.metrics;
  const MetricsSettings& s = r.scenario.metrics;
  Json fe = Json::object();
  fe["available"] = m.has_estimate;
  fe["est_mean"] = vec3(m.est_force_mean);
  fe["true_mean"] = vec3(m.true_force_mean);
  fe["est_peak"] = num(m.est_force_peak);
  fe["true_peak"] = num(m.true_force_peak);
  fe["error_rms"] = num(m.est_force_error_rms);
  Json j = Json::object();
  j["window"] = window(s.t0, s.t1);
  j["window_complete"] = m.window_complete;
  j["com_reference"] = m.reference_from_controller ? kControllerDes : kWindowStart;
  j["iae"] = num(m.iae);
  j["d_max_com"] = num(m.d_max);
  j["com_range"] = vec3(m.com_range);
  j["peak_com_deviation"] = num(m.peak_deviation);
  j["settling_band"] = num(s.settling_band);
  j["settling_time"] = num(m.settling_time);
  j["rms_window"] = window(s.rms_t0, s.rms_t1);
  j["com_error_rms"] = num(m.com_error_rms);
  j["force_estimate"] = fe;
  return j;
}

void metricsFromJson(const Json& j, RunResult& r) {
  const std::string w = "metrics";
  Metrics& m = r.metrics;
  MetricsSettings& s = r.scenario.metrics;
  getWindow(j, "window", w, s.t0, s.t1);
  m.window_complete = getBool(j, "window_complete", w);
  m.reference_from_controller = getStr(j, "com_reference", w) == kControllerDes;
  m.iae = getNum(j, "iae", w);
  m.d_max = getNum(j, "d_max_com", w);
  m.com_range = getVec3(j, "com_range", w);
  m.peak_deviation = getNum(j, "peak_com_deviation", w);
  s.settling_band = getNum(j, "settling_band", w);
  m.settling_time = getNum(j, "settling_time", w);
  getWindow(j, "rms_window", w, s.rms_t0, s.rms_t1);
  m.com_error_rms = getNum(j, "com_error_rms", w);
  const std::string fw = w + ".force_estimate";
  const Json& fe = at(j, "force_estimate", w);
  m.has_estimate = getBool(fe, "available", fw);
  m.est_force_mean = getVec3(fe, "est_mean", fw);
  m.true_force_mean = getVec3(fe, "true_mean", fw);
  m.est_force_peak = getNum(fe, "est_peak", fw);
  m.true_force_peak = getNum(fe, "true_peak", fw);
  m.est_force_error_rms = getNum(fe, "error_rms", fw);
}

// "walking": optional (only a walking controller has it); -1 counts are null.
Json count(int v) { return v < 0 ? Json(nullptr) : Json(v); }
int getCount(const Json& j, const char* key, const std::string& where) {
  const Json& v = at(j, key, where);
  if (v.is_null()) return -1;
  if (!v.is_number_integer() || v.get<long>() < 0) throw HostError(path(where, key) + ": must be a count or null");
  return v.get<int>();
}
std::vector<std::string> getStrings(const Json& j, const char* key, const std::string& where) {
  const Json& v = at(j, key, where);
  if (!v.is_array()) throw HostError(path(where, key) + ": must be a list of strings");
  std::vector<std::string> out;
  for (const auto& e : v) {
    if (!e.is_string()) throw HostError(path(where, key) + ": must be a list of strings");
    out.push_back(e.get<std::string>());
  }
  return out;
}

Json walkingJson(const WalkingMetrics& w) {
  Json j = Json::object();
  j["completed"] = w.completed;
  j["failed_checks"] = w.failed_checks;
  j["unchecked"] = w.unchecked;
  j["tolerances"] = {{"placement", num(w.tolerances.placement)}, {"slip", num(w.tolerances.slip)},
                     {"final_com", num(w.tolerances.final_com)}};
  j["reached_final_stand"] = w.reached_final_stand;
  j["fell"] = w.fell;
  j["walk_window"] = window(w.walk_t0, w.walk_t1);
  j["swings_planned"] = count(w.swings_planned);
  j["swings_ended"] = count(w.swings_ended);
  j["steps_completed"] = count(w.steps_completed);
  j["placement_error_max"] = num(w.placement_error_max);
  j["slip_max"] = num(w.slip_max);
  j["com_iae"] = num(w.com_iae);
  j["com_error_max"] = num(w.com_error_max);
  j["final_com_error"] = num(w.final_com_error);
  j["feet_available"] = w.feet_available;
  j["feet"] = w.feet;
  Json initial = Json::array();
  for (double v : w.initial_slip) initial.push_back(num(v));
  j["initial_stance_slip"] = initial;
  Json steps = Json::array();
  for (const WalkingStep& st : w.steps)
    steps.push_back({{"index", st.index},
                     {"foot", st.foot},
                     {"touchdown_time", num(st.touchdown_time)},
                     {"landed_time", num(st.landed_time)},
                     {"planned", vec3(st.planned)},
                     {"landed", vec3(st.landed)},
                     {"placement_error", num(st.placement_error)},
                     {"stance_slip", num(st.stance_slip)}});
  j["steps"] = steps;
  return j;
}

WalkingMetrics walkingFromJson(const Json& j) {
  const std::string w = "walking";
  WalkingMetrics m;
  m.available = true;
  m.completed = getBool(j, "completed", w);
  m.failed_checks = getStrings(j, "failed_checks", w);
  m.unchecked = getStrings(j, "unchecked", w);
  const Json& tol = at(j, "tolerances", w);
  m.tolerances.placement = getNum(tol, "placement", w + ".tolerances");
  m.tolerances.slip = getNum(tol, "slip", w + ".tolerances");
  m.tolerances.final_com = getNum(tol, "final_com", w + ".tolerances");
  m.reached_final_stand = getBool(j, "reached_final_stand", w);
  m.fell = getBool(j, "fell", w);
  getWindow(j, "walk_window", w, m.walk_t0, m.walk_t1);
  m.swings_planned = getCount(j, "swings_planned", w);
  m.swings_ended = getCount(j, "swings_ended", w);
  m.steps_completed = getCount(j, "steps_completed", w);
  m.placement_error_max = getNum(j, "placement_error_max", w);
  m.slip_max = getNum(j, "slip_max", w);
  m.com_iae = getNum(j, "com_iae", w);
  m.com_error_max = getNum(j, "com_error_max", w);
  m.final_com_error = getNum(j, "final_com_error", w);
  m.feet_available = getBool(j, "feet_available", w);
  m.feet = getStrings(j, "feet", w);
  const Json& initial = at(j, "initial_stance_slip", w);
  if (!initial.is_array()) throw HostError(w + ".initial_stance_slip: must be a list");
  for (const auto& e : initial) {
    if (!e.is_null() && !e.is_number()) throw HostError(w + ".initial_stance_slip: must hold numbers or null");
    m.initial_slip.push_back(elem(e));
  }
  const Json& steps = at(j, "steps", w);
  if (!steps.is_array()) throw HostError(w + ".steps: must be a list");
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const std::string sw = w + ".steps." + std::to_string(k);
    const Json& e = steps[k];
    WalkingStep st;
    st.index = static_cast<int>(getInt(e, "index", sw));
    st.foot = getStr(e, "foot", sw);
    st.touchdown_time = getNum(e, "touchdown_time", sw);
    st.landed_time = getNum(e, "landed_time", sw);
    st.planned = getVec3(e, "planned", sw);
    st.landed = getVec3(e, "landed", sw);
    st.placement_error = getNum(e, "placement_error", sw);
    st.stance_slip = getNum(e, "stance_slip", sw);
    m.steps.push_back(st);
  }
  return m;
}

}  // namespace

long RunResult::clampsTotal() const {
  long total = 0;
  for (long c : clamps) total += c;
  return total;
}

void to_json(Json& j, const RunResult& r) {
  j = Json::object();
  j["schema_version"] = kRunRecordSchemaVersion;
  j["run_id"] = r.run_id;
  j["scenario"] = {{"name", r.scenario.name},
                   {"file", r.scenario.file},
                   {"robot", r.scenario.robot},
                   {"duration", num(r.scenario.duration)},
                   {"control_period", num(r.scenario.control_period)}};
  j["controller"] = {{"name", r.controller_name}, {"version", r.controller_version}, {"file", r.controller_file}};
  j["outcome"] = r.outcome;
  j["reason"] = r.reason;
  j["end_time"] = num(r.end_time);
  j["fall_time"] = num(r.fall_time);
  j["ticks"] = r.ticks;
  j["timings"] = {{"controller_tick_median_us", num(r.tick_median_us)},
                  {"controller_tick_p99_us", num(r.tick_p99_us)},
                  {"controller_tick_max_us", num(r.tick_max_us)},
                  {"real_time_factor", num(r.real_time_factor)}};
  Json clamps = Json::object();
  for (std::size_t i = 0; i < r.joint_names.size() && i < r.clamps.size(); ++i) clamps[r.joint_names[i]] = r.clamps[i];
  j["clamps"] = clamps;
  j["clamps_total"] = r.clampsTotal();
  j["solver_messages"] = r.solver_messages;
  j["last_solver_message"] = r.last_solver_message;
  j["limits"] = {{"wall_clock_s", num(r.limits.wall_clock_s)},
                 {"tick_s", num(r.limits.tick_s)},
                 {"hang_s", num(r.limits.hang_s)},
                 {"memory_mib", num(r.limits.memory_mib)}};
  j["slow_ticks"] = r.slow_ticks;
  j["step_allocations"] = r.step_allocations >= 0 ? Json(r.step_allocations) : Json(nullptr);
  j["warnings"] = r.warnings;
  j["metrics"] = metricsJson(r);
  if (r.walking.available) j["walking"] = walkingJson(r.walking);
}

void from_json(const Json& j, RunResult& r) {
  const long version = getInt(j, "schema_version");
  if (version != kRunRecordSchemaVersion)
    throw HostError("schema_version: " + std::to_string(version) + ", this pushbench reads " +
                    std::to_string(kRunRecordSchemaVersion));
  r.run_id = getStr(j, "run_id");
  const Json& sc = at(j, "scenario", "");
  r.scenario.name = getStr(sc, "name", "scenario");
  r.scenario.file = getStr(sc, "file", "scenario");
  r.scenario.robot = getStr(sc, "robot", "scenario");
  r.scenario.duration = getNum(sc, "duration", "scenario");
  r.scenario.control_period = getNum(sc, "control_period", "scenario");
  const Json& ct = at(j, "controller", "");
  r.controller_name = getStr(ct, "name", "controller");
  r.controller_version = getStr(ct, "version", "controller");
  r.controller_file = getStr(ct, "file", "controller");
  r.outcome = getStr(j, "outcome");
  r.reason = getStr(j, "reason");
  r.end_time = getNum(j, "end_time");
  r.fall_time = getNum(j, "fall_time");
  r.ticks = getInt(j, "ticks");
  const Json& tm = at(j, "timings", "");
  r.tick_median_us = getNum(tm, "controller_tick_median_us", "timings");
  r.tick_p99_us = getNum(tm, "controller_tick_p99_us", "timings");
  r.tick_max_us = getNum(tm, "controller_tick_max_us", "timings");
  r.real_time_factor = getNum(tm, "real_time_factor", "timings");
  r.joint_names.clear();
  r.clamps.clear();
  for (const auto& [joint, count] : at(j, "clamps", "").items()) {
    if (!count.is_number_integer()) throw HostError("clamps." + joint + ": must be an integer");
    r.joint_names.push_back(joint);
    r.clamps.push_back(count.get<long>());
  }
  if (getInt(j, "clamps_total") != r.clampsTotal()) throw HostError("clamps_total: is not the sum of clamps");
  r.solver_messages = getInt(j, "solver_messages");
  r.last_solver_message = getStr(j, "last_solver_message");
  const Json& lim = at(j, "limits", "");
  r.limits.wall_clock_s = getNum(lim, "wall_clock_s", "limits");
  r.limits.tick_s = getNum(lim, "tick_s", "limits");
  r.limits.hang_s = lim.contains("hang_s") ? getNum(lim, "hang_s", "limits") : NAN;  // records before the hang limit
  r.limits.memory_mib = getNum(lim, "memory_mib", "limits");
  r.slow_ticks = getInt(j, "slow_ticks");
  r.step_allocations = at(j, "step_allocations", "").is_null() ? -1 : getInt(j, "step_allocations");
  r.warnings.clear();
  for (const auto& w : at(j, "warnings", "")) {
    if (!w.is_string()) throw HostError("warnings: must hold strings");
    r.warnings.push_back(w.get<std::string>());
  }
  metricsFromJson(at(j, "metrics", ""), r);
  r.walking = j.contains("walking") ? walkingFromJson(j["walking"]) : WalkingMetrics();
}

// A string that is not UTF-8 (a plugin's last_error() or name, a file name) is
// written with U+FFFD for the bytes that are not: the record stays JSON.
std::string summaryJson(const RunResult& r) { return Json(r).dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

void writeFileAtomically(const std::string& file, const std::string& text) {
  const std::string tmp = file + ".tmp";
  claimOutputFile(tmp);
  claimOutputFile(file);
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw HostError(file + ": cannot " + what + ": " + reason);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("write");
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      ::close(fd);
      fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {
    ::close(fd);
    fail("flush");
  }
  if (::close(fd) != 0) fail("close");
  if (::rename(tmp.c_str(), file.c_str()) != 0) fail("rename");
}

void writeRunRecord(const std::string& file, const RunResult& r) { writeFileAtomically(file, summaryJson(r)); }

RunResult readRunRecord(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw HostError(file + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  RunResult r;
  try {
    from_json(Json::parse(text.str()), r);
  } catch (const nlohmann::json::exception& e) {
    throw HostError(file + ": not a run record: " + e.what());
  } catch (const HostError& e) {
    throw HostError(file + ": " + e.what());
  }
  r.out_dir = std::filesystem::path(file).parent_path().string();
  return r;
}

}  // namespace pb::host
