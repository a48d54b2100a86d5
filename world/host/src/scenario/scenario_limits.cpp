// Size and range bounds of a scenario (scenario_limits.hpp).
#include "pushbench/host/scenario/scenario_limits.hpp"


#include <cmath>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

namespace {

using Where = std::function<std::string(const std::string&)>;

void atMost(const Where& where, const std::string& key, double value, double bound, const char* unit) {
  if (std::abs(value) > bound)
    throw ScenarioError(where(key) + ": |" + formatNumber(value, "%g") + "| " + unit + " is beyond the limit of " +
                        formatNumber(bound, "%g") + " " + unit);
}

void eachAtMost(const Where& where, const std::string& key, const Eigen::Vector3d& v, double bound, const char* unit) {
  for (int i = 0; i < 3; ++i) atMost(where, key, v[i], bound, unit);
}

}  // namespace

void checkScenarioLimits(const Scenario& s, const Where& where) {
  using namespace limits;
  const double ticks = s.duration / s.physics.control_period;
  if (ticks > static_cast<double>(kMaxTicks))
    throw ScenarioError(where("duration") + ": " + formatNumber(s.duration, "%g") + " s at physics.control_period " +
                        formatNumber(s.physics.control_period, "%g") + " s is " + formatNumber(ticks, "%.3g") +
                        " ticks, beyond the limit of " + std::to_string(kMaxTicks));
  if (s.disturbances.size() > kMaxDisturbances)
    throw ScenarioError(where("disturbances") + ": " + std::to_string(s.disturbances.size()) +
                        " disturbances, beyond the limit of " + std::to_string(kMaxDisturbances));
  if (s.physics.terrain.size() > kMaxTerrainBoxes)
    throw ScenarioError(where("physics.terrain") + ": " + std::to_string(s.physics.terrain.size()) +
                        " boxes, beyond the limit of " + std::to_string(kMaxTerrainBoxes));
  eachAtMost(where, "physics.gravity", s.physics.gravity, kMaxGravity, "m/s^2");
  atMost(where, "physics.contact_stiffness", s.physics.contact_stiffness, kMaxContactStiffness, "N/m");
  atMost(where, "physics.contact_damping", s.physics.contact_damping, kMaxContactStiffness, "N s/m");
  for (std::size_t i = 0; i < s.physics.terrain.size(); ++i) {
    const std::string p = "physics.terrain." + std::to_string(i);
    eachAtMost(where, p + ".center", s.physics.terrain[i].center, kMaxPosition, "m");
    eachAtMost(where, p + ".size", s.physics.terrain[i].size, kMaxPosition, "m");
  }
  eachAtMost(where, "initial.base_position", s.base_position, kMaxPosition, "m");
  atMost(where, "harness.stiffness", s.harness.stiffness, kMaxStiffness, "N/m");
  atMost(where, "harness.damping", s.harness.damping, kMaxStiffness, "N s/m");
  atMost(where, "harness.angular_stiffness", s.harness.angular_stiffness, kMaxStiffness, "N m/rad");
  atMost(where, "harness.angular_damping", s.harness.angular_damping, kMaxStiffness, "N m s/rad");
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    const std::string p = "disturbances." + std::to_string(i);
    eachAtMost(where, p + ".point", s.disturbances[i].point, kMaxPoint, "m");
    eachAtMost(where, p + ".force", s.disturbances[i].force, kMaxForce, "N");
    eachAtMost(where, p + ".torque", s.disturbances[i].torque, kMaxTorque, "N m");
  }
}

}  // namespace pb::host
