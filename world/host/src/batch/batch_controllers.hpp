// What compare.cpp and sweep.cpp share: the controllers of a batch, checked once
// before any child starts, and whether any run of a batch failed.
#pragma once

#include <string>
#include <vector>

#include "pushbench/host/batch/compare.hpp"

namespace pb::host {

// Each controller's entry, the scenario with its --set, and its plugin's own
// name (which picks its configuration out of the scenario).
struct CheckedController {
  ControllerEntry entry;
  std::vector<std::string> sets;  // shared, then its own
  std::string plugin_name;
  std::string configuration;
};

std::vector<CheckedController> checkControllers(const ControllerEntries& ce, const std::vector<std::string>& shared,
                                                const std::string& scenario);

bool anyFailedRun(const std::vector<ChildRun>& runs);

}  // namespace pb::host
