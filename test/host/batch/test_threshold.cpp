// The threshold bisection against synthetic outcome functions with known thresholds.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "pushbench/host/batch/threshold.hpp"

using pb::host::ThresholdResult;
using pb::host::ThresholdSearch;

namespace {
// Drive a search to the end with `k` runs per round; returns the number of runs.
int drive(ThresholdSearch& s, int k, const std::function<bool(double)>& survives) {
  int n = 0;
  for (int guard = 0; !s.done() && guard < 1000; ++guard) {
    const auto batch = s.propose(k);
    EXPECT_FALSE(batch.empty());
    for (double a : batch) {
      s.record(a, survives(a));
      ++n;
    }
  }
  EXPECT_TRUE(s.done());
  return n;
}
}  // namespace

TEST(Threshold, BisectionBracketsAStepToTheTolerance) {
  for (double T : {0.7, 13.0, 37.3, 99.9}) {
    ThresholdSearch s(0.0, 100.0, 0.5);
    const int n = drive(s, 1, [&](double a) { return a <= T; });
    const ThresholdResult r = s.result();
    EXPECT_LE(r.survived, T);
    EXPECT_GT(r.fell, T);
    EXPECT_LE(r.fell - r.survived, 0.5);
    EXPECT_FALSE(r.reached_max || r.non_monotonic);
    // 1 run at max, then halving 100 down to <= 0.5: 8 bisections.
    EXPECT_EQ(n, 9) << "T = " << T;
    EXPECT_EQ(static_cast<int>(s.runs().size()), n);  // every run kept
  }
}

TEST(Threshold, SeveralPointsPerRoundNeedFewerRounds) {
  const double T = 46.2;
  ThresholdSearch s(0.0, 100.0, 0.5);
  int rounds = 0;
  while (!s.done()) {
    for (double a : s.propose(2)) s.record(a, a <= T);
    ++rounds;
  }
  const ThresholdResult r = s.result();
  EXPECT_LE(r.survived, T);
  EXPECT_GT(r.fell, T);
  EXPECT_LE(r.fell - r.survived, 0.5);
  EXPECT_LT(rounds, 8);  // trisection: ~log3(200) rounds instead of 9
}

TEST(Threshold, MaxSurvivedStopsAtOnce) {
  ThresholdSearch s(0.0, 60.0, 0.5);
  EXPECT_EQ(drive(s, 1, [](double) { return true; }), 1);
  const ThresholdResult r = s.result();
  EXPECT_TRUE(r.reached_max);
  EXPECT_EQ(r.survived, 60.0);
  EXPECT_TRUE(std::isinf(r.fell));
}

TEST(Threshold, EverythingFallsGivesTheMinimum) {
  ThresholdSearch s(10.0, 20.0, 0.5);
  drive(s, 1, [](double) { return false; });
  const ThresholdResult r = s.result();
  EXPECT_EQ(r.survived, 10.0);  // assumed, never run
  EXPECT_LE(r.fell - 10.0, 0.5);
}

TEST(Threshold, NonMonotonicOutcomeIsReportedNotHidden) {
  // Falls only inside a band [40, 60]: max (100) survives, the midpoint (50) falls.
  ThresholdSearch s(0.0, 100.0, 0.5);
  const auto falls_in_band = [](double a) { return !(a >= 40.0 && a <= 60.0); };
  drive(s, 2, falls_in_band);
  ThresholdResult r = s.result();
  EXPECT_TRUE(r.non_monotonic);
  EXPECT_FALSE(r.reached_max);
  ASSERT_EQ(r.contradictions.size(), 1u);
  EXPECT_EQ(r.contradictions[0].amplitude, 100.0);
  EXPECT_LE(r.survived, 40.0);  // the conservative threshold: below the first fall
  EXPECT_GE(r.fell, 40.0);
  EXPECT_LE(r.fell - r.survived, 0.5);

  // A run recorded from outside the proposals can contradict a converged search.
  ThresholdSearch t(0.0, 100.0, 0.5);
  drive(t, 1, [](double a) { return a <= 30.0; });
  EXPECT_FALSE(t.result().non_monotonic);
  t.record(70.0, true);
  EXPECT_TRUE(t.result().non_monotonic);
  EXPECT_LE(t.result().survived, 30.0);
}

TEST(Threshold, BadArgumentsThrow) {
  EXPECT_THROW(ThresholdSearch(5.0, 5.0, 0.5), std::invalid_argument);
  EXPECT_THROW(ThresholdSearch(0.0, 10.0, 0.0), std::invalid_argument);
  EXPECT_THROW(ThresholdSearch(0.0, NAN, 0.5), std::invalid_argument);
  ThresholdSearch s(0.0, 10.0, 0.5);
  EXPECT_THROW(s.record(NAN, true), std::invalid_argument);
}
