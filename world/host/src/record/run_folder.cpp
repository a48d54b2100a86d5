// Output folders, their manifests and locks, and run ids (run_folder.hpp).
#include "pushbench/host/record/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <vector>

#include "pushbench/host/util/errors.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

// The marker's first line; the lines after it are the manifest.
struct Marker {
  std::string kind, id;  // kind empty: no marker
  std::set<std::string> owned;
};

Marker readMarker(const fs::path& dir) {
  Marker m;
  std::ifstream in(dir / kFolderMarker);
  std::string first;
  if (!std::getline(in, first)) return m;
  std::istringstream words(first);
  std::string word;
  if (!(words >> word >> m.kind) || word != "pushbench") return {};
  words >> m.id;
  for (std::string name; std::getline(in, name);)
    if (!name.empty()) m.owned.insert(name);
  return m;
}

// The marker and the lock are pushbench's in any folder that holds them.
bool isBookkeeping(const std::string& name) { return name == kFolderMarker || name == kFolderLock; }

bool isRealFolder(const fs::directory_entry& e) {
  std::error_code ec;
  return e.symlink_status(ec).type() == fs::file_type::directory;
}

void writeMarker(const fs::path& d, const std::string& kind, const std::string& run_id) {
  std::ofstream m(d / kFolderMarker, std::ios::trunc);
  m << "pushbench " << kind << " " << run_id << "\n";
  if (!m.flush()) throw HostError(d.string() + ": cannot write " + kFolderMarker + ": " + std::strerror(errno));
}

// An open lock file, flock()ed exclusively; -1 if another process holds it.
// Throws HostError if the lock file cannot be opened.
int tryLock(const fs::path& dir) {
  const fs::path file = dir / kFolderLock;
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw HostError(file.string() + ": cannot open the folder's lock: " + std::strerror(errno));
  while (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK) return -1;
    throw HostError(file.string() + ": cannot lock the folder: " + std::strerror(err));
  }
  return fd;
}

UsageError lockedError(const fs::path& dir) {
  return UsageError(dir.string() + ": another pushbench process is writing this folder (it holds " + kFolderLock +
                    "); wait for it to end or choose another --out");
}

// The locks this process holds until it ends (the kernel releases them then,
// however it ends), by folder.
std::map<std::string, int>& heldLocks() {
  static std::map<std::string, int> fds;
  return fds;
}

std::string lockKey(const fs::path& dir) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(dir, ec);
  return (ec ? fs::absolute(dir) : p).string();
}

// Locks `dir` unless this process holds its lock already; the open lock file,
// or -1 if this process held it. Throws UsageError if another process holds it.
int lockUnlessHeld(const fs::path& dir) {
  if (heldLocks().count(lockKey(dir))) return -1;
  const int fd = tryLock(dir);
  if (fd < 0) throw lockedError(dir);
  return fd;
}

// After lockUnlessHeld: keep the lock until the process ends, or release it.
void keepOrRelease(const fs::path& dir, int fd, bool keep) {
  if (fd < 0) return;
  if (keep)
    heldLocks()[lockKey(dir)] = fd;
  else
    ::close(fd);
}

// What in `dir` pushbench did not write, as paths relative to `top`: every
// entry its manifest does not list, and, inside the subfolders it lists, the
// same again. A listed subfolder another process has locked is refused.
void survey(const fs::path& dir, const fs::path& top, std::vector<std::string>& foreign) {
  const Marker m = readMarker(dir);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (isBookkeeping(name)) continue;
    if (!m.owned.count(name)) {
      foreign.push_back(e.path().lexically_relative(top).string());
      continue;
    }
    if (!isRealFolder(e)) continue;
    if (readMarker(e.path()).kind.empty()) {
      foreign.push_back(e.path().lexically_relative(top).string());
      continue;
    }
    if (fs::exists(e.path() / kFolderLock))
      if (const int fd = lockUnlessHeld(e.path()); fd >= 0) ::close(fd);
    survey(e.path(), top, foreign);
  }
  if (ec) throw HostError(dir.string() + ": cannot list the folder: " + ec.message());
}

void removeOrThrow(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
  if (ec) throw HostError(p.string() + ": cannot remove a stale file: " + ec.message());
}

// Removes what the manifests list under `dir`; true if nothing else is left
// in it (but its marker and lock). Unlisted entries are kept.
bool clearOwned(const fs::path& dir) {
  const Marker m = readMarker(dir);
  bool emptied = true;
  std::vector<fs::directory_entry> entries;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) entries.push_back(e);
  if (ec) throw HostError(dir.string() + ": cannot list the folder: " + ec.message());
  for (const auto& e : entries) {
    const std::string name = e.path().filename().string();
    if (isBookkeeping(name)) continue;
    if (!m.owned.count(name)) {
      emptied = false;
    } else if (!isRealFolder(e)) {
      removeOrThrow(e.path());
    } else if (!readMarker(e.path()).kind.empty() && clearOwned(e.path())) {
      removeOrThrow(e.path() / kFolderMarker);
      removeOrThrow(e.path() / kFolderLock);
      removeOrThrow(e.path());
    } else {
      emptied = false;
    }
  }
  return emptied;
}

