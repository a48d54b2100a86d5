// pushbench gain adaptation (Lee et al. 2021, Section 3, Algorithm 1).
//
// The adaptation is a pure function of explicit inputs: two model snapshots
// (the previous control tick P and the current one), the kinematic-level
// configuration q^d, the contact forces the last QP planned, and the
// joint-level and nominal QP gains. It produces the QP gains for the next
// tick, k^h = k^h_nominal + eps (recomputed from the nominal values every
// tick), and everything worth logging. docs/adaptation.md derives each step.
//
// Layout (Pinocchio-like: the static description is separated from the
// workspace, one algorithm per source file):
//   Config           parsed `adaptation:` section (config.cpp)
//   AdaptationModel  static: frame ids, coefficients, bounds (adaptation_model.cpp)
//   Snapshot         model quantities at one tick (snapshot.cpp)
//   AdaptationData   workspace + outputs, sized once (adaptation_data.cpp)
//   estimateDisturbance       eqs. (15)-(17)     disturbance_estimate.cpp
//   estimateFromDynamics      option `estimate_contacts: dynamics`: contact and push wrenches
//                             from the full dynamics with the applied torques  dynamics_estimate.cpp
//   linearisationGains        k^f, k^tau of (20), (24)   closed_loop_terms.cpp
//   closedLoopTerms           eqs. (22), (25), (27), (28)  closed_loop_terms.cpp
//   invariantLinearisationGains  laws `invariant`, `coupling`: |q^d - q^P| in (20), (24)  invariant_law.cpp
//   stiffnessTerms            law `stiffness`: z from F^_t, J_CoM and M_ii  stiffness_law.cpp
//   supportWeight             option `support_weight`: load balance of the planned contacts  support_weight.cpp
//   updateGains               eq. (35), Conditions 1-3  gain_update.cpp
//   adaptGains                Algorithm 1 (all of the above)  adapt_gains.cpp
// Nothing allocates after construction.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <pushbench/model/model.hpp>
#include <pushbench/sdk/config_error.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace YAML {
class Node;
}
namespace pb::config {
class Source;
}

