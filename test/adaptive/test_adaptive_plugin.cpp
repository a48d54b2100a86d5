// The wblc_adaptive plugin behind the C ABI: it loads beside wblc_fixed in one
// process without interfering (only the entry symbol exported, results
// bit-identical to runs in separate processes), adapts, and does not allocate
// in step. The scenario is a short Draco2 stand in the ODE world (pb_world_sim):
// harness released at 0.3 s, a lateral push on the pelvis from 0.35 s.
#include <dlfcn.h>
#include <abi_create_info.hpp>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <algorithm>
#include <map>
#include <regex>
#include <pushbench/adaptation/adaptation.hpp>
#include <pushbench/controller_abi.h>
#include <pushbench/model/model.hpp>
#include <pushbench/world/abi_state.hpp>
#include <pushbench/world/world.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <pushbench/sdk/config.hpp>

#include "alloc_counter.hpp"

namespace {

const std::string kSrc = PB_SOURCE_DIR;
const std::string kPlugins = PUSHBENCH_PLUGIN_DIR;
const std::string kUrdf = kSrc + "/robots/draco2/draco2.urdf";

std::string readFile(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// A configuration file as the host hands it to create(): over its `base:`, re-emitted.
std::string composedConfig(const std::string& path) { return pb::config::emit(pb::config::loadComposed(path)); }

struct Plugin {
  void* handle = nullptr;
  const pb_controller_api* api = nullptr;
  explicit Plugin(const std::string& name) {
    const std::string path = kPlugins + "/" + name + ".so";
    handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error(std::string("dlopen: ") + dlerror());
    auto entry = reinterpret_cast<pb_entry_fn>(dlsym(handle, PB_ENTRY_SYMBOL));
    if (!entry) throw std::runtime_error(path + ": no entry symbol");
    api = entry();
  }
};

// One closed-loop run: a world, a controller, and the record of every tick.
struct WorldRun {
  const pb_controller_api* api;
  std::unique_ptr<pb::world::World> world;
  pb_controller* ctrl = nullptr;
  std::vector<std::string> joint_names;
  std::vector<std::string> contacts = {"lFootFront", "lFootBack", "rFootFront", "rFootBack"};
  std::vector<double> q, qd, tau;
  pb::world::RobotState st;
  std::vector<double> record;    // tau and telemetry of every tick
  std::vector<std::string> tel_names;
  std::size_t allocs = 0;
  int ticks = 0;

  Eigen::Vector3d push{0, -20.0, 0};  // on the Torso from 0.35 s
  std::vector<double> base;            // world base position and orientation (w, x, y, z) of every tick

  // `config` names robots/draco2/<config>.yaml, composed as the host does;
  // `config_text`, if given, replaces that document.
  WorldRun(const pb_controller_api* a, const std::string& config, const std::string& urdf = kUrdf,
           const std::string& config_text = "", const Eigen::Vector3d& push_force = Eigen::Vector3d(0, -20.0, 0))
      : api(a), push(push_force) {
    pb::world::PhysicsSettings ph;
    pb::world::HarnessSettings hs;
    hs.enabled = true;
    hs.release_time = 0.3;
    world = std::make_unique<pb::world::World>(urdf, ph, hs);
    joint_names = world->jointNames();
    // Stand pose (robot-facts A6) with the contact points on the ground.
    const pb::model::Model m = pb::model::buildModelFromUrdfFile(urdf);
    Eigen::VectorXd qm = m.neutral();
    const double leg[5] = {0.0, 0.0, -0.785, 1.3565, 1.0};
    const char* nm[5] = {"HipYaw", "HipRoll", "HipPitch", "Knee", "Ankle"};
    for (const char* s : {"l", "r"})
      for (int k = 0; k < 5; ++k) qm[7 + m.jointId(std::string(s) + nm[k])] = leg[k];
    pb::model::Data d(m);
    pb::model::forwardKinematics(m, d, qm, Eigen::VectorXd::Zero(m.nv));
    double zmin = 1e9;
    for (auto& c : contacts) zmin = std::min(zmin, pb::model::framePlacement(m, d, m.frameId(c)).translation().z());
    Eigen::VectorXd qj(joint_names.size());
    for (std::size_t i = 0; i < joint_names.size(); ++i) qj[i] = qm[7 + m.jointId(joint_names[i])];
    world->setInitialState(Eigen::Vector3d(0, 0, -zmin), Eigen::Quaterniond::Identity(), qj);

    const std::string config_path = kSrc + "/robots/draco2/" + config + ".yaml";
    const pbtest::AbiCreateInfo create_info(readFile(urdf), urdf, joint_names, contacts,
                                            config_text.empty() ? composedConfig(config_path) : config_text, config_path);
    char err[512] = "";
    ctrl = api->create(create_info.get(), err, sizeof err);
    if (!ctrl) throw std::runtime_error(std::string("create: ") + err);
    pb_telemetry tel{};
    api->telemetry(ctrl, &tel);
    tel_names.assign(tel.names, tel.names + tel.count);
    q.resize(joint_names.size());
    qd.resize(joint_names.size());
    tau.resize(joint_names.size());
    pb_state s = state();
    if (api->reset(ctrl, &s) != PB_OK) throw std::runtime_error(api->last_error(ctrl));
  }
  ~WorldRun() { api->destroy(ctrl); }

  pb_state state() {
    world->readState(st);
    pb_state s{};
    s.struct_size = sizeof s;
    s.num_joints = static_cast<uint32_t>(q.size());
    pb::world::toAbiState(st, s, q, qd);
    return s;
  }

  void tick() {
    pb_state s = state();
    pb_command cmd{};
    cmd.struct_size = sizeof cmd;
    cmd.num_joints = s.num_joints;
    cmd.tau = tau.data();
    // Counted only where the build counts: pbtest::startCountingAllocations() would mark
    // every closed-loop test of this fixture skipped under the sanitizers, though it ran.
    const bool counted = pb::host::allocationsCounted();
    if (counted) pbtest::startCountingAllocations();
    const int32_t rc = api->step(ctrl, &s, &cmd);
    if (counted) {
      const std::size_t n = pbtest::stopCountingAllocations();
      if (ticks >= 3) allocs += n;
    }
    if (rc != PB_OK) throw std::runtime_error(api->last_error(ctrl));
    pb_telemetry tel{};
    api->telemetry(ctrl, &tel);
    record.insert(record.end(), tau.begin(), tau.end());
    record.insert(record.end(), tel.values, tel.values + tel.count);
    world->setJointTorques(Eigen::Map<Eigen::VectorXd>(tau.data(), static_cast<Eigen::Index>(tau.size())));
    if (st.time >= 0.35) {
      pb::world::ExternalWrench w;
      w.link = "Torso";
      w.force_world = push;
      world->addExternalWrench(w);
    }
    for (int k = 0; k < 3; ++k) base.push_back(st.base_position[k]);
    base.insert(base.end(), {st.base_orientation.w(), st.base_orientation.x(), st.base_orientation.y(),
                             st.base_orientation.z()});
    world->step();
    ++ticks;
  }

  // `name` at every tick.
  std::vector<double> series(const std::string& name) const {
    const std::size_t stride = tau.size() + tel_names.size();
    std::vector<double> out;
    for (std::size_t i = 0; i < tel_names.size(); ++i)
      if (tel_names[i] == name)
        for (std::size_t k = 0; k * stride < record.size(); ++k) out.push_back(record[k * stride + tau.size() + i]);
    return out;
  }

  double channel(const std::string& name) const {
    // value of `name` at the last tick
    const std::size_t stride = tau.size() + tel_names.size();
    for (std::size_t i = 0; i < tel_names.size(); ++i)
      if (tel_names[i] == name) return record[record.size() - stride + tau.size() + i];
    return NAN;
  }
};

constexpr int kTicks = 500;

// WorldRun `plugin` alone in a child process and return its record.
std::vector<double> runInChild(const std::string& plugin, const std::string& config) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe");
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    int code = 0;
    try {
      Plugin p(plugin);
      WorldRun r(p.api, config);
      for (int k = 0; k < kTicks; ++k) r.tick();
      const char* data = reinterpret_cast<const char*>(r.record.data());
      std::size_t left = r.record.size() * sizeof(double);
      while (left > 0) {
        const ssize_t w = write(fds[1], data, left);
        if (w <= 0) { code = 2; break; }
        data += w;
        left -= static_cast<std::size_t>(w);
      }
    } catch (...) {
      code = 1;
    }
    close(fds[1]);
    _exit(code);
  }
  close(fds[1]);
  std::vector<double> out;
  double buf[512];
  ssize_t n;
  std::string bytes;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) bytes.append(reinterpret_cast<char*>(buf), static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(plugin + ": child run failed");
  out.resize(bytes.size() / sizeof(double));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(double));
  return out;
}

