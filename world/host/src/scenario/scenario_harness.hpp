// The `harness:` section (docs/scenarios.md "Keys", `harness.*`).
#pragma once

#include <pushbench/sdk/config.hpp>

#include "pushbench/world/settings.hpp"

namespace pb::host {

// A missing section: no harness; a present one is enabled unless it says not.
pb::world::HarnessSettings parseHarness(const pb::config::Value& harness);

}  // namespace pb::host
