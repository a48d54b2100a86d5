// The `walking:` section of a controller configuration (docs/locomotion.md,
// "Configuration", lists every key with its unit and range).
//
// Parsing is strict: an unknown key, a wrong type or an out-of-range value
// throws WalkingConfigError whose what() is one line "FILE: walking.KEY: PROBLEM".
#pragma once

#include <pushbench/sdk/config_error.hpp>

#include <stdexcept>
#include <string>

namespace YAML {
class Node;
}
namespace pb::config {
class Source;
}

namespace pb::locomotion {

// A refused `walking:` section (a configuration error to the plugin glue).
class WalkingConfigError : public pb::config::ConfigError {
 public:
  using pb::config::ConfigError::ConfigError;
};

// Index of a foot in every per-foot array of this library.
enum Side : int { kLeft = 0, kRight = 1 };
inline Side otherSide(Side s) { return s == kLeft ? kRight : kLeft; }

// Where a replanned DCM trajectory starts (docs/locomotion.md, "Replanning").
enum class ReplanFrom {
  kMeasured,   // measured DCM and filtered DCM velocity (the authors' Valkyrie code)
  kReference,  // the running plan's DCM and DCM velocity (fully continuous reference)
};
// What ends a swing before its planned time (docs/locomotion.md, "Contact transitions (eq. 39) and the state machine").
enum class Touchdown {
  kTime,   // the planned time, or earlier the foot's measured height (no force sensing)
  kForce,  // the planned time, or earlier the foot's measured normal force (the authors' rule)
};
// Where the CoM reference restarts at a replan (docs/locomotion.md, "CoM continuity").
enum class ComRestart {
  kReference,    // the running CoM reference: continuous position (default)
  kMeasuredCom,  // the measured CoM
  // The authors' restart at the measured DCM with its seed corrected: the DCM x + b xdot of the new
  // CoM reference is the DCM the plan starts from, with the position continuous and the velocity
  // taking the difference. That is the running reference's position, so the reference equals kReference's.
  kMeasuredDcm,
  kMeasuredDcmLiteral,  // the authors' code as written: the CoM seeded WITH the DCM (steps by b xdot)
};

// Defaults: the paper's Section 4.3.2 (com_height, t_ss, t_ds, a 0.2 m stride)
// and, where it is silent, the authors' public Valkyrie parameters
// (docs/locomotion.md, "Defaults and their sources").
struct WalkingConfig {
  // Footstep plan (built in the mid-feet yaw frame at the start of the walk).
  int steps = 5;               // forward steps, square-up excluded
  double stride = 0.2;         // [m] displacement of a foot in a full step; first and square-up steps are half
  double width = 0.27;         // [m] lateral distance between the feet's contact frames
  Side first_side = kLeft;     // foot of the first swing
  double yaw = 0.0;            // [rad] walking heading relative to the mid-feet frame
  bool square_up = true;       // a last half step that brings the feet side by side
  double swing_height = 0.05;  // [m] apex of the swing foot above the mid-point of lift-off and target
  // Timing.
  double t_ss = 0.75;             // [s] single support (swing)
  double t_ds = 0.45;             // [s] double support between steps
  double alpha = 0.5;             // fraction of the double support before the step boundary
  double initial_transfer = 0.0;  // [s] extra transfer before the first double support
  double settle = 0.9;            // fraction of the final DCM convergence waited for after the plan
  double start_time = 2.0;        // [s] controller time at which the walk starts
  double stand_time = 1.0;        // [s] initial stand: CoM moves to mid-feet + com_height (<= start_time)
  // Dynamics.
  double com_height = 1.015;   // [m] nominal CoM height above the contact frames (b = sqrt(com_height / g))
  // Touchdown.
  Touchdown touchdown = Touchdown::kTime;
  double touchdown_tolerance = 0.002;  // [m] (time) swing-foot height above its target that counts as landed
  double touchdown_force = 10.0;       // [N] (force) measured normal force on the swing foot that counts as landed
  double touchdown_after = 0.5;        // fraction of t_ss before which a touchdown is not accepted
  double touchdown_extension = 0.0;    // [s] longest wait past t_ss for a foot still above the band (0: none)
  // Contact transitions.
  double nominal_cap = 1500.0;        // [N] normal-force cap of a loaded foot
  double w_contact_stance = 1000.0;   // contact-acceleration weight W_xc, loaded foot (eq. 39)
  double w_contact_swing = 1e-3;      // contact-acceleration weight W_xc, swing foot (eq. 39)
  double w_foot_stance = 40.0;        // foot task weight, loaded foot
  double w_foot_swing = 20.0;         // foot task weight, swing foot
  // Replanning.
  double dcm_velocity_filter = 0.1;   // first-order filter weight per tick of the DCM-velocity estimate
  ReplanFrom replan_from = ReplanFrom::kMeasured;
  ComRestart com_restart = ComRestart::kReference;
  // Lean (docs/locomotion.md "Lean"): in single support the leaned DCM stays this far inside the
  // stance sole (when the soles are known, WalkingGenerator::setSoles), so that the robot can
  // still be caught on that sole if the push stops.
  double lean_margin = 0.01;  // [m]
};

// Parses the `walking:` map (node may be null: defaults). source names the file in errors.
WalkingConfig parseWalkingConfig(const YAML::Node& node, const std::string& source);
// The same inside a document read through `source` (e.g. one the host composed, pb::config::Source::composed).
WalkingConfig parseWalkingConfig(const YAML::Node& node, const pb::config::Source& source);
// Parses the `walking:` key of a YAML document (absent: defaults).
WalkingConfig parseWalkingConfigText(const std::string& yaml_text, const std::string& source);

}  // namespace pb::locomotion
