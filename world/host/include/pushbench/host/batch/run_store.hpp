// Finished runs on disk, shared by `campaign` and `sweep` (docs/campaigns.md
// "Identity, resume, stale results"). A run is identified by a hash of what it
// runs (its effective scenario, the controller argument and the configuration
// handed to the controller); a folder holds a finished run once its
// `exit_status` is there, which is written only after the run's record is
// final; folders of runs a batch no longer has are removed, so a table never
// mixes in the result of something else.
#pragma once

#include <cstddef>
#include <set>
#include <string>

#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

// 16 hex digits of FNV-1a 64 over `text` (stable across builds and machines).
std::string stableHash(const std::string& text);

// The identity of one run: `effective` is the scenario after every --set,
// `controller` the argument given to `pushbench run --controller`,
// `plugin_name` the name the loaded plugin reports (which picks its
// configuration out of the scenario).
std::string runIdentity(const Scenario& effective, const std::string& controller, const std::string& plugin_name);

// The file marking a finished run; it holds the child's waitpid() status.
constexpr const char* kExitStatusFile = "exit_status";
// The file holding a run's identity, in folders not named by it (sweep).
constexpr const char* kIdentityFile = "identity";

// Writes dir/exit_status whole or not at all (temp file + rename): a batch
// killed mid-write never leaves a status that marks an unfinished run done.
// Throws HostError.
void markRunFinished(const std::string& dir, int status);

// True and `status` set if dir holds a finished run.
bool runFinished(const std::string& dir, int& status);

// Removes the run's logs (log.h5, log.csv, timing.*), keeping its record.
void dropRunLogs(const std::string& dir);

// dir/identity: written before the run starts; "" if there is none.
void writeRunIdentity(const std::string& dir, const std::string& identity);
std::string readRunIdentity(const std::string& dir);

// Run folders are root/<label>/<run>: removes every such <run> not in `keep`
// (paths as fs::path(root) / label / run) and label folders left empty. Files
// directly in root are not touched. Returns the number of runs removed.
std::size_t removeStaleRuns(const std::string& root, const std::set<std::string>& keep);

}  // namespace pb::host
