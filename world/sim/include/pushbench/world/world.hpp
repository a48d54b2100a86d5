// The simulated world: one robot built from URDF, a ground plane and optional
// static boxes, stepped by ODE at a fixed control period. This is the "real"
// robot of a run; the controller never sees it except through pb_state.
//
// Frames: world z up. Each URDF link with mass is an ODE body placed at its
// centre of mass; links joined by fixed joints are merged into their parent's
// body. Velocities returned here refer to the base *link origin* (not its CoM).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "pushbench/world/settings.hpp"

namespace pb::world {

// Any bad input (URDF, settings). what() is one line: "FILE: PLACE: PROBLEM".
class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A wrench applied for the next step only.
struct ExternalWrench {
  std::string link;                                         // URDF link name
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();  // [m] application point, link frame
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();    // [N]
  Eigen::Vector3d torque_world = Eigen::Vector3d::Zero();   // [N m] pure couple
};

struct RobotState {
  double time = 0.0;
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();              // base link origin
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();       // world, of the link origin
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();      // world
  Eigen::VectorXd q, qd;                                                // actuated joints
};

// Ground-truth contact between one link's body and the environment.
struct ContactReading {
  std::string link;
  bool in_contact = false;
  int num_points = 0;
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();   // [N] total force on the link
  Eigen::Vector3d torque_world = Eigen::Vector3d::Zero();  // [N m] about the link origin
  // The same wrench in the link frame's axes (still about its origin): what a
  // force/torque sensor at the link frame reads.
  Eigen::Vector3d force_link = Eigen::Vector3d::Zero();    // [N]
  Eigen::Vector3d torque_link = Eigen::Vector3d::Zero();   // [N m]
};

struct BodyInfo {
  std::string link;                    // the URDF link that owns the body
  std::vector<std::string> merged;     // links merged into it through fixed joints
  double mass = 0.0;
  Eigen::Vector3d com_world = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_world = Eigen::Matrix3d::Zero();  // about the body CoM, world axes
  // Body CoM velocity and angular velocity, world frame.
  Eigen::Vector3d com_velocity_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_world = Eigen::Vector3d::Zero();
};

class World {
 public:
  World(const std::string& urdf_path, const PhysicsSettings& physics, const HarnessSettings& harness);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // The model as built.
  const std::string& urdfPath() const;
  const std::string& urdfText() const;
  const std::vector<std::string>& jointNames() const;   // revolute joints, URDF document order
  const std::vector<std::string>& linkNames() const;    // every URDF link
  Eigen::VectorXd effortLimits() const;                 // [N m] per joint
  double totalMass() const;
  std::vector<BodyInfo> bodies() const;

  // Place the robot at rest (zero velocities) and anchor the harness there.
  void setInitialState(const Eigen::Vector3d& base_position, const Eigen::Quaterniond& base_orientation,
                       const Eigen::VectorXd& q);

  // Inputs for the next step().
  void setJointTorques(const Eigen::VectorXd& tau);     // held until changed
  void addExternalWrench(const ExternalWrench& w);      // cleared after the step

  // Advance one control period (physics.substeps ODE steps).
  void step();

  // Observations (after setInitialState / step).
  double time() const;
  RobotState state() const;
  Eigen::Vector3d centerOfMass() const;                 // from the simulated bodies
  Eigen::Vector3d centerOfMassVelocity() const;
  Eigen::Isometry3d linkPose(const std::string& link) const;  // any URDF link (merged ones too)
  std::vector<ContactReading> contacts(const std::vector<std::string>& links) const;
  // Links (body owners) touching the ground or terrain in the last step.
  std::vector<std::string> linksTouchingGround() const;
  bool harnessActive() const;
  Eigen::Matrix<double, 6, 1> harnessWrench() const;    // [force; torque] applied to the base last step

  // Per-tick queries by id (no string lookup, no allocation): ids from linkId(),
  // body indices in the order of bodies().
  int linkId(const std::string& link) const;            // throws WorldError for an unknown link
  int bodyOfLink(int link_id) const;
  Eigen::Isometry3d linkPose(int link_id) const;
  // All fields but `link`: ODE's contact-joint feedback (dJointSetFeedback) of the last physics
  // step, summed over the contact points of the link's body.
  void readContact(int link_id, ContactReading& out) const;
  // Per body: 1 if it touched the ground or terrain in the last step.
  const std::vector<char>& bodiesTouchingGround() const;

  // state() into caller storage: no allocation once out.q/out.qd have the right size (per-tick use).
  void readState(RobotState& out) const;
  // [rad] URDF position limits per joint (continuous joints: -inf / +inf).
  Eigen::VectorXd jointLowerLimits() const;
  Eigen::VectorXd jointUpperLimits() const;
  // Warnings ODE emitted through dMessage while this world stepped (e.g. "LCP internal error").
  std::uint64_t solverMessageCount() const;
  std::string lastSolverMessage() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pb::world
