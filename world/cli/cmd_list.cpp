// `pushbench list`: the controller plugins on the plugin path (docs/cli.md "Finding controllers").
// Each candidate is loaded in a child process (the job pool of compare/sweep),
// so a file that crashes, hangs or exits while being loaded is listed as
// broken with its reason instead of taking the listing down.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/batch/job_pool.hpp"
#include "pushbench/host/run/plugin.hpp"
#include "pushbench/host/run/run_guard.hpp"

namespace fs = std::filesystem;

namespace pb::cli {

namespace {

// How long loading one candidate may take before it is listed as hanging.
constexpr double kProbeTimeLimit = 5.0;  // [s]
// The address space of a probe child: loading a plugin needs little.
constexpr double kProbeMemoryMiB = 1024;
// How the probe child's answer begins (the plugin's own output may surround it).
constexpr const char* kProbeOk = "pushbench-probe-ok\t";
constexpr const char* kProbeRefused = "pushbench-probe-refused\t";

// A plugin's text on one line of the listing (its strings are the plugin's, not ours).
std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return s;
}

// The probe child: load FILE, print one answer line, exit 0 (loaded) or 1 (refused).
int probe(const std::string& file) {
  pb::host::applyMemoryLimit(kProbeMemoryMiB);
  try {
    const auto p = pb::host::Plugin::load(file);
    std::printf("\n%s%s\t%s\t%s\n", kProbeOk, oneLine(p->name()).c_str(), oneLine(p->version()).c_str(),
                oneLine(p->description()).c_str());
    std::fflush(stdout);
    return kOk;
  } catch (const std::exception& e) {
    std::printf("\n%s%s\n", kProbeRefused, oneLine(e.what()).c_str());
    std::fflush(stdout);
    return kFailed;
  }
}

// A temporary folder for the probes' output, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "pushbench-list-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw pb::host::HostError("cannot make a temporary folder in " + fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The listing line of one probed file: its answer, or why there is none.
std::string describeProbe(const fs::path& file, const pb::host::ChildJob& job) {
  const std::string out = slurp(job.output);
  std::string answer, last;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(kProbeOk, 0) == 0 || line.rfind(kProbeRefused, 0) == 0) answer = line;
    if (!line.empty()) last = line;
  }
  char b[1024];
  std::snprintf(b, sizeof b, "  %-16s", file.stem().c_str());
  const std::string stem = b;
  if (answer.rfind(kProbeOk, 0) == 0 && WIFEXITED(job.status) && WEXITSTATUS(job.status) == kOk) {
    std::istringstream f(answer.substr(std::string(kProbeOk).size()));
    std::string name, version, description;
    std::getline(f, name, '\t');
    std::getline(f, version, '\t');
    std::getline(f, description);
    std::snprintf(b, sizeof b, "  %-16s %-8s %s", name.c_str(), version.c_str(), description.c_str());
    return b;
  }
  if (answer.rfind(kProbeRefused, 0) == 0 && WIFEXITED(job.status) && WEXITSTATUS(job.status) == kFailed)
    return stem + " (refused) " + answer.substr(std::string(kProbeRefused).size());
  std::string why;
  if (job.timed_out)
    why = "loading did not finish within " + pb::host::formatNumber(kProbeTimeLimit, "%g") + " s";
  else if (WIFSIGNALED(job.status))
    why = "crashed with " + pb::host::signalName(WTERMSIG(job.status)) + " while loading";
  else if (WIFEXITED(job.status))
    why = "the process exited with code " + std::to_string(WEXITSTATUS(job.status)) + " while loading" +
          (last.empty() ? std::string() : ": " + oneLine(last));
  else
    why = "ended with wait status " + std::to_string(job.status);
  return stem + " (broken) " + file.string() + ": " + why;
}

int list() {
  struct Folder {
    std::string dir;
    std::vector<fs::path> files;
  };
  std::vector<Folder> folders;
  std::vector<pb::host::ChildJob> jobs;
  const TempDir tmp;
  for (const auto& dir : pb::host::pluginSearchPath()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    Folder folder{dir, {}};
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".so") folder.files.push_back(e.path());
    std::sort(folder.files.begin(), folder.files.end());
    for (const auto& f : folder.files) {
      pb::host::ChildJob job;
      job.args = {"list", "--probe", f.string()};
      job.output = (tmp.path() / (std::to_string(jobs.size()) + ".out")).string();
      job.time_limit_s = kProbeTimeLimit;
      jobs.push_back(job);
    }
    if (!folder.files.empty()) folders.push_back(std::move(folder));
  }
  // Loading is short and mostly waits on the disk and the dynamic linker: a few more at once than cores.
  const int parallel = static_cast<int>(std::clamp(2 * std::thread::hardware_concurrency(), 4u, 16u));
  pb::host::runChildren(jobs, parallel);
  std::size_t k = 0;
  for (const auto& folder : folders) {
    std::printf("%s:\n", folder.dir.c_str());
    for (const auto& f : folder.files) std::printf("%s\n", describeProbe(f, jobs[k++]).c_str());
  }
  if (jobs.empty()) std::printf("no controller plugins found (set PUSHBENCH_PLUGIN_PATH)\n");
  return kOk;
}

}  // namespace

void registerList(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("list", "controller plugins found on the plugin path");
  static std::string probe_file;
  // The child of a listing: loads one file (not for direct use, hence no group).
  cmd->add_option("--probe", probe_file, "load one FILE and print what it is")->group("");
  cmd->footer(
      "Lists the controller plugins (*.so) in the plugin folders, in lookup order: the build's\n"
      "plugin folder, <prefix>/lib/pushbench/plugins of an installed pushbench, then each folder of\n"
      "$PUSHBENCH_PLUGIN_PATH (colon-separated). Files that fail the ABI checks are listed with the\n"
      "reason (refused); each file is loaded in a child process, so one that crashes, exits or does\n"
      "not load within 5 s is listed as broken, with what happened.\n"
      "\n"
      "examples:\n  pushbench list");
  cmd->callback([&exit_code] { exit_code = probe_file.empty() ? list() : probe(probe_file); });
}

}  // namespace pb::cli
