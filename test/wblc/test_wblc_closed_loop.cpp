// Closed loop through the real host (`pushbench run`, ODE world): the Draco2
// standing scenarios with wblc_fixed.so, and Valkyrie standing with both WBLC
// plugins, each judged on its summary.json.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#ifndef PB_PUSHBENCH_EXE
#error "PB_PUSHBENCH_EXE, PB_WBLC_FIXED_SO, PB_SOURCE_DIR and PB_RUN_DIR must be defined"
#endif

namespace {

struct Summary {
  std::string text;
  std::string outcome() const {
    const std::string key = "\"outcome\": \"";
    const auto p = text.find(key);
    if (p == std::string::npos) return "";
    return text.substr(p + key.size(), text.find('"', p + key.size()) - p - key.size());
  }
  // The first number after "key": (nested keys are unique in the summary).
  double number(const std::string& key) const {
    const auto p = text.find("\"" + key + "\":");
    if (p == std::string::npos) return -1.0;
    return std::strtod(text.c_str() + p + key.size() + 3, nullptr);
  }
};

// `args`: extra command-line arguments (--set ...); `tag` names the run folder.
Summary run(const std::string& scenario, const std::string& args = "", const std::string& tag = "",
            const std::string& controller = PB_WBLC_FIXED_SO) {
  const std::string out = std::string(PB_RUN_DIR) + "/" + scenario + tag;
  const std::string cmd = std::string("\"") + PB_PUSHBENCH_EXE + "\" run \"" + PB_SOURCE_DIR + "/scenarios/" + scenario +
                          ".yaml\" --controller \"" + controller + "\" --quiet --out \"" + out + "\" " + args;
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  std::ifstream f(out + "/summary.json");
  std::stringstream s;
  s << f.rdbuf();
  Summary r{s.str()};
  EXPECT_FALSE(r.text.empty()) << "no summary.json in " << out;
  return r;
}

}  // namespace

TEST(WblcClosedLoop, Draco2StandHoldsTheCom) {
  const Summary s = run("draco2_stand");
  EXPECT_EQ(s.outcome(), "completed");  // no fall over the 40 s
  EXPECT_DOUBLE_EQ(s.number("end_time"), 40.0);
  const double rms = s.number("com_error_rms");  // over [20, 40] s
  EXPECT_GE(rms, 0.0);
  EXPECT_LE(rms, 0.005);
  std::cout << "draco2_stand: CoM error RMS " << rms << " m, tick median " << s.number("controller_tick_median_us")
            << " us\n";
}

TEST(WblcClosedLoop, Draco2SwingTracksTheSinusoid) {
  const Summary s = run("draco2_swing");
  EXPECT_EQ(s.outcome(), "completed");
  const double rms = s.number("com_error_rms");  // over [10, 32] s
  EXPECT_GE(rms, 0.0);
  EXPECT_LE(rms, 0.010);
  std::cout << "draco2_swing: CoM tracking RMS " << rms << " m\n";
}

TEST(WblcClosedLoop, Draco2StandsThroughAFiveNewtonPush) {
  const Summary s = run("draco2_push5_stand");
  EXPECT_EQ(s.outcome(), "completed");
  EXPECT_DOUBLE_EQ(s.number("end_time"), 20.0);
  std::cout << "draco2_push5_stand: IAE " << s.number("iae") << " m s, peak CoM deviation "
            << s.number("peak_com_deviation") << " m\n";
}

// The `paper` configuration (eq. 4 as printed, the reference's Draco QP weights) is
// as compliant as the paper's fixed Draco (83.5 mm under -12 N, Section 4.1.1); the
// `stiff` one is not. Shortened timeline: release at 2.5 s, stand-up over 2 s, a
// static -12 N on the pelvis over [5.5, 8.5] s (the deflection has settled by then).
TEST(WblcClosedLoop, Draco2PaperConfigYieldsLikeThePaperUnderTwelveNewtons) {
  const std::string shorter =
      "--set harness.release_time=2.5 --set controller.reference.com.move.start=2.5 "
      "--set controller.reference.com.move.duration=2 --set disturbances.0.start=5.5 "
      "--set disturbances.0.duration=3 --set 'metrics.window=[5.5,8.5]' --set duration=8.5";
  const Summary paper = run("draco2_push_stand", shorter + " --set controller_config=../robots/draco2/paper/wblc.yaml", "_paper");
  EXPECT_EQ(paper.outcome(), "completed");
  EXPECT_GE(paper.number("d_max_com"), 0.070);
  EXPECT_LE(paper.number("d_max_com"), 0.095);
  const Summary stiff = run("draco2_push_stand", shorter + " --set controller_config=../robots/draco2/wblc.yaml", "_stiff");
  EXPECT_EQ(stiff.outcome(), "completed");
  EXPECT_LT(stiff.number("d_max_com"), 0.02);
  std::cout << "-12 N static deflection: paper " << paper.number("d_max_com") << " m, stiff " << stiff.number("d_max_com")
            << " m\n";
}

// Valkyrie stands without any joint at its effort limit. 4 s are enough: the
// ForearmYaw damping instability this guards against (docs/wblc.md) saturates
// the joint within 10 ms, and by 3 s the harness is off and the CoM move done.
void valkyrieStands(const std::string& controller, const std::string& tag) {
  const Summary s = run("valkyrie_stand", "--set duration=4 --set 'metrics.window=[2,4]' --set 'metrics.rms_window=[3,4]'",
                        tag, controller);
  EXPECT_EQ(s.outcome(), "completed");
  EXPECT_DOUBLE_EQ(s.number("end_time"), 4.0);
  EXPECT_EQ(s.number("clamps_total"), 0.0);  // no command reached an effort limit, any tick
  const double rms = s.number("com_error_rms");  // over [3, 4] s
  EXPECT_GE(rms, 0.0);
  EXPECT_LE(rms, 0.002);
  std::cout << "valkyrie_stand (" << tag << "): CoM error RMS " << rms << " m, d_max " << s.number("d_max_com")
            << " m, tick median " << s.number("controller_tick_median_us") << " us\n";
}

TEST(WblcClosedLoop, ValkyrieStandsFixed) { valkyrieStands(PB_WBLC_FIXED_SO, "-fixed"); }

#ifdef PB_WBLC_ADAPTIVE_SO
TEST(WblcClosedLoop, ValkyrieStandsAdaptive) { valkyrieStands(PB_WBLC_ADAPTIVE_SO, "-adaptive"); }
#endif
