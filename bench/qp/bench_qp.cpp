// bench_qp: both QP backends on WBLC-shaped problems (test/qp/random_qp.hpp):
//   Draco2-sized:   n = 16 + 12 + 12 = 40, m_eq = 6 + 12, m_in = 4 x 6 + 2 x 10 = 44
//   Valkyrie-sized: n = 34 + 12 + 12 = 58, m_eq = 6 + 12, m_in = 2 x 18 + 2 x 28 = 92
// dense random problems of the Draco2 size, and the QPs recorded from WBLC
// runs in test/qp/data/wblc_*.qp (if any). Each benchmark cycles through
// 32 problems; counters: p50_us / p90_us = median / 90th percentile of the
// single-solve times, iters = mean iterations per solve (GI: adds + drops,
// SLSQP: function evaluations), drops = mean GI drops per solve.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include "pushbench/qp/goldfarb_idnani.hpp"
#include "pushbench/qp/nlopt_slsqp.hpp"
#include "random_qp.hpp"

namespace {

using namespace pb::qp;

enum class Kind { Draco2, Valkyrie, DenseRandom, Recorded };

std::vector<Problem> problems(Kind kind) {
  std::vector<Problem> ps;
  if (kind == Kind::Recorded) {  // test/qp/data/wblc_*.qp, recorded from closed-loop WBLC runs
    std::vector<std::string> files;
    if (std::filesystem::is_directory(PB_QP_DATA_DIR))
      for (const auto& e : std::filesystem::directory_iterator(PB_QP_DATA_DIR))
        if (e.path().extension() == ".qp" && e.path().filename().string().rfind("wblc_", 0) == 0)
          files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) ps.push_back(loadProblem(f));
    return ps;
  }
  for (unsigned seed = 1; seed <= 32; ++seed) {
    switch (kind) {
      case Kind::Draco2: ps.push_back(testing::draco2Like(seed)); break;
      case Kind::Valkyrie: ps.push_back(testing::valkyrieLike(seed)); break;
      case Kind::DenseRandom: ps.push_back(testing::randomFeasible(40, 18, 44, seed)); break;
      case Kind::Recorded: break;  // handled above
    }
  }
  return ps;
}

template <class SolverT>
void run(benchmark::State& state, Kind kind) {
  const std::vector<Problem> ps = problems(kind);
  if (ps.empty()) {
    state.SkipWithError("no recorded problems (test/qp/data/wblc_*.qp)");
    return;
  }
  SolverT solver;
  solver.resize(ps[0].n(), static_cast<int>(ps[0].b_eq.size()), static_cast<int>(ps[0].b_in.size()));
  Result r;
  r.resize(ps[0].n(), static_cast<int>(ps[0].b_eq.size()), static_cast<int>(ps[0].b_in.size()));
  std::vector<double> times;
  times.reserve(1 << 16);
  std::size_t i = 0;
  long iterations = 0, failures = 0, drops = 0;
  for (auto _ : state) {
    const Problem& p = ps[i++ % ps.size()];
    const auto t0 = std::chrono::steady_clock::now();
    const Status s = solver.solve(p, r);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.x.data());
    if (times.size() < times.capacity())
      times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    iterations += r.iterations;
    if constexpr (std::is_same_v<SolverT, GoldfarbIdnaniSolver>) drops += solver.dropped();
    failures += s != Status::Optimal;
  }
  std::sort(times.begin(), times.end());
  if (!times.empty()) {
    state.counters["p50_us"] = times[times.size() / 2];
    state.counters["p90_us"] = times[times.size() * 9 / 10];
  }
  state.counters["iters"] = static_cast<double>(iterations) / std::max<double>(1, i);
  state.counters["failures"] = static_cast<double>(failures);
  if constexpr (std::is_same_v<SolverT, GoldfarbIdnaniSolver>)
    state.counters["drops"] = static_cast<double>(drops) / std::max<double>(1, i);
}

void BM_GoldfarbIdnani_Draco2(benchmark::State& s) { run<GoldfarbIdnaniSolver>(s, Kind::Draco2); }
void BM_GoldfarbIdnani_Valkyrie(benchmark::State& s) { run<GoldfarbIdnaniSolver>(s, Kind::Valkyrie); }
void BM_GoldfarbIdnani_Dense40(benchmark::State& s) { run<GoldfarbIdnaniSolver>(s, Kind::DenseRandom); }
void BM_GoldfarbIdnani_Recorded(benchmark::State& s) { run<GoldfarbIdnaniSolver>(s, Kind::Recorded); }
void BM_NloptSlsqp_Recorded(benchmark::State& s) { run<NloptSlsqpSolver>(s, Kind::Recorded); }
void BM_NloptSlsqp_Draco2(benchmark::State& s) { run<NloptSlsqpSolver>(s, Kind::Draco2); }
void BM_NloptSlsqp_Valkyrie(benchmark::State& s) { run<NloptSlsqpSolver>(s, Kind::Valkyrie); }
void BM_NloptSlsqp_Dense40(benchmark::State& s) { run<NloptSlsqpSolver>(s, Kind::DenseRandom); }

BENCHMARK(BM_GoldfarbIdnani_Draco2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GoldfarbIdnani_Valkyrie)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GoldfarbIdnani_Dense40)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GoldfarbIdnani_Recorded)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptSlsqp_Recorded)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptSlsqp_Draco2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptSlsqp_Valkyrie)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptSlsqp_Dense40)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
