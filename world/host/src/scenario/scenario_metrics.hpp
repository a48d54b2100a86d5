// The `metrics:` section (docs/scenarios.md "Keys", `metrics.*`).
#pragma once

#include <pushbench/sdk/config.hpp>

#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

// Windows default to the whole run [0, duration]; an end of .inf means the end of the run.
MetricsSettings parseMetrics(const pb::config::Value& metrics, double duration);

}  // namespace pb::host
