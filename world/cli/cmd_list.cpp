// `pushbench list`: the controller plugins on the plugin path (docs/cli.md "Finding controllers").
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "pushbench/host/plugin.hpp"

namespace fs = std::filesystem;

namespace pb::cli {

namespace {

int list() {
  int found = 0;
  for (const auto& dir : pb::host::pluginSearchPath()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".so") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) continue;
    std::printf("%s:\n", dir.c_str());
    for (const auto& f : files) {
      try {
        auto p = pb::host::Plugin::load(f.string());
        std::printf("  %-16s %-8s %s\n", p->name().c_str(), p->version().c_str(), p->description().c_str());
      } catch (const std::exception& e) {
        std::printf("  %-16s (refused) %s\n", f.stem().c_str(), e.what());
      }
      ++found;
    }
  }
  if (found == 0) std::printf("no controller plugins found (set PUSHBENCH_PLUGIN_PATH)\n");
  return kOk;
}

}  // namespace

void registerList(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("list", "controller plugins found on the plugin path");
  cmd->footer(
      "Lists the controller plugins (*.so) in the plugin folders, in lookup order: the build's\n"
      "plugin folder, <prefix>/lib/pushbench/plugins of an installed pushbench, then each folder of\n"
      "$PUSHBENCH_PLUGIN_PATH (colon-separated). Files that fail the ABI checks are listed with the\n"
      "reason.\n"
      "\n"
      "examples:\n  pushbench list");
  cmd->callback([&exit_code] { exit_code = list(); });
}

}  // namespace pb::cli
