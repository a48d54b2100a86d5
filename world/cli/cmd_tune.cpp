// `pushbench tune TUNE.yaml` (docs/tune.md).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "pushbench/host/batch/campaign_stats.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/tune/tune.hpp"

namespace pb::cli {

namespace {

struct TuneArgs {
  std::string file, executor, out;
  int jobs = 0, chunk = 0, budget = 0;
  bool no_final = false;
};

void applyExecutor(const TuneArgs& a, pb::host::CampaignSpec& c) {
  if (!a.executor.empty()) c.executor.kind = a.executor;
  if (a.jobs > 0) c.executor.jobs = a.jobs;
  if (a.chunk > 0) c.executor.chunk = a.chunk;
}

std::string statsText(const pb::host::TuneStats& s) {
  std::string t = "survived " + std::to_string(s.survived) + "/" + std::to_string(s.runs) + ", mean IAE " +
                  pb::host::formatOrNa(s.mean_iae) + ", worst IAE " + pb::host::formatOrNa(s.worst_iae);
  if (s.threshold_runs > 0)
    t += ", largest survived push " + pb::host::formatOrNa(s.threshold) + " (" + std::to_string(s.threshold_runs) + " runs)";
  return t;
}

int runTune(const TuneArgs& a) {
  if (!a.executor.empty() && a.executor != "local" && a.executor != "slurm")
    throw pb::host::UsageError("--executor must be local or slurm");
  pb::host::TuneSpec spec = pb::host::loadTune(a.file);
  applyExecutor(a, spec.training);
  applyExecutor(a, spec.heldout);
  if (!a.out.empty()) spec.out_dir = a.out;
  if (a.budget > 0) spec.budget = a.budget;
  std::fprintf(stderr, "tune %s: %zu parameter(s) of %s, %s (seed %llu), budget %d evaluations (%s, %d at once)\n",
               a.file.c_str(), spec.parameters.size(), spec.controller.c_str(), spec.algorithm.c_str(),
               static_cast<unsigned long long>(spec.seed), spec.budget, spec.training.executor.kind.c_str(),
               spec.training.executor.jobs);
  const bool tty = isatty(STDERR_FILENO);
  // On a terminal, the runs of the evaluation in progress on one line (overwritten).
  pb::host::CampaignCallback on_run;
  if (tty)
    on_run = [](const pb::host::CampaignProgress& p) {
      std::fprintf(stderr, "\r\033[K  runs %zu/%zu, falls %zu", p.done, p.total, p.falls);
      std::fflush(stderr);
    };
  pb::host::CampaignTuneEvaluator evaluator(spec, on_run);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t fresh = 0;
  const pb::host::TuneResult r =
      pb::host::runTune(spec, evaluator, [&](const pb::host::TuneEvaluation& e, const pb::host::TuneResult& so_far) {
        fresh += e.cached ? 0 : 1;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double left = static_cast<double>(spec.budget) - static_cast<double>(e.index + 1);
        const double eta = fresh ? el / static_cast<double>(fresh) * left : NAN;
        const auto& best = so_far.evaluations[so_far.best];
        std::fprintf(stderr, "%s[tune %zu/%d] cost %s (%s)%s; best %s at #%zu; elapsed %s, ETA %s\n", tty ? "\r\033[K" : "",
                     e.index + 1, spec.budget, pb::host::formatOrNa(e.cost).c_str(), statsText(e.stats).c_str(),
                     e.cached ? " cached" : "", pb::host::formatOrNa(best.cost).c_str(), best.index,
                     pb::host::formatClock(el).c_str(), pb::host::formatClock(eta).c_str());
        std::fflush(stderr);
      });
  std::vector<pb::host::TuneComparison> comparisons;
  const pb::host::TuneEvaluation& best = r.evaluations[r.best];
  if (!a.no_final) {
    std::fprintf(stderr, "%sbest (evaluation %zu) against untuned: training set, then held-out set\n", tty ? "\r\033[K" : "",
                 best.index);
    comparisons.push_back(pb::host::compareTuned(spec, spec.training, best, "Training", "training", on_run));
    comparisons.push_back(pb::host::compareTuned(spec, spec.heldout, best, "Held-out", "heldout", on_run));
    if (tty) std::fputs("\r\033[K", stderr);
  }
  pb::host::writeTuneReport(spec, r, comparisons);
  std::printf("%s after %zu evaluations: best cost %s at evaluation %zu:", r.stop.c_str(), r.evaluations.size(),
              pb::host::formatOrNa(best.cost).c_str(), best.index);
  for (const auto& s : best.sets) std::printf(" %s", s.c_str());
  std::printf("\n");
  for (const auto& c : comparisons)
    std::printf("%-9s untuned: %s (cost %s); tuned: %s (cost %s)\n", c.set.c_str(), statsText(c.untuned).c_str(),
                pb::host::formatOrNa(c.untuned_cost).c_str(), statsText(c.tuned).c_str(),
                pb::host::formatOrNa(c.tuned_cost).c_str());
  std::printf("written: %s/{tune.md, tune.csv, convergence.svg, best.yaml}\n", spec.out_dir.c_str());
  return kOk;
}

}  // namespace

void registerTune(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<TuneArgs>();
  CLI::App* cmd = app.add_subcommand("tune", "tune a controller's parameters with NLopt on a training campaign, judged on held-out pushes");
  cmd->add_option("TUNE", a->file, "tune file (docs/tune.md)")->required();
  cmd->add_option("--executor", a->executor, "override the campaign's executor.kind")->type_name("local|slurm");
  cmd->add_option("-j", a->jobs, "child runs at once (overrides executor.jobs)")->check(CLI::Range(1, 256));
  cmd->add_option("--chunk", a->chunk, "slurm: runs per array task (overrides executor.chunk)")->check(CLI::Range(1, 100000));
  cmd->add_option("--out", a->out, "output folder (overrides out:)")->type_name("DIR");
  cmd->add_option("--budget", a->budget, "objective evaluations (overrides budget:)")->check(CLI::Range(1, 100000));
  cmd->add_flag("--no-final", a->no_final, "skip the untuned/tuned comparison on the training and held-out sets");
  cmd->footer(
      "Each objective evaluation is the training campaign with the tuned controller given one\n"
      "parameter vector, in OUT/evals/<id>/; running the command again replays the optimiser from\n"
      "the finished evaluations and continues. Writes OUT/tune.md, tune.csv, convergence.svg,\n"
      "best.yaml, and the comparisons OUT/training/ and OUT/heldout/ (campaign reports).\n"
      "\n"
      "example:\n"
      "  pushbench tune scenarios/tunes/draco2_fixed_gains.yaml -j 2\n"
      "\n"
      "exit codes: 0 done, 2 bad input");
  cmd->callback([a, &exit_code] { exit_code = runTune(*a); });
}

}  // namespace pb::cli