std::vector<std::string> exportedSymbols(const std::string& so) {
  std::vector<std::string> syms;
  FILE* p = popen(("nm -D --defined-only " + so).c_str(), "r");
  if (!p) return syms;
  char line[1024];
  while (std::fgets(line, sizeof line, p)) {
    std::istringstream s(line);
    std::string addr, type, name;
    s >> addr >> type >> name;
    if (!name.empty()) syms.push_back(type + " " + name);
  }
  pclose(p);
  return syms;
}

}  // namespace

TEST(AdaptivePlugin, ExportsOnlyTheEntrySymbol) {
  for (const char* name : {"wblc_adaptive", "wblc_fixed"}) {
    const auto syms = exportedSymbols(kPlugins + "/" + name + ".so");
    ASSERT_EQ(syms.size(), 1u) << name << ": " << (syms.empty() ? "" : syms[0] + " ...");
    EXPECT_EQ(syms[0], "T pushbench_controller_entry") << name;
  }
}

TEST(AdaptivePlugin, FixedAndAdaptiveInOneProcessMatchSeparateProcesses) {
  const std::vector<double> alone_fixed = runInChild("wblc_fixed", "wblc");
  const std::vector<double> alone_adaptive = runInChild("wblc_adaptive", "wblc_adaptive");

  Plugin pf("wblc_fixed"), pa("wblc_adaptive");
  EXPECT_NE(pf.api, pa.api);
  EXPECT_STREQ(pa.api->name, "wblc_adaptive");
  WorldRun fixed(pf.api, "wblc"), adaptive(pa.api, "wblc_adaptive");
  for (int k = 0; k < kTicks; ++k) {  // interleaved tick by tick
    adaptive.tick();
    fixed.tick();
  }
  ASSERT_EQ(fixed.record.size(), alone_fixed.size());
  ASSERT_EQ(adaptive.record.size(), alone_adaptive.size());
  // Bit-identical (the adaptive tick time channels are wall-clock: skip them).
  auto compare = [](const WorldRun& r, const std::vector<double>& ref) {
    const std::size_t stride = r.tau.size() + r.tel_names.size();
    std::size_t diffs = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const std::size_t c = i % stride;
      if (c >= r.tau.size()) {
        const std::string& n = r.tel_names[c - r.tau.size()];
        if (n.size() >= 3 && (n.compare(n.size() - 3, 3, "_us") == 0 || n == "adapt.us")) continue;
      }
      if (std::memcmp(&r.record[i], &ref[i], sizeof(double)) != 0) ++diffs;
    }
    return diffs;
  };
  EXPECT_EQ(compare(fixed, alone_fixed), 0u);
  EXPECT_EQ(compare(adaptive, alone_adaptive), 0u);
  // The adaptation did something: the torques differ from the fixed run's.
  double max_dtau = 0.0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(kTicks); ++k)
    for (std::size_t j = 0; j < fixed.tau.size(); ++j) {
      const std::size_t sf = k * (fixed.tau.size() + fixed.tel_names.size()) + j;
      const std::size_t sa = k * (adaptive.tau.size() + adaptive.tel_names.size()) + j;
      max_dtau = std::max(max_dtau, std::abs(fixed.record[sf] - adaptive.record[sa]));
    }
  EXPECT_GT(max_dtau, 1e-3);
  std::printf("[ info ] after %d ticks: est.force.y %.2f N (filtered %.2f, true -20), cond1/2/3 %g/%g/%g, "
              "kd_h lKnee %.2f, adapt %.1f us, max |tau_adaptive - tau_fixed| %.2f N m\n",
              kTicks, adaptive.channel("est.force.y"), adaptive.channel("est.filt.force.y"),
              adaptive.channel("adapt.cond1"), adaptive.channel("adapt.cond2"), adaptive.channel("adapt.cond3"),
              adaptive.channel("gain.kd_h.lKnee"), adaptive.channel("adapt.us"), max_dtau);
}

