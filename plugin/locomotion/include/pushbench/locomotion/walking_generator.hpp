// WalkingGenerator: the per-tick walking reference (docs/locomotion.md,
// "The generator" and "Contract with the WBLC tasks").
//
// Feed it the measured state every control tick; it runs the contact state
// machine, replans the DCM at every touchdown and returns the references of
// the CoM, both feet and the pelvis, and the contact schedule (normal-force
// caps, eq. 39 weights). Construction allocates; update() never does.
//
// Phases, in order: InitialStand -> [Transfer -> LiftOff -> Swing] x swings ->
// Transfer (final, t_ds + settling) -> FinalStand.
//   InitialStand  both feet loaded; CoM moves (min-jerk) to mid-feet + Dz in stand_time.
//   Transfer      double support after a touchdown (or at the walk start): both caps
//                 ramp to nominal, both weights to their stance values; DCM replanned at entry.
//   LiftOff       end of double support: the next swing foot's cap ramps to 0 and its
//                 weights to their swing values.
//   Swing         single support: the swing foot follows its trajectory with cap 0.
//                 Ends at the planned time, or earlier (after touchdown_after t_ss)
//                 when the foot has landed, or, with touchdown_extension > 0, up to
//                 that much later while it has not (the reference holds the target
//                 meanwhile). Landed: with `touchdown: time` the measured foot is
//                 within touchdown_tolerance of its target height while its
//                 reference is still above that band; with `touchdown: force` the
//                 measured normal force on it is at least touchdown_force.
//   FinalStand    the plan has settled: both feet loaded, everything held.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <pushbench/locomotion/config.hpp>
#include <pushbench/locomotion/contact_transition.hpp>
#include <pushbench/locomotion/dcm_planner.hpp>
#include <pushbench/locomotion/footstep_plan.hpp>
#include <pushbench/locomotion/orientation.hpp>
#include <pushbench/locomotion/swing_trajectory.hpp>
#include <vector>

