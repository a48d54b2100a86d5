// pushbench rigid-body model: the controller's model of the robot.
//
// Model = static description built once from URDF; Data = per-call workspace,
// preallocated by its constructor, so that the algorithms below never allocate.
//
// Conventions (docs/model.md has the full story):
//   q  = [ p (3), quat (4: w, x, y, z), joint positions (nj) ]      nq = 7 + nj
//   v  = [ v_b (3), w_b (3), joint velocities (nj) ]                 nv = 6 + nj
//        v_b: linear velocity of the base-link origin, w_b: angular velocity,
//        both expressed in the BASE frame (Pinocchio's free-flyer convention).
//   Joint order: depth-first from the root link, children in URDF document
//   order (for Draco2 and Valkyrie this is the document order of the joints).
//   6-D quantities are stacked [linear; angular] (twists, Jacobian rows,
//   momenta, wrenches [force; torque]).
//   Frame Jacobians are expressed in the world orientation at the frame origin
//   ("local world aligned"): J * v = [ d/dt p_frame (world) ; omega_frame (world) ].
//   Tangent-space differences: difference(q0, q1) = v such that
//   integrate(q0, v, 1) = q1; the base part uses the base-frame log map.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

namespace pb::model {

// Thrown by the builders for bad input; what() is one line naming the file,
// the place and the problem, e.g. "robots/x.urdf: link 'Torso': mass is NaN".
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Rigid-body inertia expressed in the body frame.
struct Inertia {
  double mass = 0.0;                                        // [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();            // [m] CoM in body frame
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();    // [kg m^2] about CoM, body axes
};

// Spatial inertia about a frame's origin, in that frame's axes: mass, first
// moment h = m c and rotational inertia about the origin (not about the CoM).
// Compact form of the 6x6 [m 1, -h^; h^, I] used by the algorithms.
struct SpatialInertia {
  double mass = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
};

// A named frame rigidly attached to a body (a URDF link, including links
// merged through fixed joints).
struct Frame {
  std::string name;
  int body = 0;                                             // index into Model::bodies
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  // frame pose in body frame
};

struct Model {
  int nq = 0;   // 7 + nj
  int nv = 0;   // 6 + nj
  int nj = 0;   // actuated (revolute) joints = bodies - 1

  // Bodies: 0 is the floating base (URDF root link); body i > 0 is moved by
  // joint i - 1 and has parent[i] < i.
  std::vector<std::string> body_names;
  std::vector<int> parent;                        // parent[0] = -1
  std::vector<Eigen::Isometry3d> joint_placement; // joint frame in parent body frame at q = 0
  std::vector<Eigen::Vector3d> joint_axis;        // unit axis in the joint (child body) frame
  std::vector<Inertia> inertias;                  // per body, fixed children merged in

  std::vector<std::string> joint_names;           // [nj], joint j moves body j + 1
  Eigen::VectorXd lower, upper, velocity_limit, effort_limit;  // [nj]

  std::vector<Frame> frames;                      // every URDF link, by name
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
  double total_mass = 0.0;

  int frameId(const std::string& name) const;     // -1 if absent
  int jointId(const std::string& name) const;     // -1 if absent
  Eigen::VectorXd neutral() const;                // base at origin, identity, joints 0
};

// Build from a URDF file or text. `source_name` is used in error messages.
Model buildModelFromUrdfFile(const std::string& path);
Model buildModelFromUrdfString(const std::string& xml, const std::string& source_name);

// Per-call workspace. Sized by the constructor; the algorithms fill it.
struct Data {
  explicit Data(const Model& model);

  // forwardKinematics
  std::vector<Eigen::Isometry3d> oMb;     // body poses in world
  std::vector<Vector6d> v_body;           // body spatial velocity, body frame [lin; ang]
  std::vector<Vector6d> a_bias;           // body spatial acceleration with vdot = 0 (body frame)

  // crba / rnea / gravity
  Eigen::MatrixXd M;                      // [nv x nv] symmetric mass matrix
  Eigen::VectorXd tau;                    // rnea output [nv]
  Eigen::VectorXd b;                      // nonlinear effects b(q, v) = C v + g  [nv]
  Eigen::VectorXd g;                      // generalized gravity [nv]

  // center of mass
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d vcom = Eigen::Vector3d::Zero();
  Matrix3Xd J_com;                        // [3 x nv]
  Eigen::Vector3d dJcom_v = Eigen::Vector3d::Zero();  // Jdot_com * v

  // centroidal
  Matrix6Xd A_G;                          // centroidal momentum matrix [6 x nv], about the CoM, world axes
  Vector6d h_G = Vector6d::Zero();        // A_G v = [linear momentum; angular momentum about CoM]
  Vector6d dAG_v = Vector6d::Zero();      // Adot_G * v
  Matrix6Xd H_G;                          // d(A_G(q) v)/dq at fixed v, tangent-space columns (paper eq. 23)

