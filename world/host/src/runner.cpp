// The run loop (see runner.hpp for the order of operations and what a log row means).
#include "pushbench/host/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "pushbench/host/csv_log.hpp"
#include "pushbench/host/json.hpp"
#include "pushbench/host/plugin.hpp"
#include "pushbench/world/world.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

std::atomic<double> g_run_time{NAN};
static_assert(std::atomic<double>::is_always_lock_free, "the crash handler reads the run time");

std::string fmtTime(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", t);
  return b;
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (!out) throw HostError(p.string() + ": cannot write");
  out << text;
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

}  // namespace

double currentRunTime() { return g_run_time.load(std::memory_order_relaxed); }

RunResult runScenario(const Scenario& sc, const RunOptions& opt) {
  RunResult r;
  // --- Inputs: plugin, world, names. Anything wrong here is bad input (exceptions).
  r.controller_file = resolveController(opt.controller);
  std::shared_ptr<Plugin> plugin = Plugin::load(r.controller_file);
  r.controller_name = plugin->name();
  r.controller_version = plugin->version();

  pb::world::World world(sc.robot, sc.physics, sc.harness);
  const std::vector<std::string>& joints = world.jointNames();
  const std::size_t nj = joints.size();
  r.joint_names = joints;
  r.clamps.assign(nj, 0);

  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nj));
  for (const auto& [name, value] : sc.initial_q) {
    auto it = std::find(joints.begin(), joints.end(), name);
    if (it == joints.end()) {
      const auto line = sc.initial_q_line.count(name) ? sc.initial_q_line.at(name) : 0;
      throw ScenarioError(sc.file + (line ? ":" + std::to_string(line) : std::string()) + ": initial.q." + name +
                          ": no actuated joint '" + name + "' in " + sc.robot);
    }
    q0[it - joints.begin()] = value;
  }

  // Contact frames and allowed links are mapped onto the body that carries them
  // (fixed-joint children such as lFootFront are merged into lAnkle's body).
  std::map<std::string, std::string> owner;
  for (const auto& b : world.bodies()) {
    owner[b.link] = b.link;
    for (const auto& m : b.merged) owner[m] = b.link;
  }
  auto ownerOf = [&](const std::string& link, const std::string& place) {
    auto it = owner.find(link);
    if (it == owner.end()) throw ScenarioError(sc.file + ": " + place + ": no link '" + link + "' with a body in " + sc.robot);
    return it->second;
  };
  std::vector<std::string> contact_bodies;
  for (std::size_t i = 0; i < sc.contact_frames.size(); ++i) {
    const std::string o = ownerOf(sc.contact_frames[i], "contacts.frames." + std::to_string(i));
    if (std::find(contact_bodies.begin(), contact_bodies.end(), o) == contact_bodies.end()) contact_bodies.push_back(o);
  }
  std::set<std::string> allowed(contact_bodies.begin(), contact_bodies.end());
  for (std::size_t i = 0; i < sc.allowed_ground_links.size(); ++i)
    allowed.insert(ownerOf(sc.allowed_ground_links[i], "contacts.allowed_ground_links." + std::to_string(i)));
  struct Rule {
    std::vector<std::size_t> bodies;  // indices into rule_bodies
    double from, to;
  };
  std::vector<std::string> rule_bodies;
  std::vector<Rule> rules;
  for (std::size_t i = 0; i < sc.termination.must_stay_in_contact.size(); ++i) {
    const auto& cr = sc.termination.must_stay_in_contact[i];
    Rule rule{{}, cr.from, cr.to};
    for (std::size_t j = 0; j < cr.links.size(); ++j) {
      const std::string o = ownerOf(cr.links[j], "termination.must_stay_in_contact." + std::to_string(i) + ".links." + std::to_string(j));
      auto it = std::find(rule_bodies.begin(), rule_bodies.end(), o);
      if (it == rule_bodies.end()) it = rule_bodies.insert(rule_bodies.end(), o);
      rule.bodies.push_back(static_cast<std::size_t>(it - rule_bodies.begin()));
    }
    rules.push_back(rule);
  }
  const auto& links = world.linkNames();
  double disturbance_end = NAN;
  for (std::size_t i = 0; i < sc.disturbances.size(); ++i) {
    const auto& d = sc.disturbances[i];
    if (std::find(links.begin(), links.end(), d.link) == links.end())
      throw ScenarioError(sc.file + ": disturbances." + std::to_string(i) + ".link: no link '" + d.link + "' in " + sc.robot);
    const double end = d.start + d.duration;
    disturbance_end = std::isnan(disturbance_end) ? end : std::max(disturbance_end, end);
  }

  world.setInitialState(sc.base_position, sc.base_orientation, q0);
  const Eigen::VectorXd effort = world.effortLimits();

  // --- Output folder; a placeholder summary survives a crash of the run.
  r.out_dir = opt.out_dir.empty() ? "runs/" + sc.name + "-" + r.controller_name : opt.out_dir;
  {
    std::error_code ec;
    fs::create_directories(r.out_dir, ec);
    if (ec) throw HostError(r.out_dir + ": cannot create the output folder: " + ec.message());
  }
  const fs::path out(r.out_dir);
  writeFile(out / "scenario.yaml", sc.effective_yaml);
  writeFile(out / "controller.yaml", sc.controller_config_text);
  r.outcome = "failed";
  r.reason = "the run did not finish (crashed or was killed)";
  writeFile(out / "summary.json", summaryJson(sc, r));

  auto finish = [&](const std::string& outcome, const std::string& reason) {
    r.outcome = outcome;
    r.reason = reason;
    r.end_time = world.time();
    g_run_time.store(NAN);
    writeFile(out / "summary.json", summaryJson(sc, r));
    return r;
  };

  // --- The controller. From here on, its failures are a result.
  std::vector<const char*> joint_ptrs, frame_ptrs;
  for (const auto& j : joints) joint_ptrs.push_back(j.c_str());
  for (const auto& f : sc.contact_frames) frame_ptrs.push_back(f.c_str());
  pb_robot_description robot{};
  robot.struct_size = sizeof(robot);
  robot.urdf_text = world.urdfText().c_str();
  robot.urdf_length = world.urdfText().size();
  robot.urdf_path = sc.robot.c_str();
  robot.num_joints = static_cast<uint32_t>(nj);
  robot.joint_names = joint_ptrs.data();
  robot.num_contacts = static_cast<uint32_t>(frame_ptrs.size());
  robot.contact_frames = frame_ptrs.data();
  for (int i = 0; i < 3; ++i) robot.gravity[i] = sc.physics.gravity[i];
  pb_create_info info{};
  info.struct_size = sizeof(info);
  info.robot = &robot;
  info.control_period = sc.physics.control_period;
  info.config_text = sc.controller_config_text.c_str();
  info.config_length = sc.controller_config_text.size();
  info.config_path = sc.controller_config_path.c_str();

  std::unique_ptr<Controller> ctrl;
  try {
    ctrl = std::make_unique<Controller>(plugin, info);
  } catch (const PluginError& e) {
    return finish("failed", e.what());
  }
  const std::vector<std::string>& tm = ctrl->telemetryNames();
  auto channel = [&](const char* name) -> long {
    auto it = std::find(tm.begin(), tm.end(), name);
    return it == tm.end() ? -1 : it - tm.begin();
  };
  const long com_des[3] = {channel("com.des.x"), channel("com.des.y"), channel("com.des.z")};
  const long est_force[3] = {channel("est.force.x"), channel("est.force.y"), channel("est.force.z")};
  const bool has_com_des = com_des[0] >= 0 && com_des[1] >= 0 && com_des[2] >= 0;
  const bool has_est = est_force[0] >= 0 && est_force[1] >= 0 && est_force[2] >= 0;

  // --- Log columns.
  std::vector<std::string> cols = {"time"};
  auto xyz = [&](const std::string& p) {
    for (const char* a : {"x", "y", "z"}) cols.push_back(p + "." + a);
  };
  auto wxyz = [&](const std::string& p) {
    for (const char* a : {"w", "x", "y", "z"}) cols.push_back(p + "." + a);
  };
  xyz("base.pos");
  wxyz("base.quat");
  xyz("base.vel");
  xyz("base.angvel");
  for (const char* group : {"q", "qd", "tau_cmd", "tau"})
    for (const auto& j : joints) cols.push_back(std::string(group) + "." + j);
  xyz("com");
  for (const auto& c : contact_bodies) {
    xyz("contact." + c + ".pos");
    wxyz("contact." + c + ".quat");
    xyz("contact." + c + ".force");
    xyz("contact." + c + ".torque");
    cols.push_back("contact." + c + ".active");
  }
  for (std::size_t i = 0; i < sc.disturbances.size(); ++i) {
    xyz("dist." + std::to_string(i) + ".force");
    xyz("dist." + std::to_string(i) + ".torque");
  }
  xyz("harness.force");
  xyz("harness.torque");
  for (const auto& name : tm) cols.push_back("tm." + name);
  CsvLog log((out / "log.csv").string(), cols);

  // --- Buffers, sized once.
  const long n_ticks = sc.ticks();
  std::vector<double> q(nj), qd(nj), tau_cmd(nj), tau(nj), tick_us;
  tick_us.reserve(static_cast<std::size_t>(n_ticks));
  MetricSamples samples;
  samples.reserve(static_cast<std::size_t>(n_ticks));
  std::vector<Eigen::Isometry3d> contact_pose(contact_bodies.size());
  std::vector<pb::world::ExternalWrench> wrenches(sc.disturbances.size());
  for (std::size_t i = 0; i < wrenches.size(); ++i) {
    wrenches[i].link = sc.disturbances[i].link;
    wrenches[i].point_in_link = sc.disturbances[i].point;
  }
  pb_state st{};
  st.struct_size = sizeof(st);
  st.num_joints = static_cast<uint32_t>(nj);
  st.q = q.data();
  st.qd = qd.data();
  pb_command cmd{};
  cmd.struct_size = sizeof(cmd);
  cmd.num_joints = static_cast<uint32_t>(nj);
  cmd.tau = tau_cmd.data();
  Eigen::VectorXd tau_vec(static_cast<Eigen::Index>(nj));

  pb::world::RobotState rs = world.state();
  auto fill = [&](const pb::world::RobotState& s) {
    st.time = s.time;
    for (int i = 0; i < 3; ++i) {
      st.base_position[i] = s.base_position[i];
      st.base_linear_velocity[i] = s.base_linear_velocity[i];
      st.base_angular_velocity[i] = s.base_angular_velocity[i];
    }
    st.base_orientation[0] = s.base_orientation.w();
    st.base_orientation[1] = s.base_orientation.x();
    st.base_orientation[2] = s.base_orientation.y();
    st.base_orientation[3] = s.base_orientation.z();
    for (std::size_t j = 0; j < nj; ++j) {
      q[j] = s.q[static_cast<Eigen::Index>(j)];
      qd[j] = s.qd[static_cast<Eigen::Index>(j)];
    }
  };
  fill(rs);
  g_run_time.store(rs.time);
  if (ctrl->reset(st) != PB_OK) return finish("failed", "controller reset failed: " + ctrl->lastError());

  std::string fall_reason;
  const auto wall0 = std::chrono::steady_clock::now();
  for (long k = 0; k < n_ticks; ++k) {
    fill(rs);
    const double t = rs.time;
    g_run_time.store(t);
    // NaN first: a joint the plugin forgets to write is caught as non-finite.
    std::fill(tau_cmd.begin(), tau_cmd.end(), NAN);
    const auto c0 = std::chrono::steady_clock::now();
    const int32_t rc = ctrl->step(st, cmd);
    const auto c1 = std::chrono::steady_clock::now();
    tick_us.push_back(std::chrono::duration<double, std::micro>(c1 - c0).count());
    if (rc != PB_OK) {
      timings(tick_us, r);
      return finish("failed", "controller step failed at t=" + fmtTime(t) + ": " + ctrl->lastError());
    }
    for (std::size_t j = 0; j < nj; ++j) {
      if (!std::isfinite(tau_cmd[j])) {
        timings(tick_us, r);
        return finish("failed", "controller returned non-finite torque on joint " + joints[j] + " at t=" + fmtTime(t));
      }
      const double lim = effort[static_cast<Eigen::Index>(j)];
      tau[j] = tau_cmd[j];
      if (lim > 0 && std::isfinite(lim) && std::abs(tau[j]) > lim) {
        tau[j] = std::copysign(lim, tau[j]);
        ++r.clamps[j];
      }
      tau_vec[static_cast<Eigen::Index>(j)] = tau[j];
    }
    const double* tv = ctrl->telemetryValues();
    if (!tm.empty() && tv == nullptr) {
      timings(tick_us, r);
      return finish("failed", "controller telemetry() failed or changed its channel count at t=" + fmtTime(t));
    }
    world.setJointTorques(tau_vec);
    Eigen::Vector3d true_force = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < wrenches.size(); ++i) {
      const double s = disturbanceScale(sc.disturbances[i], t);
      wrenches[i].force_world = s * sc.disturbances[i].force;
      wrenches[i].torque_world = s * sc.disturbances[i].torque;
      true_force += wrenches[i].force_world;
      if (s != 0.0) world.addExternalWrench(wrenches[i]);
    }
    const Eigen::Vector3d com = world.centerOfMass();
    for (std::size_t c = 0; c < contact_bodies.size(); ++c) contact_pose[c] = world.linkPose(contact_bodies[c]);

    world.step();

    const auto contacts = world.contacts(contact_bodies);
    const Eigen::Matrix<double, 6, 1> harness = world.harnessWrench();
    log.add(t);
    log.add(st.base_position, 3);
    log.add(st.base_orientation, 4);
    log.add(st.base_linear_velocity, 3);
    log.add(st.base_angular_velocity, 3);
    log.add(q.data(), nj);
    log.add(qd.data(), nj);
    log.add(tau_cmd.data(), nj);
    log.add(tau.data(), nj);
    log.add(com.data(), 3);
    for (std::size_t c = 0; c < contact_bodies.size(); ++c) {
      const Eigen::Vector3d p = contact_pose[c].translation();
      const Eigen::Quaterniond qc(contact_pose[c].rotation());
      log.add(p.data(), 3);
      log.add(qc.w());
      log.add(qc.x());
      log.add(qc.y());
      log.add(qc.z());
      log.add(contacts[c].force_world.data(), 3);
      log.add(contacts[c].torque_world.data(), 3);
      log.add(contacts[c].in_contact ? 1.0 : 0.0);
    }
    for (const auto& w : wrenches) {
      log.add(w.force_world.data(), 3);
      log.add(w.torque_world.data(), 3);
    }
    log.add(harness.data(), 6);
    if (!tm.empty()) log.add(tv, tm.size());
    log.endRow();
    const Eigen::Vector3d nan3 = Eigen::Vector3d::Constant(NAN);
    samples.push(t, com, has_com_des ? Eigen::Vector3d(tv[com_des[0]], tv[com_des[1]], tv[com_des[2]]) : nan3,
                 has_est ? Eigen::Vector3d(tv[est_force[0]], tv[est_force[1]], tv[est_force[2]]) : nan3, true_force);

    // --- Termination, on the state after the step.
    world.readState(rs);
    const double t1 = rs.time;
    if (fall_reason.empty()) {
      if (rs.base_position.z() < sc.termination.min_base_height) {
        fall_reason = "base height " + fmtTime(rs.base_position.z()) + " m < " + fmtTime(sc.termination.min_base_height) +
                      " m at t=" + fmtTime(t1);
      }
      if (fall_reason.empty() && sc.termination.non_foot_contact) {
        for (const auto& l : world.linksTouchingGround())
          if (!allowed.count(l)) {
            fall_reason = "link " + l + " touched the ground at t=" + fmtTime(t1);
            break;
          }
      }
      if (fall_reason.empty() && !rules.empty()) {
        const auto rc2 = world.contacts(rule_bodies);
        for (const auto& rule : rules) {
          if (t1 < rule.from - 1e-9 || t1 > rule.to + 1e-9) continue;
          for (std::size_t b : rule.bodies)
            if (!rc2[b].in_contact) {
              fall_reason = "link " + rule_bodies[b] + " left contact at t=" + fmtTime(t1) +
                            " (must stay in contact from " + fmtTime(rule.from) + " s)";
              break;
            }
          if (!fall_reason.empty()) break;
        }
      }
      if (!fall_reason.empty()) {
        r.fall_time = t1;
        if (sc.termination.end_on_fall) break;
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  timings(tick_us, r);
  r.real_time_factor = wall > 0 ? world.time() / wall : NAN;
  r.metrics = computeMetrics(samples, sc.metrics, disturbance_end, sc.physics.control_period);
  r.solver_messages = static_cast<long>(world.solverMessageCount());
  r.last_solver_message = world.lastSolverMessage();
  return fall_reason.empty() ? finish("completed", "") : finish("fell", fall_reason);
}

std::string summaryJson(const Scenario& sc, const RunResult& r) {
  JsonWriter j;
  j.beginObject();
  j.beginObject("scenario").value("name", sc.name).value("file", sc.file).value("robot", sc.robot)
      .value("duration", sc.duration).value("control_period", sc.physics.control_period).endObject();
  j.beginObject("controller").value("name", r.controller_name).value("version", r.controller_version)
      .value("file", r.controller_file).endObject();
  j.value("outcome", r.outcome).value("reason", r.reason).value("end_time", r.end_time);
  j.value("fall_time", r.fall_time).value("ticks", r.ticks);
  j.beginObject("timings")
      .value("controller_tick_median_us", r.tick_median_us)
      .value("controller_tick_p99_us", r.tick_p99_us)
      .value("controller_tick_max_us", r.tick_max_us)
      .value("real_time_factor", r.real_time_factor)
      .endObject();
  long total = 0;
  j.beginObject("clamps");
  for (std::size_t i = 0; i < r.joint_names.size() && i < r.clamps.size(); ++i) {
    j.value(r.joint_names[i].c_str(), r.clamps[i]);
    total += r.clamps[i];
  }
  j.endObject();
  j.value("clamps_total", total);
  j.value("solver_messages", r.solver_messages).value("last_solver_message", r.last_solver_message);
  const Metrics& m = r.metrics;
  auto vec = [&](const char* key, const Eigen::Vector3d& v) {
    j.beginArray(key).value(nullptr, v.x()).value(nullptr, v.y()).value(nullptr, v.z()).endArray();
  };
  j.beginObject("metrics");
  j.beginArray("window").value(nullptr, sc.metrics.t0).value(nullptr, sc.metrics.t1).endArray();
  j.value("window_complete", m.window_complete);
  j.value("com_reference", std::string(m.reference_from_controller ? "controller com.des" : "com at window start"));
  j.value("iae", m.iae).value("d_max_com", m.d_max);
  vec("com_range", m.com_range);
  j.value("peak_com_deviation", m.peak_deviation);
  j.value("settling_band", sc.metrics.settling_band).value("settling_time", m.settling_time);
  j.beginArray("rms_window").value(nullptr, sc.metrics.rms_t0).value(nullptr, sc.metrics.rms_t1).endArray();
  j.value("com_error_rms", m.com_error_rms);
  j.beginObject("force_estimate");
  j.value("available", m.has_estimate);
  vec("est_mean", m.est_force_mean);
  vec("true_mean", m.true_force_mean);
  j.value("est_peak", m.est_force_peak).value("true_peak", m.true_force_peak);
  j.value("error_rms", m.est_force_error_rms);
  j.endObject();
  j.endObject();
  j.endObject();
  return j.str();
}

}  // namespace pb::host
