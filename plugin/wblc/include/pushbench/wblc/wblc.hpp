// Wblc: the fixed-gain Whole-Body Locomotion Controller of Lee et al. 2021,
// Section 2.1 (eqs. 1-6), on pb::model and pb::qp. docs/wblc.md has the
// formulation and every choice.
//
// One tick (step):
//   1. model quantities at (q, v): FK, CoM, M (CRBA), b (RNEA), contact
//      Jacobians J_c and Jdot_c v;
//   2. tasks (task.hpp): each samples its reference (the configured CoM
//      reference, a hold, or an attached reference object) and returns J,
//      Jdot v and its task-space command;
//   3. kinematic level, eqs. (3)-(4): q^d, qd^d, qdd^d (KinematicWbc);
//   4. QP input qdd: actuated rows qdd^d + K_p^h e + K_d^h edot with
//      e = q^d - q (= dq) and edot = qd^d - qd; floating rows 0;
//   5. dynamic level, eq. (5)-(6): contact forces, dqdd, tau_ff (DynamicWbc);
//   6. joint command, eq. (2) in the configured form:
//        plain (default):  tau = tau_ff + K_p e + K_d edot   (reference simulator)
//        mass_weighted:    tau = tau_ff + S M [0; K_p e + K_d edot]  (paper's (2))
//   On a failed QP: tau_ff = last good tau_ff (gravity torques S g if none yet),
//   the PD is still added, and last().qp_fail is set.
//
// API for the adaptive layer (plugin/adaptation): every quantity it needs is
// public and explicit. Vectors indexed by joint use the MODEL joint order
// (model().joint_names); vectors over the tangent space have nv entries.
//   setQpGains(kp_h, kd_h)  -- K_p^h, K_d^h used from the next step on [nj]
//   nominalQpKp()/Kd()      -- the configured K_p^h, K_d^h
//   qpKp()/qpKd()           -- the ones in use
//   jointKp()/jointKd()     -- K_p, K_d of eq. (2)
//   last()                  -- TickOutput of the last step (q^d, qd^d, qdd^d,
//                              tau_ff, tau_cmd, planned contact forces with
//                              their world application points, QP status...)
//   previousQ()/previousV() -- (q^P, qd^P): the state of the tick before the last
//   model(), data()         -- the controller model and its workspace, holding
//                              the quantities of the last step at (q, v)
// Per-tick inputs for a walking layer (all allocation-free, used from the next step):
//   task(k) / taskIndex(name) -- the tasks; PointTask / PoseTask::setSource()
//                              attaches a reference object (e.g. a
//                              TrajectoryPointReference set every tick)
//   setContactCap(i, N)      -- contact i's normal-force cap instead of the
//                              configured ramps (useConfiguredContactCap(i) undoes it)
//   setContactAccelerationWeight(i, w) -- W_xc of contact i (eq. 39 interpolation)
//   setContactInKinematics(i, on) -- contact i in the IK's contact null space or not
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "pushbench/locomotion/walking_generator.hpp"
#include "pushbench/model/model.hpp"
#include "pushbench/qp/qp.hpp"
#include "pushbench/wblc/config.hpp"
#include "pushbench/wblc/contact_wrench_cone.hpp"
#include "pushbench/wblc/dynamic_wbc.hpp"
#include "pushbench/wblc/kinematic_wbc.hpp"
#include "pushbench/wblc/reference.hpp"
#include "pushbench/wblc/task.hpp"

namespace pb::wblc {

// Measured state in model coordinates (see model.hpp): q [nq], v [nv] with the
// base twist in the base frame. Sized by Wblc::makeInput().
// A measured contact wrench (pb_state.contact_wrench, ABI minor 2): [force; torque] in the
// axes of a contact frame, about its origin.
struct MeasuredWrench {
  int frame = -1;  // model frame id of the host's contact frame (-1: not a frame of the model)
  Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
};

struct RobotInput {
  double time = 0.0;
  Eigen::VectorXd q, v;
  // By host contact frame, sized once (the plugin glue); read only when `wrenches_measured`.
  std::vector<MeasuredWrench> wrenches;
  bool wrenches_measured = false;
};

struct ContactOutput {
  std::string frame;
  ContactType type = ContactType::Point;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // application point, world [m]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // contact frame orientation, world
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // planned force F_c*, world [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // planned couple about `point` (surface only) [N m]
  double cap = 0.0;                                  // normal-force cap in use [N]
};

struct TickOutput {
  double time = 0.0;
  Eigen::VectorXd q_des, qd_des, qdd_des;  // kinematic level: [nq], [nv], [nv]
  Eigen::VectorXd qdd_cmd;                 // QP input qdd (floating rows 0) [nv]
  Eigen::VectorXd dqdd;                    // QP correction dqdd* [nv]
  Eigen::VectorXd qdd_star;                // qdd_cmd + dqdd* [nv]
  Eigen::VectorXd tau_ff, tau_cmd;         // [nj], model joint order
  std::vector<ContactOutput> contacts;     // config order
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_des = Eigen::Vector3d::Zero();
  Eigen::Vector3d vcom = Eigen::Vector3d::Zero(), vcom_des = Eigen::Vector3d::Zero();
  qp::Status qp_status = qp::Status::InvalidInput;
  int qp_iterations = 0;
  double qp_solve_us = 0.0;
  bool qp_fail = false;
  double tick_us = 0.0;                    // time inside step()
};

// Named scalar channels, fixed after construction (the plugin glue publishes them).
class Telemetry {
 public:
  int add(const std::string& name);
  void set(int id, double v) { values_[static_cast<std::size_t>(id)] = v; }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<std::string> names_;
  std::vector<double> values_;
};

class Wblc {
 public:
  // `model` is the controller's model; `control_period` [s].
  Wblc(const WblcConfig& config, pb::model::Model model, double control_period);