namespace pb::adaptation {

// Bad configuration or inconsistent input; what() is "FILE: PLACE: PROBLEM". A
// pb::config::ConfigError: raised while a controller is created, it is always about
// the configuration (a refused configuration to the plugin glue); raised by a step,
// the step fails.
class AdaptationError : public pb::config::ConfigError {
 public:
  using pb::config::ConfigError::ConfigError;
};

// The `adaptation:` section of a controller config. Defaults are the paper's
// Draco values or, where the paper gives none, the authors' reference
// implementation (docs/adaptation.md, "Defaults").
struct Config {
  // How the disturbance is linearised in joint space before (28)
  // (docs/adaptation.md, "Laws"):
  //   Paper      k_pi = eta (q^d_i - q^P_i), eq. (20) as printed: a signed
  //              per-joint factor, so z_i flips with joint i's axis convention.
  //   Invariant  z_i = eta |q^d_i - q^P_i| |[M^-1 J_t^T A]_ii| = |z_i of the paper|:
  //              the paper's magnitude, always read as destabilising (stiffens).
  //   Coupling   k_pi = eta |q^d_i - q^P_i|: the paper's magnitude with the sign
  //              left to the (axis-invariant) coupling [M^-1 J_t^T A]_ii.
  //   Stiffness  z_i = [J_CoM^T K_w J_CoM]_ii / M_ii with the world-frame
  //              stiffness K_w = f_h f_h^T / (|f_h| stiffness_length) of the
  //              estimated horizontal push f_h (no joint-coordinate factor).
  enum class Law { Paper, Invariant, Coupling, Stiffness };
  Law law = Law::Paper;
  double stiffness_length = 0.005;  // [m] law Stiffness: deflection at which K_w would hold f_h
  // Disturbance point r_t (eq. 17) and its Jacobian J_t (eq. 28): a model
  // frame (URDF link) plus an offset in that frame. "" = the root link.
  std::string disturbance_frame;
  Eigen::Vector3d disturbance_offset = Eigen::Vector3d::Zero();
  // Linearisation coefficients, k^f_pi = eta (q^d_i - q^P_i), k^f_di = xi dt k^f_pi.
  // eta <= 0 means "2 / dt" (reference). The torque side (24) defaults to the same.
  double eta_f = 0.0;
  double xi_f = 100.0;
  double eta_tau = 0.0;       // <= 0: same as eta_f
  double xi_tau = -1.0;       // < 0: same as xi_f
  // Closed-loop targets of (35): (W_n^d)^2 and zeta^d. wn_squared <= 0 means
  // the reference rule (W_n^d)^2 = k^_p per joint (so eps_p = z_p). damping_ratio
  // <= 0 (`nominal`) means each joint's own nominal ratio k^_d / (2 sqrt(k^_p)): with
  // the reference rule the update then only cancels z (eps_p = z_p, eps_d = z_d).
  double wn_squared = 0.0;
  double damping_ratio = 1.5;
  // Condition 3 bounds (paper's Draco values, Section 4.1; the reference
  // implementation used [-100, 500] and [-5, 60]).
  double eps_p_min = -100.0, eps_p_max = 350.0;
  double eps_d_min = -10.0, eps_d_max = 60.0;
  // false: the damping line of (35) uses the unclamped eps_p (so its square root
  // is sqrt((W_n^d)^2)); true: the clamped eps_p, as the reference implementation
  // does, so a clamped stiffness gets the damping ratio zeta^d of what it delivers.
  bool clamp_inside_sqrt = false;
  std::vector<std::string> zero_eps_d_joints;  // eps_d forced to 0 there (e.g. ankles)
  // Sigma_a = S^T S in (28): keep only the actuated rows of J_t^T (as the
  // paper prints it). Default false = the reference implementation's
  // M^-1 J_t^T: with Sigma_a, a wrench on the floating-base link (the paper's
  // pelvis pushes) has J_t zero in every joint column, so Z = 0 identically.
  bool sigma_a = false;
  // false: z = 0 (only the nominal re-tuning of (35) to zeta^d remains).
  bool z_terms = true;
  // Scale the adaptation by the support weight w in [0, 1] of the planned contact
  // forces (supportWeight): z -> w z, and the damping target of (35) blended from
  // each joint's nominal ratio (w = 0) to damping_ratio (w = 1). With the reference
  // rule (W_n^d)^2 = k^_p that is eps = w eps(unweighted); w = 0 gives the nominal
  // gains (docs/adaptation.md, "Support weight"). Point contacts, or surfaces by their CoP margin.
  bool support_weight = false;
  // With the support weight: the height [m] of a contact above the lowest contact of its foot
  // (along its normal) at which it counts as off the ground; its planned load counts in the
  // foot's balance by max(0, 1 - height / support_lift). 0 (`off`): the planned loads alone.
  // A value above what the sole and ground deflect between two contacts of one foot
  // (docs/adaptation.md, "Grounded contacts").
  double support_lift = 0.0;
  // With the support weight, which support each joint's loop (34) is taken to rest on:
  //   Robot  every joint gets the robot's weight w (sum over the feet);
  //   Foot   a joint on the chain from the root to exactly one foot f rests on that foot as
  //          far as f carries load: w_j = n_f min f_n / F_max + (1 - F_f / F_max) w, F_f the
  //          foot's planned normal load, F_max the largest of them; the most loaded foot gives
  //          its own balance, an unloaded foot's leg w; joints above several feet get w
  //          (docs/adaptation.md, "Per-foot support").
  enum class SupportScope { Robot, Foot };
  SupportScope support_scope = SupportScope::Robot;
  // Algorithm 1 applies eps only if these conditions hold (else nominal gains). Condition 3 is a
  // clamp of eps to its bounds; gate_condition3 also gates on it (no clamp active), as printed.
  bool gate_condition1 = true;
  bool gate_condition2 = true;
  bool gate_condition3 = false;
  // Moving averages [s] (0 = off): of the displayed estimate F^_t (reference
  // 30 ms), and of z_p, z_d before they enter (35) (off by default).
  double estimate_filter_window = 0.03;
  double z_filter_window = 0.0;
  // The CoM acceleration p_ddot of (16) (docs/adaptation.md, "Estimate"):
  //   Velocity   (J_CoM(q) q_dot - J_CoM(q^P) q_dot^P) / dt: exact for a world that steps with
  //              semi-implicit Euler (p - p^P = p_dot dt, as ODE does);
  //   Paper      eq. (15), p_dot = 2 (p - p^P)/dt - p_dot^P: exact for the trapezoidal rule
  //              (p - p^P = (p_dot^P + p_dot) dt / 2); under semi-implicit Euler it returns 2 p_ddot.
  enum class Acceleration { Velocity, Paper };
  Acceleration estimate_acceleration = Acceleration::Velocity;
  // The contact wrenches subtracted in (16)-(17):
  //   Planned    the paper's: the wrenches the last QP planned (no force sensing);
  //   Dynamics   the wrenches (and the push) that make the full dynamics M q_ddot + b = S^T tau +
  //              J_c^T F_c + J_t^T F_t hold with the torques actually applied and the measured
  //              q_ddot = (q_dot - q_dot^P)/dt, in least squares (estimateFromDynamics). Also without
  //              force sensing: the joint torques are the controller's own output.
  enum class Contacts { Planned, Dynamics };
  Contacts estimate_contacts = Contacts::Planned;
  // Estimate_contacts dynamics: Tikhonov weight [m^2] on the wrenches, so that a wrench the
  // torques cannot see (a straight leg) comes out as zero rather than as noise.
  double estimate_regularisation = 1e-6;
  // Uses of the estimate beyond the paper (the paper's law reads F^ nowhere; docs/adaptation.md,
  // "Using the estimate"). Both act on the filtered F^ from the next tick on; off by default.
  //   push_lean         walking: the DCM and CoM references lean into the push, every VRP shifted
  //                     by -f^_h h / (m g) (WalkingInput::external_acceleration), at most
  //                     push_lean_max [m];
  //   push_feedforward  the QP's dynamics include J_t^T F^ (Wblc::setExternalForce), so its
  //                     contact forces and feed-forward torques hold the push.
  bool push_lean = false;
  double push_lean_max = 0.1;
  bool push_feedforward = false;
};

// Parse `node` (the adaptation map; a null/undefined node gives the defaults).
// `source` names the file in error messages; unknown keys are errors.
Config parseConfig(const YAML::Node& node, const std::string& source);
// The same inside a document read through `source` (e.g. one the host composed, pb::config::Source::composed).
Config parseConfig(const YAML::Node& node, const pb::config::Source& source);

// A point contact of the controller, as the support weight needs it: the model
// frame it sits on (contacts on frames of the same body form one foot) and its
// world normal. Listed in the order of PlannedContacts' columns.
struct SupportContact {
  std::string frame;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  bool surface = false;  // false: a point contact (force, 3 rows); true: a surface (force and moment, 6 rows)
  // A surface's sole rectangle in the contact frame: half extents along its x and y axes [m] and
  // its centre, on the plane z = center.z (the support weight's CoP margin).
  double half_length = 0.0, half_width = 0.0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
};

// Static part: resolved frame, joint masks, coefficients.
struct AdaptationModel {
  // `contacts` is needed only with config.support_weight (else it may be empty).
  // `source` names where each key came from in messages (Source::at).
  AdaptationModel(const model::Model& model, const Config& config, double dt, const pb::config::Source& source,
                  const std::vector<SupportContact>& contacts = {});
  AdaptationModel(const model::Model& model, const Config& config, double dt, const std::string& source = "adaptation",
                  const std::vector<SupportContact>& contacts = {});

