// The run loop (see runner.hpp for the order of operations and what a log row means).
#include "pushbench/host/run/runner.hpp"

#include <pushbench/telemetry_names.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <tuple>

#include <stdlib.h>
#include <unistd.h>

#include "pushbench/host/util/format.hpp"
#include "pushbench/host/util/signal_name.hpp"
#include "pushbench/host/util/text_file.hpp"
#include "pushbench/host/run/model_mismatch.hpp"
#include "pushbench/host/run/plugin.hpp"
#include "pushbench/host/record/run_folder.hpp"
#include "pushbench/host/record/run_log.hpp"
#include "pushbench/host/record/run_log_files.hpp"
#include "pushbench/host/run/sensor_model.hpp"
#include "pushbench/host/run/termination.hpp"
#include "pushbench/host/record/walking_metrics.hpp"
#include "pushbench/world/abi_state.hpp"
#include "pushbench/world/world.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

AllocationCounter g_alloc_counter;

// Doubles before the first and after the last torque of the command buffer,
// checked after every step: a plugin writing before tau[0] or past
// tau[num_joints - 1] fails its run instead of corrupting the host's heap.
constexpr std::size_t kTauCanaries = 8;
constexpr double kTauCanary = -7.7e307;

// Inside a catch block: what the plugin threw, as one line.
std::string thrownBy(const std::string& where) {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    return where + " threw std::bad_alloc (out of memory: see --memory-limit)";
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (char& ch : what)
      if (ch == '\n') ch = ' ';
    return where + " threw an exception: " + what;
  } catch (...) {
    return where + " threw an exception that is not a std::exception";
  }
}

void writeFile(const fs::path& p, const std::string& text) {
  claimOutputFile(p.string());
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (!out) throw HostError(p.string() + ": cannot write: " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw HostError(p.string() + ": cannot write: " + std::strerror(errno ? errno : EIO));
}

// Tick-time statistics in µs: nearest-rank percentiles.
void timings(std::vector<double> us, RunResult& r) {
  r.ticks = static_cast<long>(us.size());
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  const std::size_t n = us.size();
  r.tick_median_us = n % 2 ? us[n / 2] : 0.5 * (us[n / 2 - 1] + us[n / 2]);
  r.tick_p99_us = us[std::min(n - 1, static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n))) - 1)];
  r.tick_max_us = us.back();
}

Eigen::VectorXd initialJointPositions(const Scenario& sc, const std::vector<std::string>& joints) {
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints.size()));
  for (const auto& [name, value] : sc.initial_q) {
    auto it = std::find(joints.begin(), joints.end(), name);
    if (it == joints.end()) {
      const auto line = sc.initial_q_line.count(name) ? sc.initial_q_line.at(name) : 0;
      throw ScenarioError(sc.file + (line ? ":" + std::to_string(line) : std::string()) + ": initial.q." + name +
                          ": no actuated joint '" + name + "' in " + sc.robot);
    }
    q0[it - joints.begin()] = value;
  }
  return q0;
}

// The bodies carrying the contact frames, each once, in the order first named.
std::vector<std::string> contactBodies(const Scenario& sc, const pb::world::World& world) {
  std::vector<std::string> bodies;
  for (std::size_t i = 0; i < sc.contact_frames.size(); ++i) {
    const std::string b = bodyOf(sc, world, sc.contact_frames[i], "contacts.frames." + std::to_string(i));
    if (std::find(bodies.begin(), bodies.end(), b) == bodies.end()) bodies.push_back(b);
  }
  return bodies;
}

// Checks every disturbance's link; returns when the last one ends (NaN if none).
double disturbanceEnd(const Scenario& sc, const pb::world::World& world) {
  const auto& links = world.linkNames();
  double end = NAN;
  for (std::size_t i = 0; i < sc.disturbances.size(); ++i) {
    const auto& d = sc.disturbances[i];
    if (std::find(links.begin(), links.end(), d.link) == links.end())
      throw ScenarioError(sc.file + ": disturbances." + std::to_string(i) + ".link: no link '" + d.link + "' in " + sc.robot);
    end = std::isnan(end) ? d.start + d.duration : std::max(end, d.start + d.duration);
  }
  return end;
}

// The pb_robot_description / pb_create_info of a run. Every string it points
// to is a copy of the host's own (a plugin writing its const input changes
// only the copy), kept twice over to tell afterwards (intact()).
struct CreateInfo {
  struct Text {
    std::vector<std::string> joints, frames, origin_keys, origins;
    std::string urdf, urdf_path, config, config_path;
    bool operator==(const Text& o) const {
      return joints == o.joints && frames == o.frames && origin_keys == o.origin_keys && origins == o.origins &&
             urdf == o.urdf && urdf_path == o.urdf_path && config == o.config && config_path == o.config_path;
    }
  };
  Text text, original;
  std::vector<const char*> joints, frames, origin_keys, origins;
  std::string nominal_urdf;  // with model_mismatch: the scenario's URDF, not the world's
  pb_robot_description robot{}, robot_original{};
  pb_create_info info{}, info_original{};
  std::vector<const char*> joints_original, frames_original, origin_keys_original, origins_original;
  int32_t config_refused = 0;  // the plugin's answer (pb_create_info.config_refused)
  bool intact() const {
    return text == original && joints == joints_original && frames == frames_original &&
           origin_keys == origin_keys_original && origins == origins_original &&
           std::memcmp(&robot, &robot_original, sizeof robot) == 0 && std::memcmp(&info, &info_original, sizeof info) == 0;
  }
};

