// bench_wblc: one full wblc_fixed tick on Draco2 (through the plugin glue, as the
// host calls it), the QP solve alone, and the NLopt SLSQP backend on the same QPs.
// States and QPs come from a closed-loop draco2_stand run (t in [10, 10.5) s, standing).
#include <abi_create_info.hpp>
#include <benchmark/benchmark.h>

#include <memory>

#include "sim_driver.hpp"

#ifndef PB_SOURCE_DIR
#error "PB_SOURCE_DIR must be defined"
#endif

namespace {

struct Recording {
  std::vector<std::vector<double>> q, qd;
  std::vector<pb_state> states;
  std::vector<pb::qp::Problem> problems;
  std::string urdf_text, urdf_path, config_text, config_path;
  std::vector<std::string> joint_names;
};

const Recording& recording() {
  static const Recording rec = [] {
    Recording r;
    wblc_bench::SimDriver sim(std::string(PB_SOURCE_DIR) + "/scenarios/draco2_stand.yaml");
    while (sim.world.time() < 10.0) sim.tick();
    for (int k = 0; k < 500; ++k) {
      sim.tick();
      r.q.push_back(sim.q);
      r.qd.push_back(sim.qd);
      r.states.push_back(sim.state);
      if (k % 5 == 0) r.problems.push_back(sim.ctrl.wblc().dynamicWbc().problem());
    }
    for (std::size_t k = 0; k < r.states.size(); ++k) {
      r.states[k].q = r.q[k].data();
      r.states[k].qd = r.qd[k].data();
    }
    r.urdf_text = sim.world.urdfText();
    r.urdf_path = sim.world.urdfPath();
    r.config_text = sim.sc.configFor("default").text;
    r.config_path = sim.sc.configFor("default").path;
    r.joint_names = sim.world.jointNames();
    return r;
  }();
  return rec;
}

void tickThroughAbi(benchmark::State& st, const char* solver) {
  const Recording& r = recording();
  std::string cfg = r.config_text;
  const auto p = cfg.find("goldfarb_idnani");
  if (p != std::string::npos) cfg.replace(p, 15, solver);
  const pbtest::AbiCreateInfo create_info(r.urdf_text, r.urdf_path, r.joint_names, {}, cfg, r.config_path);
  const pb_controller_api api = pb::wblc::PluginGlue<pb::wblc::WblcController>::table("wblc_fixed", "bench", "");
  char err[256];
  pb_controller* c = api.create(create_info.get(), err, sizeof err);
  if (!c) {
    st.SkipWithError(err);
    return;
  }
  api.reset(c, &r.states[0]);
  std::vector<double> tau(r.joint_names.size());
  pb_command cmd{sizeof(pb_command), static_cast<uint32_t>(tau.size()), tau.data()};
  std::size_t k = 0;
  for (auto _ : st) {
    api.step(c, &r.states[k], &cmd);
    benchmark::DoNotOptimize(tau.data());
    k = (k + 1) % r.states.size();
  }
  api.destroy(c);
}

void solveRecorded(benchmark::State& st, const char* backend) {
  const Recording& r = recording();
  auto solver = pb::qp::makeSolver(backend);
  const pb::qp::Problem& p0 = r.problems[0];
  solver->resize(p0.n(), static_cast<int>(p0.b_eq.size()), static_cast<int>(p0.b_in.size()));
  pb::qp::Result res;
  res.resize(p0.n(), static_cast<int>(p0.b_eq.size()), static_cast<int>(p0.b_in.size()));
  std::size_t k = 0;
  for (auto _ : st) {
    solver->solve(r.problems[k], res);
    benchmark::DoNotOptimize(res.x.data());
    k = (k + 1) % r.problems.size();
  }
  st.counters["n"] = p0.n();
  st.counters["m_eq"] = static_cast<double>(p0.b_eq.size());
  st.counters["m_in"] = static_cast<double>(p0.b_in.size());
}

}  // namespace

static void BM_WblcFixedTick(benchmark::State& st) { tickThroughAbi(st, "goldfarb_idnani"); }
static void BM_WblcFixedTick_NloptSlsqp(benchmark::State& st) { tickThroughAbi(st, "nlopt_slsqp"); }
static void BM_WblcQp_GoldfarbIdnani(benchmark::State& st) { solveRecorded(st, "goldfarb_idnani"); }
static void BM_WblcQp_NloptSlsqp(benchmark::State& st) { solveRecorded(st, "nlopt_slsqp"); }
BENCHMARK(BM_WblcFixedTick)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WblcQp_GoldfarbIdnani)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WblcQp_NloptSlsqp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WblcFixedTick_NloptSlsqp)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
