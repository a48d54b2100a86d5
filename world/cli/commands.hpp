// The `pushbench` subcommands. Each lives in its own cmd_<name>.cpp and
// registers itself on the root app; main.cpp lists the register functions, so
// a new command is one file plus one line in kCommands.
#pragma once

#include <CLI/CLI.hpp>

namespace pb::host {
struct BatchOptions;
struct RunLimits;
}

namespace pb::cli {

// Exit codes (docs/cli.md): 0 the run(s) happened (a fall is a result),
// 1 a run failed, 2 bad input.
constexpr int kOk = 0, kFailed = 1, kBadInput = 2;

// Adds the subcommand to `app`; its callback stores the command's exit code in `exit_code`.
using RegisterCommand = void (*)(CLI::App& app, int& exit_code);

void registerRun(CLI::App& app, int& exit_code);
void registerCompare(CLI::App& app, int& exit_code);
void registerSweep(CLI::App& app, int& exit_code);
void registerList(CLI::App& app, int& exit_code);
void registerModel(CLI::App& app, int& exit_code);
void registerThreshold(CLI::App& app, int& exit_code);
void registerView(CLI::App& app, int& exit_code);
void registerExport(CLI::App& app, int& exit_code);
void registerCampaign(CLI::App& app, int& exit_code);
void registerBound(CLI::App& app, int& exit_code);
void registerTune(CLI::App& app, int& exit_code);

// Shared option spellings, so every command words them the same way.
void addSetOption(CLI::App& cmd, std::vector<std::string>& sets, const std::string& help);
void addControllerOption(CLI::App& cmd, std::vector<std::string>& controllers, bool many);
// --time-limit, --tick-limit, --memory-limit, --force: run, compare, sweep.
void addRunSafetyOptions(CLI::App& cmd, pb::host::RunLimits& limits, bool& force);
// SCENARIO, --controller (repeated), --set, --out, -j, and the safety options: compare and sweep.
void addBatchOptions(CLI::App& cmd, pb::host::BatchOptions& options, const std::string& set_help);

}  // namespace pb::cli
