// The `disturbances:` section (docs/scenarios.md "Disturbances").
#pragma once

#include <pushbench/sdk/config.hpp>
#include <vector>

#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

std::vector<Disturbance> parseDisturbances(const pb::config::Value& disturbances);

}  // namespace pb::host
