// Campaign executors (docs/campaigns.md "Executors"): `local` runs the pending
// runs as child processes of this one; `slurm` writes a manifest into the
// campaign folder (which must be on a file system the nodes share), submits a
// job array whose task k runs chunk k of the manifest, waits for it, and
// resubmits once the tasks that left runs unfinished. Either way a run leaves
// `exit_status` (its waitpid status) in its folder: that file is what marks it
// finished, for resuming and for gathering.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "pushbench/host/batch/campaign.hpp"
#include "pushbench/host/batch/job_pool.hpp"
#include "pushbench/host/record/run_folder.hpp"
#include "pushbench/host/batch/run_store.hpp"
#include "pushbench/host/util/text_file.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

// After a child run ended: the logs dropped unless kept, then its status.
void finishRun(const std::string& dir, int status, bool keep_log) {
  if (!keep_log) dropRunLogs(dir);
  markRunFinished(dir, status);
}

// The child run of `args` in `dir`, its output in dir/run.log. The folder is
// prepared for the id the child is given, so the child keeps it as it is
// (otherwise its own preparation would empty it, run.log included).
ChildJob childJob(const std::string& dir, std::vector<std::string> args) {
  const std::string id = newRunId();
  prepareOutputFolder(dir, "run", id, false, false);  // the child locks it for its run
  ChildJob j;
  j.args = std::move(args);
  j.args.insert(j.args.end(), {"--run-id", id});
  j.output = (fs::path(dir) / "run.log").string();
  claimOutputFile(j.output);
  return j;
}

ChildJob jobOf(const CampaignRun& r) { return childJob(r.dir, r.args); }

struct Tally {
  CampaignProgress p;
  void add(const CampaignRun& r) {
    ++p.done;
    if (r.outcome == outcome::kFell) ++p.falls;
    if (r.outcome != outcome::kFell && r.outcome != outcome::kCompleted) ++p.failures;
  }
};

void runLocal(Campaign& c, std::vector<std::size_t>& pending, Tally& tally, const CampaignCallback& cb) {
  std::vector<ChildJob> jobs;
  for (std::size_t i : pending) jobs.push_back(jobOf(c.runs[i]));
  runChildren(jobs, c.spec.executor.jobs, [&](std::size_t, std::size_t, const ChildJob& j) {
    if (j.interrupted) return;  // stopped by the user's signal: left unfinished, to be run on resume
    CampaignRun& r = c.runs[pending[static_cast<std::size_t>(&j - jobs.data())]];
    finishRun(r.dir, j.status, c.spec.keep_log);
    r.outcome = readRunOutcome(r.dir, r.result);
    tally.add(r);
    tally.p.run = &r;
    if (cb) cb(tally.p);
  });
}

// argv[0] run with its stdout captured; returns the exit status (-1: could not start).
int capture(const std::vector<std::string>& argv, std::string& out) {
  int fds[2];
  if (pipe(fds) != 0) throw HostError(std::string("pipe: ") + std::strerror(errno));
  std::vector<char*> a;
  for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw HostError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    execvp(a[0], a.data());
    _exit(127);
  }
  close(fds[1]);
  out.clear();
  char buf[4096];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) out.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// The manifest: one line per run, "DIR\tARG\tARG...". Chunk k is lines [k*chunk, (k+1)*chunk).
void writeManifest(const Campaign& c, const std::vector<std::size_t>& pending, const fs::path& file) {
  std::ofstream out(file, std::ios::trunc);
  for (std::size_t i : pending) {
    const CampaignRun& r = c.runs[i];
    out << r.dir;
    for (const auto& a : r.args) {
      if (a.find('\t') != std::string::npos || a.find('\n') != std::string::npos)
        throw HostError(c.spec.file + ": a --set value holds a tab or newline, which the Slurm manifest cannot carry: " + a);
      out << '\t' << a;
    }
    out << '\n';
  }
  if (!out) throw HostError(file.string() + ": cannot write the Slurm manifest");
}

std::string submit(const Campaign& c, const fs::path& slurm_dir, const std::string& array) {
  const auto& x = c.spec.executor;
  std::vector<std::string> argv = {x.sbatch, "--parsable", "--job-name=pushbench-campaign", "--array=" + array,
                                   "--output=" + (slurm_dir / "task-%a.out").string(), "--chdir=" + fs::current_path().string()};
  if (!x.partition.empty()) argv.push_back("--partition=" + x.partition);
  // The array task's own limit: every run of its chunk at the campaign's timeout, and a minute of slack.
  const long minutes = static_cast<long>(std::ceil(c.spec.timeout * x.chunk / std::max(1, x.jobs) / 60.0)) + 1;
  argv.push_back("--time=" + std::to_string(minutes));
  argv.insert(argv.end(), x.sbatch_args.begin(), x.sbatch_args.end());
  argv.push_back((slurm_dir / "task.sh").string());
  std::string out;
  const int rc = capture(argv, out);
  if (rc != 0) throw HostError(c.spec.file + ": sbatch failed (exit " + std::to_string(rc) + "): " + trimmed(out));
  std::string id = trimmed(out);
  if (const std::size_t semi = id.find(';'); semi != std::string::npos) id = id.substr(0, semi);  // "id;cluster"
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw HostError(c.spec.file + ": sbatch printed no job id: " + trimmed(out));
  return id;
}

