// The error rule of docs/cli.md, walked over a table of bad inputs: every
// configuration error names where the key came from (FILE:LINE, or
// `--set KEY`), says what was expected, and exits 2. Each row writes its
// files into a fresh folder and runs `pushbench` there.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "scratch.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSrc = PB_SOURCE_DIR;
const std::string kExe = PB_PUSHBENCH;
const pbtest::Scratch kScratch(fs::temp_directory_path(), "pb_cli_errors_");

struct Proc {
  int status;
  std::string out;
};

Proc pushbenchIn(const fs::path& dir, const std::string& args) {
  const fs::path out = dir / "output.txt";
  const std::string cmd = "cd '" + dir.string() + "' && '" + kExe + "' " + args + " > '" + out.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, s.str()};
}

// A hang scenario (joint_pd), a few ticks long; `extra` is appended (a top-level key per line).
std::string hangScenario(const std::string& config, const std::string& extra = "") {
  return "robot: " + kSrc + "/robots/draco2/draco2.urdf\n"  // line 1
         "controller_configs: {joint_pd: " + config + "}\n"  // line 2
         "duration: 0.005\n"                                  // line 3
         "initial: {base_position: [0, 0, 1.1], q: {lAnkle: 1.0, rAnkle: 1.0}}\n"  // line 4
         "harness: {enabled: true, release_time: .inf}\n"     // line 5
         + extra;                                              // line 6 on
}

const std::string kJointPd = kSrc + "/robots/draco2/joint_pd.yaml";
const std::string kWblc = kSrc + "/robots/draco2/wblc.yaml";

// The same few ticks with the WBLC (`run` below with --controller wblc_fixed, or wblc_adaptive): its
// configuration is created, and refused, before the first tick.
std::string wblcScenario(const std::string& config, const std::string& extra = "") {
  return "robot: " + kSrc + "/robots/draco2/draco2.urdf\n"                      // line 1
         "controller_configs: {wblc_fixed: " + config + ", wblc_adaptive: " + config + "}\n"  // line 2
         "duration: 0.005\n"                                                       // line 3
         "initial: {base_position: [0, 0, 1.1], q: {lAnkle: 1.0, rAnkle: 1.0}}\n"  // line 4
         "harness: {enabled: true, release_time: .inf}\n"                          // line 5
         + extra;                                                                   // line 6 on
}

struct Row {
  const char* name;
  std::map<std::string, std::string> files;  // relative path -> content
  std::string args;                          // after `pushbench`, run in the row's folder
  std::vector<std::string> expected;         // each a part of the output
  int exit = 2;
};

// c0.yaml -> c1.yaml -> ... -> c<n>.yaml: n bases below the file named.
std::map<std::string, std::string> baseChain(int n) {
  std::map<std::string, std::string> files{{"s.yaml", hangScenario("c0.yaml")}};
  for (int k = 0; k < n; ++k) files["c" + std::to_string(k) + ".yaml"] = "base: c" + std::to_string(k + 1) + ".yaml\n";
  files["c" + std::to_string(n) + ".yaml"] = "kp: {lKnee: 1}\n";
  return files;
}

