// `pushbench compare` and `pushbench sweep` (docs/cli.md): many runs of one
// scenario, each in its own child process (`pushbench run ...` re-executed),
// so that a crashing or NaN-producing controller fails its own run only.
// These return data; the reports are written by reports.hpp and the command
// line prints.
#pragma once

#include <cstddef>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/run/run_guard.hpp"
#include "pushbench/host/record/run_record.hpp"
#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

struct ChildRun;

struct BatchOptions {
  std::string scenario;                  // scenario file
  std::vector<std::string> controllers;  // PLUGIN[@LABEL]: a name or .so path, in table order (controllerEntries)
  std::vector<std::string> sets;         // --set [LABEL:]KEY=VALUE (sweep: KEY=V1,V2,...)
  std::string out_dir;                   // "" -> runs/compare-<scenario> / runs/sweep-<scenario>
  int parallel = 2;                      // child runs at once
  RunLimits limits;                      // passed on to every child run
  bool force = false;                    // --force: a foreign non-empty out_dir is written into
  bool resume = false;                   // sweep --resume: keep the finished runs of an earlier sweep in out_dir
  // Called as each child run ends and its record has been read (done, total, run).
  std::function<void(std::size_t, std::size_t, const ChildRun&)> on_run_done;
};

// One child run and what it left behind.
struct ChildRun {
  std::string label;                // folder-safe controller label, table row
  std::string controller;           // the plugin as given (without @LABEL)
  std::vector<std::string> sets;    // the --set it ran with
  std::string configuration;        // the controller configuration it got (configurationOf), for the reports
  std::string dir;                  // its run folder
  RunResult result;                 // its summary.json (outcome "crashed" if it died from a signal)
  std::string run_id;               // given to the child; a summary.json without it is not this run's
  std::string identity;             // run_store.hpp runIdentity ("": not resumable); with it the run's folder
                                    // gets `identity` before and `exit_status` after the run
  bool reused = false;              // finished by an earlier sweep (--resume): not run again
  bool bad_input = false;           // the child exited 2: its inputs (e.g. its configuration) were refused
  bool failed() const { return result.outcome == outcome::kFailed || result.outcome == outcome::kCrashed; }
};

// The exit code of a batch (docs/cli.md): 2 if a child refused its input, 1 if a run failed or crashed, else 0.
int batchExitCode(const std::vector<ChildRun>& runs);

struct CompareResult {
  Scenario scenario;
  std::string out_dir;
  std::vector<ChildRun> runs;  // one per controller, in the order given
  bool anyFailed() const;
};

// Runs each of `runs` (label, controller, sets and dir filled in) that is not
// `reused` as a child `pushbench run options.scenario ...`, at most
// options.parallel at once, and reads back its record (threshold searches
// place their own points this way). Each folder is made fresh and given a new
// run id; a record is only read back if it carries that id, otherwise the run
// is failed with the child's last line. A child past its wall-clock limit
// (plus kBatchKillGrace) is killed and failed. A run with an identity ends
// with its final record in summary.json and then `exit_status`, unless it was
// stopped by an interrupt. Progress counts the reused runs as done. Throws
// Interrupted (job_pool.hpp) on SIGINT/SIGTERM.
void runChildRuns(std::vector<ChildRun>& runs, const BatchOptions& options);

// Folder-safe label of one controller argument: "joint_pd", "/x/my.so" -> "my".
std::string controllerLabel(const std::string& controller);
// The labels of a list of controllers, each unique: a repeated one gets
// "_2", "_3", ..., never a label another argument already has nor one in `taken`.
std::vector<std::string> controllerLabels(const std::vector<std::string>& controllers,
                                          const std::set<std::string>& taken = {});

// One controller of a compare, sweep or threshold: `--controller PLUGIN[@LABEL]`
// and the `--set LABEL:KEY=VALUE` that apply to its runs only (the command
// line's form of a campaign's `controllers: [{plugin, label, set}]`).
struct ControllerEntry {
  std::string plugin;             // name or .so path, as the child run gets it
  std::string label;              // unique, folder-safe: table row and run folder
  std::vector<std::string> sets;  // its own KEY=VALUE, applied after the shared --set
};

