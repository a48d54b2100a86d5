// The `random_pushes:` section (docs/scenarios.md "Random pushes").
#pragma once

#include <pushbench/sdk/config.hpp>
#include <vector>

#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

// The drawn pushes (none for a missing section), appended to the timeline.
std::vector<Disturbance> parseRandomPushes(const pb::config::Value& random_pushes);

}  // namespace pb::host