// Until squeue no longer lists the job; reports runs as they finish.
void waitFor(Campaign& c, const std::string& id, const std::vector<std::size_t>& pending, std::vector<char>& seen,
             Tally& tally, const CampaignCallback& cb) {
  const auto poll = std::chrono::duration<double>(c.spec.executor.poll);
  // squeue beside a given sbatch path, else on PATH.
  const fs::path sbatch(c.spec.executor.sbatch);
  const std::string squeue = sbatch.has_parent_path() ? (sbatch.parent_path() / "squeue").string() : "squeue";
  for (;;) {
    std::string out;
    const int rc = capture({squeue, "-h", "-j", id, "-o", "%i"}, out);
    for (std::size_t n = 0; n < pending.size(); ++n) {
      CampaignRun& r = c.runs[pending[n]];
      if (seen[n] || (r.outcome = readRunOutcome(r.dir, r.result)).empty()) continue;
      seen[n] = 1;
      tally.add(r);
      tally.p.run = &r;
      if (cb) cb(tally.p);
    }
    // squeue exits non-zero for a job id it has forgotten: finished too.
    if (rc != 0 || trimmed(out).empty()) return;
    std::this_thread::sleep_for(poll);
  }
}

void runSlurm(Campaign& c, std::vector<std::size_t>& pending, Tally& tally, const CampaignCallback& cb) {
  const fs::path slurm_dir = fs::absolute(fs::path(c.out_dir) / "slurm");
  fs::create_directories(slurm_dir);
  for (std::size_t i : pending) fs::create_directories(c.runs[i].dir);
  const fs::path manifest = slurm_dir / "manifest.tsv";
  writeManifest(c, pending, manifest);
  {
    std::ofstream sh(slurm_dir / "task.sh", std::ios::trunc);
    sh << "#!/bin/sh\n# One array task: chunk $SLURM_ARRAY_TASK_ID of the manifest.\nexec '" << selfExecutable()
       << "' campaign --manifest '" << manifest.string() << "' --task \"$SLURM_ARRAY_TASK_ID\" --chunk "
       << c.spec.executor.chunk << " -j " << c.spec.executor.jobs << (c.spec.keep_log ? " --keep-log" : "") << "\n";
  }
  fs::permissions(slurm_dir / "task.sh", fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  const std::size_t chunk = static_cast<std::size_t>(c.spec.executor.chunk);
  const std::size_t tasks = (pending.size() + chunk - 1) / chunk;
  std::vector<char> seen(pending.size(), 0);
  std::string array = "0-" + std::to_string(tasks - 1);
  for (int attempt = 0; attempt < 2; ++attempt) {
    const std::string id = submit(c, slurm_dir, array);
    tally.p.run = nullptr;
    tally.p.status = (attempt ? "resubmitted job " : "submitted job ") + id + " (array " + array + ", " +
                     std::to_string(chunk) + " runs per task)";
    if (cb) cb(tally.p);
    waitFor(c, id, pending, seen, tally, cb);
    std::set<std::size_t> failed;
    for (std::size_t n = 0; n < pending.size(); ++n)
      if (!seen[n]) failed.insert(n / chunk);
    if (failed.empty()) return;
    array.clear();
    for (std::size_t t : failed) array += (array.empty() ? "" : ",") + std::to_string(t);
  }
  // Twice without a result: recorded, not retried again.
  for (std::size_t n = 0; n < pending.size(); ++n)
    if (!seen[n]) {
      CampaignRun& r = c.runs[pending[n]];
      r.outcome = outcome::kFailed;
      r.result = RunResult();
      r.result.reason = "its Slurm array task failed twice (see " + (slurm_dir / ("task-" + std::to_string(n / chunk) + ".out")).string() + ")";
      tally.add(r);
    }
}

}  // namespace

void executeCampaign(Campaign& c, const CampaignCallback& cb) {
  std::vector<std::size_t> pending;
  Tally tally;
  tally.p.total = c.runs.size();
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    if (c.runs[i].reused)
      tally.add(c.runs[i]);
    else
      pending.push_back(i);
  }
  if (cb && tally.p.done) {
    tally.p.status = std::to_string(tally.p.done) + " runs already finished (resumed)";
    cb(tally.p);
    tally.p.status.clear();
  }
  if (pending.empty()) return;
  if (c.spec.executor.kind == "slurm")
    runSlurm(c, pending, tally, cb);
  else
    runLocal(c, pending, tally, cb);
}

void runCampaignTask(const std::string& manifest, long task, int chunk, int jobs, bool keep_log) {
  std::istringstream in(readTextFile(manifest));
  std::string line;
  std::vector<ChildJob> batch;
  std::vector<std::string> dirs;
  for (long n = 0; std::getline(in, line); ++n) {
    if (n / chunk != task) continue;
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (;;) {
      const std::size_t tab = line.find('\t', start);
      fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
      if (tab == std::string::npos) break;
      start = tab + 1;
    }
    // A run finished by an earlier attempt of this task is not run again.
    if (int status = 0; runFinished(fields[0], status)) continue;
    dirs.push_back(fields[0]);
    batch.push_back(childJob(fields[0], std::vector<std::string>(fields.begin() + 1, fields.end())));
  }
  runChildren(batch, jobs, [&](std::size_t, std::size_t, const ChildJob& j) {
    if (!j.interrupted) finishRun(dirs[static_cast<std::size_t>(&j - batch.data())], j.status, keep_log);
  });
}

}  // namespace pb::host