std::vector<Row> rows() {
  const std::string run = "run s.yaml --controller joint_pd --out out --quiet ";
  const std::string wblc = "run s.yaml --controller wblc_fixed --out out --quiet ";
  return {
      {"too many bases", baseChain(9), run, {"c8.yaml:1: base: more than 8 bases in a chain"}},
      // Scenario file keys.
      {"unknown scenario key", {{"s.yaml", hangScenario(kJointPd, "physiks: {}\n")}}, run,
       {"s.yaml:6: physiks: unknown key (allowed: "}},
      {"bad scenario value", {{"s.yaml", hangScenario(kJointPd, "physics: {control_period: -1}\n")}}, run,
       {"s.yaml:6: physics.control_period: must be > 0, got -1"}},
      // --set keys of the scenario.
      {"--set of a misspelt section", {{"s.yaml", hangScenario(kJointPd)}}, run + "--set physic.friction=0.5",
       {"s.yaml: --set physic.friction: unknown key (allowed: "}},
      {"--set into a list the scenario lacks", {{"s.yaml", hangScenario(kJointPd)}},
       run + "--set disturbances.0.force=[0,-10,0]",
       {"s.yaml: --set disturbances.0.force: there is no list 'disturbances' (so no element 0)"}},
      {"--set of a bad scenario value", {{"s.yaml", hangScenario(kJointPd)}}, run + "--set duration=-1",
       {"s.yaml: --set duration: must be > 0, got -1"}},
      // --set keys of the controller configuration.
      {"--set of a bad controller value", {{"s.yaml", hangScenario(kJointPd)}}, run + "--set controller.kp.lKnee=abc",
       {"s.yaml: --set controller.kp.lKnee: ", "abc"}},
      {"--set of an unknown controller section", {{"s.yaml", hangScenario(kJointPd)}},
       run + "--set controller.joint_pd.kp.lKnee=200",
       {"s.yaml: --set controller.joint_pd.kp.lKnee: unknown key (allowed: kd, kp, target)"}},
      // The allowed keys of an adaptive configuration include its adaptation section; a fixed one's do not.
      {"unknown key of wblc_adaptive", {}, "run " + kSrc + "/scenarios/draco2_push_stand.yaml --controller wblc_adaptive "
       "--out out --quiet --set duration=0.01 --set controller.qpp.w=1",
       {"draco2_push_stand.yaml: --set controller.qpp.w: unknown key (allowed: adaptation, contacts, ik, "}},
      {"adaptation given to wblc_fixed", {}, "run " + kSrc + "/scenarios/draco2_push_stand.yaml --controller wblc_fixed "
       "--out out --quiet --set duration=0.01 --set controller.adaptation.xi=100",
       {"draco2_push_stand.yaml: --set controller.adaptation.xi: unknown key (allowed: contacts, ik, "}},
      {"--set of a configuration's key as a file", {{"s.yaml", hangScenario(kJointPd)}},
       run + "--set controller_configs.wblc_fixed.qp.kp_h=200",
       {"s.yaml: --set controller_configs.wblc_fixed.qp.kp_h: must be a file path, got a map; a key of one controller's "
        "configuration is --set controller.KEY=VALUE (run), or --set LABEL:controller.KEY=VALUE"}},
      {"unknown key in controller: without a configuration file",
       {{"s.yaml", "robot: " + kSrc + "/robots/draco2/draco2.urdf\nduration: 0.005\n"
                   "initial: {base_position: [0, 0, 1.1], q: {lAnkle: 1.0, rAnkle: 1.0}}\n"
                   "harness: {enabled: true, release_time: .inf}\ncontroller:\n  kp: {lKnee: 1}\n  kpp: 1\n"}},
       run, {"s.yaml:7: controller.kpp: unknown key (allowed: kd, kp, target)"}},
      {"a bad grid point", {{"s.yaml", hangScenario(kJointPd)}}, "sweep s.yaml --controller joint_pd --out out --set duration=0.01,-1",
       {"s.yaml: --set duration: must be > 0, got -1"}},
      // The scenario's `controller:` section.
      {"unknown key in controller:", {{"s.yaml", hangScenario(kJointPd, "controller:\n  kpp: {lKnee: 1}\n")}}, run,
       {"s.yaml:7: controller.kpp: unknown key (allowed: kd, kp, target)"}},
      {"bad value in controller:", {{"s.yaml", hangScenario(kJointPd, "controller:\n  kd: {lKnee: fast}\n")}}, run,
       {"s.yaml:7: controller.kd.lKnee: ", "fast"}},
      {"controller: that is not a map", {{"s.yaml", hangScenario(kJointPd, "controller: [1]\n")}}, run,
       {"s.yaml:6: controller: must be a map, got a list"}},
      // The configuration file and its bases.
      {"bad value in the configuration file", {{"s.yaml", hangScenario("c.yaml")}, {"c.yaml", "kp:\n  lKnee: soft\n"}}, run,
       {"c.yaml:2: kp.lKnee: ", "soft"}},
      {"bad value in a base", {{"s.yaml", hangScenario("c.yaml")}, {"c.yaml", "base: b.yaml\nkd: {lKnee: 1}\n"},
                               {"b.yaml", "# base\nkp: {lKnee: 1, rKnee: soft}\n"}}, run,
       {"b.yaml:2: kp.rKnee: ", "soft"}},
      {"bad value in a base of a base", {{"s.yaml", hangScenario("c.yaml")}, {"c.yaml", "base: b.yaml\n"},
                                         {"b.yaml", "base: a.yaml\n"}, {"a.yaml", "\nkd:\n  rAnkle: []\n"}}, run,
       {"a.yaml:3: kd.rAnkle: "}},
      {"a cycle of bases", {{"s.yaml", hangScenario("c.yaml")}, {"c.yaml", "base: b.yaml\n"}, {"b.yaml", "base: c.yaml\n"}},
       run, {"b.yaml:1: base: '", "c.yaml' is already in this chain of bases (a cycle)"}},
      {"a file that is its own base", {{"s.yaml", hangScenario("c.yaml")}, {"c.yaml", "base: ./c.yaml\n"}}, run,
       {"c.yaml:1: base: '", "is already in this chain of bases (a cycle)"}},
      {"a missing base", {{"s.yaml", hangScenario("c.yaml")}, {"c.yaml", "kp: {}\nbase: none.yaml\n"}}, run,
       {"c.yaml:2: base: cannot read '"}},
      {"a missing configuration file", {{"s.yaml", hangScenario("none.yaml")}}, run,
       {"s.yaml:2: controller_configs.joint_pd: cannot read '"}},
      // The WBLC checks its configuration against the model after reading it; the place it names is the
      // origin the host handed over, whichever layer set the key.
      {"a WBLC key the model lacks, in the configuration file",
       {{"s.yaml", wblcScenario("c.yaml")}, {"c.yaml", "base: " + kSrc + "/robots/draco2/wblc.yaml\njoint_pd:\n  kd: {default: 20, lFoo: 1}\n"}},
       wblc, {"c.yaml:3: joint_pd.kd.lFoo: not a joint of the model"}},
      {"a WBLC key the model lacks, in a base", {{"s.yaml", wblcScenario("c.yaml")}, {"c.yaml", "base: b.yaml\nqp: {kp_h: 150}\n"},
                                                 {"b.yaml", "base: " + kSrc + "/robots/draco2/wblc.yaml\n# below\njoint_pd: {kp: {default: 100, rFoo: 1}}\n"}},
       wblc, {"b.yaml:3: joint_pd.kp.rFoo: not a joint of the model"}},
      {"a WBLC key the model lacks, in controller:", {{"s.yaml", wblcScenario(kWblc, "controller:\n  joint_pd: {kd: {default: 1, lFoo: 2}}\n")}},
       wblc, {"s.yaml:7: controller.joint_pd.kd.lFoo: not a joint of the model"}},
      {"a WBLC key the model lacks, by --set", {{"s.yaml", wblcScenario(kWblc)}}, wblc + "--set 'controller.joint_pd.kd={default: 1, lFoo: 2}'",
       {"s.yaml: --set controller.joint_pd.kd.lFoo: not a joint of the model"}},
      {"a WBLC contact frame the model lacks, in the configuration file",
       {{"s.yaml", wblcScenario("c.yaml")},
        {"c.yaml", "base: " + kSrc + "/robots/draco2/wblc.yaml\ncontacts:\n  list:\n    - {frame: lFootFront}\n    - {frame: nowhere}\n"}},
       wblc, {"c.yaml:5: contacts.list.1.frame: 'nowhere' is not a frame of the model"}},
      {"an adaptation frame the model lacks, by --set", {{"s.yaml", wblcScenario(kSrc + "/robots/draco2/wblc_adaptive.yaml")}},
       "run s.yaml --controller wblc_adaptive --out out --quiet --set controller.adaptation.disturbance_frame=nowhere",
       {"s.yaml: --set controller.adaptation.disturbance_frame: no frame 'nowhere' in the model"}},
      {"an adaptation key in a base", {{"s.yaml", wblcScenario("c.yaml")}, {"c.yaml", "base: b.yaml\n"},
                                       {"b.yaml", "base: " + kSrc + "/robots/draco2/wblc_adaptive.yaml\nadaptation:\n  xi: -1\n"}},
       "run s.yaml --controller wblc_adaptive --out out --quiet", {"b.yaml:3: adaptation.xi: must be "}},
      // Batch commands: labels and per-controller --set.
      {"--set of a label no controller has", {{"s.yaml", hangScenario(kJointPd)}},
       "compare s.yaml --controller joint_pd@a --out out --set b:duration=1",
       {"--set b:duration: no controller is labelled 'b' (labels: a; "}},
      {"a label given twice", {{"s.yaml", hangScenario(kJointPd)}},
       "compare s.yaml --controller joint_pd@a --controller joint_pd@a --out out",
       {"--controller joint_pd@a: label 'a' given twice"}},
      {"a bad label", {{"s.yaml", hangScenario(kJointPd)}}, "compare s.yaml --controller 'joint_pd@a b' --out out",
       {"--controller joint_pd@a b: a label must be letters, digits, '_' and '-', got 'a b'"}},
      {"a bad per-controller value", {{"s.yaml", hangScenario(kJointPd)}},
       "compare s.yaml --controller joint_pd@a --out out --set a:duration=-1", {"s.yaml: --set duration: must be > 0, got -1"}},
      {"a controller's configuration refused in a compare", {{"s.yaml", hangScenario(kJointPd)}},
       "compare s.yaml --controller joint_pd --controller joint_pd@soft --out out --set soft:controller.kp.lKnee=abc",
       {"s.yaml: --set controller.kp.lKnee: "}},
      {"a per-controller sweep axis", {{"s.yaml", hangScenario(kJointPd)}},
       "sweep s.yaml --controller joint_pd@a --out out --set a:duration=0.01,0.02 --set harness.stiffness=100,200",
       {"--set a:duration: a controller's own --set takes one value"}},
      {"a per-controller value of a swept key", {{"s.yaml", hangScenario(kJointPd)}},
       "sweep s.yaml --controller joint_pd@a --out out --set a:duration=0.01 --set duration=0.01,0.02",
       {"--set a:duration: duration is swept; a controller's own --set may not fix it"}},
  };
}

}  // namespace

