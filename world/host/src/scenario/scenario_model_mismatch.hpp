// The `model_mismatch:` section (docs/scenarios.md "Model mismatch").
#pragma once

#include <pushbench/sdk/config.hpp>

#include "pushbench/host/scenario/model_mismatch_settings.hpp"

namespace pb::host {

// A missing section: the world is built from the scenario's URDF.
ModelMismatchSettings parseModelMismatch(const pb::config::Value& model_mismatch);

}  // namespace pb::host