  Config config;
  int nv = 0, nj = 0;
  double dt = 0.0;
  double total_mass = 0.0;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  int disturbance_frame_id = 0;
  Eigen::Vector3d disturbance_offset = Eigen::Vector3d::Zero();  // in that frame
  double eta_f = 0.0, xi_f = 0.0, eta_tau = 0.0, xi_tau = 0.0;
  Eigen::VectorXd eps_d_mask;  // [nj] 0 on zero_eps_d_joints, 1 elsewhere
  int estimate_filter_length = 1;  // samples (1 = no filtering)
  int z_filter_length = 1;
  // Support weight: per contact its foot (index into foot_size) and world normal.
  std::vector<int> contact_foot;   // [nc]
  std::vector<int> foot_size;      // contacts per foot
  std::vector<int> joint_foot;     // [nj] the one foot whose chain holds joint j, -1 if none or several
  Eigen::Matrix3Xd contact_normal;  // [3 x nc], unit
  // Every contact's frame and wrench rows, in the order of PlannedContacts' columns.
  std::vector<int> contact_frame;    // [nc] model frame ids
  std::vector<int> contact_rows;     // [nc] 3 (point) or 6 (surface)
  int contact_dim = 0;               // sum of contact_rows
  std::vector<SupportContact> contact_spec;  // [nc] as given (the surfaces' rectangles)
};

// Model quantities at one tick, computed once and used twice: as "current"
// at this tick and as "previous" (superscript P) at the next one.
struct Snapshot {
  Snapshot(const model::Model& model, const AdaptationModel& amodel);