TEST(CliErrors, EveryConfigurationErrorNamesItsOriginAndExits2) {
  int i = 0;
  for (const Row& row : rows()) {
    SCOPED_TRACE(row.name);
    const fs::path dir = kScratch.fresh("row" + std::to_string(i++));
    fs::create_directories(dir);
    for (const auto& [file, text] : row.files) std::ofstream(dir / file) << text;
    const Proc p = pushbenchIn(dir, row.args);
    EXPECT_EQ(p.status, row.exit) << "pushbench " << row.args << "\n" << p.out;
    for (const auto& part : row.expected) EXPECT_NE(p.out.find(part), std::string::npos) << "expected: " << part << "\ngot: " << p.out;
  }
}

// A configuration whose base has a base: three files compose, the nearest winning.
TEST(CliErrors, ABaseMayHaveABase) {
  {
    // Eight bases are allowed.
    const fs::path dir = kScratch.fresh("eight_bases");
    fs::create_directories(dir);
    for (const auto& [file, text] : baseChain(8)) std::ofstream(dir / file) << text;
    const Proc p = pushbenchIn(dir, "run s.yaml --controller joint_pd --out out --quiet");
    EXPECT_EQ(p.status, 0) << p.out;
  }
  const fs::path dir = kScratch.fresh("bases");
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << hangScenario("c.yaml");
  std::ofstream(dir / "c.yaml") << "base: b.yaml\nkp: {lKnee: 333}\n";
  std::ofstream(dir / "b.yaml") << "base: " + kJointPd + "\nkp: {lKnee: 222, rKnee: 111}\n";
  const Proc p = pushbenchIn(dir, "run s.yaml --controller joint_pd --out out --quiet");
  ASSERT_EQ(p.status, 0) << p.out;
  std::ifstream in(dir / "out" / "controller.yaml");
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  EXPECT_NE(text.find("lKnee: 333"), std::string::npos) << text;
  EXPECT_NE(text.find("rKnee: 111"), std::string::npos) << text;
  EXPECT_NE(text.find("lAnkle: 50"), std::string::npos) << text;  // from joint_pd.yaml, two bases down
  EXPECT_EQ(text.find("base"), std::string::npos) << text;
}