// The adaptation adds no allocation to the WBLC tick. (The shared core's own
// count is pb_wblc's business: it is compared here, not asserted to be zero,
// and printed so that a regression on either side shows.)
TEST(AdaptivePlugin, AdaptationAddsNoAllocationAndPublishesTheChannels) {
  Plugin pa("wblc_adaptive"), pf("wblc_fixed");
  WorldRun r(pa.api, "wblc_adaptive"), rf(pf.api, "wblc");
  for (int k = 0; k < 100; ++k) r.tick(), rf.tick();
  if (pb::host::allocationsCounted()) {  // else no counts: the channels are still checked
    EXPECT_LE(r.allocs, rf.allocs);
  }
  std::printf("[ info ] heap allocations in 97 steps: wblc_adaptive %zu, wblc_fixed %zu\n", r.allocs, rf.allocs);
  for (const char* must : {"est.force.x", "est.force.y", "est.force.z", "est.torque.x", "est.torque.y",
                           "est.torque.z", "est.filt.force.y", "adapt.zp.lKnee", "adapt.zd.lKnee", "adapt.ep.rAnkle",
                           "adapt.ed.rAnkle", "adapt.cond1", "adapt.cond2", "adapt.cond3", "adapt.applied", "adapt.support",
                           "gain.kp_h.lKnee", "gain.kd_h.lKnee"})
    EXPECT_FALSE(std::isnan(r.channel(must))) << must;
  EXPECT_EQ(r.channel("adapt.ed.lAnkle"), 0.0);  // zero_eps_d_joints in robots/draco2/wblc_adaptive.yaml
}

TEST(AdaptivePlugin, ZTermsOffRetunesOnly) {
  // The third configuration: z = 0, so only (35)'s re-tuning to zeta^d remains:
  // kd_h = 3 sqrt(kp + kp_h) - kd = 3 sqrt(250) - 20 (joint kd 20) on the knees.
  Plugin pa("wblc_adaptive");
  std::string cfg = composedConfig(kSrc + "/robots/draco2/wblc_adaptive.yaml");
  const auto at = cfg.find("z_terms: on");
  ASSERT_NE(at, std::string::npos);
  cfg.replace(at, 11, "z_terms: off");
  const std::string path = kSrc + "/robots/draco2/wblc_adaptive.yaml";  // named in messages
  pb::world::PhysicsSettings ph;
  pb::world::World w(kUrdf, ph, pb::world::HarnessSettings{});
  std::vector<std::string> jn = w.jointNames();
  const pbtest::AbiCreateInfo create_info(readFile(kUrdf), kUrdf, jn, {}, cfg, path);
  const pb_robot_description& rd = create_info.robot();
  char err[512] = "";
  pb_controller* c = pa.api->create(create_info.get(), err, sizeof err);
  ASSERT_NE(c, nullptr) << err;
  pb::world::RobotState st = w.state();
  std::vector<double> q(jn.size(), 0.0), qd(jn.size(), 0.0), tau(jn.size());
  pb_state s{};
  s.struct_size = sizeof s;
  s.num_joints = rd.num_joints;
  s.base_position[2] = 1.0;
  s.base_orientation[0] = 1.0;
  s.q = q.data();
  s.qd = qd.data();
  ASSERT_EQ(pa.api->reset(c, &s), PB_OK) << pa.api->last_error(c);
  pb_command cmd{};
  cmd.struct_size = sizeof cmd;
  cmd.num_joints = rd.num_joints;
  cmd.tau = tau.data();
  for (int k = 0; k < 3; ++k) {
    s.time = 1e-3 * k;
    ASSERT_EQ(pa.api->step(c, &s, &cmd), PB_OK) << pa.api->last_error(c);
  }
  pb_telemetry tel{};
  pa.api->telemetry(c, &tel);
  std::map<std::string, double> v;
  for (uint32_t i = 0; i < tel.count; ++i) v[tel.names[i]] = tel.values[i];
  EXPECT_EQ(v["adapt.zp.lKnee"], 0.0);
  EXPECT_EQ(v["adapt.zd.lKnee"], 0.0);
  EXPECT_NEAR(v["adapt.ed.lKnee"], 3.0 * std::sqrt(250.0) - 30.0, 1e-9);
  EXPECT_NEAR(v["gain.kd_h.lKnee"], 10.0 + 3.0 * std::sqrt(250.0) - 30.0, 1e-9);  // in use since tick 2
  EXPECT_EQ(v["adapt.ed.lAnkle"], 0.0);
  pa.api->destroy(c);

  // A bad adaptation key is a create() error with a one-line message.
  std::string bad = cfg;
  bad.replace(bad.find("xi: 100"), 7, "xi: -3");
  const pbtest::AbiCreateInfo bad_info(readFile(kUrdf), kUrdf, jn, {}, bad, path);
  EXPECT_EQ(pa.api->create(bad_info.get(), err, sizeof err), nullptr);
  EXPECT_STREQ(err, (path + ": adaptation.xi: must be >= 0, got -3").c_str());
}

