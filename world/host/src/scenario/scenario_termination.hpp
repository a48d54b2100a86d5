// The `termination:` section (docs/scenarios.md "Keys", `termination.*`).
#pragma once

#include <pushbench/sdk/config.hpp>

#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

Termination parseTermination(const pb::config::Value& termination);

}  // namespace pb::host
