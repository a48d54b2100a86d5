// What a scenario may ask for: sizes that keep a run's memory and time
// bounded, and physical ranges beyond which the simulation would fail
// mid-run instead of at the key (docs/reliability.md "Limits"). The checks run
// once on the parsed scenario, after every section's own validation.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "pushbench/world/input_file.hpp"

namespace pb::host {

struct Scenario;

namespace limits {
constexpr long kMaxTicks = 5'000'000;            // duration / control_period
constexpr std::size_t kMaxDisturbances = 1000;   // disturbances list
constexpr std::size_t kMaxTerrainBoxes = 1000;   // physics.terrain list
constexpr double kMaxGravity = 100.0;            // [m/s^2] each component of physics.gravity
constexpr double kMaxPosition = 1e4;             // [m] initial.base_position, terrain centers and sizes
constexpr double kMaxPoint = 100.0;              // [m] disturbances.N.point, in the link frame
constexpr double kMaxForce = 1e6;                // [N] each component of disturbances.N.force
constexpr double kMaxTorque = 1e6;               // [N m] each component of disturbances.N.torque
constexpr double kMaxStiffness = 1e9;            // [N/m, N m/rad, N s/m, N m s/rad] harness gains
constexpr double kMaxContactStiffness = 1e12;    // [N/m] physics.contact_stiffness
using pb::world::kMaxInputFileBytes;  // a scenario, configuration or URDF file
}  // namespace limits

// Throws ScenarioError "<where(key)>: problem" for the first value out of
// bounds; `where` turns a dotted key into "FILE:LINE: key" or "FILE: --set key".
void checkScenarioLimits(const Scenario& scenario, const std::function<std::string(const std::string& key)>& where);

// The bounded reader of every input file: pushbench/world/input_file.hpp.
using pb::world::readInputFile;

}  // namespace pb::host
