// The record of one run, and its one serialised form: summary.json.
//
// `to_json` / `from_json` are the only place the summary.json keys are spelled
// (docs/cli.md shows the layout); `pushbench compare`/`sweep` read a child's
// run back through `readRunRecord`, and scripts/results_report.py reads the
// same keys. `kRunRecordSchemaVersion` grows whenever a key is renamed or
// removed, so readers can refuse a file they do not understand.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "pushbench/host/record/metrics.hpp"
#include "pushbench/host/record/walking_metrics.hpp"

namespace pb::host {

constexpr int kRunRecordSchemaVersion = 2;

// What a run ended as. "crashed" is only ever written by the parent of a child
// run (compare/sweep) that died from a signal.
namespace outcome {
constexpr const char* kCompleted = "completed";
constexpr const char* kFell = "fell";
constexpr const char* kFailed = "failed";
constexpr const char* kCrashed = "crashed";
}  // namespace outcome

// The parts of the scenario a record carries, so that it reads alone.
struct RunScenarioInfo {
  std::string name, file, robot;
  double duration = NAN;        // [s]
  double control_period = NAN;  // [s]
  MetricsSettings metrics;      // the windows the metrics were computed over
};

// The limits a run ran under (docs/reliability.md); NaN / 0: none.
struct AppliedLimits {
  double wall_clock_s = NAN;  // [s] the run is stopped and failed beyond this
  double tick_s = NAN;        // [s] a controller step longer than this is counted and warned about
  double hang_s = NAN;        // [s] a controller call that has not returned after this long fails the run
  double memory_mib = NAN;    // [MiB] address-space limit of the run process (NaN: none)
};

struct RunResult {
  std::string run_id;  // unique per run; compare/sweep only read back a record carrying the id they gave
  RunScenarioInfo scenario;
  std::string outcome;     // outcome::k*
  std::string reason;      // why it fell, failed or crashed ("" if completed)
  double end_time = NAN;   // [s] simulation time the run stopped (NaN: unknown, it did not finish)
  double fall_time = NAN;  // [s] first fall detection (also when end_on_fall is false)
  std::string out_dir;     // not serialised: where the record is
  bool bad_config = false; // not serialised: failed because the plugin refused its configuration (bad input, exit 2)
  std::string controller_name, controller_version, controller_file;
  long ticks = 0;
  double tick_median_us = NAN, tick_p99_us = NAN, tick_max_us = NAN, real_time_factor = NAN;
  std::vector<std::string> joint_names;
  std::vector<long> clamps;  // per joint: ticks whose torque was clamped
  long solver_messages = 0;  // ODE warnings during the run (e.g. LCP internal error)
  std::string last_solver_message;
  AppliedLimits limits;
  long slow_ticks = 0;              // controller steps longer than limits.tick_s
  long step_allocations = -1;       // heap allocations made inside step() (-1: not counted in this build)
  std::vector<std::string> warnings;  // one line each: what the plugin author should know
  Metrics metrics;
  WalkingMetrics walking;  // written as "walking" only when available (the controller walks)

  long clampsTotal() const;
};

// Non-finite numbers are written as null and read back as NaN.
void to_json(nlohmann::ordered_json& j, const RunResult& r);
// Throws HostError naming the key when a key is missing or has the wrong type,
// or when schema_version is not kRunRecordSchemaVersion.
void from_json(const nlohmann::ordered_json& j, RunResult& r);

// summary.json text (two-space indent, trailing newline).
std::string summaryJson(const RunResult& r);
// Atomic: written to PATH.tmp, flushed, checked and renamed over PATH, so a
// reader sees the old record or the new one, never a part. Throws HostError
// with the errno text when any step fails.
void writeRunRecord(const std::string& path, const RunResult& r);
// The same, for any small text file the run folder holds.
void writeFileAtomically(const std::string& path, const std::string& text);
// Throws HostError "PATH: problem".
RunResult readRunRecord(const std::string& path);

}  // namespace pb::host