  RobotInput makeInput() const;
  // Start from this state: captures the hold targets (CoM, orientation,
  // posture joints not given in the config) and q^P = q.
  void reset(const RobotInput& in);
  // One tick. Writes nj torques (model joint order) into tau_out. Returns
  // false if the QP failed (tau_out then holds the safe command).
  bool step(const RobotInput& in, double* tau_out);

  void setQpGains(const Eigen::VectorXd& kp_h, const Eigen::VectorXd& kd_h);
  // A known external generalized force [nv] (e.g. J_t^T F^ of an estimated push), from the
  // next step on: the QP's dynamics (5)-(6) become M qdd + b = S^T tau + J_c^T F_c + it, so the
  // planned contact forces and the feed-forward torques hold it. Never set: exactly the paper's QP.
  void setExternalForce(const Eigen::Ref<const Eigen::VectorXd>& generalized_force);
  // [m/s^2] a known external force over the robot's mass, handed to the walking generator
  // (WalkingInput::external_acceleration) from the next step on; no effect without `walking:`.
  void setWalkingExternalAcceleration(const Eigen::Vector3d& a) { walk_in_.external_acceleration = a; }
  void setJointGains(const Eigen::VectorXd& kp, const Eigen::VectorXd& kd);
  const Eigen::VectorXd& nominalQpKp() const { return kp_h_nominal_; }
  const Eigen::VectorXd& nominalQpKd() const { return kd_h_nominal_; }
  const Eigen::VectorXd& qpKp() const { return kp_h_; }
  const Eigen::VectorXd& qpKd() const { return kd_h_; }
  const Eigen::VectorXd& jointKp() const { return kp_; }
  const Eigen::VectorXd& jointKd() const { return kd_; }

  const TickOutput& last() const { return out_; }
  const Eigen::VectorXd& previousQ() const { return q_prev_; }
  const Eigen::VectorXd& previousV() const { return v_prev_; }
  const pb::model::Model& model() const { return model_; }
  pb::model::Data& data() { return data_; }
  const WblcConfig& config() const { return cfg_; }
  double controlPeriod() const { return dt_; }
  const DynamicWbc& dynamicWbc() const { return dyn_; }

  // Tasks in hierarchy order (config order).
  int taskCount() const { return static_cast<int>(task_objs_.size()); }
  Task& task(int k) { return *task_objs_[static_cast<std::size_t>(k)]; }
  const Task& task(int k) const { return *task_objs_[static_cast<std::size_t>(k)]; }
  int taskIndex(const std::string& name) const;  // -1 if none
  const std::vector<TaskState>& taskStates() const { return tasks_; }
  // The CoM task's configured reference (reference.com); a CoM task without an
  // attached source follows it.
  const TrajectoryPointReference& configuredComReference() const { return com_cfg_; }

  // Contacts in config order.
  int contactCount() const { return static_cast<int>(slots_.size()); }
  int contactIndex(const std::string& frame) const;  // -1 if none
  // Normal-force cap [N] of contact i from the next step on (cap >= 0, finite),
  // replacing f_max times the configured ramps; f_min is lowered to it if needed.
  void setContactCap(int i, double cap);
  void useConfiguredContactCap(int i);
  // W_xc of contact i (every row of its acceleration), > 0, from the next step on.
  void setContactAccelerationWeight(int i, double w);
  // The walking generator (config `walking:`), null without one. When present it
  // drives, every tick before the tasks, the CoM, pelvis and foot task
  // references, both feet's caps, W_xc and kinematic contact set.
  const pb::locomotion::WalkingGenerator* walking() const { return walk_.get(); }
  // Whether step() reads measured contact wrenches (RobotInput::wrenches): `walking.touchdown:
  // force` reads the walking contacts' normal forces. The frames it needs them of, else empty.
  std::vector<std::string> framesNeedingWrench() const;

