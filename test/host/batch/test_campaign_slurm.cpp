// The Slurm executor against a real single-node cluster (scripts/slurm-local,
// started and stopped by the ctest fixture): a 2-task job array, and a task
// that fails on its first attempt is resubmitted once.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "campaign_test_util.hpp"

namespace fs = std::filesystem;
using namespace pb_test;

namespace {

// Skips where no cluster was started, unless the suite demands one (scripts/test, CI).
bool haveCluster() {
  const char* conf = std::getenv("SLURM_CONF");
  if (conf && fs::exists(conf) && std::system("sinfo -h >/dev/null 2>&1") == 0) return true;
  const char* require = std::getenv("PUSHBENCH_REQUIRE_SLURM");
  if (require && std::string(require) == "1") ADD_FAILURE() << "no Slurm cluster (scripts/slurm-local start failed?)";
  return false;
}

std::string slurmCampaign(const fs::path& out, const std::string& sbatch) {
  return "scenario: " + kSrc + "/scenarios/draco2_hang.yaml\nset: {duration: 0.2}\ncontrollers: [joint_pd]\n"
         "grid:\n  - {key: physics.friction, values: [0.5, 0.6, 0.7, 0.8]}\n"
         "executor: {kind: slurm, chunk: 2, jobs: 1, poll: 0.2, sbatch: " + sbatch + "}\n"
         "timeout: 60\nout: " + out.string() + "\n";
}

}  // namespace

TEST(CampaignSlurm, TwoTaskArrayGivesTheLocalResult) {
  if (!haveCluster()) GTEST_SKIP() << "no Slurm cluster";
  const fs::path d = scratch("slurm");
  const auto f = write(d, "s.yaml", slurmCampaign(d / "slurm_out", "sbatch"));
  std::string log;
  ASSERT_EQ(run({"campaign", f.string()}, &log), 0) << log;
  EXPECT_NE(log.find("(array 0-1, 2 runs per task)"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(d / "slurm_out" / "slurm" / "task-1.out"));
  // The same campaign through the local executor: the same table, byte for byte.
  ASSERT_EQ(run({"campaign", f.string(), "--executor", "local"}, &log), 0) << log;  // resumes: nothing to run
  EXPECT_NE(log.find("4 runs, 0 to run"), std::string::npos) << log;
  std::string local = slurmCampaign(d / "local_out", "sbatch");
  const auto g = write(d, "l.yaml", local);
  ASSERT_EQ(run({"campaign", g.string(), "--executor", "local"}, &log), 0) << log;
  EXPECT_EQ(slurp(d / "slurm_out" / "campaign.csv"), slurp(d / "local_out" / "campaign.csv"));
}

TEST(CampaignSlurm, FailedTaskIsResubmittedOnce) {
  if (!haveCluster()) GTEST_SKIP() << "no Slurm cluster";
  const fs::path d = scratch("slurm_retry");
  // An sbatch in front of the real one: on its first call, array task 1 exits 1
  // before running anything (a node lost, say); later calls pass through.
  fs::create_directories(d / "bin");
  write(d / "bin", "sbatch",
        "#!/bin/sh\nlast=$(eval echo \\${$#})\nif [ ! -f " + (d / "bin" / "called").string() + " ]; then\n"
        "  touch " + (d / "bin" / "called").string() + "\n"
        "  { echo '#!/bin/sh'; echo '[ \"$SLURM_ARRAY_TASK_ID\" = 1 ] && exit 1'; tail -n +2 \"$last\"; } > \"$last.first\"\n"
        "  chmod +x \"$last.first\"\n  n=$#; i=0\n  for a in \"$@\"; do i=$((i+1)); [ $i -lt $n ] && set -- \"$@\" \"$a\"; done\n"
        "  shift $n; exec sbatch \"$@\" \"$last.first\"\nfi\nexec sbatch \"$@\"\n");
  fs::permissions(d / "bin" / "sbatch", fs::perms::owner_all);
  fs::create_symlink("/usr/bin/squeue", d / "bin" / "squeue");
  const auto f = write(d, "s.yaml", slurmCampaign(d / "out", (d / "bin" / "sbatch").string()));
  std::string log;
  ASSERT_EQ(run({"campaign", f.string()}, &log), 0) << log;
  EXPECT_NE(log.find("resubmitted job"), std::string::npos) << log;
  EXPECT_NE(log.find("(array 1, 2 runs per task)"), std::string::npos) << log;
  const std::string csv = slurp(d / "out" / "campaign.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_EQ(csv.find(",failed,"), std::string::npos) << csv;
}

// `pushbench tune` through the Slurm executor: each evaluation one job array,
// the same evaluations (tune.csv, byte for byte) as the local executor.
TEST(TuneSlurm, ATuneThroughSlurmGivesTheLocalEvaluations) {
  if (!haveCluster()) GTEST_SKIP() << "no Slurm cluster";
  const fs::path d = scratch("tune_slurm");
  auto tune = [&](const fs::path& out) {
    return "campaign:\n  scenario: " + kSrc + "/scenarios/draco2_hang.yaml\n"
           "  set: {duration: 0.2, metrics.window: [0.0, 0.2]}\n  controllers: [joint_pd]\n"
           "  grid:\n    - {key: physics.friction, values: [0.5, 0.8]}\n"
           "  executor: {kind: slurm, chunk: 1, jobs: 1, poll: 0.2}\n  timeout: 60\n"
           "parameters:\n  - {key: controller.kp.lKnee, bounds: [50, 2000], scale: log, initial: 300}\n"
           "objective: mean_iae\nalgorithm: subplex\nbudget: 2\nheldout: {}\nout: " + out.string() + "\n";
  };
  const auto f = write(d, "s.yaml", tune(d / "slurm_out"));
  const auto g = write(d, "l.yaml", tune(d / "local_out"));
  std::string log;
  ASSERT_EQ(run({"tune", f.string(), "--no-final"}, &log), 0) << log;
  EXPECT_TRUE(fs::exists(d / "slurm_out" / "evals")) << log;
  std::size_t arrays = 0;
  for (const auto& e : fs::recursive_directory_iterator(d / "slurm_out" / "evals")) arrays += e.path().filename() == "task.sh";
  EXPECT_EQ(arrays, 2u);
  ASSERT_EQ(run({"tune", g.string(), "--no-final", "--executor", "local"}, &log), 0) << log;
  EXPECT_EQ(slurp(d / "slurm_out" / "tune.csv"), slurp(d / "local_out" / "tune.csv"));
}
