// Helpers for the robot-model tests: an independent reading of a URDF (urdfdom for the
// tree, tinyxml for the document order), a minimal forward kinematics and CoM, and
// geometry checks on the primitive collision shapes.
//
// This code deliberately does not use pb_model: the URDF checks must not trust the
// library they are meant to feed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <urdf_parser/urdf_parser.h>
#include <vector>

namespace pb::test_robots {

// Absolute path of a file in the source tree (PB_SOURCE_DIR is set by CMake).
std::string sourcePath(const std::string& relative);

// Parse with urdfdom; throws std::runtime_error with "FILE: parse: PROBLEM" on failure.
urdf::ModelInterfaceSharedPtr loadUrdf(const std::string& path);

// Names of the joints of the given type attribute ("revolute", "fixed", ...; "" = all) in
// document order, read with tinyxml (urdfdom keeps joints in a map and loses the order).
std::vector<std::string> jointNamesInDocumentOrder(const std::string& path, const std::string& type);
// All joint type attributes present in the file.
std::vector<std::string> jointTypesInFile(const std::string& path);

Eigen::Isometry3d toIsometry(const urdf::Pose& pose);
Eigen::Matrix3d inertiaMatrix(const urdf::Inertial& inertial);

// Link poses in the world for joint positions q (by joint name, missing = 0) and a base pose.
using Poses = std::map<std::string, Eigen::Isometry3d>;
Poses linkPoses(const urdf::ModelInterface& model, const std::map<std::string, double>& q,
                const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

double totalMass(const urdf::ModelInterface& model);
// Sum m_i c_i / sum m_i over every link that has an inertial element.
Eigen::Vector3d centerOfMass(const urdf::ModelInterface& model, const Poses& poses);

// A collision primitive placed in the world.
struct Shape {
  std::string link;
  int type = 0;                      // urdf::Geometry::SPHERE / BOX / CYLINDER
  Eigen::Isometry3d pose;            // world pose of the shape centre
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box half extents; sphere: radius in x; cylinder: (r, r, L/2)
};
// Every collision element of every link; throws if one is a mesh.
std::vector<Shape> collisionShapes(const urdf::ModelInterface& model, const Poses& poses);
double lowestZ(const Shape& s);
// True if the two shapes intersect (cylinders are treated as their bounding box, which is
// conservative: it can only report more overlaps).
bool overlap(const Shape& a, const Shape& b);

}  // namespace pb::test_robots
