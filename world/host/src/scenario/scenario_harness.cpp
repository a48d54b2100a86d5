#include "scenario_harness.hpp"

namespace pb::host {

pb::world::HarnessSettings parseHarness(const pb::config::Value& h) {
  using namespace pb::config;
  pb::world::HarnessSettings H;
  if (!h.defined()) return H;
  h.allowKeys({"enabled", "release_time", "stiffness", "damping", "angular_stiffness", "angular_damping"});
  H.enabled = h.boolean("enabled", true);
  H.release_time = h.number("release_time", H.release_time, atLeast(0.0).orInfinite());
  H.stiffness = h.number("stiffness", H.stiffness, atLeast(0.0));
  H.damping = h.number("damping", H.damping, atLeast(0.0));
  H.angular_stiffness = h.number("angular_stiffness", H.angular_stiffness, atLeast(0.0));
  H.angular_damping = h.number("angular_damping", H.angular_damping, atLeast(0.0));
  return H;
}

}  // namespace pb::host