void fillCreateInfo(const Scenario& sc, const ControllerConfig& config, const pb::world::World& world, CreateInfo& c) {
  c.text = {world.jointNames(), sc.contact_frames, {}, {}, c.nominal_urdf.empty() ? world.urdfText() : c.nominal_urdf,
            sc.robot, config.text, config.path};
  for (const auto& [key, origin] : config.origins) {
    c.text.origin_keys.push_back(key);
    c.text.origins.push_back(origin);
  }
  c.original = c.text;
  for (const auto& j : c.text.joints) c.joints.push_back(j.c_str());
  for (const auto& f : c.text.frames) c.frames.push_back(f.c_str());
  for (const auto& k : c.text.origin_keys) c.origin_keys.push_back(k.c_str());
  for (const auto& o : c.text.origins) c.origins.push_back(o.c_str());
  c.robot.struct_size = sizeof(c.robot);
  const std::string& urdf = c.text.urdf;
  c.robot.urdf_text = urdf.c_str();
  c.robot.urdf_length = urdf.size();
  c.robot.urdf_path = c.text.urdf_path.c_str();
  c.robot.num_joints = static_cast<uint32_t>(c.joints.size());
  c.robot.joint_names = c.joints.data();
  c.robot.num_contacts = static_cast<uint32_t>(c.frames.size());
  c.robot.contact_frames = c.frames.data();
  for (int i = 0; i < 3; ++i) c.robot.gravity[i] = sc.physics.gravity[i];
  c.info.struct_size = sizeof(c.info);
  c.info.robot = &c.robot;
  c.info.control_period = sc.physics.control_period;
  c.info.config_text = c.text.config.c_str();
  c.info.config_length = c.text.config.size();
  c.info.config_path = c.text.config_path.c_str();
  c.info.host_abi_major = PB_ABI_MAJOR;
  c.info.host_abi_minor = PB_ABI_MINOR;
  c.info.num_config_origins = static_cast<uint32_t>(c.origins.size());
  c.info.config_origin_keys = c.origin_keys.data();
  c.info.config_origins = c.origins.data();
  c.info.config_refused = &c.config_refused;
  // memcpy, padding included: intact() compares the bytes.
  std::memcpy(&c.robot_original, &c.robot, sizeof c.robot);
  std::memcpy(&c.info_original, &c.info, sizeof c.info);
  c.joints_original = c.joints;
  c.frames_original = c.frames;
  c.origin_keys_original = c.origin_keys;
  c.origins_original = c.origins;
}

// Indices of three telemetry channels, or -1 if any is missing.
struct Channel3 {
  long index[3] = {-1, -1, -1};
  Channel3(const std::vector<std::string>& names, const char* x, const char* y, const char* z) {
    const char* want[3] = {x, y, z};
    for (int i = 0; i < 3; ++i) {
      auto it = std::find(names.begin(), names.end(), want[i]);
      if (it == names.end()) return;
      index[i] = it - names.begin();
    }
  }
  Eigen::Vector3d read(const double* values) const {
    if (index[2] < 0) return Eigen::Vector3d::Constant(NAN);
    return {values[index[0]], values[index[1]], values[index[2]]};
  }
};

// What one tick reads and writes, sized once; the log columns point into it.
// The controller is handed copies (`handed`, `cmd`) and never the host's own
// state `st`, which the log records: a plugin that writes its const input
// cannot change what is logged, and is caught doing it.
struct TickData {
  struct Contact {
    double pos[3], quat[4], force[3], torque[3], active;
  };
  std::vector<double> q, qd, tau_guarded, tau, telemetry;
  std::vector<double> wrench;  // st.contact_wrench: 6 per contact frame
  double* tau_cmd;  // the commanded torques, between kTauCanaries guards on either side in tau_guarded
  pb_state st{};
  pb_state handed{}, handed_copy{};
  std::vector<double> q_in, qd_in, wrench_in;  // handed.q, handed.qd, handed.contact_wrench
  pb_command cmd{};
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::vector<Contact> contacts;
  std::vector<pb::world::ExternalWrench> wrenches;
  Eigen::Matrix<double, 6, 1> harness = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::VectorXd tau_vec;

  TickData(const Scenario& sc, std::size_t nj, std::size_t ncontacts, std::size_t ntelemetry)
      : q(nj), qd(nj), tau_guarded(nj + 2 * kTauCanaries, kTauCanary), tau(nj), telemetry(ntelemetry),
        wrench(6 * sc.contact_frames.size()), tau_cmd(tau_guarded.data() + kTauCanaries), q_in(nj), qd_in(nj),
        wrench_in(wrench.size()), contacts(ncontacts),
        wrenches(sc.disturbances.size()), tau_vec(static_cast<Eigen::Index>(nj)) {
    st.struct_size = sizeof(st);
    st.num_joints = static_cast<uint32_t>(nj);
    st.q = q.data();
    st.qd = qd.data();
    st.num_contact_wrenches = static_cast<uint32_t>(sc.contact_frames.size());
    st.contact_wrench = wrench.empty() ? nullptr : wrench.data();
    cmd.struct_size = sizeof(cmd);
    cmd.num_joints = static_cast<uint32_t>(nj);
    cmd.tau = tau_cmd;
    for (std::size_t i = 0; i < wrenches.size(); ++i) {
      wrenches[i].link = sc.disturbances[i].link;
      wrenches[i].point_in_link = sc.disturbances[i].point;
    }
  }