// z = 0 with `damping_ratio: nominal`: (35) then asks for eps = 0 exactly, so the adaptive
// controller is the fixed one, torque for torque, in the closed loop (pushed by -20 N).
// The shipped adaptive configuration (z on, zeta^d = 1.5) differs in the same run.
TEST(AdaptivePlugin, ZTermsOffWithNominalDampingIsTheFixedController) {
  Plugin pf("wblc_fixed"), pa("wblc_adaptive");
  std::string cfg = composedConfig(kSrc + "/robots/draco2/wblc_adaptive.yaml");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"z_terms: on", "z_terms: off"},
                                 std::pair<std::string, std::string>{"damping_ratio: 1.5", "damping_ratio: nominal"}}) {
    const auto at = cfg.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    cfg.replace(at, from.size(), to);
  }
  WorldRun fixed(pf.api, "wblc"), nominal(pa.api, "wblc_adaptive", kUrdf, cfg), retuned(pa.api, "wblc_adaptive");
  double max_nominal = 0.0, max_retuned = 0.0;
  for (int k = 0; k < kTicks; ++k) {
    fixed.tick();
    nominal.tick();
    retuned.tick();
    for (std::size_t j = 0; j < fixed.tau.size(); ++j) {
      max_nominal = std::max(max_nominal, std::abs(nominal.tau[j] - fixed.tau[j]));
      max_retuned = std::max(max_retuned, std::abs(retuned.tau[j] - fixed.tau[j]));
    }
  }
  std::printf("[ info ] max |tau - tau_fixed| over %d ticks: z off + nominal damping %.3g N m, wblc_adaptive.yaml %.3g N m\n",
              kTicks, max_nominal, max_retuned);
  EXPECT_EQ(max_nominal, 0.0);
  EXPECT_GT(max_retuned, 1e-3);
}

// A plain WBLC config carries no adaptation section: the plugin takes the
// defaults and opens no other file, so the ankles are not masked (the Draco2
// scenarios name wblc_adaptive.yaml for this plugin; docs/adaptation.md).
TEST(AdaptivePlugin, PlainWblcConfigGetsTheDefaultAdaptation) {
  Plugin pa("wblc_adaptive");
  WorldRun r(pa.api, "wblc");
  for (int k = 0; k < 5; ++k) r.tick();
  EXPECT_NE(r.channel("adapt.ed.lAnkle"), 0.0);
  EXPECT_NE(r.channel("adapt.ed.rAnkle"), 0.0);
  EXPECT_NEAR(r.channel("adapt.ed.lKnee"), 3.0 * std::sqrt(250.0) - 30.0 + r.channel("adapt.zd.lKnee"), 1e-9);
}

// The two named configurations reach the law: the `paper` one (xi 200,
// paper/wblc_adaptive.yaml) and the `stiff` one (xi 100, wblc_adaptive.yaml). With the
// torque side's gains equal to the force side's, z_d = xi dt z_p at every joint.
TEST(AdaptivePlugin, PaperAndStiffConfigurationsCarryTheirXi) {
  Plugin pa("wblc_adaptive");
  for (const auto& [config, xi] : {std::pair<std::string, double>{"paper/wblc_adaptive", 200.0}, {"wblc_adaptive", 100.0}}) {
    WorldRun r(pa.api, config);
    for (int k = 0; k < 5; ++k) r.tick();
    const double zp = r.channel("adapt.zp.lKnee");
    EXPECT_GT(std::abs(zp), 1e-6) << config;
    EXPECT_NEAR(r.channel("adapt.zd.lKnee"), xi * 1e-3 * zp, 1e-9 * (1.0 + std::abs(zp))) << config;
    EXPECT_EQ(r.channel("adapt.ed.lAnkle"), 0.0) << config;
  }
}

// ---- invariance in closed loop -----------------------------------------------

