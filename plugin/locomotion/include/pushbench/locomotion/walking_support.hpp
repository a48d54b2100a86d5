// The support schedule of a walk as the generator plans it, and the LIP bound
// problem built on it (docs/locomotion.md, "The LIP bound").
//
// previewWalk() runs the WalkingGenerator on a robot that tracks its own
// reference exactly (trackedInput), so the contact schedule, the footholds and
// the CoM reference are those of the unpushed plan, tick by tick.
// walkingBoundProblem() turns that preview into a LipBoundProblem in the plan
// frame (x along the walk, y to the left): the feet with in_contact = 1 are the
// support of each tick, each carrying its sole rectangle, and the CoM's lateral
// band is the strip between the two sole centres.
#pragma once

#include <Eigen/Core>
#include <pushbench/locomotion/lip_bound.hpp>
#include <pushbench/locomotion/walking_generator.hpp>
#include <vector>

namespace pb::locomotion {

// A sole rectangle fixed to a contact frame: half extents along the frame's x
// and y axes, centred at `center` (contact frame; center.z < 0: the sole lies
// below the frame).
struct SoleGeometry {
  double half_length = 0.0, half_width = 0.0;          // [m]
  Eigen::Vector3d center = Eigen::Vector3d::Zero();    // [m]
};

struct WalkPreviewTick {
  double t = 0.0;                 // [s] the tick covers [t, t + dt)
  int contact[2] = {1, 1};        // in_contact by Side
  Eigen::Vector3d foot_pos[2];    // [m] contact-frame reference, world
  Eigen::Vector4d foot_quat[2];   // (w, x, y, z)
  Eigen::Vector3d com_pos, com_vel;  // CoM reference [m, m/s], world
};

struct WalkPreview {
  PlanFrame frame;            // the walk's plan frame (valid: walk started)
  double dt = 0.0;            // [s] tick
  double walk_start = 0.0;    // [s] first transfer tick
  double final_stand = 0.0;   // [s] first final-stand tick
  std::vector<WalkPreviewTick> ticks;  // ticks[k].t = k dt
};

// Runs from time 0 (input `first`) at period dt until `after_final` past the
// final stand and at least until `until`. Throws WalkingConfigError if the walk
// never reaches its final stand (an inconsistent configuration).
WalkPreview previewWalk(const WalkingConfig& cfg, double gravity, const WalkingInput& first, double dt, double until,
                        double after_final = 0.0);

enum class PushKnowledge {
  kCausal,  // the CoP follows the unpushed plan until the push starts: the LP starts at the window, from the plan's state
  kFull,    // the CoP is free from the walk start (or the window start, if earlier), the push known in advance
};

struct WalkingBoundOptions {
  double mass = 0.0, gravity = 9.81;   // [kg], [m/s^2]
  SoleGeometry sole[2];                // by Side
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // push direction, WORLD horizontal
  double push_t0 = 0.0, push_t1 = 0.0; // [s] window [t0, t1), snapped to ticks as the host applies it
  PushKnowledge knowledge = PushKnowledge::kCausal;
  double lp_dt = 0.01;                 // [s] longest control interval of the LP
  double tail = 1.0;                   // [s] kept after the later of the final stand and the window end
};

// The horizon ends `tail` after the later of the final stand and the window end
// (the preview must reach it). The CoM height is the walk's com_height plus the
// contact frames' height above the soles (-center.z). Throws std::invalid_argument
// on a window outside the preview or a preview that does not cover the horizon.
LipBoundProblem walkingBoundProblem(const WalkPreview& preview, const WalkingConfig& cfg, const WalkingBoundOptions& o);

// The tick of the first host tick at or after t (the host pushes a tick starting at t when t0 <= t < t1).
long firstTickAtOrAfter(double t, double dt);

}  // namespace pb::locomotion