  TickData(const TickData&) = delete;  // tau_cmd points into tau_guarded
  TickData& operator=(const TickData&) = delete;

  // `s` copied into the state handed to the controller.
  const pb_state& hand(const pb_state& s) {
    handed = s;
    if (!q_in.empty()) {
      std::memcpy(q_in.data(), s.q, q_in.size() * sizeof(double));
      std::memcpy(qd_in.data(), s.qd, qd_in.size() * sizeof(double));
    }
    if (!wrench_in.empty()) std::memcpy(wrench_in.data(), s.contact_wrench, wrench_in.size() * sizeof(double));
    handed.q = q_in.data();
    handed.qd = qd_in.data();
    handed.contact_wrench = wrench_in.empty() ? nullptr : wrench_in.data();
    std::memcpy(&handed_copy, &handed, sizeof handed);  // untouched() compares the bytes
    return handed;
  }
  // Whether the state handed to the controller still equals `s`, bit for bit.
  bool untouched(const pb_state& s) const {
    return std::memcmp(&handed, &handed_copy, sizeof(pb_state)) == 0 &&
           (q_in.empty() || (std::memcmp(q_in.data(), s.q, q_in.size() * sizeof(double)) == 0 &&
                             std::memcmp(qd_in.data(), s.qd, qd_in.size() * sizeof(double)) == 0)) &&
           (wrench_in.empty() || std::memcmp(wrench_in.data(), s.contact_wrench, wrench_in.size() * sizeof(double)) == 0);
  }
  // "" or which end of tau the controller wrote beyond.
  const char* tauOverrun() const {
    const std::size_t nj = tau.size();
    for (std::size_t i = 0; i < kTauCanaries; ++i) {
      if (std::memcmp(&tau_guarded[i], &kTauCanary, sizeof(double)) != 0) return "before the start";
      if (std::memcmp(&tau_guarded[kTauCanaries + nj + i], &kTauCanary, sizeof(double)) != 0) return "past the end";
    }
    return "";
  }
  bool commandIntact() const {
    return cmd.struct_size == sizeof(cmd) && cmd.num_joints == tau.size() && cmd.tau == tau_cmd;
  }

  void readState(const pb::world::RobotState& s) { pb::world::toAbiState(s, st, q, qd); }
  // pb_state.contact_wrench from ODE's contact feedback of the last step: per contact frame
  // (world link id in `links`), about its origin, in its axes (controller_abi.h).
  void readWrenches(const pb::world::World& world, const std::vector<int>& links, pb::world::ContactReading& reading) {
    for (std::size_t f = 0; f < links.size(); ++f) {
      world.readContact(links[f], reading);
      for (int i = 0; i < 3; ++i) {
        wrench[6 * f + i] = reading.force_link[i];
        wrench[6 * f + 3 + i] = reading.torque_link[i];
      }
    }
  }
};

// The run log's channel table (docs/cli.md "Run log channels"), in column order.
// Wall-clock channels go to the timing log, so the data log repeats byte for byte.
void declareColumns(RunLog& log, RunLog& timing, TickData& d, const std::vector<std::string>& joints,
                    const std::vector<std::string>& contact_bodies, const std::vector<std::string>& telemetry) {
  log.group("base", "time [s] and the floating base: link origin position, orientation (w,x,y,z), world velocities");
  log.add("time", &d.st.time, "s");
  log.addXyz("base.pos", d.st.base_position, "m");
  log.addWxyz("base.quat", d.st.base_orientation);
  log.addXyz("base.vel", d.st.base_linear_velocity, "m/s");
  log.addXyz("base.angvel", d.st.base_angular_velocity, "rad/s");
  log.group("joints", "actuated joints (URDF order): position, velocity, commanded and applied (clamped) torque");
  const std::tuple<const char*, double*, const char*> groups[] = {
      {"q", d.q.data(), "rad"}, {"qd", d.qd.data(), "rad/s"}, {"tau_cmd", d.tau_cmd, "N m"}, {"tau", d.tau.data(), "N m"}};
  for (const auto& [group, values, unit] : groups)
    for (std::size_t j = 0; j < joints.size(); ++j) log.add(std::string(group) + "." + joints[j], &values[j], unit);
  log.group("com", "centre of mass of the simulated bodies, world frame");
  log.addXyz("com", d.com.data(), "m");
  log.group("contacts", "contact bodies: link pose before the step, ground-truth wrench about the link origin over the step, active flag");
  for (std::size_t c = 0; c < contact_bodies.size(); ++c) {
    const std::string p = "contact." + contact_bodies[c];
    log.addXyz(p + ".pos", d.contacts[c].pos, "m");
    log.addWxyz(p + ".quat", d.contacts[c].quat);
    log.addXyz(p + ".force", d.contacts[c].force, "N");
    log.addXyz(p + ".torque", d.contacts[c].torque, "N m");
    log.add(p + ".active", &d.contacts[c].active);
  }
  log.group("disturbances", "scripted disturbance wrenches as applied over the step, world frame");
  for (std::size_t i = 0; i < d.wrenches.size(); ++i) {
    log.addXyz("dist." + std::to_string(i) + ".force", d.wrenches[i].force_world.data(), "N");
    log.addXyz("dist." + std::to_string(i) + ".torque", d.wrenches[i].torque_world.data(), "N m");
  }
  log.group("harness", "harness wrench on the base over the step, world frame");
  log.addXyz("harness.force", d.harness.data(), "N");
  log.addXyz("harness.torque", d.harness.data() + 3, "N m");
  log.group("telemetry", "the controller's telemetry channels (units as the plugin documents them)");
  timing.group("timing", "wall-clock telemetry channels [us]: differ from run to run");
  timing.add("time", &d.st.time, "s");
  for (std::size_t i = 0; i < telemetry.size(); ++i) {
    if (isTimingChannel(telemetry[i]))
      timing.add("tm." + telemetry[i], &d.telemetry[i], "us");
    else
      log.add("tm." + telemetry[i], &d.telemetry[i]);
  }
}

