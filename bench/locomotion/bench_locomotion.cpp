// The walking generator (docs/locomotion.md, "Timing"):
//   BM_WalkingTick   one update() of a 5-step walk tracked perfectly, averaged over
//                    the whole walk (stand, transfers with their replans, swings)
//   BM_DcmReplan     one DcmPlanner::plan() of the full 5-step + square-up plan
//   BM_DcmQuery      DCM and CoM reference at one time of that plan
#include <benchmark/benchmark.h>

#include <pushbench/locomotion/locomotion.hpp>

namespace loco = pb::locomotion;

namespace {

loco::WalkingInput standing() { return loco::standingInput(Eigen::Vector3d::Zero(), 0.0, 0.27, 1.015); }

void BM_WalkingTick(benchmark::State& state) {
  loco::WalkingConfig cfg;
  cfg.start_time = 0.1;
  cfg.stand_time = 0.1;
  loco::WalkingGenerator gen(cfg);
  const long ticks = 9000;  // 9 s: the whole walk
  long k = 0;
  loco::WalkingInput in = standing();
  gen.update(in);
  for (auto _ : state) {
    if (++k > ticks) {
      k = 0;
      gen.reset();
      in = standing();
    } else {
      in = loco::trackedInput(1e-3 * static_cast<double>(k), gen.reference());
    }
    benchmark::DoNotOptimize(gen.update(in));
  }
}
BENCHMARK(BM_WalkingTick);

struct FullPlan {
  loco::DcmPlanner planner{8};
  Eigen::Vector3d vrps[7];
  loco::DcmTiming timing;
  FullPlan() {
    const double dz = 1.015;
    vrps[0] = Eigen::Vector3d(0, -0.135, dz);
    for (int k = 1; k <= 5; ++k) vrps[k] = Eigen::Vector3d(0.1 * k, k % 2 ? 0.135 : -0.135, dz);
    vrps[6] = Eigen::Vector3d(0.5, 0, dz);
    timing.settle = 0.741;
    plan();
  }
  void plan() {
    planner.plan(timing, Eigen::Vector3d(0, 0, 1.015), Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1.015), 0.0, vrps, 7);
  }
};

void BM_DcmReplan(benchmark::State& state) {
  FullPlan p;
  for (auto _ : state) {
    p.plan();
    benchmark::DoNotOptimize(p.planner.endOfStep(0));
  }
}
BENCHMARK(BM_DcmReplan);

void BM_DcmQuery(benchmark::State& state) {
  FullPlan p;
  loco::DcmState x;
  loco::ComState c;
  double t = 0;
  for (auto _ : state) {
    t += 1e-3;
    if (t > 8.6) t = 0;
    p.planner.dcm(t, x);
    p.planner.com(t, c);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_DcmQuery);

}  // namespace

BENCHMARK_MAIN();