namespace {

// robots/draco2/wblc_adaptive.yaml, composed, with `adaptation.law` set.
// `law` is an adaptation.law value, or "support": law invariant with support_weight on, or
// "grounded": that with support_scope foot and support_lift 1 mm.
std::string adaptiveConfigWithLaw(const std::string& law) {
  YAML::Node cfg = pb::config::loadComposed(kSrc + "/robots/draco2/wblc_adaptive.yaml");
  if (!cfg["adaptation"].IsMap()) throw std::runtime_error("wblc_adaptive.yaml: no adaptation section");
  const bool support = law == "support" || law == "grounded";
  cfg["adaptation"]["law"] = support ? std::string("invariant") : law;
  if (support) cfg["adaptation"]["support_weight"] = true;
  if (law == "grounded") {
    cfg["adaptation"]["support_scope"] = "foot";
    cfg["adaptation"]["support_lift"] = 0.001;
  }
  return pb::config::emit(cfg);
}

// max_k |a_k - b_k| / max_k |a_k| of two series (sign applies to b).
double seriesRelDiff(const std::vector<double>& a, const std::vector<double>& b, double sign = 1.0) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    diff = std::max(diff, std::abs(a[k] - sign * b[k]));
    scale = std::max(scale, std::abs(a[k]));
  }
  return scale == 0.0 ? diff : diff / scale;
}

}  // namespace

// Draco2 with both hip-roll axes reversed (`<axis xyz="-1 0 0"/>`; the limits
// are symmetric and the stand pose has roll 0, so nothing else changes) in
// the ODE world, pushed by -20 N from 0.35 s. The physics is the same robot:
// the fixed WBLC and the invariant laws must give the same motion and the
// same gains; the paper's law must not (its z flips on the hip rolls).
// Measured over 0.7 s: 1e-13 relative (CoM, gains) under the invariant laws,
// 0.12 (CoM) and 0.27 (gains) under the paper's; the test asks for the
// issue's 1e-9 and prints the values.
TEST(AdaptivePlugin, ReversedHipRollAxesChangeNothingUnderTheInvariantLaws) {
  std::string urdf = readFile(kUrdf);
  for (const char* joint : {"<joint name=\"lHipRoll\"", "<joint name=\"rHipRoll\""}) {
    const auto at = urdf.find(joint);
    ASSERT_NE(at, std::string::npos);
    const auto ax = urdf.find("<axis xyz=\"1 0 0\"/>", at);
    ASSERT_LT(ax, urdf.find("</joint>", at)) << joint;
    urdf.replace(ax, 19, "<axis xyz=\"-1 0 0\"/>");
  }
  const std::string flipped = testing::TempDir() + "/draco2_flipped_hip_roll.urdf";
  {
    std::ofstream f(flipped);
    f << urdf;
  }
  Plugin pa("wblc_adaptive");
  const int ticks = 700;
  for (const char* law : {"paper", "invariant", "coupling", "stiffness", "support", "grounded"}) {
    const std::string cfg = adaptiveConfigWithLaw(law);
    WorldRun a(pa.api, "wblc_adaptive", kUrdf, cfg), b(pa.api, "wblc_adaptive", flipped, cfg);
    for (int k = 0; k < ticks; ++k) a.tick(), b.tick();
    double com = 0.0, gains = 0.0, base = seriesRelDiff(a.base, b.base), roll_q = 0.0;
    for (const char* c : {"com.x", "com.y", "com.z"}) com = std::max(com, seriesRelDiff(a.series(c), b.series(c)));
    for (const auto& j : a.joint_names)
      for (const char* g : {"gain.kp_h.", "gain.kd_h."})
        gains = std::max(gains, seriesRelDiff(a.series(g + j), b.series(g + j)));
    // The roll torques (and so angles) are mirrored exactly when the controller is invariant.
    for (std::size_t k = 0; k < static_cast<std::size_t>(ticks); ++k)
      for (std::size_t j = 0; j < a.joint_names.size(); ++j) {
        const bool roll = a.joint_names[j].find("HipRoll") != std::string::npos;
        const std::size_t ia = k * (a.tau.size() + a.tel_names.size()) + j;
        const std::size_t ib = k * (b.tau.size() + b.tel_names.size()) + j;
        roll_q = std::max(roll_q, std::abs(a.record[ia] - (roll ? -1.0 : 1.0) * b.record[ib]));
      }
    const double zp = a.channel("adapt.zp.lHipRoll");
    std::printf("[ info ] law %s, reversed hip-roll axes, %d ticks: max rel diff CoM %.2e, base pose %.2e, "
                "QP gains %.2e, max |tau - D tau'| %.2e N m (z_p lHipRoll %.2f vs %.2f)\n",
                law, ticks, com, base, gains, roll_q, zp, b.channel("adapt.zp.lHipRoll"));
    if (std::string(law) == "paper") {
      EXPECT_GT(gains, 1e-2) << "the paper's law should see the axis convention";
      EXPECT_GT(com, 1e-9);
      // Up to the first tick where z_p differs the two runs are identical; there it is exactly negated.
      const std::vector<double> za = a.series("adapt.zp.lHipRoll"), zb = b.series("adapt.zp.lHipRoll");
      std::size_t k = 0;
      while (k < za.size() && za[k] == zb[k]) ++k;
      ASSERT_LT(k, za.size());
      EXPECT_NEAR(zb[k], -za[k], 1e-9 * std::abs(za[k])) << "z_p flips on a reversed axis (tick " << k << ")";
    } else {
      EXPECT_LE(com, 1e-9) << law;
      EXPECT_LE(base, 1e-9) << law;
      EXPECT_LE(gains, 1e-9) << law;
    }
  }
}