  // intermediate results kept by the algorithms (read-only for callers)
  std::vector<Eigen::Isometry3d> liMi;    // body pose in its parent body frame (forwardKinematics)
  std::vector<Eigen::Vector3d> axis_world;  // joint axis in world axes, [nbodies], entry 0 unused
  std::vector<SpatialInertia> Ycrb;       // composite inertias about the base origin, world axes (crba)
  std::vector<SpatialInertia> Y_G;        // composite inertias about the CoM, world axes (centroidalMomentum)
  std::vector<Vector6d> h_sub;            // subtree momenta about the CoM, world axes (centroidalMomentum)
  std::vector<Vector6d> v_G;              // body velocities as world twists at the CoM point (centroidalMomentum)
  std::vector<Vector6d> f;                // body forces, body frames (rnea)
  Eigen::VectorXd q_fk, v_fk;             // the state forwardKinematics last ran at
  long fk_count = 0;                      // forwardKinematics calls; centroidal_at records the one it used
  long centroidal_at = -1;

  // scratch space owned by the algorithms (do not rely on its contents)
  std::vector<Eigen::Matrix<double, 6, 6>> scratch66;
  std::vector<Vector6d> scratch6;
  Eigen::MatrixXd scratchXX;
  Eigen::VectorXd scratchX;
};

// ---- configuration space -------------------------------------------------
Eigen::VectorXd integrate(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double dt);
Eigen::VectorXd difference(const Model& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);
void integrateInPlace(const Model& model, Eigen::Ref<Eigen::VectorXd> q, const Eigen::Ref<const Eigen::VectorXd>& v, double dt);
void differenceInPlace(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0, const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out);

// ---- algorithms (each in its own source file) -----------------------------
// forward_kinematics.cpp: body poses, velocities and bias accelerations.
void forwardKinematics(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
// crba.cpp: data.M. Uses the poses of the last forwardKinematics if it ran at this q
// (otherwise recomputes them).
const Eigen::MatrixXd& crba(const Model& model, Data& data, const Eigen::VectorXd& q);
// rnea.cpp: inverse dynamics tau = M a + b; also nonLinearEffects and gravity.
// Reuse forwardKinematics results at the same (q, v), recompute otherwise.
const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a);
const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
const Eigen::VectorXd& computeGravity(const Model& model, Data& data, const Eigen::VectorXd& q);

// jacobian.cpp: after forwardKinematics(q, v).
Eigen::Isometry3d framePlacement(const Model& model, const Data& data, int frame_id);
void frameJacobian(const Model& model, const Data& data, int frame_id, Eigen::Ref<Matrix6Xd> J);  // 6 x nv
// Classical acceleration bias: [d/dt(J) v] = [p_ddot ; omega_dot] of the frame when vdot = 0 (world axes).
Vector6d frameJdotV(const Model& model, const Data& data, int frame_id);
// Same for a point given in a body frame (e.g. a contact point).
void pointJacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& point_in_body, Eigen::Ref<Matrix3Xd> J);
// Classical acceleration bias of that point: p_ddot (world axes) when vdot = 0.
Eigen::Vector3d pointJdotV(const Model& model, const Data& data, int body, const Eigen::Vector3d& point_in_body);

// center_of_mass.cpp: com, vcom, J_com, dJcom_v. After forwardKinematics(q, v).
void centerOfMass(const Model& model, Data& data);

// centroidal.cpp: A_G, h_G, dAG_v, and H_G. After forwardKinematics(q, v)
// (centroidalMomentum also refreshes data.com).
void centroidalMomentum(const Model& model, Data& data);
// H_G (paper eq. 23), analytic, O(n). Reuses forwardKinematics/centerOfMass/
// centroidalMomentum results when they were computed at this (q, v); otherwise
// it runs them first.
void centroidalMomentumDerivativeWrtQ(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v);

// ---- base velocity conventions (ABI <-> model) ----------------------------
// The ABI passes the base twist in the world frame; the model's v holds it in
// the base frame: v_b = R^T v_world, w_b = R^T w_world, R = R(quat).
// quat_wxyz is (w, x, y, z); it is normalised (a zero quaternion throws ModelError).
Vector6d baseVelocityFromWorldTwist(const Eigen::Vector4d& quat_wxyz, const Eigen::Vector3d& lin_world, const Eigen::Vector3d& ang_world);
Vector6d worldTwistFromBaseVelocity(const Eigen::Vector4d& quat_wxyz, const Vector6d& v_base);  // returns [v_world; w_world]

}  // namespace pb::model
