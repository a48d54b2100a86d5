// The `physics:` section (docs/scenarios.md "Keys", `physics.*`).
#pragma once

#include <pushbench/sdk/config.hpp>

#include "pushbench/world/settings.hpp"

namespace pb::host {

// Defaults for a missing section or key.
pb::world::PhysicsSettings parsePhysics(const pb::config::Value& physics);

}  // namespace pb::host