// The data log's columns before the controller's telemetry (which is known only
// once the controller exists), counted from the channel table itself; 0 for `log.format: none`.
std::size_t loggedColumnsBeforeTelemetry(const Scenario& sc, const pb::world::World& world, const std::vector<std::string>& contact_bodies) {
  if (sc.log.format == LogFormat::None) return 0;
  TickData d(sc, world.jointNames().size(), contact_bodies.size(), 0);
  RunLog log, timing;
  declareColumns(log, timing, d, world.jointNames(), contact_bodies, {});
  log.keepGroups(sc.log.groups);
  return log.columns().size();
}

// What the run log carries about its run: enough to know what produced the data.
std::vector<LogAttribute> logAttributes(const Scenario& sc, const RunResult& r) {
  return {{"scenario", sc.name},
          {"scenario_yaml", sc.effective_yaml},
          {"controller", r.controller_name},
          {"controller_version", r.controller_version},
          {"controller_yaml", sc.configFor(r.controller_name).text}};
}

// One run in progress: the state the loop carries from tick to tick.
class RunLoop {
 public:
  RunLoop(const Scenario& sc, pb::world::World& world, Controller& ctrl, RunResult& r, const fs::path& out,
          const std::vector<std::string>& contact_bodies, double disturbance_end, RunGuard& guard,
          const RunOptions& opt)
      : sc_(sc), world_(world), ctrl_(ctrl), r_(r), out_(out), contact_bodies_(contact_bodies), guard_(guard), opt_(opt),
        tick_limit_us_(std::isnan(r.limits.tick_s) ? INFINITY : r.limits.tick_s * 1e6),
        disturbance_end_(disturbance_end), effort_(world.effortLimits()),
        data_(sc, world.jointNames().size(), contact_bodies.size(), ctrl.telemetryNames().size()),
        detector_(sc, world, contact_bodies), sensors_(sc.sensors, world.jointNames().size(), sc.contact_frames.size()),
        com_des_(ctrl.telemetryNames(), PB_TM_COM_DES_X, PB_TM_COM_DES_Y, PB_TM_COM_DES_Z),
        est_force_(ctrl.telemetryNames(), PB_TM_EST_FORCE_X, PB_TM_EST_FORCE_Y, PB_TM_EST_FORCE_Z),
        walking_(ctrl.telemetryNames(), sc.contact_frames, sc.physics.control_period), walk_feet_(sc.contact_frames.size()) {
    for (const auto& f : sc.contact_frames) {
      const std::string body = bodyOf(sc, world, f, "contacts.frames");
      walk_body_.push_back(static_cast<std::size_t>(std::find(contact_bodies.begin(), contact_bodies.end(), body) - contact_bodies.begin()));
      walk_links_.push_back(world.linkId(f));
    }
    declareColumns(log_, timing_, data_, world.jointNames(), contact_bodies, ctrl.telemetryNames());
    for (const auto& b : contact_bodies) contact_links_.push_back(world.linkId(b));
    sensors_.declareColumns(log_, world.jointNames(), sc.contact_frames);
    tick_us_.reserve(static_cast<std::size_t>(sc.ticks()));
    samples_.reserve(static_cast<std::size_t>(sc.ticks()));
  }

  RunResult run() {
    try {
      openRunLogs(sc_.log, out_, log_, timing_, logAttributes(sc_, r_));
      return loop();
    } catch (const LogWriteError& e) {
      return finish(outcome::kFailed, e.what());
    } catch (const std::bad_alloc&) {  // the host's own allocation, its reserve spent too
      return finish(outcome::kFailed, "the host ran out of memory at t=" + formatNumber(world_.time(), "%.3f") +
                                          " s (see --memory-limit)");
    }
  }