  model::Data data;        // FK, M (crba), com, J_com, A_G, h_G, H_G at (q, v)
  Eigen::VectorXd q, v;    // [nq], [nv]
  Eigen::Vector3d r_t = Eigen::Vector3d::Zero();  // disturbance point, world
  model::Matrix6Xd J_t;    // its Jacobian, world-aligned, [linear; angular]
  // With estimate_contacts dynamics only (else empty): data.b = b(q, v), and the contact
  // Jacobians stacked in AdaptationModel's order, world-aligned [linear; angular] rows [contact_dim x nv].
  Eigen::MatrixXd J_c;
  model::Matrix6Xd J6;     // scratch
  bool valid = false;
};
// Fill `snap` at (q, v). Allocation-free.
void evaluateSnapshot(const model::Model& model, const AdaptationModel& amodel, Snapshot& snap,
                      const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v);

// Contact forces the last QP planned, world frame, one column per contact
// (torques may have 0 columns for point contacts). Points are world positions.
struct PlannedContacts {
  const Eigen::Matrix3Xd* forces = nullptr;
  const Eigen::Matrix3Xd* points = nullptr;
  const Eigen::Matrix3Xd* torques = nullptr;  // optional: couples about the points (surfaces)
  // World orientation of each contact frame: the support weight of a surface contact needs it.
  const std::vector<Eigen::Matrix3d>* rotations = nullptr;
};

// Moving average over a fixed window, allocation-free after construction.
class MovingAverage {
 public:
  MovingAverage(int dim, int length);
  void reset();
  // Push x, return the mean of the last min(count, length) samples.
  const Eigen::VectorXd& push(const Eigen::Ref<const Eigen::VectorXd>& x);
  const Eigen::VectorXd& mean() const { return mean_; }

 private:
  Eigen::MatrixXd buffer_;
  Eigen::VectorXd mean_;
  int next_ = 0, count_ = 0;
};

// Workspace and outputs.
struct AdaptationData {
  explicit AdaptationData(const AdaptationModel& amodel);
  void reset();

  // (15)-(17)
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();      // p_dot estimate
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();  // p_ddot estimate
  Eigen::Vector3d hdot = Eigen::Vector3d::Zero();              // h_dot estimate
  model::Vector6d F_hat = model::Vector6d::Zero();             // [f^_t; tau^_t]
  model::Vector6d F_hat_filtered = model::Vector6d::Zero();    // display filter

