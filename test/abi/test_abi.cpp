// The loader's ABI checks against purpose-built plugins, and joint_pd and the
// plain-C joint_hold_c driven through the C ABI alone (their torques checked
// against their laws by hand).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "pushbench/host/run/plugin.hpp"

extern std::atomic<long> g_pb_test_allocations;  // alloc_count.cpp

using pb::host::Controller;
using pb::host::Plugin;
using pb::host::PluginError;

namespace {

std::string testPlugin(const std::string& kind) { return std::string(PB_TEST_PLUGIN_DIR) + "/pbtest_" + kind + ".so"; }

std::string loadError(const std::string& path) {
  try {
    Plugin::load(path);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "(loaded)";
}

// A robot description for tests that do not need a world.
struct FakeRobot {
  std::vector<std::string> names = {"a", "b", "c"};
  std::vector<const char*> ptrs;
  pb_robot_description robot{};
  pb_create_info info{};
  std::string config;
  explicit FakeRobot(const std::string& cfg = "") : config(cfg) {
    for (auto& n : names) ptrs.push_back(n.c_str());
    robot.struct_size = sizeof(robot);
    robot.urdf_text = "";
    robot.urdf_path = "";
    robot.num_joints = static_cast<uint32_t>(names.size());
    robot.joint_names = ptrs.data();
    robot.gravity[2] = -9.81;
    info.struct_size = sizeof(info);
    info.robot = &robot;
    info.control_period = 1e-3;
    info.config_text = config.c_str();
    info.config_length = config.size();
    info.config_path = "cfg.yaml";
    info.host_abi_major = PB_ABI_MAJOR;
    info.host_abi_minor = PB_ABI_MINOR;
  }
};

// A state and a command for FakeRobot's three joints over arrays the test keeps changing:
// q, qd and the wrenches are read by the plugin through `state`, tau is written through `cmd`.
struct ThreeJointIo {
  std::vector<double> q, qd, tau, wrench;
  pb_state state{};
  pb_command cmd{};
  ThreeJointIo(std::vector<double> q0, std::vector<double> qd0, double tau0 = NAN, std::vector<double> wrench0 = {})
      : q(std::move(q0)), qd(std::move(qd0)), tau(3, tau0), wrench(std::move(wrench0)) {
    state.struct_size = sizeof state;
    state.num_joints = 3;
    state.base_orientation[0] = 1.0;
    state.q = q.data();
    state.qd = qd.data();
    if (!wrench.empty()) {
      state.num_contact_wrenches = static_cast<uint32_t>(wrench.size() / 6);
      state.contact_wrench = wrench.data();
    }
    cmd.struct_size = sizeof cmd;
    cmd.num_joints = 3;
    cmd.tau = tau.data();
  }
  ThreeJointIo(const ThreeJointIo&) = delete;  // state and cmd point into this object's arrays
  ThreeJointIo& operator=(const ThreeJointIo&) = delete;
};

}  // namespace

TEST(Abi, Minor0TableSizeIsFrozen) {
  // 3 x uint32 (+4 padding), 3 strings, 6 function pointers on LP64.
  EXPECT_EQ(pb::host::kMinor0TableSize, 88u);
  EXPECT_EQ(sizeof(pb_controller_api), pb::host::kMinor0TableSize);  // minor 0: nothing appended yet
}

TEST(Abi, GoodPluginLoads) {
  auto p = Plugin::load(testPlugin("good"));
  EXPECT_EQ(p->name(), "pbtest_good");
  EXPECT_EQ(p->version(), "0.0.1");
  EXPECT_EQ(p->description(), "purpose-built test plugin");
}

TEST(Abi, WrongMajorIsRefused) {
  const std::string f = testPlugin("wrong_major");
  EXPECT_EQ(loadError(f), f + ": ABI major " + std::to_string(PB_ABI_MAJOR + 1) + ", host speaks " +
                              std::to_string(PB_ABI_MAJOR));
}

TEST(Abi, ShortTableIsRefused) {
  const std::string f = testPlugin("short_table");
  EXPECT_EQ(loadError(f), f + ": table size 24 < 88");
}

TEST(Abi, MissingSymbolIsRefused) {
  const std::string f = testPlugin("not_a_plugin");
  EXPECT_EQ(loadError(f), f + ": not a pushbench controller: no symbol 'pushbench_controller_entry'");
}

TEST(Abi, NullFunctionIsRefused) {
  const std::string f = testPlugin("null_fn");
  EXPECT_EQ(loadError(f), f + ": function 'step' is NULL");
}

TEST(Abi, EmptyNameIsRefused) {
  const std::string f = testPlugin("empty_name");
  EXPECT_EQ(loadError(f), f + ": empty controller name");
}

TEST(Abi, NullTableIsRefused) {
  const std::string f = testPlugin("null_table");
  EXPECT_EQ(loadError(f), f + ": pushbench_controller_entry() returned NULL");
}

TEST(Abi, MissingAndNonElfFilesAreRefused) {
  EXPECT_EQ(loadError("/nonexistent/x.so"), "/nonexistent/x.so: no such file");
  const std::string junk = std::string(PB_TEST_PLUGIN_DIR) + "/junk.so";
  std::ofstream(junk) << "not an ELF file\n";
  const std::string e = loadError(junk);
  EXPECT_EQ(e.rfind(junk + ": cannot load: ", 0), 0u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(Abi, CreateFailureCarriesThePluginMessage) {
  auto p = Plugin::load(testPlugin("create_fails"));
  FakeRobot r;
  try {
    Controller c(p, r.info);
    FAIL() << "create should have failed";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()), testPlugin("create_fails") + ": create failed: test_plugin: refusing to start on purpose");
  }
}

// Minor 1 appended fields (pb_create_info.host_abi_*, pb_telemetry.struct_size):
// a plugin built against minor 0 knows none of them and must still run.
TEST(Abi, Minor0PluginIsStillAccepted) {
  auto p = Plugin::load(testPlugin("minor0"));
  EXPECT_EQ(p->api().abi_minor, 0u);
  FakeRobot r;
  pb::host::Controller c(p, r.info);
  ASSERT_EQ(c.telemetryNames(), std::vector<std::string>{"tick"});
  ASSERT_NE(c.telemetryValues(), nullptr);
  EXPECT_EQ(*c.telemetryValues(), 0.0);
}

// The host fills what minor 1 appended; a plugin relying on it fails when it is missing.
TEST(Abi, Minor1FieldsAreFilledByTheHost) {
  auto p = Plugin::load(testPlugin("minor1"));
  FakeRobot r;
  pb::host::Controller c(p, r.info);
  EXPECT_NE(c.telemetryValues(), nullptr);  // telemetry() saw struct_size
  FakeRobot old;
  old.info.struct_size = offsetof(pb_create_info, host_abi_major);  // a minor-0 host's create info
  try {
    pb::host::Controller refused(p, old.info);
    FAIL() << "create should have failed";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("the host does not announce ABI"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(pb_abi_compatible(PB_ABI_MAJOR, 0));
  EXPECT_TRUE(pb_abi_compatible(PB_ABI_MAJOR, PB_ABI_MINOR + 1));
  EXPECT_FALSE(pb_abi_compatible(PB_ABI_MAJOR + 1, 0));
}

// Minor 2 appended the contact wrenches to pb_state, after every field of 1.1: a plugin
// compiled against the 1.1 header (pbtest_v1_1, plugins/abi_1_1) reads the state it knows
// at the offsets it knows and runs unchanged on this host.
TEST(Abi, PluginBuiltAgainstMinor1RunsUnchanged) {
  EXPECT_EQ(offsetof(pb_state, num_contact_wrenches), 136u) << "minor 2's fields must follow qd, the last of 1.1";
  auto p = Plugin::load(testPlugin("v1_1"));
  EXPECT_EQ(p->api().abi_minor, 1u);
  EXPECT_EQ(p->api().struct_size, pb::host::kMinor0TableSize);
  FakeRobot r;
  pb::host::Controller c(p, r.info);
  ThreeJointIo io({0.1, -0.2, 0.3}, {0, 0, 0}, NAN, {1, 2, 3, 4, 5, 6});
  io.state.time = 0.5;
  ASSERT_EQ(c.reset(io.state), PB_OK);
  ASSERT_EQ(c.step(io.state, io.cmd), PB_OK);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(io.tau[i], io.q[i] + 0.5) << i;
}

// A plugin that needs the wrenches refuses, in create, a host that does not announce
// minor 2 (a clear message, no crash), and fails its step cleanly on a state without them.
TEST(Abi, PluginNeedingTheWrenchRefusesAnOlderHost) {
  auto p = Plugin::load(testPlugin("minor2"));
  const std::string f = testPlugin("minor2");
  FakeRobot old;
  old.info.host_abi_minor = 1;  // a minor-1 host
  FakeRobot older;
  older.info.struct_size = offsetof(pb_create_info, host_abi_major);  // a minor-0 host announces nothing
  for (const auto& [host, text] : {std::pair<FakeRobot*, std::string>{&old, "1.1"}, {&older, "1.0"}}) {
    try {
      pb::host::Controller refused(p, host->info);
      FAIL() << "create should have failed on a " << text << " host";
    } catch (const PluginError& e) {
      EXPECT_EQ(std::string(e.what()),
                f + ": create failed: test_plugin: needs the contact wrenches of ABI 1.2; the host speaks " + text);
    }
  }
  FakeRobot r;
  const char* frames[] = {"foot"};
  r.robot.num_contacts = 1;
  r.robot.contact_frames = frames;
  pb::host::Controller c(p, r.info);
  ThreeJointIo io({0, 0, 0}, {0, 0, 0}, 0.0, {1, 2, 3, 4, 5, 6});
  ASSERT_EQ(c.step(io.state, io.cmd), PB_OK);
  ASSERT_NE(c.telemetryValues(), nullptr);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(c.telemetryValues()[1 + i], io.wrench[static_cast<std::size_t>(i)]) << i;
  io.state.struct_size = offsetof(pb_state, num_contact_wrenches);  // a state as a 1.1 host writes it
  EXPECT_EQ(c.step(io.state, io.cmd), PB_ERROR);
  EXPECT_EQ(c.lastError(), "test_plugin: the state carries no contact wrench per contact frame");
}

TEST(Abi, ResolveByNameAndSearchPath) {
  // Not on the build's plugin folder; found through PUSHBENCH_PLUGIN_PATH.
  ::setenv("PUSHBENCH_PLUGIN_PATH", (std::string("/nonexistent:") + PB_TEST_PLUGIN_DIR).c_str(), 1);
  EXPECT_EQ(pb::host::resolveController("pbtest_good"), testPlugin("good"));
  try {
    pb::host::resolveController("no_such_controller");
    FAIL();
  } catch (const PluginError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("no_such_controller: no controller of that name (searched ", 0), 0u) << m;
    EXPECT_NE(m.find(PB_TEST_PLUGIN_DIR), std::string::npos) << m;
  }
  ::unsetenv("PUSHBENCH_PLUGIN_PATH");
  // The build's plugin folder is compiled in.
  EXPECT_EQ(pb::host::resolveController("joint_pd"), std::string(PB_PLUGIN_DIR) + "/joint_pd.so");
  // Anything with a '/' is a path, made absolute.
  EXPECT_EQ(pb::host::resolveController("./x/y.so"), (std::filesystem::current_path() / "x/y.so").string());
}

TEST(JointPd, TorqueIsThePdLaw) {
  auto p = Plugin::load(std::string(PB_PLUGIN_DIR) + "/joint_pd.so");
  EXPECT_EQ(p->name(), "joint_pd");
  FakeRobot r("kp: {a: 100, b: 50}\nkd: 2\ntarget: {a: 0.5, c: -1}\n");
  Controller c(p, r.info);
  ASSERT_EQ(c.telemetryNames(), (std::vector<std::string>{"pd.err.a", "pd.err.b", "pd.err.c"}));
  ThreeJointIo io({0.1, 0.2, 0.3}, {1.0, -2.0, 0.5});
  const std::vector<double>& tau = io.tau;
  ASSERT_EQ(c.reset(io.state), PB_OK);
  ASSERT_EQ(c.step(io.state, io.cmd), PB_OK);
  // kp: a=100, b=50, c unlisted -> 0; kd = 2 everywhere; target a=0.5, b unlisted -> 0, c=-1.
  EXPECT_DOUBLE_EQ(tau[0], 100 * (0.5 - 0.1) - 2 * 1.0);
  EXPECT_DOUBLE_EQ(tau[1], 50 * (0.0 - 0.2) - 2 * -2.0);
  EXPECT_DOUBLE_EQ(tau[2], 0 * (-1 - 0.3) - 2 * 0.5);
  const double* v = c.telemetryValues();
  ASSERT_NE(v, nullptr);
  EXPECT_DOUBLE_EQ(v[0], 0.4);
  EXPECT_DOUBLE_EQ(v[1], -0.2);
  EXPECT_DOUBLE_EQ(v[2], -1.3);
}

// Each configuration is refused by create() with its one-line message.
template <std::size_t N>
void expectCreateErrors(const std::shared_ptr<Plugin>& p, const std::pair<std::string, std::string> (&cases)[N]) {
  for (const auto& [cfg, msg] : cases) {
    FakeRobot r(cfg);
    try {
      Controller c(p, r.info);
      ADD_FAILURE() << "accepted: " << cfg;
    } catch (const PluginError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(": create failed: " + msg), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
}

TEST(JointPd, BadConfigIsAOneLineCreateError) {
  auto p = Plugin::load(std::string(PB_PLUGIN_DIR) + "/joint_pd.so");
  const std::pair<std::string, std::string> cases[] = {
      {"kp: 1\nkdd: 2\n", "cfg.yaml: kdd: unknown key (allowed: kd, kp, target)"},
      {"kp: {a: 1, zz: 2}\n", "cfg.yaml: kp.zz: no joint 'zz' in the robot"},
      {"kp: -1\n", "cfg.yaml: kp: must be >= 0"},
      {"kd: {b: [1]}\n", "cfg.yaml: kd.b: must be a number"},
      {"kp: [1, 2\n", "cfg.yaml:2: invalid YAML: "},
  };
  expectCreateErrors(p, cases);
}

TEST(JointPd, ExportsOnlyTheEntrySymbol) {
  for (const char* plugin : {"joint_pd", "joint_hold_c"}) {
    const std::string cmd = "nm -D --defined-only " + std::string(PB_PLUGIN_DIR) + "/" + plugin + ".so";
    std::FILE* f = ::popen(cmd.c_str(), "r");
    ASSERT_NE(f, nullptr);
    std::vector<std::string> symbols;
    char line[1024];
    while (std::fgets(line, sizeof line, f)) {
      std::string s(line);
      symbols.push_back(s.substr(s.find_last_of(' ') + 1));
    }
    ASSERT_EQ(::pclose(f), 0) << "nm failed";
    ASSERT_EQ(symbols.size(), 1u) << plugin << ": " << symbols.size() << " exported symbols, first: " << symbols.at(0);
    EXPECT_EQ(symbols[0], "pushbench_controller_entry\n") << plugin;
  }
}

// joint_hold_c, the plain-C example: tau = kp (q0 - q) - kd qd with q0 the state at reset.
TEST(JointHoldC, TorqueHoldsTheResetPose) {
  auto p = Plugin::load(std::string(PB_PLUGIN_DIR) + "/joint_hold_c.so");
  EXPECT_EQ(p->name(), "joint_hold_c");
  FakeRobot r("# hold gains\nkp: 10\nkd: 2   # N m s/rad\n");
  Controller c(p, r.info);
  ASSERT_EQ(c.telemetryNames(), (std::vector<std::string>{"hold.err_max"}));
  ThreeJointIo io({0.1, 0.2, 0.3}, {0, 0, 0});
  std::vector<double>& q = io.q;
  std::vector<double>& qd = io.qd;
  const std::vector<double>& tau = io.tau;
  pb_state& s = io.state;
  ASSERT_EQ(c.reset(s), PB_OK);
  q[0] = 0.2;
  q[1] = 0.1;
  qd[0] = 1.0;
  qd[2] = -1.0;
  ASSERT_EQ(c.step(s, io.cmd), PB_OK);
  EXPECT_DOUBLE_EQ(tau[0], 10 * (0.1 - 0.2) - 2 * 1.0);
  EXPECT_DOUBLE_EQ(tau[1], 10 * (0.2 - 0.1));
  EXPECT_DOUBLE_EQ(tau[2], 2 * 1.0);
  const double* v = c.telemetryValues();
  ASSERT_NE(v, nullptr);
  EXPECT_DOUBLE_EQ(v[0], 0.2 - 0.1);
  // A state of the wrong size is an error of the step, with its reason.
  s.num_joints = 2;
  EXPECT_EQ(c.step(s, io.cmd), PB_ERROR);
  EXPECT_EQ(c.lastError(), "joint_hold_c: step: expected a state of 3 joints");
}

TEST(JointHoldC, AnEmptyConfigurationKeepsTheDefaults) {
  auto p = Plugin::load(std::string(PB_PLUGIN_DIR) + "/joint_hold_c.so");
  for (const std::string cfg : {"", "{}\n", "---\n# nothing\n"}) {
    FakeRobot r(cfg);
    Controller c(p, r.info);
    ThreeJointIo io({0, 0, 0}, {1, 0, 0});
    ASSERT_EQ(c.reset(io.state), PB_OK);
    io.q[1] = -0.01;
    ASSERT_EQ(c.step(io.state, io.cmd), PB_OK);
    EXPECT_DOUBLE_EQ(io.tau[0], -5.0) << cfg;  // kd = 5
    EXPECT_DOUBLE_EQ(io.tau[1], 1.0) << cfg;   // kp = 100
  }
}

TEST(JointHoldC, BadConfigIsAOneLineCreateError) {
  auto p = Plugin::load(std::string(PB_PLUGIN_DIR) + "/joint_hold_c.so");
  const std::pair<std::string, std::string> cases[] = {
      {"kp: 1\nkq: 2\n", "cfg.yaml: kq: unknown key (allowed: kd, kp)"},
      {"kp: -1\n", "cfg.yaml: kp: must be >= 0"},
      {"kd: fast\n", "cfg.yaml: kd: must be a number"},
      {"kd: nan\n", "cfg.yaml: kd: must be a number"},
      {"kp:\n", "cfg.yaml: kp: must be a number"},
      {"kp: 1\nkp: 2\n", "cfg.yaml: kp: given twice"},
      {"kp: 1\n  kd: 2\n", "cfg.yaml: a nested value: joint_hold_c takes only top-level kp and kd"},
  };
  expectCreateErrors(p, cases);
  // Without a file the plugin names its configuration "joint_hold_c config", as the host expects.
  FakeRobot r("kq: 1\n");
  r.info.config_path = "";
  try {
    Controller c(p, r.info);
    ADD_FAILURE() << "accepted kq";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find(": create failed: joint_hold_c config: kq: unknown key"), std::string::npos)
        << e.what();
  }
}

// Minor 2: the host hands over where each key came from (config_origins) and asks
// whether a failed create refused the configuration (config_refused). The plugin's
// message names the origin of the key, or of the nearest key above it, itself.
struct OriginsRobot : FakeRobot {
  std::vector<std::string> keys, places;
  std::vector<const char*> key_ptrs, place_ptrs;
  int32_t refused = 0;
  OriginsRobot(const std::string& cfg, const std::vector<std::pair<std::string, std::string>>& origins) : FakeRobot(cfg) {
    for (const auto& [k, o] : origins) {
      keys.push_back(k);
      places.push_back(o);
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
      key_ptrs.push_back(keys[i].c_str());
      place_ptrs.push_back(places[i].c_str());
    }
    info.num_config_origins = static_cast<uint32_t>(keys.size());
    info.config_origin_keys = key_ptrs.data();
    info.config_origins = place_ptrs.data();
    info.config_refused = &refused;
  }
};

std::string createError(const std::shared_ptr<Plugin>& p, const pb_create_info& info) {
  try {
    Controller c(p, info);
  } catch (const PluginError& e) {
    const std::string m = e.what();
    const std::string lead = p->path() + ": create failed: ";
    return m.rfind(lead, 0) == 0 ? m.substr(lead.size()) : m;
  }
  return "(created)";
}

TEST(Abi, PluginsNameTheOriginOfAKeyAndSayTheConfigurationWasRefused) {
  auto pd = Plugin::load(std::string(PB_PLUGIN_DIR) + "/joint_pd.so");
  auto hold = Plugin::load(std::string(PB_PLUGIN_DIR) + "/joint_hold_c.so");
  {
    OriginsRobot r("kp: {a: 1, zz: 2}\n", {{"kp", "s.yaml:7: controller.kp"}, {"kp.zz", "s.yaml: --set controller.kp.zz"}});
    EXPECT_EQ(createError(pd, r.info), "s.yaml: --set controller.kp.zz: no joint 'zz' in the robot");
    EXPECT_EQ(r.refused, 1);
  }
  {  // no origin of the key itself: the nearest map above it, with the rest of the key
    OriginsRobot r("kp: {a: 1, zz: 2}\n", {{"kp", "base.yaml:3: kp"}});
    EXPECT_EQ(createError(pd, r.info), "base.yaml:3: kp.zz: no joint 'zz' in the robot");
    EXPECT_EQ(r.refused, 1);
  }
  {  // no origin at all: the configuration's file
    OriginsRobot r("kp: {zz: 2}\n", {});
    EXPECT_EQ(createError(pd, r.info), "cfg.yaml: kp.zz: no joint 'zz' in the robot");
    EXPECT_EQ(r.refused, 1);
  }
  {  // the plain-C plugin does the same by hand
    OriginsRobot r("kp: 1\nkq: 2\n", {{"kp", "s.yaml:8: controller.kp"}, {"kq", "s.yaml:9: controller.kq"}});
    EXPECT_EQ(createError(hold, r.info), "s.yaml:9: controller.kq: unknown key (allowed: kd, kp)");
    EXPECT_EQ(r.refused, 1);
  }
  for (const auto& p : {pd, hold}) {
    SCOPED_TRACE(p->name());
    // A minor-1 host's create info ends before the minor-2 fields: neither is read nor written.
    OriginsRobot old("kq: 1\n", {{"kq", "s.yaml:9: controller.kq"}});
    old.info.struct_size = offsetof(pb_create_info, num_config_origins);
    EXPECT_EQ(createError(p, old.info).rfind("cfg.yaml: kq: unknown key", 0), 0u) << createError(p, old.info);
    EXPECT_EQ(old.refused, 0);
    // A create that fails for another reason refuses no configuration.
    OriginsRobot other("", {});
    other.info.robot = nullptr;
    EXPECT_NE(createError(p, other.info), "(created)");
    EXPECT_EQ(other.refused, 0);
  }
}

// The hot path does not allocate: 1000 steps (and telemetry reads) of joint_pd
// make no operator new call, while create() visibly does (so the counter sees
// the plugin's allocations at all).
TEST(JointPd, StepDoesNotAllocate) {
  auto p = Plugin::load(std::string(PB_PLUGIN_DIR) + "/joint_pd.so");
  FakeRobot r("kp: 10\nkd: 1\ntarget: {a: 0.5}\n");
  {
    // The plugin's own create(), called directly: no host allocation in between.
    char err[256];
    const long before_create = g_pb_test_allocations.load();
    pb_controller* raw = p->api().create(&r.info, err, sizeof err);
    ASSERT_NE(raw, nullptr);
    EXPECT_GT(g_pb_test_allocations.load(), before_create);
    p->api().destroy(raw);
  }
  Controller c(p, r.info);
  ThreeJointIo io({0.1, 0.2, 0.3}, {0, 0, 0}, 0.0);
  ASSERT_EQ(c.reset(io.state), PB_OK);
  const long before = g_pb_test_allocations.load();
  double sum = 0;
  for (int k = 0; k < 1000; ++k) {
    io.state.time = k * 1e-3;
    io.q[0] = 0.1 + 1e-4 * k;
    ASSERT_EQ(c.step(io.state, io.cmd), PB_OK);
    sum += c.telemetryValues()[0];
  }
  EXPECT_EQ(g_pb_test_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}