 private:
  RunResult loop() {
    pb::world::RobotState rs = world_.state();
    data_.readState(rs);
    setCurrentRunTime(rs.time);
    if (std::string failure = resetController(); !failure.empty()) return finish(outcome::kFailed, failure);
    std::string fall;
    const auto wall0 = std::chrono::steady_clock::now();
    for (long k = 0; k < sc_.ticks(); ++k) {
      if (const int sig = stopSignal(); sig != 0)
        return finish(outcome::kFailed, "interrupted by " + signalName(sig) + " at t=" + formatNumber(rs.time, "%.3f") + " s");
      data_.readState(rs);
      if (std::string failure = controlTick(); !failure.empty()) return finish(outcome::kFailed, failure);
      stepWorld();
      world_.readState(rs);
      if (fall.empty() && !(fall = detector_.check(world_, rs)).empty()) {
        r_.fall_time = rs.time;
        if (sc_.termination.end_on_fall) break;
      }
    }
    recordResults(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
    return fall.empty() ? finish(outcome::kCompleted, "") : finish(outcome::kFell, fall);
  }

  // reset() on the first measured state and the checks on it; "" or why the run failed.
  std::string resetController() {
    try {
      int32_t rc = PB_OK;
      const pb_state& measured = sensors_.measure(data_.st, 0);
      {
        const RunGuard::ControllerCall call(guard_, kCallReset);
        rc = ctrl_.reset(data_.hand(measured));
      }
      if (!data_.untouched(measured)) return "controller reset wrote into its input state (const pb_state)";
      if (rc != PB_OK) return "controller reset failed: " + lastError();
    } catch (...) {
      return thrownBy("controller reset");
    }
    return "";
  }

  // What the record keeps of a run that reached its end (or its fall): speed, metrics, solver notes.
  void recordResults(double wall_s) {
    r_.real_time_factor = wall_s > 0 ? world_.time() / wall_s : NAN;
    r_.metrics = computeMetrics(samples_, sc_.metrics, disturbance_end_, sc_.physics.control_period);
    r_.walking = walking_.result(r_.fall_time);
    r_.solver_messages = static_cast<long>(world_.solverMessageCount());
    r_.last_solver_message = world_.lastSolverMessage();
  }

  RunResult finish(const std::string& outcome, const std::string& reason) {
    guard_.disarm();
    timings(tick_us_, r_);
    addWarnings();
    r_.outcome = outcome;
    r_.reason = reason;
    try {
      log_.close();
      timing_.close();
    } catch (const LogWriteError& e) {  // data lost at the end: the run cannot count as complete
      r_.outcome = outcome::kFailed;
      r_.reason = reason.empty() ? e.what() : reason + "; " + e.what();
    }
    r_.end_time = world_.time();
    setCurrentRunTime(NAN);
    try {
      writeRunRecord((out_ / "summary.json").string(), r_);
    } catch (const HostError& e) {  // the result is still returned (and printed), as failed
      r_.outcome = outcome::kFailed;
      r_.reason = r_.reason.empty() ? e.what() : r_.reason + "; " + e.what();
    }
    return r_;
  }

  // The controller's step and the checks on its command; "" or why the run failed.
  std::string controlTick() {
    const double t = data_.st.time;
    setCurrentRunTime(t);
    // NaN first: a joint the plugin forgets to write is caught as non-finite.
    std::fill(data_.tau_cmd, data_.tau_cmd + data_.tau.size(), NAN);
    auto at = [t] { return " at t=" + formatNumber(t, "%.3f"); };  // built on failure only: no allocation per tick
    int32_t rc = PB_OK;
    if (g_alloc_counter.start) g_alloc_counter.start();
    const pb_state& measured = sensors_.measure(data_.st, std::lround(t / sc_.physics.control_period));
    const auto c0 = std::chrono::steady_clock::now();
    try {
      const RunGuard::ControllerCall call(guard_, kCallStep);
      rc = ctrl_.step(data_.hand(measured), data_.cmd);
    } catch (...) {
      if (g_alloc_counter.stop) g_alloc_counter.stop();
      return thrownBy("controller step") + at();
    }
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - c0).count();
    if (g_alloc_counter.stop) countAllocations(g_alloc_counter.stop(), t);
    tick_us_.push_back(us);
    if (us > tick_limit_us_) slowTick(us, t);
    if (const std::string failure = checkCommand(measured); !failure.empty()) return failure + at();
    if (rc != PB_OK) return "controller step failed" + at() + ": " + lastError();
    if (const std::string failure = clampTorques(); !failure.empty()) return failure + at();
    if (const std::string failure = readTelemetry(); !failure.empty()) return failure + at();
    return "";
  }

  // What step() may not do to its command and input; "" or what it did.
  std::string checkCommand(const pb_state& measured) const {
    if (const std::string where = data_.tauOverrun(); !where.empty())
      return "controller wrote " + where + " of tau (num_joints = " + std::to_string(data_.tau.size()) + ")";
    if (!data_.commandIntact()) return "controller changed its pb_command (struct_size, num_joints or the tau pointer)";
    if (!data_.untouched(measured)) return "controller step wrote into its input state (const pb_state)";
    return "";
  }