// Creates `d` and the folders above it that are missing; each new folder is
// listed in its parent's manifest (if pushbench owns the parent), and each new
// folder above `d` is marked as pushbench's ("folder").
void createFolder(const fs::path& d, const std::string& run_id) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = d; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec)
      throw HostError(d.string() + ": cannot create the output folder: " + ec.message());
    claimOutputFile(it->string());
    if (*it != d) writeMarker(*it, "folder", run_id);
  }
}

std::string foreignList(const std::vector<std::string>& foreign) {
  std::string s = foreign.front();
  if (foreign.size() > 1) s += " and " + std::to_string(foreign.size() - 1) + " more";
  return s;
}

}  // namespace

std::string newRunId() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
  std::random_device rd;
  const unsigned long long r = (static_cast<unsigned long long>(rd()) << 32) ^ rd();
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s-%d-%016llx", stamp, static_cast<int>(::getpid()), r);
  return buf;
}

std::string folderRunId(const std::string& dir) { return readMarker(dir).id; }

void claimOutputFile(const std::string& path) {
  const fs::path p = fs::path(path).lexically_normal();
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  const std::string name = p.filename().string();
  const Marker m = readMarker(dir);
  if (name.empty() || m.kind.empty() || m.owned.count(name) || isBookkeeping(name)) return;
  // O_APPEND: a line written by one write() is never interleaved with another's.
  const fs::path file = dir / kFolderMarker;
  const int fd = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  const std::string line = name + "\n";
  const bool ok = fd >= 0 && ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  const int err = errno;
  if (fd >= 0) ::close(fd);
  if (!ok) throw HostError(file.string() + ": cannot record " + name + ": " + std::strerror(err));
}

void prepareOutputFolder(const std::string& dir, const std::string& kind, const std::string& run_id, bool force,
                         bool hold_lock) {
  std::error_code ec;
  const fs::path d(dir);
  if (fs::exists(d, ec) && !fs::is_directory(d, ec)) throw UsageError(dir + ": the output folder is not a folder");
  const bool existed = fs::is_directory(d, ec);
  const Marker marker = existed ? readMarker(d) : Marker{};
  const bool mine = !marker.kind.empty() && marker.id == run_id && !run_id.empty();
  if (existed && !mine) {
    std::vector<std::string> foreign;
    survey(d, d, foreign);
    std::sort(foreign.begin(), foreign.end());  // the message names the same entry every time
    if (!foreign.empty() && !force)
      throw UsageError(dir + ": the output folder holds files pushbench did not write (" + foreignList(foreign) +
                       "); choose another --out, empty it, or pass --force (which replaces only pushbench's own files)");
  }
  if (!existed) createFolder(d, run_id);
  const int fd = lockUnlessHeld(d);
  try {
    if (!mine) {
      clearOwned(d);
      writeMarker(d, kind, run_id);
    }
  } catch (...) {
    keepOrRelease(d, fd, false);
    throw;
  }
  keepOrRelease(d, fd, hold_lock);
}

void releaseFolderLock(const std::string& dir) {
  const auto it = heldLocks().find(lockKey(dir));
  if (it == heldLocks().end()) return;
  ::close(it->second);
  heldLocks().erase(it);
}

bool keepOutputFolder(const std::string& dir, const std::string& kind, const std::string& run_id) {
  const fs::path d(dir);
  const Marker marker = readMarker(d);
  if (marker.kind != kind) return false;
  keepOrRelease(d, lockUnlessHeld(d), true);
  std::vector<std::string> kept;
  for (const auto& name : marker.owned) {
    const fs::path p = d / name;
    std::error_code ec;
    if (fs::is_directory(fs::symlink_status(p, ec))) {
      kept.push_back(name);
    } else {
      removeOrThrow(p);
    }
  }
  writeMarker(d, kind, run_id);
  for (const auto& name : kept) claimOutputFile((d / name).string());
  return true;
}

bool removeOwnedFolder(const std::string& dir) {
  const fs::path d(dir);
  if (readMarker(d).kind.empty()) return false;
  std::vector<std::string> foreign;
  survey(d, d, foreign);  // refuses a folder a run is writing
  if (!clearOwned(d)) return false;
  removeOrThrow(d / kFolderMarker);
  removeOrThrow(d / kFolderLock);
  removeOrThrow(d);
  return true;
}

std::string safeFolderName(const std::string& name) {
  std::string s = name;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.') ch = '_';
  if (!s.empty() && s[0] == '.') s[0] = '_';
  return s.empty() ? "controller" : s;
}

}  // namespace pb::host