namespace pb::locomotion {

enum class Phase : int { kInitialStand = 0, kTransfer = 1, kLiftOff = 2, kSwing = 3, kFinalStand = 4 };
const char* phaseName(Phase p);

// Measured state, world frame (z up). Foot poses are those of the contact
// frames the WBLC's contacts use (the frames the footsteps are planned for).
struct WalkingInput {
  double time = 0.0;                                     // [s] controller time, non-decreasing
  Eigen::Vector3d com_pos = Eigen::Vector3d::Zero();     // [m]
  Eigen::Vector3d com_vel = Eigen::Vector3d::Zero();     // [m/s]
  Eigen::Vector3d foot_pos[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // [m], by Side
  Eigen::Vector4d foot_quat[2] = {Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector4d(1, 0, 0, 0)};  // (w,x,y,z)
  Eigen::Vector4d pelvis_quat = Eigen::Vector4d(1, 0, 0, 0);  // (w,x,y,z)
  // [m/s^2] a known external force on the robot divided by its mass (an estimate of the
  // push); only its horizontal part is used. While it is zero from the start the reference
  // is exactly the plan's; otherwise the reference leans into it (docs/locomotion.md, "Lean").
  Eigen::Vector3d external_acceleration = Eigen::Vector3d::Zero();
  // [N] by Side: the measured normal force on the foot (z of the force in its contact frame, > 0
  // pressing on the ground); NaN when not measured. Read only with `touchdown: force`.
  double foot_normal_force[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
};

struct FootReference {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();      // [m] contact-frame position
  Eigen::Vector4d quat = Eigen::Vector4d(1, 0, 0, 0); // (w,x,y,z) contact-frame orientation
  Eigen::Vector3d lin_vel = Eigen::Vector3d::Zero();  // [m/s]
  Eigen::Vector3d ang_vel = Eigen::Vector3d::Zero();  // [rad/s] world frame
  Eigen::Vector3d lin_acc = Eigen::Vector3d::Zero();  // [m/s^2] feed-forward
  Eigen::Vector3d ang_acc = Eigen::Vector3d::Zero();  // [rad/s^2] world frame, feed-forward
  int in_contact = 1;           // 1: the foot is a support (stance, transfer, lift-off ramp); 0: swing
  double normal_force_cap = 0;  // [N] upper bound on the contact's normal force (0 = unloaded)
  double contact_weight = 0;    // contact-acceleration weight W_xc, eq. (39)
  double task_weight = 0;       // foot-task weight (stance / swing values, ramped)
};

struct WalkingReference {
  double time = 0.0;  // [s] the input time
  Phase phase = Phase::kInitialStand;
  int step = -1;           // index of the current or next swing, 0-based; -1 before the walk,
                           // swingCount() once every swing has landed
  int swing_side = -1;     // Side of the foot in the air (Swing) or about to lift (LiftOff), else -1
  double phase_time = 0.0; // [s] time since the phase started
  ComState com;            // CoM reference [m, m/s, m/s^2] (eq. 38 feed-forward)
  DcmState dcm;            // DCM reference [m, m/s]
  Eigen::Vector3d dcm_measured = Eigen::Vector3d::Zero();  // [m] x + b xdot of the input
  Eigen::Vector3d lean = Eigen::Vector3d::Zero();          // [m] DCM shift -b^2 a_ext (horizontal), in com and dcm
  FootReference foot[2];   // by Side
  Eigen::Vector4d pelvis_quat = Eigen::Vector4d(1, 0, 0, 0);  // (w,x,y,z)
  Eigen::Vector3d pelvis_ang_vel = Eigen::Vector3d::Zero();   // [rad/s] world
  Eigen::Vector3d pelvis_ang_acc = Eigen::Vector3d::Zero();   // [rad/s^2] world
  int touchdowns_early = 0;  // swings that ended on the touchdown test (height or force) so far
  int touchdowns_late = 0;   // swings that ended after their planned time (touchdown_extension)
};

// Inputs of a robot that is not a robot, for plan previews and tests:
// standing still with both contact frames at feet_centre +- width/2 across the
// heading yaw, the CoM com_height above the centre (time 0) ...
WalkingInput standingInput(const Eigen::Vector3d& feet_centre, double yaw, double width, double com_height);
// ... or, at time t, exactly where the reference r of the previous tick put it.
WalkingInput trackedInput(double t, const WalkingReference& r);

// A sole rectangle in its contact frame: half extents along the frame's x and y axes [m] and
// its centre (x, y) in that frame.
struct Sole {
  double half_length = 0.0, half_width = 0.0;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
};

class WalkingGenerator {
 public:
  // gravity [m/s^2] > 0 sets b = sqrt(com_height / gravity). Throws
  // WalkingConfigError on an inconsistent configuration.
  explicit WalkingGenerator(const WalkingConfig& cfg, double gravity = 9.81);

  // Forget everything; the next update() is a first tick again.
  void reset();
  // The soles of the contact frames, by Side: with them the lean keeps config().lean_margin inside
  // the stance sole in single support. Without them the lean is not bounded by the soles.
  void setSoles(const Sole& left, const Sole& right);
  // One control tick. The first call latches the feet and the start CoM.
  // Preconditions (not checked per tick): finite inputs, time non-decreasing.
  const WalkingReference& update(const WalkingInput& in);

  const WalkingReference& reference() const { return ref_; }
  const WalkingConfig& config() const { return cfg_; }
  double timeConstant() const { return b_; }
  int swingCount() const { return footstepCount(cfg_); }
  // Valid once the walk has started.
  const std::vector<Footstep>& footsteps() const { return steps_; }
  const PlanFrame& planFrame() const { return frame_; }
  const DcmPlanner& dcmPlan() const { return planner_; }
  double planStartTime() const { return plan_t0_; }
  // Lift-off/touchdown times of each swing so far (NaN while unknown).
  double liftoffTime(int step) const { return liftoff_t_[static_cast<std::size_t>(step)]; }
  double touchdownTime(int step) const { return touchdown_t_[static_cast<std::size_t>(step)]; }

 private:
  void firstTick(const WalkingInput& in);
  void estimateDcm(const WalkingInput& in);
  void updateLean(const WalkingInput& in, const Eigen::Vector3d& plan_dcm);  // plan_dcm: the unleaned DCM at in.time
  bool advance(const WalkingInput& in);  // one transition; true if the phase changed
  void enterTransfer(const WalkingInput& in, double t, double first_transfer);
  void enterLiftOff(double t);
  void enterSwing(const WalkingInput& in, double t);
  void comReferenceAt(double t, ComState& com, DcmState& dcm) const;
  void fill(const WalkingInput& in);
  FootPose measuredFoot(const WalkingInput& in, Side s) const;
  bool landed(const WalkingInput& in, const Footstep& f) const;  // the touchdown test of `touchdown:`

  WalkingConfig cfg_;
  double b_;
  DcmTiming timing_;

  // Static storage sized at construction.
  std::vector<Footstep> steps_;
  std::vector<Eigen::Vector3d> vrps_;
  std::vector<double> liftoff_t_, touchdown_t_;
  DcmPlanner planner_;
  PlanFrame frame_;

  // State.
  bool started_ = false;  // first tick seen
  bool walking_ = false;  // plan built
  Phase phase_ = Phase::kInitialStand;
  double phase_t0_ = 0.0, phase_t1_ = 0.0;
  int next_ = 0;  // next (or current) swing
  double plan_t0_ = 0.0;
  FootPose hold_[2];
  CapRamp cap_[2];
  WeightBlend w_contact_[2], w_task_[2];
  SwingTrajectory swing_;
  OrientationCurve pelvis_;
  double stand_t0_ = 0.0;
  Eigen::Vector3d stand_from_ = Eigen::Vector3d::Zero(), stand_to_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d xi_meas_ = Eigen::Vector3d::Zero(), xi_dot_filt_ = Eigen::Vector3d::Zero();
  double last_t_ = 0.0;
  int early_ = 0, late_ = 0;
  bool waiting_ = false;  // the swing is past its planned end, waiting for the foot (touchdown_extension)
  // Lean: the DCM shift -b^2 a_ext and the CoM's shift, which follows it through (38).
  bool leaning_ = false;
  Eigen::Vector3d lean_ = Eigen::Vector3d::Zero(), lean_com_ = Eigen::Vector3d::Zero();
  bool have_soles_ = false;
  Sole sole_[2];
  void boundLeanBySole(const Eigen::Vector3d& plan_dcm);
  WalkingReference ref_;
};

}  // namespace pb::locomotion
