// The adaptive tick on Draco2 (target: <= 100 us median):
//   BM_Adaptation     pb_adaptation alone: snapshot (FK, CRBA, CoM, A_G, H_G, J_t) + Algorithm 1
//   BM_TickFixed      the wblc_fixed controller's step (pb_wblc)
//   BM_TickAdaptive   the wblc_adaptive controller's step (pb_wblc + Algorithm 1)
//   BM_TickAdaptivePerTick  the same step timed call by call (thread CPU and wall time): median and
//                     p99 as counters, for `law: invariant` with `damping_ratio: nominal` (arg 1)
//                     the paper's law (arg 0), `law: invariant` with `support_weight: on` (arg 2), and
//                     that with `support_scope: foot` and `support_lift: 0.001` (arg 3)
// The adaptive benchmarks take the law as their argument: 0 paper, 1 invariant, 2 coupling, 3 stiffness.
// Standing pose of robot-facts A6 with the contact points on the ground and a
// small base motion, stepping forward in time.
#include <benchmark/benchmark.h>

#include <time.h>

#include <adaptive_controller.hpp>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <pushbench/adaptation/adaptation.hpp>
#include <sstream>

#include <pushbench/sdk/config.hpp>

#include "draco_fixture.hpp"
#include <vector>

namespace {

const std::string kSrc = PB_SOURCE_DIR;
using draco_test::readFile;

pb::wblc::CreateContext context(const std::string& config) {
  pb::wblc::CreateContext ctx;
  ctx.urdf_path = kSrc + "/robots/draco2/draco2.urdf";
  ctx.urdf_text = readFile(ctx.urdf_path);
  ctx.config_path = kSrc + "/robots/draco2/" + config + ".yaml";
  ctx.config_text = pb::config::emit(pb::config::loadComposed(ctx.config_path));  // as the host composes it
  ctx.control_period = 1e-3;
  return ctx;
}

pb::wblc::RobotInput standInput(const pb::model::Model& m) {
  pb::wblc::RobotInput in;
  in.q = m.neutral();
  in.v = Eigen::VectorXd::Zero(m.nv);
  draco_test::placeStanding(m, in);
  in.v[1] = 0.02;  // a slow lateral sway, so the estimate and z terms are non-trivial
  in.v[3] = 0.01;
  return in;
}

const char* const kLaws[] = {"paper", "invariant", "coupling", "stiffness"};

template <class Controller>
void tickBenchmark(benchmark::State& state, const std::string& config, const char* law = nullptr) {
  pb::wblc::CreateContext ctx = context(config);
  if (law) ctx.config_text += std::string("  law: ") + law + "\n";  // the adaptation section is the document's last
  Controller c(ctx);
  pb::wblc::RobotInput in = standInput(c.model());
  c.reset(in);
  Eigen::VectorXd tau(c.model().nj);
  double t = 0.0;
  for (int k = 0; k < 100; ++k) {  // past the first ticks
    in.time = t += 1e-3;
    c.step(in, tau.data());
  }
  for (auto _ : state) {
    in.time = t += 1e-3;
    in.q[1] += 1e-3 * in.v[1];
    c.step(in, tau.data());
    benchmark::DoNotOptimize(tau.data());
  }
}

void BM_TickFixed(benchmark::State& s) { tickBenchmark<pb::wblc::WblcController>(s, "wblc"); }
void BM_TickAdaptive(benchmark::State& s) {
  tickBenchmark<pb::wblc_adaptive::AdaptiveController>(s, "wblc_adaptive", kLaws[s.range(0)]);
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double quantile(std::vector<double>& x, double p) {
  const auto k = static_cast<std::size_t>(p * static_cast<double>(x.size() - 1));
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
  return x[k];
}

void BM_TickAdaptivePerTick(benchmark::State& state) {
  pb::wblc::CreateContext ctx = context("wblc_adaptive");
  if (state.range(0) == 1) {
    ctx.config_text += "  law: invariant\n";
    const std::string key = "damping_ratio: 1.5";
    const auto at = ctx.config_text.find(key);
    if (at == std::string::npos) {
      state.SkipWithError("wblc_adaptive.yaml has no 'damping_ratio: 1.5' to replace");
      return;
    }
    ctx.config_text.replace(at, key.size(), "damping_ratio: nominal");
  } else if (state.range(0) == 2) {
    ctx.config_text += "  law: invariant\n  support_weight: true\n";
  } else if (state.range(0) == 3) {
    ctx.config_text += "  law: invariant\n  support_weight: true\n  support_scope: foot\n  support_lift: 0.001\n";
  }
  pb::wblc_adaptive::AdaptiveController c(ctx);
  pb::wblc::RobotInput in = standInput(c.model());
  c.reset(in);
  Eigen::VectorXd tau(c.model().nj);
  double t = 0.0;
  for (int k = 0; k < 100; ++k) {
    in.time = t += 1e-3;
    c.step(in, tau.data());
  }
  std::vector<double> cpu, wall;
  cpu.reserve(static_cast<std::size_t>(state.max_iterations));
  wall.reserve(static_cast<std::size_t>(state.max_iterations));
  for (auto _ : state) {
    in.time = t += 1e-3;
    in.q[1] += 1e-3 * in.v[1];
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = threadCpuSeconds();
    c.step(in, tau.data());
    const double c1 = threadCpuSeconds();
    const auto w1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(tau.data());
    cpu.push_back(1e6 * (c1 - c0));
    wall.push_back(std::chrono::duration<double, std::micro>(w1 - w0).count());
  }
  state.counters["cpu_median_us"] = quantile(cpu, 0.5);
  state.counters["cpu_p99_us"] = quantile(cpu, 0.99);
  state.counters["wall_median_us"] = quantile(wall, 0.5);
  state.counters["wall_p99_us"] = quantile(wall, 0.99);
}

void BM_Adaptation(benchmark::State& state) {
  const pb::model::Model m = pb::model::buildModelFromUrdfFile(kSrc + "/robots/draco2/draco2.urdf");
  pb::adaptation::Config cfg;
  cfg.zero_eps_d_joints = {"lAnkle", "rAnkle"};
  cfg.law = static_cast<pb::adaptation::Config::Law>(state.range(0));
  const pb::adaptation::AdaptationModel am(m, cfg, 1e-3);
  pb::adaptation::AdaptationData ad(am);
  pb::adaptation::Snapshot s[2] = {pb::adaptation::Snapshot(m, am), pb::adaptation::Snapshot(m, am)};
  pb::wblc::RobotInput in = standInput(m);
  Eigen::VectorXd q_des = in.q;
  q_des.tail(m.nj).array() += 0.01;
  Eigen::Matrix3Xd F(3, 4), P(3, 4);
  F.setZero();
  F.row(2).setConstant(m.total_mass * 9.81 / 4);
  P.setRandom();
  pb::adaptation::PlannedContacts pc{&F, &P, nullptr};
  const Eigen::VectorXd kp = Eigen::VectorXd::Constant(m.nj, 100), kd = Eigen::VectorXd::Constant(m.nj, 20);
  const Eigen::VectorXd kph = Eigen::VectorXd::Constant(m.nj, 150), kdh = Eigen::VectorXd::Constant(m.nj, 10);
  int k = 0;
  for (auto _ : state) {
    in.q[1] += 1e-3 * in.v[1];
    pb::adaptation::evaluateSnapshot(m, am, s[k & 1], in.q, in.v);
    pb::adaptation::adaptGains(m, am, ad, s[(k + 1) & 1], s[k & 1], q_des, pc, kp, kd, kph, kdh);
    benchmark::DoNotOptimize(ad.kd_h.data());
    ++k;
  }
}

}  // namespace

BENCHMARK(BM_Adaptation)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_TickFixed)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_TickAdaptive)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_TickAdaptivePerTick)->DenseRange(0, 3)->Iterations(20000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
