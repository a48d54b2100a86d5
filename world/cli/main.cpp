// pushbench — command-line front end (docs/cli.md). The subcommands are in
// cmd_*.cpp; this file builds the app from kCommands and maps errors to exit codes.
#include <signal.h>

#include <cstdio>
#include <exception>
#include <string>

#include "commands.hpp"
#include "pushbench/controller_abi.h"
#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/batch/job_pool.hpp"

#ifndef PUSHBENCH_VERSION
#define PUSHBENCH_VERSION "0.0.0"
#endif

namespace {

constexpr pb::cli::RegisterCommand kCommands[] = {
    pb::cli::registerRun, pb::cli::registerCompare, pb::cli::registerSweep, pb::cli::registerList, pb::cli::registerModel,
    pb::cli::registerThreshold, pb::cli::registerView, pb::cli::registerExport,
    pb::cli::registerCampaign, pb::cli::registerBound, pb::cli::registerTune,
};

}  // namespace

int main(int argc, char** argv) {
  using namespace pb::cli;
  CLI::App app("pushbench: whole-body controller plugins pushed in an ODE world (docs/cli.md)", "pushbench");
  app.set_version_flag("--version", std::string("pushbench ") + PUSHBENCH_VERSION + " (controller ABI " +
                                        std::to_string(PB_ABI_MAJOR) + "." + std::to_string(PB_ABI_MINOR) + ")");
  app.require_subcommand(1);
  app.footer("exit codes: 0 ok (a fall is a result), 1 run failed, 2 bad input\n"
             "pushbench <command> --help   options and examples of a command");
  int exit_code = kOk;
  for (RegisterCommand add : kCommands) add(app, exit_code);
  try {
    if (argc >= 2 && argv[1][0] != '-' && app.get_subcommands([&](CLI::App* c) { return c->get_name() == argv[1]; }).empty())
      throw pb::host::UsageError(std::string("unknown command '") + argv[1] + "' (pushbench --help)");
    app.parse(argc, argv);
    return exit_code;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (argc < 2) std::fputs(app.help().c_str(), stderr);
    std::fprintf(stderr, "pushbench: %s\n", e.what());
    return kBadInput;
  } catch (const pb::host::Interrupted& e) {
    // The children got the signal and were reaped; end the way the signal would have.
    std::fprintf(stderr, "pushbench: %s; the child runs were stopped\n", e.what());
    ::signal(e.signal, SIG_DFL);
    ::raise(e.signal);
    return 128 + e.signal;
  } catch (const pb::host::UsageError& e) {
    std::fprintf(stderr, "pushbench: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    // ScenarioError, PluginError, WorldError, HostError: already "FILE: PLACE: PROBLEM".
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  }
}
