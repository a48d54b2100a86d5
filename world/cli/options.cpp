// Options several commands share.
#include "commands.hpp"
#include "pushbench/host/batch/compare.hpp"

namespace pb::cli {

void addSetOption(CLI::App& cmd, std::vector<std::string>& sets, const std::string& help) {
  cmd.add_option("--set", sets, help)
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void addControllerOption(CLI::App& cmd, std::vector<std::string>& controllers, bool many) {
  cmd.add_option("--controller", controllers,
                 many ? "controller plugin, once per controller: a name (see `pushbench list`) or a .so path; "
                        "@LABEL names it (table row, folder, --set LABEL:KEY=VALUE), so one plugin can appear twice"
                      : "controller plugin: a name (see `pushbench list`) or a .so path")
      ->type_name(many ? "PLUGIN[@LABEL]" : "NAME|PATH")
      ->required()
      ->expected(1)
      ->multi_option_policy(many ? CLI::MultiOptionPolicy::TakeAll : CLI::MultiOptionPolicy::Throw);
}

void addRunSafetyOptions(CLI::App& cmd, pb::host::RunLimits& limits, bool& force) {
  cmd.add_option("--time-limit", limits.wall_clock_s,
                 "wall-clock limit of a run; beyond it the run is stopped and failed, its log kept "
                 "(default max(60, 50 x duration); 0: none)")
      ->type_name("SECONDS")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--tick-limit", limits.tick_s,
                 "a controller step longer than this is counted and warned about (default 0.02; 0: none)")
      ->type_name("SECONDS")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--hang-limit", limits.hang_s,
                 "a controller call (step, create, destroy, loading the file) that has not returned after this long "
                 "is hung: the run is stopped and failed (default 10; 0: none)")
      ->type_name("SECONDS")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--memory-limit", limits.memory_mib, "address-space limit of a run process (default 4096; 0: none)")
      ->type_name("MIB")
      ->check(CLI::NonNegativeNumber);
  cmd.add_flag("--force", force,
               "write into a folder holding entries pushbench did not write (they are kept; what pushbench wrote is "
               "replaced), and run past the log-size limit");
}

void addBatchOptions(CLI::App& cmd, pb::host::BatchOptions& o, const std::string& set_help) {
  cmd.add_option("SCENARIO", o.scenario, "scenario file (docs/scenarios.md)")->required();
  addControllerOption(cmd, o.controllers, true);
  addSetOption(cmd, o.sets, set_help);
  cmd.add_option("--out", o.out_dir, "output folder")->type_name("DIR");
  cmd.add_option("-j", o.parallel, "child runs at once")->default_val(2)->check(CLI::Range(1, 64));
  addRunSafetyOptions(cmd, o.limits, o.force);
}

}  // namespace pb::cli
