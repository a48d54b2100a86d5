// `pushbench campaign CAMPAIGN.yaml` (docs/campaigns.md): many runs of one
// base scenario, per controller, over grid, list and seeded random axes, with
// repetitions. Every run is named by a stable hash of what it runs (the
// effective scenario and the controller configuration), so a campaign resumes
// after an interruption and never reads a result of something else. This
// module returns data; the CLI prints and campaign_report writes the files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/record/run_record.hpp"
#include "pushbench/host/batch/run_store.hpp"

namespace pb::config {
class Value;
}

namespace pb::host {

// One controller of the campaign: a plugin and its own --set overrides
// (e.g. `controller.adaptation.enabled=false`), so two configurations of one
// plugin can be compared.
struct CampaignController {
  std::string label;              // folder-safe, unique; the csv's `controller`
  std::string plugin;             // name or .so path
  std::vector<std::string> sets;  // KEY=VALUE
};

// One swept scenario key. A grid/list axis has `values`; a random axis draws
// one value per sample from its distribution.
struct CampaignAxis {
  enum class Kind { Values, Uniform, Choice, Push };
  Kind kind = Kind::Values;
  std::string key;                  // dotted scenario path, as --set
  std::vector<std::string> values;  // Values / Choice: YAML texts
  double lo = 0, hi = 0;            // Uniform: [lo, hi); Push: magnitude [N] range
  double dir_lo = 0, dir_hi = 360;  // Push: direction in the xy plane [deg], 0 = +x, 90 = +y
  bool integer = false;             // Uniform: draw integers in [lo, hi]
};

struct CampaignExecutor {
  std::string kind = "local";  // local | slurm
  int jobs = 2;                // local: child runs at once; slurm: child runs at once inside one array task
  int chunk = 10;              // slurm: runs per array task
  std::string partition;       // slurm: "" = the cluster's default
  std::string sbatch = "sbatch";
  std::vector<std::string> sbatch_args;  // extra sbatch arguments
  double poll = 1.0;           // slurm: seconds between squeue polls
};

struct CampaignSpec {
  std::string file;         // the campaign file (messages)
  std::string description;
  std::string scenario;     // base scenario (absolute)
  std::vector<std::string> sets;  // fixed overrides of every run
  std::vector<CampaignController> controllers;
  std::vector<CampaignAxis> grid;    // every combination
  std::vector<CampaignAxis> random;  // one draw per random sample
  long samples = 0;                  // random samples per grid point (0: no random axes)
  uint64_t seed = 1;
  int repetitions = 1;
  std::vector<std::string> repetition_keys;  // integer keys set to repetition index + their base (e.g. sensors.seed)
  std::string magnitude_key;  // axis plotted as "magnitude" (default: the first push axis, else the first axis)
  double timeout = 600;       // [s] wall time per run, then it is killed and recorded as "timeout"
  bool keep_log = false;      // keep: log keeps each run's log; summary (default) runs with log.format: none and removes any log
  CampaignExecutor executor;
  std::string out_dir;        // default runs/campaign-<file stem>
};

// Throws ScenarioError "FILE:LINE: key: problem".
CampaignSpec loadCampaign(const std::string& path);
CampaignSpec parseCampaign(const std::string& text, const std::string& file, const std::string& base_dir);
// A campaign document that is part of another file (a tune file's `campaign:`):
// messages name that file's lines. Throws pb::config::ConfigError.
CampaignSpec parseCampaignDocument(const pb::config::Value& root, const std::string& file, const std::string& base_dir);

// One point of the campaign's parameter space (shared by every controller).
struct CampaignSample {
  std::size_t index = 0;      // row order
  std::size_t point = 0;      // grid point
  long draw = -1;             // random draw within the point (-1: none)
  int repetition = 0;
  std::vector<std::string> values;  // per axis (grid axes, then random axes): the YAML value set
  double magnitude = NAN;           // [N] |force| of the magnitude axis (NaN: none)
  double direction_deg = NAN;       // [deg] in the xy plane of the magnitude axis
  std::vector<std::string> sets;    // every --set of the sample (fixed, axes, repetition keys)
};

// One run: a sample with a controller.
struct CampaignRun {
  std::size_t sample = 0, controller = 0;
  std::string hash;    // 16 hex digits of the effective scenario + controller configuration
  std::string dir;     // OUT/runs/<controller>/<hash>
  std::vector<std::string> args;  // the child's `pushbench run ...` arguments
  std::string outcome;  // completed | fell | failed | crashed | timeout ("" before it ran)
  RunResult result;
  bool reused = false;  // found finished from an earlier invocation
};

struct Campaign {
  CampaignSpec spec;
  std::vector<std::string> axis_keys;  // grid keys then random keys
  std::vector<CampaignSample> samples;
  std::vector<CampaignRun> runs;       // sample-major, controllers in order
  std::string out_dir;
  std::size_t removed_stale = 0;       // run folders of an earlier, different campaign removed
};

// Expands the spec into samples and runs (validating every effective scenario
// and every controller before anything starts), finds finished runs in
// out_dir, and removes run folders that are not part of this campaign.
Campaign planCampaign(const CampaignSpec& spec);

struct CampaignProgress {
  std::size_t done = 0, total = 0, falls = 0, failures = 0;
  const CampaignRun* run = nullptr;  // the run that just finished (nullptr: a status update)
  std::string status;                // executor news ("submitted job 12", "resubmitting 2 tasks")
};
using CampaignCallback = std::function<void(const CampaignProgress&)>;

// Runs every run not yet finished with the spec's executor, then reads every
// run's record. Throws HostError if the executor cannot run (sbatch missing,
// the job array failed twice).
void executeCampaign(Campaign& c, const CampaignCallback& on_progress = {});

// Slurm array task body: runs chunk `task` (lines [task*chunk, (task+1)*chunk))
// of the manifest written by the slurm executor, `jobs` at once, skipping runs
// an earlier attempt finished.
void runCampaignTask(const std::string& manifest, long task, int chunk, int jobs, bool keep_log);

// The outcome of one finished run folder, from its record and the status file
// the executor leaves there; "" if the run has not finished.
std::string readRunOutcome(const std::string& dir, RunResult& result);

}  // namespace pb::host
