// Output folders and run ids: a result is only ever read from a folder made
// fresh for it, and only if it carries the id of the run that wrote it; only
// what pushbench wrote into a folder is ever removed, and one process at a
// time writes a folder (docs/reliability.md "What the data promises").
#pragma once

#include <string>

namespace pb::host {

// A new id, unique across processes and time: "<UTC time>-<pid>-<random>".
std::string newRunId();

// The marker file pushbench writes into every folder it owns; its first line
// is "pushbench <kind> <run id>", each line after it the name of one entry
// pushbench wrote into the folder (the manifest).
constexpr const char* kFolderMarker = ".pushbench";
// The file a process writing the folder holds an exclusive flock() on.
constexpr const char* kFolderLock = ".pushbench.lock";

// Lists `path` in the manifest of its folder before pushbench writes it (a file
// or a subfolder); does nothing in a folder pushbench does not own (no marker).
// Throws HostError if the manifest cannot be written.
void claimOutputFile(const std::string& path);

// Makes `dir` ready for a run (kind "run") or a batch ("compare", "sweep",
// "threshold") with id `run_id`, and locks it:
// - missing: created (each folder created is listed in its parent's manifest,
//   and those above `dir` are marked as pushbench's, kind "folder");
// - marked by pushbench with the same id: left as it is (a batch prepared it
//   for this child run);
// - otherwise every entry its manifest lists goes, and in the subfolders it
//   lists, what theirs list (stale logs, records and runs of an earlier run);
//   an entry no manifest lists (a user's file, a folder of an older pushbench
//   without a manifest) is refused with UsageError naming it, before anything
//   is removed, unless `force`, which keeps every such entry.
// Another process holding the folder's lock (or that of a subfolder to be
// emptied) is refused with UsageError. The lock is then held until this
// process ends, or, without `hold_lock`, released at once (a batch preparing
// the folder of a child run, which locks it itself). Writes the marker with an
// empty manifest. Throws HostError if the folder cannot be made.
void prepareOutputFolder(const std::string& dir, const std::string& kind, const std::string& run_id, bool force,
                         bool hold_lock = true);

// Releases this process's lock of `dir` (a run done in a process that goes
// on, such as a test); a no-op if it holds none.
void releaseFolderLock(const std::string& dir);

// For a resumed batch: if `dir` is marked by pushbench as a `kind` folder,
// locks it (until the process ends), keeps its subfolders (the runs), removes
// the files its manifest lists directly in it (the reports, rewritten at the
// end), marks it with `run_id` and returns true; otherwise changes nothing and
// returns false. Throws UsageError if another process holds its lock, HostError.
bool keepOutputFolder(const std::string& dir, const std::string& kind, const std::string& run_id);

// Removes the folder `dir` if pushbench owns it and everything in it was
// written by pushbench (by the manifests); otherwise removes only what the
// manifests list and returns false. Throws UsageError if a run holds its lock.
bool removeOwnedFolder(const std::string& dir);

// The run id recorded in dir's marker, "" if none.
std::string folderRunId(const std::string& dir);

// `name` made safe as one path component: anything but [A-Za-z0-9._-] becomes
// '_', a leading '.' too ("..", ".hidden"), and an empty name becomes "controller".
std::string safeFolderName(const std::string& name);

}  // namespace pb::host