namespace {

// "-x" for "x" (and back); "0" stays "0".
std::string negated(const std::string& x) {
  if (!x.empty() && x[0] == '-') return x.substr(1);
  return std::stod(x) == 0.0 ? x : "-" + x;
}

// Draco2 made exactly left/right symmetric: the torso's CoM and products of
// inertia put on the sagittal plane, and the right leg replaced by the mirror
// image of the left one (origins y -> -y, rpy (r, p, y) -> (-r, p, -y), ixy
// and iyz negated, axes unchanged: the same convention as Draco2's own right
// leg). The mirror then maps left roll/yaw to minus right roll/yaw.
std::string symmetricDraco2Urdf() {
  std::string u = readFile(kUrdf);
  auto replaceOnce = [&](const std::string& from, const std::string& to) {
    const auto at = u.find(from);
    if (at == std::string::npos) throw std::runtime_error("draco2.urdf: '" + from + "' not found");
    u.replace(at, from.size(), to);
  };
  replaceOnce("<origin xyz=\"-0.01339 0.0007535 0.1078\"", "<origin xyz=\"-0.01339 0 0.1078\"");
  replaceOnce("ixy=\"-9.467e-05\"", "ixy=\"0\"");
  replaceOnce("iyz=\"-0.0002306\"", "iyz=\"0\"");
  const auto l0 = u.find("<joint name=\"lHipYaw\""), r0 = u.find("<joint name=\"rHipYaw\""), end = u.find("</robot>");
  if (l0 == std::string::npos || r0 == std::string::npos || end == std::string::npos || !(l0 < r0 && r0 < end))
    throw std::runtime_error("draco2.urdf: expected the left leg, then the right leg, then </robot>");
  std::string leg = u.substr(l0, r0 - l0);
  leg = std::regex_replace(leg, std::regex("(name|link)=\"l([A-Z])"), "$1=\"r$2");
  std::string out;
  const std::regex origin("<origin xyz=\"(\\S+) (\\S+) (\\S+)\" rpy=\"(\\S+) (\\S+) (\\S+)\"");
  auto it = std::sregex_iterator(leg.begin(), leg.end(), origin);
  std::size_t last = 0;
  for (; it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out += leg.substr(last, static_cast<std::size_t>(m.position(0)) - last);
    out += "<origin xyz=\"" + m[1].str() + " " + negated(m[2].str()) + " " + m[3].str() + "\" rpy=\"" +
           negated(m[4].str()) + " " + m[5].str() + " " + negated(m[6].str()) + "\"";
    last = static_cast<std::size_t>(m.position(0) + m.length(0));
  }
  out += leg.substr(last);
  for (const char* key : {"ixy", "iyz"}) {
    const std::regex r(std::string(key) + "=\"(\\S+?)\"");
    std::string res;
    std::size_t at = 0;
    for (auto i = std::sregex_iterator(out.begin(), out.end(), r); i != std::sregex_iterator(); ++i) {
      res += out.substr(at, static_cast<std::size_t>(i->position(0)) - at) + key + "=\"" + negated((*i)[1].str()) + "\"";
      at = static_cast<std::size_t>(i->position(0) + i->length(0));
    }
    out = res + out.substr(at);
  }
  return u.substr(0, r0) + out + u.substr(end);
}

}  // namespace

// The symmetric Draco2 in the ODE world pushed by +20 N and by -20 N along y:
// under an invariant law the two runs are mirror images (CoM y negated, the
// gains of each joint equal to those of its mirror joint), under the paper's
// they are not. ODE and the QP process left before right in both runs, so the
// mirror holds to rounding, not bit for bit: measured 7e-14 relative for the
// fixed WBLC (the world's own tolerance) and 6e-14..3e-12 for the invariant
// laws over 0.7 s, so all are held to the 1e-9.
TEST(AdaptivePlugin, MirroredPushOnASymmetricRobotGivesMirroredMotionAndGains) {
  const std::string sym = testing::TempDir() + "/draco2_symmetric.urdf";
  {
    std::ofstream f(sym);
    f << symmetricDraco2Urdf();
  }
  // The generated model is symmetric: every left link and joint has its mirror.
  {
    const pb::model::Model m = pb::model::buildModelFromUrdfFile(sym);
    Eigen::VectorXd q = m.neutral();
    pb::model::Data d(m);
    pb::model::forwardKinematics(m, d, q, Eigen::VectorXd::Zero(m.nv));
    pb::model::centerOfMass(m, d);
    EXPECT_LT(std::abs(d.com.y()), 1e-15);
    for (const char* f : {"FootFront", "FootBack"}) {
      const Eigen::Vector3d l = pb::model::framePlacement(m, d, m.frameId(std::string("l") + f)).translation();
      const Eigen::Vector3d r = pb::model::framePlacement(m, d, m.frameId(std::string("r") + f)).translation();
      EXPECT_LT((l - Eigen::Vector3d(r.x(), -r.y(), r.z())).norm(), 1e-15) << f;
    }
  }
  Plugin pa("wblc_adaptive"), pf("wblc_fixed");
  const int ticks = 700;
  auto mirrorDiff = [&](const WorldRun& a, const WorldRun& b, double& com, double& gains) {
    com = std::max({seriesRelDiff(a.series("com.x"), b.series("com.x")),
                    seriesRelDiff(a.series("com.y"), b.series("com.y"), -1.0),
                    seriesRelDiff(a.series("com.z"), b.series("com.z"))});
    gains = 0.0;
    for (const auto& j : a.joint_names) {
      std::string mj = j;
      mj[0] = j[0] == 'l' ? 'r' : 'l';
      for (const char* g : {"gain.kp_h.", "gain.kd_h."})
        gains = std::max(gains, seriesRelDiff(a.series(g + j), b.series(g + mj)));
    }
  };
  double world_tol = 0.0;
  {
    WorldRun a(pf.api, "wblc", sym, "", Eigen::Vector3d(0, 20.0, 0)), b(pf.api, "wblc", sym, "", Eigen::Vector3d(0, -20.0, 0));
    for (int k = 0; k < ticks; ++k) a.tick(), b.tick();
    double gains = 0.0;
    mirrorDiff(a, b, world_tol, gains);
    std::printf("[ info ] wblc_fixed, symmetric Draco2, +-20 N: max rel mirror diff CoM %.2e\n", world_tol);
    EXPECT_LT(world_tol, 1e-9) << "the world itself is not mirror-symmetric";
  }
  for (const char* law : {"paper", "invariant", "coupling", "stiffness", "support", "grounded"}) {
    const std::string cfg = adaptiveConfigWithLaw(law);
    WorldRun a(pa.api, "wblc_adaptive", sym, cfg, Eigen::Vector3d(0, 20.0, 0));
    WorldRun b(pa.api, "wblc_adaptive", sym, cfg, Eigen::Vector3d(0, -20.0, 0));
    for (int k = 0; k < ticks; ++k) a.tick(), b.tick();
    double com = 0.0, gains = 0.0;
    mirrorDiff(a, b, com, gains);
    std::printf("[ info ] law %s, symmetric Draco2, +-20 N: max rel mirror diff CoM %.2e, QP gains %.2e "
                "(z_p lHipRoll %.2f, mirror rHipRoll %.2f)\n",
                law, com, gains, a.channel("adapt.zp.lHipRoll"), b.channel("adapt.zp.rHipRoll"));
    const double tol = 1e-9;
    if (std::string(law) == "paper") {
      EXPECT_GT(gains, 1e-3) << "the paper's law should answer the two sides differently";
    } else {
      EXPECT_LE(com, tol) << law;
      EXPECT_LE(gains, tol) << law;
    }
  }
}

