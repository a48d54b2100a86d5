// The `log:` section (docs/scenarios.md, "Log").
#pragma once

#include <pushbench/sdk/config.hpp>

#include "pushbench/host/scenario/scenario_log.hpp"

namespace pb::host {

// An undefined section gives the defaults.
LogSettings parseLog(const pb::config::Value& log);

}  // namespace pb::host