  // Whether contact i constrains the kinematic level (its rows of J_c in eq. 3's
  // N_0; default true). A swing foot leaves it; it stays in the QP with cap 0.
  void setContactInKinematics(int i, bool on);
  bool contactInKinematics(int i) const { return kin_on_[static_cast<std::size_t>(i)] != 0; }
  const KinematicWbc& kinematicWbc() const { return kin_; }

  // Channels: tick_us, qp.status, qp.iterations, qp.fail, qp.solve_us,
  // com.x/y/z, com.des.x/y/z, fc.<frame>.x/y/z (+ .tx/.ty/.tz for surfaces),
  // gain.kp_h.<joint>, gain.kd_h.<joint>, tau_ff.<joint>. A wrapping
  // controller may add its own channels before the first step.
  Telemetry& telemetry() { return tel_; }
  const Telemetry& telemetry() const { return tel_; }

 private:
  // Construction steps, in order.
  void buildGains();
  void buildContacts();
  std::vector<int> buildTasks();
  void buildWalking();
  void buildQp(const std::vector<int>& dims);
  void buildBuffers();
  void buildTelemetry();

  // The tick's steps, in order (the numbers of "One tick" above).
  void acceptState(const RobotInput& in);
  void updateModel(double t);                   // 1.
  void updateContact(std::size_t i, double t);  // 1., contact i
  void solveKinematics(double t);               // 2.-3.
  void setQpInput();                            // 4.
  bool solveDynamics();                         // 5.
  void jointCommand(double* tau_out);           // 6.

  void evaluateTasks(double t);
  void readFootForces(const RobotInput& in);  // walk_in_.foot_normal_force from the measured wrenches
  void updateWalking(double t);
  void publish();

  WblcConfig cfg_;
  pb::model::Model model_;
  pb::model::Data data_;
  double dt_;
  int nq_, nv_, nj_, nc_ = 0, ncr_ = 0;

  struct ContactSlot {
    int frame_id = -1, offset = 0, rows_offset = 0;
    ContactType type = ContactType::Point;
    Eigen::Matrix<double, kSurfaceCwcRows, 6> cwc_local;
  };
  std::vector<ContactSlot> slots_;
  std::vector<std::unique_ptr<Task>> task_objs_;
  int com_task_ = -1;  // index of the first CoM task, -1 if none
  std::vector<double> cap_external_;  // NaN: the configured ramps
  std::vector<int> kin_on_;           // 1: contact in the kinematic level
  int kin_off_count_ = 0;
  Eigen::MatrixXd Jc_kin_;
  std::unique_ptr<pb::locomotion::WalkingGenerator> walk_;
  pb::locomotion::WalkingInput walk_in_;
  int walk_contact_[2] = {-1, -1};
  TrajectoryPointReference com_walk_;
  TrajectoryPoseReference foot_walk_[2], pelvis_walk_;
  // Planned footstep of each foot's current (in stance: last) swing; its start pose before the first.
  Eigen::Vector3d walk_target_[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int t_walk_ = -1;  // first walking telemetry channel
  std::vector<TaskState> tasks_;

  Eigen::VectorXd kp_, kd_, kp_h_, kd_h_, kp_h_nominal_, kd_h_nominal_;
  Eigen::VectorXd q_, v_, q_prev_, v_prev_;
  Eigen::MatrixXd Jc_;
  Eigen::VectorXd Jcdot_v_;
  pb::model::Matrix6Xd J6_;
  ComReference com_ref_;
  TrajectoryPointReference com_cfg_;
  PointSample com_sample_;
  Eigen::Vector3d com_acc_ref_ = Eigen::Vector3d::Zero();  // reference CoM acceleration this tick
  KinematicWbc kin_;
  DynamicWbc dyn_;
  Eigen::VectorXd tau_ff_good_, pd_, pd_full_, mpd_;
  bool external_on_ = false;              // setExternalForce was called
  Eigen::VectorXd external_, b_external_;  // [nv] its force, and b - it
  bool have_good_ = false;
  TickOutput out_;

  Telemetry tel_;
  int t_tick_, t_status_, t_iter_, t_fail_, t_solve_, t_com_, t_com_des_, t_fc_, t_kph_, t_kdh_, t_tauff_;
};

// Build from the plugin's inputs: the model from `urdf_text` (or from the
// config's model.urdf, resolved relative to config_path), gravity overridden.
// `plugin_keys`: as parseConfig's; `config_origins`: where each key of
// config_text came from (CreateContext::config_origins), named by every message.
std::unique_ptr<Wblc> makeWblc(const std::string& config_text, const std::string& config_path,
                               const std::string& urdf_text, const std::string& urdf_path,
                               const Eigen::Vector3d& gravity, double control_period,
                               const std::set<std::string>& plugin_keys = {},
                               const std::map<std::string, std::string>& config_origins = {});

}  // namespace pb::wblc