// The support weight is defined for point contacts: with surface contacts (Valkyrie's
// feet) `support_weight: on` is a create() error naming the file, the key and the contact.
// The support weight of surface contacts is their CoP margin (docs/adaptation.md "Support weight"):
// Valkyrie's feet take it; support_lift, defined for point contacts, is refused with one line.
TEST(AdaptivePlugin, SupportWeightTakesSurfaceContactsButNotTheirLift) {
  Plugin pa("wblc_adaptive");
  const std::string urdf = kSrc + "/robots/valkyrie/valkyrie.urdf";
  const std::string path = kSrc + "/robots/valkyrie/wblc_adaptive.yaml";
  YAML::Node cfg = pb::config::loadComposed(path);
  cfg["adaptation"]["support_weight"] = true;
  const pb::model::Model m = pb::model::buildModelFromUrdfFile(urdf);
  char err[512] = "";
  {
    const pbtest::AbiCreateInfo info(readFile(urdf), urdf, m.joint_names, {}, pb::config::emit(cfg), path);
    pb_controller* c = pa.api->create(info.get(), err, sizeof err);
    EXPECT_NE(c, nullptr) << err;
    if (c) pa.api->destroy(c);
  }
  cfg["adaptation"]["support_lift"] = 0.001;
  const pbtest::AbiCreateInfo info(readFile(urdf), urdf, m.joint_names, {}, pb::config::emit(cfg), path);
  EXPECT_EQ(pa.api->create(info.get(), err, sizeof err), nullptr);
  const std::string msg(err);
  EXPECT_EQ(msg.rfind(path + ": adaptation.support_lift: contact '", 0), 0u) << msg;
  EXPECT_NE(msg.find("is a surface contact"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// ---- The disturbance estimate in the world it runs in (docs/adaptation.md, "Estimate") ----

namespace {

// Model (q, v) of a world state: base twist world -> base frame, joints by name.
void modelState(const pb::model::Model& m, const pb::world::RobotState& st, const std::vector<std::string>& names,
                Eigen::VectorXd& q, Eigen::VectorXd& v) {
  q.head<3>() = st.base_position;
  q.segment<4>(3) << st.base_orientation.w(), st.base_orientation.x(), st.base_orientation.y(), st.base_orientation.z();
  const Eigen::Vector4d wxyz(st.base_orientation.w(), st.base_orientation.x(), st.base_orientation.y(),
                             st.base_orientation.z());
  v.head<6>() = pb::model::baseVelocityFromWorldTwist(wxyz, st.base_linear_velocity, st.base_angular_velocity);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int j = m.jointId(names[i]);
    q[7 + j] = st.q[static_cast<Eigen::Index>(i)];
    v[6 + j] = st.qd[static_cast<Eigen::Index>(i)];
  }
}

// f^_t of (16) with no contacts while Draco2 falls freely in the ODE world (no harness, no
// torque, 1 m above the ground): the true external force is zero. Returns the mean f^_t.
Eigen::Vector3d freeFallEstimate(pb::adaptation::Config::Acceleration acceleration) {
  pb::world::PhysicsSettings ph;
  pb::world::HarnessSettings hs;
  hs.enabled = false;
  pb::world::World world(kUrdf, ph, hs);
  const std::vector<std::string> names = world.jointNames();
  const pb::model::Model m = pb::model::buildModelFromUrdfFile(kUrdf);
  // The stand pose of WorldRun (robot-facts A6), every leg joint within its limits.
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(names.size()));
  const double leg[5] = {0.0, 0.0, -0.785, 1.3565, 1.0};
  const char* nm[5] = {"HipYaw", "HipRoll", "HipPitch", "Knee", "Ankle"};
  for (std::size_t i = 0; i < names.size(); ++i)
    for (int k = 0; k < 5; ++k)
      if (names[i] == std::string("l") + nm[k] || names[i] == std::string("r") + nm[k]) q0[static_cast<Eigen::Index>(i)] = leg[k];
  world.setInitialState(Eigen::Vector3d(0, 0, 1.0), Eigen::Quaterniond::Identity(), q0);
  pb::adaptation::Config cfg;
  cfg.estimate_acceleration = acceleration;
  const pb::adaptation::AdaptationModel am(m, cfg, ph.control_period);
  pb::adaptation::AdaptationData ad(am);
  pb::adaptation::Snapshot s[2] = {pb::adaptation::Snapshot(m, am), pb::adaptation::Snapshot(m, am)};
  Eigen::VectorXd q = m.neutral(), v = Eigen::VectorXd::Zero(m.nv);
  pb::world::RobotState st;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int k = 0; k < 100; ++k) {
    world.readState(st);
    modelState(m, st, names, q, v);
    pb::adaptation::evaluateSnapshot(m, am, s[k % 2], q, v);
    if (k > 0) {
      pb::adaptation::estimateDisturbance(am, ad, s[(k + 1) % 2], s[k % 2], {});
      sum += ad.F_hat.head<3>();
      ++n;
    }
    world.step();
  }
  return sum / n;
}

}  // namespace

