// Fall detection after each world step (scenario `termination:`): base below
// a height, a body other than the allowed ones touching the ground, a body
// leaving contact while a must-stay-in-contact rule holds.
#pragma once

#include <string>
#include <vector>

#include "pushbench/host/scenario/scenario.hpp"
#include "pushbench/world/world.hpp"

namespace pb::host {

class FallDetector {
 public:
  // Maps the scenario's links onto the world's bodies (a fixed-joint child is
  // merged into its parent's body). `contact_bodies` are the bodies carrying
  // the contact frames (always allowed on the ground). Throws ScenarioError for
  // a link with no body.
  FallDetector(const Scenario& scenario, const pb::world::World& world, const std::vector<std::string>& contact_bodies);

  // "" while standing; otherwise the reason, e.g. "base height 0.498 m < 0.500 m at t=2.133".
  // Checks on precomputed body and link ids; allocates only to format the reason of a fall.
  std::string check(const pb::world::World& world, const pb::world::RobotState& state) const;

 private:
  struct Rule {
    std::vector<std::size_t> bodies;  // indices into rule_bodies_
    double from, to;
  };
  std::string checkHeight(const pb::world::RobotState& state) const;
  std::string checkGroundContact(const pb::world::World& world, double t) const;
  std::string checkRules(const pb::world::World& world, double t) const;

  Termination settings_;
  std::vector<char> allowed_;             // per world body: may touch the ground
  std::vector<std::string> body_names_;   // per world body: its owner link (for the reason)
  std::vector<std::string> rule_bodies_;
  std::vector<int> rule_links_;           // world link id of each rule body
  std::vector<Rule> rules_;
};

// The body carrying `link` (itself or the body a fixed-joint child is merged
// into). Throws ScenarioError "FILE: PLACE: no link ... with a body in ROBOT".
std::string bodyOf(const Scenario& scenario, const pb::world::World& world, const std::string& link,
                   const std::string& place);

}  // namespace pb::host