  // The commanded torques, each finite, clamped to its joint's effort limit (counted); "" or the joint that was not finite.
  std::string clampTorques() {
    const std::vector<std::string>& joints = world_.jointNames();
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (!std::isfinite(data_.tau_cmd[j])) return "controller returned non-finite torque on joint " + joints[j];
      const double lim = effort_[static_cast<Eigen::Index>(j)];
      data_.tau[j] = data_.tau_cmd[j];
      if (lim > 0 && std::isfinite(lim) && std::abs(data_.tau[j]) > lim) {
        data_.tau[j] = std::copysign(lim, data_.tau[j]);
        ++r_.clamps[j];
      }
      data_.tau_vec[static_cast<Eigen::Index>(j)] = data_.tau[j];
    }
    return "";
  }

  // The controller's telemetry of this tick into the log row; "" or why it failed.
  std::string readTelemetry() {
    try {
      const RunGuard::ControllerCall call(guard_, kCallTelemetry);
      telemetry_ = ctrl_.telemetryValues();
    } catch (...) {
      return thrownBy("controller telemetry");
    }
    if (!data_.telemetry.empty()) {
      if (telemetry_ == nullptr) return "controller telemetry() failed or changed its channel count";
      std::memcpy(data_.telemetry.data(), telemetry_, data_.telemetry.size() * sizeof(double));
    }
    return "";
  }

  // The plugin's last_error(), as a call like any other.
  std::string lastError() {
    try {
      const RunGuard::ControllerCall call(guard_, kCallLastError);
      return ctrl_.lastError();
    } catch (...) {
      return thrownBy("controller last_error");
    }
  }

  // Torques and disturbances in, one world step, the log row and the metric sample out.
  void stepWorld() {
    const double t = data_.st.time;
    world_.setJointTorques(data_.tau_vec);
    const Eigen::Vector3d true_force = applyDisturbances(t);
    data_.com = world_.centerOfMass();
    readContactPoses();
    if (walking_.enabled()) pushWalking(t);
    world_.step();
    readContactWrenches();
    data_.readWrenches(world_, walk_links_, reading_);
    data_.harness = world_.harnessWrench();
    log_.writeRow();
    timing_.writeRow();
    samples_.push(t, data_.com, com_des_.read(telemetry_), est_force_.read(telemetry_), true_force);
  }

  // The scripted wrenches of the tick starting at t, onto the world; returns their summed force.
  Eigen::Vector3d applyDisturbances(double t) {
    Eigen::Vector3d true_force = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < data_.wrenches.size(); ++i) {
      const double s = disturbanceScale(sc_.disturbances[i], t);
      auto& w = data_.wrenches[i];
      w.force_world = s * sc_.disturbances[i].force;
      w.torque_world = s * sc_.disturbances[i].torque;
      true_force += w.force_world;
      if (s != 0.0) world_.addExternalWrench(w);
    }
    return true_force;
  }

  // The contact bodies' poses before the step, into their log rows.
  void readContactPoses() {
    for (std::size_t c = 0; c < contact_bodies_.size(); ++c) {
      const Eigen::Isometry3d pose = world_.linkPose(contact_links_[c]);
      const Eigen::Quaterniond qc(pose.rotation());
      auto& row = data_.contacts[c];
      for (int i = 0; i < 3; ++i) row.pos[i] = pose.translation()[i];
      const double wxyz[4] = {qc.w(), qc.x(), qc.y(), qc.z()};
      std::copy(wxyz, wxyz + 4, row.quat);
    }
  }

  // The contact wrenches the step produced, into the same rows.
  void readContactWrenches() {
    for (std::size_t c = 0; c < contact_bodies_.size(); ++c) {
      world_.readContact(contact_links_[c], reading_);
      auto& row = data_.contacts[c];
      for (int i = 0; i < 3; ++i) {
        row.force[i] = reading_.force_world[i];
        row.torque[i] = reading_.torque_world[i];
      }
      row.active = reading_.in_contact ? 1.0 : 0.0;
    }
  }

  // Rare events: the first of each kind is reported at once, all are counted.
  void slowTick(double us, double t) {
    if (r_.slow_ticks++ == 0) {
      first_slow_t_ = t;
      first_slow_us_ = us;
      if (opt_.on_warning)
        opt_.on_warning("controller step took " + formatNumber(us / 1e3, "%.1f") + " ms at t=" + formatNumber(t, "%.3f") +
                        " s, over the per-tick limit of " + formatNumber(r_.limits.tick_s * 1e3, "%g") + " ms (--tick-limit)");
    }
  }
  void countAllocations(long n, double t) {
    if (r_.step_allocations < 0) r_.step_allocations = 0;
    if (n > 0 && r_.step_allocations == 0) {
      first_alloc_t_ = t;
      if (opt_.on_warning)
        opt_.on_warning("controller step allocated on the heap at t=" + formatNumber(t, "%.3f") +
                        " s (" + std::to_string(n) + " allocations; the ABI asks step() not to allocate)");
    }
    r_.step_allocations += n;
  }
  void addWarnings() {
    if (r_.slow_ticks > 0)
      r_.warnings.push_back(std::to_string(r_.slow_ticks) + " controller steps over the per-tick limit of " +
                            formatNumber(r_.limits.tick_s * 1e3, "%g") + " ms; the first at t=" +
                            formatNumber(first_slow_t_, "%.3f") + " s took " + formatNumber(first_slow_us_ / 1e3, "%.1f") + " ms");
    if (r_.step_allocations > 0)
      r_.warnings.push_back("controller step made " + std::to_string(r_.step_allocations) +
                            " heap allocations; the first at t=" + formatNumber(first_alloc_t_, "%.3f") +
                            " s (the ABI asks step() not to allocate)");
  }
  // The walking metrics' sample: the true contact frames at t, their bodies' ground
  // contact over the tick before (the latest the world has reported).
  void pushWalking(double t) {
    for (std::size_t f = 0; f < walk_feet_.size(); ++f) {
      walk_feet_[f].pos = world_.linkPose(walk_links_[f]).translation();
      walk_feet_[f].ground = data_.contacts[walk_body_[f]].active != 0.0;
    }
    walking_.push(t, telemetry_, data_.com, walk_feet_.data(), std::isfinite(r_.fall_time));
  }

  const Scenario& sc_;
  pb::world::World& world_;
  Controller& ctrl_;
  RunResult& r_;
  fs::path out_;
  const std::vector<std::string>& contact_bodies_;
  std::vector<int> contact_links_;  // world link ids of contact_bodies_
  pb::world::ContactReading reading_;
  RunGuard& guard_;
  const RunOptions& opt_;
  double tick_limit_us_;
  double first_slow_t_ = NAN, first_slow_us_ = NAN, first_alloc_t_ = NAN;
  double disturbance_end_;
  Eigen::VectorXd effort_;
  TickData data_;
  FallDetector detector_;
  SensorModel sensors_;
  Channel3 com_des_, est_force_;
  const double* telemetry_ = nullptr;
  RunLog log_, timing_;
  std::vector<double> tick_us_;
  MetricSamples samples_;
  WalkingMeter walking_;
  std::vector<WalkingFootSample> walk_feet_;
  std::vector<std::size_t> walk_body_;  // per contact frame: its body's index in contact_bodies_
  std::vector<int> walk_links_;         // per contact frame: its world link id (also the wrench sensors')
};