// Eq. (15) is exact for trapezoidal integration; ODE steps with semi-implicit Euler, where it
// returns twice the CoM acceleration: in free fall the paper's form reads M_r g as a push, the
// velocity difference reads nothing.
TEST(EstimateInTheOdeWorld, FreeFallReadsNoForceWithTheVelocityDifference) {
  const pb::model::Model m = pb::model::buildModelFromUrdfFile(kUrdf);
  const double weight = m.total_mass * 9.81;
  const Eigen::Vector3d velocity = freeFallEstimate(pb::adaptation::Config::Acceleration::Velocity);
  const Eigen::Vector3d paper = freeFallEstimate(pb::adaptation::Config::Acceleration::Paper);
  std::printf("[ info ] free fall, f^_t: velocity difference (%.3g, %.3g, %.3g) N, eq. (15) (%.3g, %.3g, %.3g) N, weight %.1f N\n",
              velocity.x(), velocity.y(), velocity.z(), paper.x(), paper.y(), paper.z(), weight);
  EXPECT_LT(velocity.norm(), 0.01 * weight);
  // (15) under semi-implicit Euler: p_ddot = 2 g, so f^_t = M_r (2 g - g) = M_r g.
  EXPECT_NEAR(paper.z(), -weight, 0.01 * weight);
}

// The Draco2 stand of WorldRun, pushed with -20 N on the torso from 0.35 s: the mean of the
// displayed (filtered) estimate over [0.40, 0.50) s, for a given adaptation section.
double standingPushEstimate(const std::string& adaptation_keys) {
  Plugin p("wblc_adaptive");
  YAML::Node doc = pb::config::loadComposed(kSrc + "/robots/draco2/wblc_adaptive.yaml");
  const YAML::Node extra = YAML::Load(adaptation_keys);
  for (const auto& kv : extra) doc["adaptation"][kv.first.as<std::string>()] = kv.second;
  WorldRun r(p.api, "wblc_adaptive", kUrdf, pb::config::emit(doc));
  for (int k = 0; k < kTicks; ++k) r.tick();
  const std::vector<double> fy = r.series("est.filt.force.y");
  double sum = 0.0;
  int n = 0;
  for (int k = 400; k < kTicks; ++k) sum += fy[static_cast<std::size_t>(k)], ++n;
  return sum / n;
}

// The push estimate standing: the planned contact forces of (16) leave a gap the push is read
// through; the wrenches consistent with the applied torques close it (docs/adaptation.md).
TEST(EstimateInTheOdeWorld, StandingPushIsReadFromTheDynamics) {
  const double planned = standingPushEstimate("{estimate_contacts: planned}");
  const double dynamics = standingPushEstimate("{estimate_contacts: dynamics}");
  std::printf("[ info ] -20 N push standing, mean f^_y over [0.40, 0.50) s: planned %.2f N, dynamics %.2f N\n",
              planned, dynamics);
  EXPECT_NEAR(dynamics, -20.0, 1.0);
}

// estimate_contacts: dynamics and push_feedforward keep step allocation-free (the least squares,
// the contact Jacobians and J_t^T F^ live in storage sized at construction).
TEST(AdaptivePlugin, DynamicsEstimateAndFeedforwardAddNoAllocation) {
  Plugin pa("wblc_adaptive"), pf("wblc_fixed");
  YAML::Node doc = pb::config::loadComposed(kSrc + "/robots/draco2/wblc_adaptive.yaml");
  doc["adaptation"]["estimate_contacts"] = "dynamics";
  doc["adaptation"]["push_feedforward"] = true;
  WorldRun r(pa.api, "wblc_adaptive", kUrdf, pb::config::emit(doc)), rf(pf.api, "wblc");
  for (int k = 0; k < 450; ++k) r.tick(), rf.tick();
  if (pb::host::allocationsCounted()) {
    EXPECT_LE(r.allocs, rf.allocs);
  }
  EXPECT_NEAR(r.channel("est.force.y"), -20.0, 1.0);  // the push of WorldRun, from 0.35 s
}
