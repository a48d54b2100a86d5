// Valkyrie walking (scenarios/valkyrie_walk.yaml, docs/benchmarks.md "Walking"):
//   BM_WalkTick/{fixed,adaptive,lean} one controller tick while walking (lean: the adaptive
//       controller with robots/valkyrie/wblc_adaptive_lean.yaml, the estimate from the dynamics). The set-up runs the
//       walk once in the ODE world with that controller and records every tick's input;
//       each benchmark iteration replays the recorded inputs through the controller from its
//       reset (the controller is deterministic, so it recomputes exactly the closed loop's
//       ticks) and times each tick of the walk, [start_time, end of plan]. Counters: the
//       median and p99 of those per-tick CPU-thread times, over all iterations.
//       Target (adaptive): median <= 250 us.
//   BM_WalkRealTime/{fixed,adaptive}  the whole closed loop (ODE world + controller, no
//       logging) of the walk, 11.2 s simulated; counters: real-time factor in CPU time
//       (rtf_cpu) and in wall time (rtf_wall), and the mean CPU time per tick of the controller
//       (controller_us) and of the world's step (world_us). Target: rtf >= 2.
#include <benchmark/benchmark.h>
#include <time.h>

#include <adaptive_controller.hpp>
#include <algorithm>
#include <chrono>
#include <vector>

#include "sim_driver.hpp"

namespace {

const std::string kScenario = std::string(PB_SOURCE_DIR) + "/scenarios/valkyrie_walk.yaml";
constexpr double kWalkStart = 2.5;  // walking.start_time of the scenario
constexpr double kPlanEnd = 11.116;  // start + plan with settling (docs/locomotion.md)
constexpr double kDuration = 11.2;

double threadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The `--set` overrides of each configuration benchmarked.
const std::vector<std::string> kPaper = {};
const std::vector<std::string> kLean = {"controller_configs.wblc_adaptive=../robots/valkyrie/wblc_adaptive_lean.yaml"};

template <class Controller, const std::vector<std::string>& Overrides>
const std::vector<pb::wblc::RobotInput>& recordedWalk() {
  static const std::vector<pb::wblc::RobotInput> rec = [] {
    wblc_bench::BasicSimDriver<Controller> sim(kScenario, Overrides);
    std::vector<pb::wblc::RobotInput> r;
    const double dt = sim.sc.physics.control_period;
    const int n = static_cast<int>(kPlanEnd / dt);
    r.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      sim.observe();
      r.push_back(sim.in);
      sim.control();
      sim.actuate();
    }
    return r;
  }();
  return rec;
}

template <class Controller, const std::vector<std::string>& Overrides = kPaper>
void walkTick(benchmark::State& st) {
  const auto& rec = recordedWalk<Controller, Overrides>();
  wblc_bench::BasicSimDriver<Controller> sim(kScenario, Overrides);  // for the controller's context only
  Controller& c = sim.ctrl;
  Eigen::VectorXd tau(c.model().nj);
  std::vector<double> us;
  us.reserve(rec.size() * 8);
  for (auto _ : st) {
    c.reset(rec.front());
    double walking = 0.0;
    for (const auto& in : rec) {
      if (in.time < kWalkStart) {
        c.step(in, tau.data());
        continue;
      }
      const double t0 = threadSeconds();
      c.step(in, tau.data());
      const double dt = threadSeconds() - t0;
      walking += dt;
      us.push_back(1e6 * dt);
    }
    benchmark::DoNotOptimize(tau.data());
    st.SetIterationTime(walking);
  }
  std::sort(us.begin(), us.end());
  st.counters["ticks"] = static_cast<double>(us.size());
  st.counters["median_us"] = us[us.size() / 2];
  st.counters["p99_us"] = us[static_cast<std::size_t>(0.99 * static_cast<double>(us.size()))];
  st.counters["max_us"] = us.back();
}

template <class Controller>
void walkRealTime(benchmark::State& st) {
  double cpu = 0.0, wall = 0.0, sim_time = 0.0, controller = 0.0, world = 0.0;
  long ticks = 0;
  for (auto _ : st) {
    st.PauseTiming();
    wblc_bench::BasicSimDriver<Controller> sim(kScenario);
    const int n = static_cast<int>(kDuration / sim.sc.physics.control_period);
    st.ResumeTiming();
    const double c0 = threadSeconds();
    const auto w0 = std::chrono::steady_clock::now();
    for (int k = 0; k < n; ++k) {
      sim.observe();
      const double a = threadSeconds();
      sim.control();
      const double b = threadSeconds();
      sim.actuate();
      controller += b - a;
      world += threadSeconds() - b;
    }
    cpu += threadSeconds() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    sim_time += kDuration;
    ticks += n;
  }
  st.counters["rtf_cpu"] = sim_time / cpu;
  st.counters["rtf_wall"] = sim_time / wall;
  st.counters["controller_us"] = 1e6 * controller / static_cast<double>(ticks);  // mean CPU per tick
  st.counters["world_us"] = 1e6 * world / static_cast<double>(ticks);
}

void BM_WalkTick_fixed(benchmark::State& s) { walkTick<pb::wblc::WblcController>(s); }
void BM_WalkTick_adaptive(benchmark::State& s) { walkTick<pb::wblc_adaptive::AdaptiveController>(s); }
void BM_WalkTick_lean(benchmark::State& s) { walkTick<pb::wblc_adaptive::AdaptiveController, kLean>(s); }
void BM_WalkRealTime_fixed(benchmark::State& s) { walkRealTime<pb::wblc::WblcController>(s); }
void BM_WalkRealTime_adaptive(benchmark::State& s) { walkRealTime<pb::wblc_adaptive::AdaptiveController>(s); }

}  // namespace

BENCHMARK(BM_WalkTick_fixed)->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WalkTick_adaptive)->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WalkTick_lean)->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WalkRealTime_fixed)->Iterations(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WalkRealTime_adaptive)->Iterations(2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