  // (20), (24): diagonal linearisation gains [nv]
  Eigen::VectorXd dq_des;              // q^d (-) q^P in the tangent space [nv]
  Eigen::VectorXd kp_f, kd_f, kp_tau, kd_tau;
  // (22), (25), (27): stacked [force rows; torque rows], 6 x nv
  model::Matrix6Xd Ks_p, Ks_d;
  // (28): G = M(q^P)^-1 Sigma_a J_t(q^P)^T [nv x 6], Z diagonals (actuated) [nj]
  Eigen::MatrixXd G;
  Eigen::VectorXd z_p, z_d;            // as computed (0 with z_terms off)
  Eigen::VectorXd z_p_used, z_d_used;  // after the optional filter

  // (35) and the conditions [nj]
  Eigen::VectorXd kp_hat, kd_hat;      // k + k^h_nominal
  Eigen::VectorXd eps_p_raw, eps_d_raw;  // (35) before Condition 3
  Eigen::VectorXd eps_p, eps_d;          // after the clamp and the eps_d mask
  Eigen::VectorXd kp_h, kd_h;            // QP gains for the next tick
  bool condition1 = false, condition2 = false, condition3 = false;  // 3: no clamp was active
  bool applied = false;                // eps entered the gains this tick
  double support_weight = 1.0;         // w of the support weight (1 with the option off)
  Eigen::VectorXd foot_balanced;       // [feet] n min f_n of each foot (supportWeight) [N]
  Eigen::VectorXd foot_load;           // [feet] sum f_n of each foot [N]
  Eigen::VectorXd joint_support;       // [nj] the support weight of each joint's loop (w for all with support_scope robot)
  int ticks = 0;                       // adaptGains calls since reset

  // estimate_contacts dynamics: the estimated contact wrenches, stacked as AdaptationModel's
  // contact rows (force, then moment for a surface), world axes [contact_dim]
  Eigen::VectorXd contact_wrench;

