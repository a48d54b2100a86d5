// The `sensors:` section (docs/scenarios.md "Sensors").
#pragma once

#include <pushbench/sdk/config.hpp>

#include "pushbench/host/scenario/sensor_settings.hpp"

namespace pb::host {

// A missing section: the controller sees the true state.
SensorSettings parseSensors(const pb::config::Value& sensors);

}  // namespace pb::host
