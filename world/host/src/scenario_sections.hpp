// Scenario sections parsed in their own files (scenario_<section>.cpp),
// each wired into parseScenario with one call; keys in docs/scenarios.md.
#pragma once

#include <vector>

#include "pushbench/host/model_mismatch.hpp"
#include "pushbench/host/scenario.hpp"
#include "pushbench/host/sensor_model.hpp"
#include "yaml_fields.hpp"

namespace pb::host {

// `sensors:` (scenario_sensors.cpp).
SensorSettings parseSensors(const YAML::Node& node, const YamlFields& f);
// `model_mismatch:` (scenario_model_mismatch.cpp).
ModelMismatchSettings parseModelMismatch(const YAML::Node& node, const YamlFields& f);
// `random_pushes:` (scenario_random_pushes.cpp): the drawn pushes, appended to the timeline.
std::vector<Disturbance> parseRandomPushes(const YAML::Node& node, const YamlFields& f);

}  // namespace pb::host
