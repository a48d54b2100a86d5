// The walking columns of the compare, sweep and threshold reports: one table
// layout for summary.json's "walking" object (docs/cli.md).
#pragma once

#include <string>
#include <vector>

#include "pushbench/host/batch/compare.hpp"

namespace pb::host {

// "## Walking" with one row per run, named rows[i] (default: the run's label); "" when no run walks.
std::string walkingMarkdown(const std::vector<ChildRun>& runs, const std::vector<std::string>& rows = {});
// walking.csv: one row per run; "" when no run walks.
std::string walkingCsv(const std::vector<ChildRun>& runs);
// A fixed-width terminal table; "" when no run walks.
std::string walkingText(const std::vector<ChildRun>& runs);

bool anyWalks(const std::vector<ChildRun>& runs);

}  // namespace pb::host