struct ControllerEntries {
  std::vector<ControllerEntry> entries;  // in the order given
  std::vector<std::string> shared;       // the --set without a label: every run
};

// Splits `--controller` and `--set` arguments. A label after the last '@'
// (letters, digits, '_', '-') names the controller; without one the label is
// controllerLabels' (made unique, never an explicit one). A `--set` whose key
// (the text before '=') holds ':' belongs to the controller labelled by what
// precedes it. Throws UsageError for a bad or repeated label and for a
// `LABEL:` no controller has.
ControllerEntries controllerEntries(const std::vector<std::string>& controllers, const std::vector<std::string>& sets);

// Which configuration a controller gets in `sc` (the scenario with that
// controller's --set applied), in one line: the configuration file (relative
// to the working folder when below it) or "scenario `controller:` only", then
// every `controller*` override of `sets`: "robots/x/wblc_adaptive.yaml +
// controller.adaptation.law=invariant".
std::string configurationOf(const Scenario& sc, const std::string& plugin_name, const std::vector<std::string>& sets);

// Throws ScenarioError / PluginError / HostError for bad input, checked once
// before any child starts.
CompareResult compare(const BatchOptions& options);

struct SweepResult {
  Scenario scenario;  // with the fixed (single-value) --set applied
  std::string out_dir;
  std::vector<std::string> keys;                 // swept keys; keys[0] is the amplitude
  std::vector<std::vector<std::string>> values;  // values[k]: the values of keys[k]
  std::vector<std::vector<std::size_t>> grid;    // grid points: one value index per key
  std::vector<ChildRun> runs;                    // every point, per controller
  std::vector<std::size_t> point_of;             // runs[i] ran grid point point_of[i]
  std::vector<double> amplitude;                 // per grid point: |value of keys[0]| (norm for a list)
  std::vector<std::string> point_name;           // per grid point: its run folder name (sweepPointNames)
  // One row of the "largest amplitude survived" table: one controller at one
  // combination of the other axes' values (keys[1..]); the amplitude axis is
  // the only one maximised over.
  struct Best {
    std::string label;
    std::string at;          // "key=value, ..." of keys[1..]; "" for a 1-D sweep
    double amplitude = NAN;  // largest amplitude whose run completed at `at` (NaN: none)
    int completed = 0;       // runs that completed at `at`
    std::vector<std::size_t> run_of;  // the runs at `at` (indices into runs), one per amplitude value
  };
  std::vector<Best> best;  // per controller (in the order given), per combination of keys[1..] (grid order)
  std::size_t reused = 0;         // runs found finished (--resume)
  std::size_t removed_stale = 0;  // run folders of points or controllers no longer swept, removed (--resume)
  bool anyFailed() const;
};

// Plans a sweep: the grid, every point's scenario validated and every
// controller loaded before any child starts, the output folder prepared.
// With options.resume and out_dir an earlier sweep's folder, a run whose
// folder is finished (`exit_status`) with the same identity (the same
// effective scenario, controller and configuration) is `reused`, and run
// folders that are not part of this sweep are removed; otherwise the folder is
// made fresh. Throws UsageError if no --set has more than one value or a
// swept key is given twice (swept twice, or swept and fixed).
SweepResult planSweep(const BatchOptions& options);

// Runs the runs of a planned sweep that are not reused, then ranks `best`.
void runSweep(SweepResult& sweep, const BatchOptions& options);

// planSweep then runSweep.
SweepResult sweep(const BatchOptions& options);

// Folder names of grid points, one per point, unique and safe on any file
// system: per swept key its last non-numeric component and the value with
// every run of other characters than [A-Za-z0-9.-] made one '_', axes joined
// by "__" ({"disturbances.0.force"}, {"[0,-10,0]"} -> "force_0_-10_0"); a
// name longer than 80 characters is cut, and a repeated name gets "_2", "_3".
std::vector<std::string> sweepPointNames(const std::vector<std::string>& keys,
                                         const std::vector<std::vector<std::string>>& values,
                                         const std::vector<std::vector<std::size_t>>& grid);

// "a,[1,2],{b: 3}" -> {"a", "[1,2]", "{b: 3}"}: commas inside brackets, braces
// or quotes do not split.
std::vector<std::string> splitValues(const std::string& list);

}  // namespace pb::host
