// Finished runs on disk (run_store.hpp).
#include "pushbench/host/batch/run_store.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/record/run_folder.hpp"

namespace fs = std::filesystem;

namespace pb::host {

std::string stableHash(const std::string& text) {
  uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 0x100000001b3ULL;  // FNV prime
  }
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string runIdentity(const Scenario& effective, const std::string& controller, const std::string& plugin_name) {
  return stableHash(effective.effective_yaml + "\n--controller " + controller + "\n--config\n" +
                    effective.configFor(plugin_name).text);
}

namespace {

// `text` into dir/name via a temp file and a rename.
void writeWhole(const std::string& dir, const char* name, const std::string& text) {
  const fs::path tmp = fs::path(dir) / (std::string(name) + ".tmp");
  claimOutputFile(tmp.string());
  claimOutputFile((fs::path(dir) / name).string());
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out.flush()) throw HostError(tmp.string() + ": cannot write: " + std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(tmp, fs::path(dir) / name, ec);
  if (ec) throw HostError(tmp.string() + ": cannot rename: " + ec.message());
}

}  // namespace

void markRunFinished(const std::string& dir, int status) { writeWhole(dir, kExitStatusFile, std::to_string(status) + "\n"); }

bool runFinished(const std::string& dir, int& status) {
  std::ifstream st(fs::path(dir) / kExitStatusFile);
  return static_cast<bool>(st >> status);
}

void dropRunLogs(const std::string& dir) {
  std::error_code ec;
  for (const char* f : {"log.h5", "log.csv", "timing.h5", "timing.csv"}) fs::remove(fs::path(dir) / f, ec);
}

void writeRunIdentity(const std::string& dir, const std::string& identity) { writeWhole(dir, kIdentityFile, identity + "\n"); }

std::string readRunIdentity(const std::string& dir) {
  std::ifstream in(fs::path(dir) / kIdentityFile);
  std::string id;
  in >> id;
  return id;
}

std::size_t removeStaleRuns(const std::string& root, const std::set<std::string>& keep) {
  std::size_t removed = 0;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return 0;
  for (const auto& label_dir : fs::directory_iterator(root, ec)) {
    if (!label_dir.is_directory()) continue;
    for (const auto& run_dir : fs::directory_iterator(label_dir.path(), ec)) {
      if (keep.count(run_dir.path().string())) continue;
      // Only what pushbench wrote: a user's file in a stale run's folder stays, and so does the folder.
      if (removeOwnedFolder(run_dir.path().string())) ++removed;
    }
    bool only_bookkeeping = true;  // the marker and lock of a folder pushbench made
    for (const auto& e : fs::directory_iterator(label_dir.path(), ec))
      if (e.path().filename().string().rfind(kFolderMarker, 0) != 0) only_bookkeeping = false;
    if (only_bookkeeping) removeOwnedFolder(label_dir.path().string());
  }
  return removed;
}

}  // namespace pb::host