// The URDF the world is built from: the scenario's, or with `model_mismatch:`
// its perturbed copy, kept in the run folder as world_robot.urdf. The world
// reads the copy from a temporary file: the run folder is prepared only once
// all input is known good, and nothing is written into it before.
struct WorldRobot {
  std::string path, text;  // text: the perturbed URDF (empty without model_mismatch)
  void writeInto(const fs::path& dir) const {
    if (!text.empty()) writeFile(dir / "world_robot.urdf", text);
  }
};

// Thrown when create() changed its const input.
struct InputWritten {};

// A file in the temporary folder holding `text`, removed with the object.
class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    std::string name = (fs::temp_directory_path() / "pushbench-world-XXXXXX.urdf").string();
    const int fd = ::mkstemps(name.data(), 5);
    if (fd < 0) throw HostError(name + ": cannot create a temporary file: " + std::strerror(errno));
    path_ = name;
    const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    const int err = errno;
    ::close(fd);
    if (!ok) throw HostError(path_ + ": cannot write: " + std::strerror(err));
  }
  ~TempFile() { ::unlink(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

WorldRobot worldRobot(const Scenario& sc) {
  if (!sc.model_mismatch.enabled()) return {sc.robot, ""};
  return {"", perturbUrdf(readTextFile(sc.robot), fs::path(sc.robot).parent_path().string(), sc.model_mismatch, sc.file)};
}

std::unique_ptr<pb::world::World> buildWorld(const Scenario& sc, const WorldRobot& robot) {
  if (robot.text.empty()) return std::make_unique<pb::world::World>(robot.path, sc.physics, sc.harness);
  const TempFile file(robot.text);
  return std::make_unique<pb::world::World>(file.path(), sc.physics, sc.harness);
}

RunResult newRecord(const Scenario& sc, const Plugin& plugin, const std::vector<std::string>& joints) {
  RunResult r;
  r.scenario = {sc.name, sc.file, sc.robot, sc.duration, sc.physics.control_period, sc.metrics};
  r.controller_file = plugin.path();
  r.controller_name = plugin.name();
  r.controller_version = plugin.version();
  r.joint_names = joints;
  r.clamps.assign(joints.size(), 0);
  return r;
}

// The run folder `out` with its inputs and a placeholder summary that survives a crash of the run.
void prepareFolder(const Scenario& sc, const ControllerConfig& config, RunResult& r, const RunOptions& opt, const fs::path& out) {
  r.out_dir = out.string();
  r.run_id = opt.run_id.empty() ? newRunId() : opt.run_id;
  prepareOutputFolder(r.out_dir, "run", r.run_id, opt.force);
  writeFile(out / "scenario.yaml", sc.effective_yaml);
  writeFile(out / "controller.yaml", config.text);
  r.outcome = outcome::kFailed;
  r.reason = "the run did not finish (crashed or was killed)";
  writeRunRecord((out / "summary.json").string(), r);
}

// The record is final: its exit code is settled before the controller is
// destroyed, so that nothing destroy() does (exit(), a hang, a crash) can
// change it, and the caller reports the result before destroy() runs.
RunResult settleAndDestroy(RunGuard& guard, std::shared_ptr<Plugin> plugin, std::unique_ptr<Controller> ctrl,
                           const RunResult& r, const RunOptions& opt) {
  guard.settle(r.bad_config ? 2 : r.outcome == outcome::kFailed ? 1 : 0);  // 2: a configuration the plugin refused
  if (opt.on_result) opt.on_result(r);
  const RunGuard::ControllerCall call(guard, kCallDestroy);
  ctrl.reset();
  plugin.reset();  // dlclose runs the plugin's destructors: also inside the call
  endStrayProcesses();
  return r;
}

}  // namespace

void setStepAllocationCounter(AllocationCounter counter) { g_alloc_counter = counter; }

double estimatedLogBytes(long ticks, std::size_t columns) {
  return static_cast<double>(ticks) * static_cast<double>(columns) * kLogBytesPerCell;
}

std::string defaultRunFolder(const Scenario& sc, const std::string& controller_name) {
  return "runs/" + safeFolderName(sc.name + "-" + controller_name);
}

RunResult runScenario(const Scenario& sc, const RunOptions& opt) {
  // Every path the run writes is made absolute before any code of the plugin
  // runs: a plugin may change the working folder (when loaded, in create, in step).
  const fs::path cwd = fs::current_path();
  const std::string file = fs::absolute(resolveController(opt.controller)).lexically_normal().string();
  const AppliedLimits limits = resolveLimits(opt.limits, sc.duration);
  // From before the file is loaded (its constructors run in dlopen) to after destroy().
  RunGuard guard(limits.wall_clock_s, limits.hang_s, opt.on_guard_fail, opt.on_warning);
  std::shared_ptr<Plugin> plugin;
  {
    const RunGuard::ControllerCall call(guard, kCallLoad);
    plugin = Plugin::load(file);
  }
  // Inputs: anything wrong here is bad input (exceptions).
  const fs::path out = (cwd / (opt.out_dir.empty() ? defaultRunFolder(sc, plugin->name()) : opt.out_dir)).lexically_normal();
  const WorldRobot world_robot = worldRobot(sc);
  const std::unique_ptr<pb::world::World> world_ptr = buildWorld(sc, world_robot);
  pb::world::World& world = *world_ptr;
  RunResult r = newRecord(sc, *plugin, world.jointNames());
  world.setInitialState(sc.base_position, sc.base_orientation, initialJointPositions(sc, world.jointNames()));
  const std::vector<std::string> contact_bodies = contactBodies(sc, world);
  const FallDetector link_check(sc, world, contact_bodies);  // bad termination links fail before anything is written
  const double disturbance_end = disturbanceEnd(sc, world);
  const ControllerConfig& config = sc.configFor(r.controller_name);
  const std::size_t columns = loggedColumnsBeforeTelemetry(sc, world, contact_bodies);
  if (const double bytes = estimatedLogBytes(sc.ticks(), columns); bytes > kMaxLogBytes && !opt.force)
    throw ScenarioError(sc.file + ": duration: the log would hold about " + formatNumber(bytes / 1e9, "%.3g") + " GB (" +
                        std::to_string(sc.ticks()) + " ticks x " + std::to_string(columns) + " columns), over the limit of " +
                        formatNumber(kMaxLogBytes / 1e9, "%.3g") + " GB; shorten the run or pass --force");
  r.limits = limits;
  prepareFolder(sc, config, r, opt, out);
  // Locked until the run is over (the process ends then, or, in-process, goes on).
  struct Unlock {
    std::string dir;
    ~Unlock() { releaseFolderLock(dir); }
  } const unlock{out.string()};
  world_robot.writeInto(out);
  guard.attach(r, (out / "summary.json").string());
  if (opt.on_folder) opt.on_folder(out.string());

  // The controller. From here on, its failures are a result.
  CreateInfo create;
  if (sc.model_mismatch.enabled()) create.nominal_urdf = readTextFile(sc.robot);
  fillCreateInfo(sc, config, world, create);
  std::unique_ptr<Controller> ctrl;
  try {
    {
      const RunGuard::ControllerCall call(guard, kCallCreate);
      ctrl = std::make_unique<Controller>(plugin, create.info);
    }
    if (!create.intact()) throw InputWritten();
  } catch (...) {
    std::string reason;
    try {
      throw;
    } catch (const InputWritten&) {
      reason = "controller create wrote into its input (const pb_create_info)";
    } catch (const PluginError& e) {
      reason = e.what();  // the plugin names the origin of a bad key itself (pb_create_info.config_origins)
      r.bad_config = create.config_refused != 0;
    } catch (...) {
      reason = thrownBy("controller create");
    }
    guard.disarm();
    r.outcome = outcome::kFailed;
    r.reason = reason;
    r.end_time = world.time();
    writeRunRecord((out / "summary.json").string(), r);
    return settleAndDestroy(guard, std::move(plugin), std::move(ctrl), r, opt);
  }
  RunLoop loop(sc, world, *ctrl, r, out, contact_bodies, disturbance_end, guard, opt);
  const RunResult result = loop.run();
  return settleAndDestroy(guard, std::move(plugin), std::move(ctrl), result, opt);
}

}  // namespace pb::host
