// `pushbench campaign CAMPAIGN.yaml` (docs/campaigns.md).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "pushbench/host/batch/campaign.hpp"
#include "pushbench/host/report/campaign_report.hpp"
#include "pushbench/host/util/format.hpp"

namespace pb::cli {

namespace {

struct CampaignArgs {
  std::string file, executor, manifest, out;
  int jobs = 0, chunk = 0;
  long samples = 0;
  long task = -1;
  bool keep_log = false;
};

// The campaign file with the command line's overrides.
pb::host::CampaignSpec specOf(const CampaignArgs& a) {
  pb::host::CampaignSpec spec = pb::host::loadCampaign(a.file);
  if (!a.executor.empty()) {
    if (a.executor != "local" && a.executor != "slurm") throw pb::host::UsageError("--executor must be local or slurm");
    spec.executor.kind = a.executor;
  }
  if (!a.out.empty()) spec.out_dir = a.out;
  if (a.jobs > 0) spec.executor.jobs = a.jobs;
  if (a.chunk > 0) spec.executor.chunk = a.chunk;
  if (a.samples > 0) {
    if (spec.random.empty()) throw pb::host::UsageError("--samples: the campaign has no random axes");
    spec.samples = a.samples;
  }
  return spec;
}

void printPlan(const std::string& file, const pb::host::Campaign& c) {
  std::size_t todo = 0;
  for (const auto& r : c.runs) todo += r.reused ? 0 : 1;
  std::fprintf(stderr, "campaign %s: %zu samples x %zu controllers = %zu runs, %zu to run (%s, %d at once)%s\n",
               file.c_str(), c.samples.size(), c.spec.controllers.size(), c.runs.size(), todo,
               c.spec.executor.kind.c_str(), c.spec.executor.jobs,
               c.removed_stale ? (", " + std::to_string(c.removed_stale) + " stale run folders removed").c_str() : "");
}

// The progress line of a campaign on stderr: rewritten in place on a terminal, a line per run otherwise;
// the ETA counts only the runs this invocation ran.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(const pb::host::Campaign& c) : c_(c), tty_(isatty(STDERR_FILENO)), t0_(std::chrono::steady_clock::now()) {}

  void operator()(const pb::host::CampaignProgress& p) {
    if (first_) first_done_ = p.run ? p.done - 1 : p.done;
    first_ = false;
    if (!p.status.empty() && !p.run) {
      std::fprintf(stderr, "%s%s\n", tty_ ? "\r\033[K" : "", p.status.c_str());
      return;
    }
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const std::size_t fresh = p.done - first_done_;
    const double eta = fresh ? el / static_cast<double>(fresh) * static_cast<double>(p.total - p.done) : NAN;
    if (tty_) {
      std::fprintf(stderr, "\r\033[K[%zu/%zu] falls %zu, failed %zu, elapsed %s, ETA %s", p.done, p.total, p.falls, p.failures,
                   pb::host::formatClock(el).c_str(), pb::host::formatClock(eta).c_str());
      if (p.done == p.total) std::fputc('\n', stderr);
    } else if (p.run) {
      const auto& s = c_.samples[p.run->sample];
      std::fprintf(stderr, "[%zu/%zu] sample %zu %s %s: %s (falls %zu, ETA %s)\n", p.done, p.total, s.index,
                   c_.spec.controllers[p.run->controller].label.c_str(), p.run->hash.c_str(), p.run->outcome.c_str(), p.falls,
                   pb::host::formatClock(eta).c_str());
    }
    std::fflush(stderr);
  }

