// Walking metrics (docs/cli.md, summary.json "walking"): foot placement error
// per step, stance slip, CoM tracking against the controller's CoM reference,
// steps completed, and whether the walk completed within the tolerances below.
//
// The plan comes from the controller's telemetry (the reserved walk.* and
// com.des.* channels of pushbench/telemetry_names.h); the feet and the CoM are
// the simulated bodies' true state, never the controller's estimate.
//
// WalkingMeter is fed once per control tick (push) and allocates only at
// construction and when a touchdown exceeds the reserved step list.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace pb::host {

// The tolerances of a completed walk [m]. They are the acceptance figures of the
// walking experiment: every foot lands within 2 cm of its planned footstep, no
// stance foot slides more than 1 cm, and the final CoM ends within 3 cm of the
// CoM reference of the final stance.
struct WalkingTolerances {
  double placement = 0.02;  // [m] 3-D distance, landed contact frame to planned footstep
  double slip = 0.01;       // [m] horizontal travel of a stance foot from where its stance began
  double final_com = 0.03;  // [m] 3-D distance, CoM to its reference at the last sample
};

// One planned touchdown (the plan's contact flag of a foot going 0 -> 1).
struct WalkingStep {
  int index = 0;                  // order of the touchdown in the walk, 0-based (= its swing when none is skipped)
  std::string foot;               // contact frame
  double touchdown_time = NAN;    // [s] the plan's touchdown (first tick with the contact flag back at 1)
  double landed_time = NAN;       // [s] first tick from then on with the foot's body in ground contact; NaN: never
  Eigen::Vector3d planned = Eigen::Vector3d::Constant(NAN);  // [m] walk.target of the foot at touchdown
  Eigen::Vector3d landed = Eigen::Vector3d::Constant(NAN);   // [m] true contact-frame position at landed_time
  double placement_error = NAN;   // [m] |landed - planned|
  double stance_slip = NAN;       // [m] max horizontal |p - landed| over the stance that followed
};

// NaN / -1 mean "not available" (written as null).
struct WalkingMetrics {
  bool available = false;       // the controller publishes walk.phase (else no "walking" object)
  bool feet_available = false;  // walk.contact.F and walk.target.F.* for every contact frame
  WalkingTolerances tolerances;
  double walk_t0 = NAN, walk_t1 = NAN;  // [s] first transfer tick; final-stand start (or the last sample)
  bool reached_final_stand = false;
  bool fell = false;                 // the run's fall detector fired (at any time)
  bool completed = false;            // every check passed (failed_checks empty); unchecked ones do not count
  std::vector<std::string> failed_checks, unchecked;
  int swings_planned = -1;    // walk.step at the first final-stand tick
  int swings_ended = -1;      // the last walk.step before a fall (the plan's count of ended swings)
  int steps_completed = -1;   // touchdowns that landed before a fall (needs the feet channels)
  double placement_error_max = NAN;  // [m] over the steps; +inf-free: a step that never landed fails "landed"
  double slip_max = NAN;             // [m] over every stance, the initial ones included
  double com_iae = NAN;              // [m s] integral of |CoM_ref - CoM| over the walk window
  double com_error_max = NAN;        // [m] max |CoM_ref - CoM| over the walk window
  double final_com_error = NAN;      // [m] |CoM_ref - CoM| at the last sample (NaN: final stand not reached)
  std::vector<WalkingStep> steps;
  std::vector<std::string> feet;         // the contact frames, in scenario order
  std::vector<double> initial_slip;      // [m] per foot: slip of the stance the walk started in
};

// The true state of one foot at a tick.
struct WalkingFootSample {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();  // [m] contact-frame position, world
  bool ground = false;                            // its body touches the ground
};

class WalkingMeter {
 public:
  // `telemetry` are the controller's channel names, `feet` the scenario's contact
  // frames, `dt` the control period [s]. Reads nothing per tick unless the
  // controller publishes walk.phase (enabled()).
  WalkingMeter(const std::vector<std::string>& telemetry, const std::vector<std::string>& feet, double dt);

  bool enabled() const { return phase_ >= 0; }
  // One tick at time t: the telemetry values of the tick, the true CoM and one
  // sample per foot (scenario order). `fallen`: the run's fall detector has
  // fired; nothing is measured from then on. Never allocates (but see above).
  void push(double t, const double* telemetry, const Eigen::Vector3d& com, const WalkingFootSample* feet, bool fallen);
  // The metrics of the samples so far; `fall_time` is the run's first fall
  // detection (NaN: none), which the last push may not have seen.
  WalkingMetrics result(double fall_time) const;

 private:
  struct Foot {
    long contact = -1, target[3] = {-1, -1, -1};
    bool was_contact = false;
    bool pending = false;        // planned touchdown seen, not yet on the ground
    bool in_stance = false;      // anchored: measuring slip
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
    long step = -1;              // steps_ index of the stance being measured, -1: the initial stance
    double initial_slip = NAN;
    bool ground = false;  // at the last sample
  };
  long phase_ = -1, step_ = -1, com_des_[3] = {-1, -1, -1};
  double dt_;
  std::vector<std::string> names_;
  std::vector<Foot> feet_;
  bool feet_available_ = false;
  bool started_ = false, final_ = false, fallen_ = false;
  double t0_ = NAN, t_final_ = NAN, t_last_ = NAN;
  int swings_planned_ = -1;
  int swings_ended_ = -1;
  double iae_ = 0, err_max_ = 0, final_err_ = NAN;
  std::vector<WalkingStep> steps_;  // foot names filled in by result()
  std::vector<int> step_foot_;
};

}  // namespace pb::host