  // scratch
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd qdd, residual;       // [nv]
  Eigen::MatrixXd J_stack, normal_matrix;  // [contact_dim + 6 x nv], [contact_dim + 6]^2
  Eigen::VectorXd wrenches;            // [contact_dim + 6]
  Eigen::LLT<Eigen::MatrixXd> llt_wrench;
  Eigen::MatrixXd JtT;                 // [nv x 6]
  MovingAverage estimate_filter, z_filter;
  Eigen::VectorXd zz;                  // [2 nj] filter input
};

// (15)-(17): F^_t from the CoM motion between the two snapshots and the planned
// contact wrenches. Moments are taken about the mid-interval CoM with the
// mid-interval r_t (second-order accurate for the (h - h^P)/dt difference).
// p_ddot as config.estimate_acceleration says. With config.estimate_contacts dynamics
// the wrenches come from estimateFromDynamics instead, and `tau_applied` (the joint
// torques that acted over the interval, [nj]) is required.
void estimateDisturbance(const AdaptationModel& amodel, AdaptationData& adata, const Snapshot& prev,
                         const Snapshot& cur, const PlannedContacts& contacts,
                         const Eigen::VectorXd* tau_applied = nullptr);

// Option estimate_contacts dynamics: with q_ddot = (q_dot - q_dot^P)/dt (exact for
// semi-implicit Euler) and the applied torques, the least-squares [F_c; F_t] of
//   J_c(q^P)^T F_c + J_t(q^P)^T F_t = M(q^P) q_ddot + b(q^P, q_dot^P) - S^T tau,
// Tikhonov-regularised. Fills adata.F_hat (F_t: force and couple at r_t, world axes),
// adata.contact_wrench and adata.com_acceleration. Preconditions: both snapshots valid
// and evaluated with the option on, tau_applied of size nj. Allocation-free.
void estimateFromDynamics(const AdaptationModel& amodel, AdaptationData& adata, const Snapshot& prev,
                          const Snapshot& cur, const Eigen::VectorXd& tau_applied);

// k^f, k^tau of (20)/(24) from q^d and q^P: k_pi = eta (q^d_i - q^P_i), k_di = xi dt k_pi.
void linearisationGains(const model::Model& model, const AdaptationModel& amodel, AdaptationData& adata,
                        const Snapshot& prev, const Eigen::Ref<const Eigen::VectorXd>& q_des);

// (22), (25), (27), (28) with the gains in adata.kp_f ... kd_tau: Ks_p, Ks_d, G, z_p, z_d.
void closedLoopTerms(const AdaptationModel& amodel, AdaptationData& adata, const Snapshot& prev);

// Laws Invariant and Coupling: k^f, k^tau as (20)/(24) but with |q^d_i - q^P_i|
// (then closedLoopTerms as for the paper; Invariant then takes |z|).
void invariantLinearisationGains(const model::Model& model, const AdaptationModel& amodel, AdaptationData& adata,
                                 const Snapshot& prev, const Eigen::Ref<const Eigen::VectorXd>& q_des);

// Law Stiffness: z_pi = [J_CoM^T K_w J_CoM]_ii / M_ii with K_w from adata.F_hat_filtered,
// z_di = xi dt z_pi (Ks_p = [K_w J_CoM; 0] kept for logging).
void stiffnessTerms(const AdaptationModel& amodel, AdaptationData& adata, const Snapshot& prev);

// Support weight of the planned contact forces:
//   w = sum_feet n_foot min_{l in foot} f_n,l / sum_l f_n,l  in [0, 1],
// f_n,l = max(normal_l . f_l, 0). 1 when every foot shares its load equally among
// its contacts, 0 when every loaded foot has an unloaded contact (its CoP at an edge);
// for a two-point line foot n min / sum = 1 - |CoP - middle| / (half length).
// A surface contact is a foot of its own whose n min f_n is f_n times its CoP margin,
// min(1 - |u - c_u| / half_length, 1 - |v - c_v| / half_width) clamped to [0, 1], with
// (u, v) the planned CoP in the contact frame (contacts.torques and .rotations required).
// With config.support_lift > 0 a contact's f_n,l in the min is scaled by
// max(0, 1 - h_l / support_lift), h_l its height above the lowest contact of its foot
// along normal_l, from contacts.points (then required).
// No planned forces (first tick) or no normal load: 0. Allocation-free.
// `foot_balanced` and `foot_load` (optional, both or neither, sized to the feet) receive each
// foot's n min f_n (with the same lift scaling) and sum f_n; 0 without a plan.
double supportWeight(const AdaptationModel& amodel, const PlannedContacts& contacts,
                     Eigen::VectorXd* foot_balanced = nullptr, Eigen::VectorXd* foot_load = nullptr);

// (35), Conditions 1-3 and the update k^h = k^h_nom + eps, from adata.z_p_used,
// z_d_used (and, with config.support_weight, adata.joint_support for the damping
// target). Gains are per actuated joint in model joint order [nj].
void updateGains(const AdaptationModel& amodel, AdaptationData& adata, const Eigen::Ref<const Eigen::VectorXd>& kp,
                 const Eigen::Ref<const Eigen::VectorXd>& kd, const Eigen::Ref<const Eigen::VectorXd>& kp_h_nominal,
                 const Eigen::Ref<const Eigen::VectorXd>& kd_h_nominal);

// Algorithm 1. `prev` invalid (first tick): F^_t = 0 and z = 0.
void adaptGains(const model::Model& model, const AdaptationModel& amodel, AdaptationData& adata, const Snapshot& prev,
                const Snapshot& cur, const Eigen::Ref<const Eigen::VectorXd>& q_des, const PlannedContacts& contacts,
                const Eigen::Ref<const Eigen::VectorXd>& kp, const Eigen::Ref<const Eigen::VectorXd>& kd,
                const Eigen::Ref<const Eigen::VectorXd>& kp_h_nominal,
                const Eigen::Ref<const Eigen::VectorXd>& kd_h_nominal,
                const Eigen::VectorXd* tau_applied = nullptr);

}  // namespace pb::adaptation