 private:
  const pb::host::Campaign& c_;
  const bool tty_;
  const std::chrono::steady_clock::time_point t0_;
  std::size_t first_done_ = 0;
  bool first_ = true;
};

// The survival table and the pairwise comparisons on stdout; true if a run failed.
bool printSummary(const pb::host::Campaign& c) {
  const pb::host::CampaignSummary S = pb::host::summarizeCampaign(c);
  std::printf("%-16s %8s %10s %20s %14s\n", "controller", "runs", "survived", "95 % Wilson CI", "median IAE");
  bool failed = false;
  for (const auto& s : S.controllers) {
    const auto ci = pb::host::wilsonInterval(s.survived, s.runs);
    const std::string ci_text = "[" + pb::host::formatNumber(100 * ci.first, "%.1f") + ", " +
                                pb::host::formatNumber(100 * ci.second, "%.1f") + "] %";
    std::printf("%-16s %8ld %10ld %20s %14s\n", s.label.c_str(), s.runs, s.survived, ci_text.c_str(),
                pb::host::formatOrNa(s.iae.empty() ? NAN : s.iae[s.iae.size() / 2]).c_str());
    failed = failed || s.failed > 0;
  }
  for (const auto& p : S.pairs)
    std::printf("%s vs %s: survival only-%s %ld, only-%s %ld (p = %.3g); IAE ratio %s [%s, %s] over %ld pairs (p = %.3g)\n",
                p.b.c_str(), p.a.c_str(), p.a.c_str(), p.only_a, p.b.c_str(), p.only_b, p.survival_p,
                pb::host::formatOrNa(p.iae_ratio.ratio).c_str(), pb::host::formatOrNa(p.iae_ratio.lo).c_str(),
                pb::host::formatOrNa(p.iae_ratio.hi).c_str(), p.iae_ratio.pairs, p.iae_p);
  return failed;
}

int runCampaign(const CampaignArgs& a) {
  if (a.task >= 0) {
    // One Slurm array task (the executor writes these command lines into task.sh).
    if (a.manifest.empty() || a.chunk <= 0) throw pb::host::UsageError("campaign --task needs --manifest and --chunk");
    pb::host::runCampaignTask(a.manifest, a.task, a.chunk, a.jobs > 0 ? a.jobs : 1, a.keep_log);
    return kOk;
  }
  if (a.file.empty()) throw pb::host::UsageError("campaign: missing CAMPAIGN file");
  pb::host::Campaign c = pb::host::planCampaign(specOf(a));
  printPlan(a.file, c);
  pb::host::executeCampaign(c, ProgressPrinter(c));
  pb::host::writeCampaignReport(c);
  const bool failed = printSummary(c);
  std::printf("written: %s/{campaign.csv, campaign.md, *.svg}\n", c.out_dir.c_str());
  return failed ? kFailed : kOk;
}

}  // namespace

namespace {

// CAMPAIGN is optional to the parser only for the Slurm tasks' hidden --task
// form; the usage line shows what a user types.
class CampaignUsage : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App*, std::string name) const override {
    return "Usage: " + name + " CAMPAIGN [OPTIONS]\n";
  }
};

}  // namespace

void registerCampaign(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<CampaignArgs>();
  CLI::App* cmd = app.add_subcommand("campaign", "a robustness campaign: many runs over grid/random axes, resumable, local or Slurm");
  cmd->add_option("CAMPAIGN", a->file, "campaign file (docs/campaigns.md), required");
  cmd->formatter(std::make_shared<CampaignUsage>());
  cmd->add_option("--executor", a->executor, "override executor.kind")->type_name("local|slurm");
  cmd->add_option("-j", a->jobs, "child runs at once (overrides executor.jobs)")->check(CLI::Range(1, 256));
  cmd->add_option("--out", a->out, "output folder (overrides out:)")->type_name("DIR");
  cmd->add_option("--chunk", a->chunk, "slurm: runs per array task (overrides executor.chunk)")->check(CLI::Range(1, 100000));
  cmd->add_option("--samples", a->samples,
                  "random draws per grid point (overrides random.samples; the first N of the seeded sequence)")
      ->check(CLI::Range(1L, 10000000L));
  cmd->add_option("--task", a->task, "run one Slurm array task of --manifest (what task.sh calls)")->group("");
  cmd->add_option("--manifest", a->manifest, "the Slurm manifest (with --task)")->group("");
  cmd->add_flag("--keep-log", a->keep_log, "with --task: keep each run's log (keep: log)")->group("");
  cmd->footer(
      "Runs every sample of the campaign with every controller; a run is named by a hash of its\n"
      "effective scenario and controller configuration, so running the command again resumes\n"
      "(finished runs are kept, folders of runs no longer in the campaign are removed). Writes\n"
      "OUT/campaign.csv, campaign.md, survival_magnitude.svg, survival_direction.svg, iae_cdf.svg.\n"
      "\n"
      "examples:\n"
      "  pushbench campaign scenarios/campaigns/draco2_random_pushes.yaml -j 2\n"
      "  pushbench campaign scenarios/campaigns/draco2_random_pushes.yaml --executor slurm --chunk 20\n"
      "\n"
      "exit codes: 0 every run completed or fell, 1 a run failed, crashed or timed out, 2 bad input");
  cmd->callback([a, &exit_code] { exit_code = runCampaign(*a); });
}

}  // namespace pb::cli
