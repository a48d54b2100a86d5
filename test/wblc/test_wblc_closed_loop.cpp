// The three fixed-gain Draco2 scenarios (stand, swing, push5_stand) through the real host
// (`pushbench run`, ODE world, wblc_fixed.so), judged on its summary.json.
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

Summary run(const std::string& scenario) {
  const std::string out = std::string(PB_RUN_DIR) + "/" + scenario;
  const std::string cmd = std::string("\"") + PB_PUSHBENCH_EXE + "\" run \"" + PB_SOURCE_DIR + "/scenarios/" + scenario +
                          ".yaml\" --controller \"" + PB_WBLC_FIXED_SO + "\" --quiet --out \"" + out + "\"";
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
