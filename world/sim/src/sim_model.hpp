// The simulated robot as a plain description (no ODE): links, moving joints and
// rigid bodies after merging fixed joints, read from a validated URDF. This is
// the "model" half; World::Impl holds the ODE "data" built from it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace pb::world::detail {

struct SimGeom {
  enum class Kind { Box, Sphere, Cylinder };
  Kind kind = Kind::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full extents; sphere: (r,0,0); cylinder: (r,length,0)
  Eigen::Isometry3d pose_in_link = Eigen::Isometry3d::Identity();  // in the owner link frame
  std::string link;                                                  // URDF link it came from
};

// One ODE body: an owner link plus every link hanging off it through fixed joints.
struct SimBody {
  std::string link;                  // owner link
  std::vector<std::string> merged;   // links merged into it (not the owner)
  double mass = 0.0;
  Eigen::Vector3d com_in_link = Eigen::Vector3d::Zero();     // CoM in the owner link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         // about the CoM, owner link axes
  std::vector<SimGeom> geoms;
};

struct SimLink {
  std::string name;
  int parent = -1;        // parent link index (-1 for the root)
  int joint = -1;         // index into SimModel::joints if the parent joint moves, else -1
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent joint origin, parent link frame
  int body = -1;          // index of the body that carries this link
  Eigen::Isometry3d in_owner = Eigen::Isometry3d::Identity();  // this link frame in the owner link frame
};

struct SimJoint {
  std::string name;
  bool continuous = false;
  int parent_link = -1, child_link = -1;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, joint (= child link) frame
  double lower = 0.0, upper = 0.0;                  // [rad]; unused when continuous
  double effort = 0.0;                              // [N m]; +inf if the URDF gives none
};

struct SimModel {
  std::string path, text;
  std::vector<std::string> link_names;  // URDF document order
  std::vector<SimLink> links;           // topological order: root first, parents before children
  std::vector<SimJoint> joints;         // moving joints (revolute, continuous), URDF document order
  std::vector<SimBody> bodies;          // body 0 carries the root link
  double total_mass = 0.0;

  int findLink(const std::string& name) const;  // index into links, -1 if absent
};

// Reads and validates `path` (see docs/world.md). Throws WorldError "FILE: PLACE: PROBLEM".
SimModel loadSimModel(const std::string& path, bool skip_mesh_collisions);

// Link frames in the world for a base pose and joint angles (same order as model.joints):
// T_child = T_parent * origin * Rot(axis, q). Writes out[i] for model.links[i].
void forwardKinematics(const SimModel& model, const Eigen::Isometry3d& base, const Eigen::VectorXd& q,
                       std::vector<Eigen::Isometry3d>& out);

}  // namespace pb::world::detail
