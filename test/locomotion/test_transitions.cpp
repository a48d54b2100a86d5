// Force-cap ramps and the eq. (39) weight interpolation at their end points.
#include <gtest/gtest.h>

#include <pushbench/locomotion/contact_transition.hpp>

namespace loco = pb::locomotion;

TEST(LocomotionTransitions, CapRampIsLinearFromTheCurrentValue) {
  loco::CapRamp up;
  const double nominal = 1500, ramp = 0.225;
  up.start(1.0, 0.0, nominal, nominal / ramp);
  EXPECT_DOUBLE_EQ(up.value(0.5), 0.0);
  EXPECT_DOUBLE_EQ(up.value(1.0), 0.0);
  EXPECT_NEAR(up.value(1.0 + 0.5 * ramp), 0.5 * nominal, 1e-9);
  EXPECT_NEAR(up.value(1.0 + ramp), nominal, 1e-9);
  EXPECT_DOUBLE_EQ(up.value(5.0), nominal);
  // Interrupted at 40 %: the new ramp starts at 600 N and reaches 0 at the same slope.
  const double cur = up.value(1.0 + 0.4 * ramp);
  EXPECT_NEAR(cur, 600.0, 1e-9);
  loco::CapRamp down;
  down.start(2.0, cur, 0.0, nominal / ramp);
  EXPECT_NEAR(down.value(2.0), 600.0, 1e-9);
  EXPECT_NEAR(down.value(2.0 + 0.4 * ramp), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(down.value(3.0), 0.0);
  loco::CapRamp held;
  held.hold(42.0);
  EXPECT_DOUBLE_EQ(held.value(-1.0), 42.0);
  EXPECT_DOUBLE_EQ(held.value(100.0), 42.0);
}

TEST(LocomotionTransitions, Eq39WeightsAtTheirEndPoints) {
  loco::WeightBlend w;
  w.start(3.0, 100.0, 1e-3, 0.225);  // stance -> swing
  EXPECT_DOUBLE_EQ(w.s(3.0), 0.0);
  EXPECT_DOUBLE_EQ(w.value(3.0), 100.0);
  EXPECT_DOUBLE_EQ(w.s(3.225), 1.0);
  EXPECT_DOUBLE_EQ(w.value(3.225), 1e-3);
  EXPECT_DOUBLE_EQ(w.value(10.0), 1e-3);
  EXPECT_DOUBLE_EQ(w.value(2.0), 100.0);
  // (1 - s) W_old + s W_new with s linear: the middle is the mean, and s rises monotonically.
  EXPECT_NEAR(w.value(3.0 + 0.1125), 0.5 * (100.0 + 1e-3), 1e-9);
  double prev = -1;
  for (double t = 2.9; t < 3.4; t += 0.001) {
    EXPECT_GE(w.s(t), prev);
    prev = w.s(t);
  }
  loco::WeightBlend step;
  step.start(1.0, 5.0, 7.0, 0.0);
  EXPECT_DOUBLE_EQ(step.value(0.999), 5.0);
  EXPECT_DOUBLE_EQ(step.value(1.0), 7.0);
}
