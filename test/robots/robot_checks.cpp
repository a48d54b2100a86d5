#include "robot_checks.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

namespace pb::test_robots {

std::string sourcePath(const std::string& relative) {
  return std::string(PB_SOURCE_DIR) + "/" + relative;
}

urdf::ModelInterfaceSharedPtr loadUrdf(const std::string& path) {
  auto model = urdf::parseURDFFile(path);
  if (!model) throw std::runtime_error(path + ": parse: urdfdom rejected the file");
  return model;
}

static TiXmlElement* robotElement(TiXmlDocument& doc, const std::string& path) {
  if (!doc.LoadFile(path.c_str())) throw std::runtime_error(path + ": parse: tinyxml cannot read the file");
  TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::runtime_error(path + ": parse: no <robot> element");
  return robot;
}

std::vector<std::string> jointNamesInDocumentOrder(const std::string& path, const std::string& type) {
  TiXmlDocument doc;
  std::vector<std::string> names;
  for (TiXmlElement* j = robotElement(doc, path)->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* t = j->Attribute("type");
    const char* n = j->Attribute("name");
    if (t && n && (type.empty() || type == t)) names.emplace_back(n);
  }
  return names;
}

std::vector<std::string> jointTypesInFile(const std::string& path) {
  TiXmlDocument doc;
  std::vector<std::string> types;
  for (TiXmlElement* j = robotElement(doc, path)->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* t = j->Attribute("type");
    types.emplace_back(t ? t : "");
  }
  return types;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return T;
}

Eigen::Matrix3d inertiaMatrix(const urdf::Inertial& in) {
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz,
       in.ixy, in.iyy, in.iyz,
       in.ixz, in.iyz, in.izz;
  // The inertial origin may be rotated: express the tensor in the link axes.
  const Eigen::Matrix3d R = toIsometry(in.origin).linear();
  return R * I * R.transpose();
}

Poses linkPoses(const urdf::ModelInterface& model, const std::map<std::string, double>& q,
                const Eigen::Isometry3d& base) {
  Poses poses;
  // Depth-first walk from the root: child = parent * joint origin * motion about the axis.
  std::function<void(const urdf::Link&, const Eigen::Isometry3d&)> walk =
      [&](const urdf::Link& link, const Eigen::Isometry3d& T) {
        poses[link.name] = T;
        for (const auto& joint : link.child_joints) {
          Eigen::Isometry3d Tj = T * toIsometry(joint->parent_to_joint_origin_transform);
          if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
            const auto it = q.find(joint->name);
            const double angle = it == q.end() ? 0.0 : it->second;
            const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
            Tj.rotate(Eigen::AngleAxisd(angle, axis.normalized()));
          } else if (joint->type != urdf::Joint::FIXED) {
            throw std::runtime_error("joint '" + joint->name + "': unsupported type in the test FK");
          }
          walk(*model.getLink(joint->child_link_name), Tj);
        }
      };
  walk(*model.getRoot(), base);
  return poses;
}

double totalMass(const urdf::ModelInterface& model) {
  double m = 0.0;
  for (const auto& [name, link] : model.links_)
    if (link->inertial) m += link->inertial->mass;
  return m;
}

Eigen::Vector3d centerOfMass(const urdf::ModelInterface& model, const Poses& poses) {
  double m = 0.0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  for (const auto& [name, link] : model.links_) {
    if (!link->inertial) continue;
    const Eigen::Vector3d c = poses.at(name) * toIsometry(link->inertial->origin).translation();
    m += link->inertial->mass;
    mc += link->inertial->mass * c;
  }
  return mc / m;
}

std::vector<Shape> collisionShapes(const urdf::ModelInterface& model, const Poses& poses) {
  std::vector<Shape> shapes;
  for (const auto& [name, link] : model.links_) {
    for (const auto& col : link->collision_array) {
      Shape s;
      s.link = name;
      s.type = col->geometry->type;
      s.pose = poses.at(name) * toIsometry(col->origin);
      switch (col->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& d = static_cast<const urdf::Box&>(*col->geometry).dim;
          s.half = 0.5 * Eigen::Vector3d(d.x, d.y, d.z);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const double r = static_cast<const urdf::Sphere&>(*col->geometry).radius;
          s.half = Eigen::Vector3d(r, r, r);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*col->geometry);
          s.half = Eigen::Vector3d(c.radius, c.radius, 0.5 * c.length);
          break;
        }
        default:
          throw std::runtime_error("link '" + name + "': collision geometry is not a primitive");
      }
      shapes.push_back(s);
    }
  }
  return shapes;
}

double lowestZ(const Shape& s) {
  const Eigen::Vector3d c = s.pose.translation();
  const Eigen::Matrix3d& R = s.pose.linear();
  if (s.type == urdf::Geometry::SPHERE) return c.z() - s.half.x();
  if (s.type == urdf::Geometry::CYLINDER) {
    const double az = std::abs(R(2, 2));  // z-component of the cylinder axis
    return c.z() - az * s.half.z() - s.half.x() * std::sqrt(std::max(0.0, 1.0 - az * az));
  }
  return c.z() - (R.row(2).cwiseAbs().dot(s.half));
}

// Separating-axis test for two oriented boxes (Gottschalk's 15 axes).
static bool boxesOverlap(const Eigen::Isometry3d& A, const Eigen::Vector3d& a,
                         const Eigen::Isometry3d& B, const Eigen::Vector3d& b) {
  const Eigen::Matrix3d R = A.linear().transpose() * B.linear();  // B axes in A
  const Eigen::Vector3d t = A.linear().transpose() * (B.translation() - A.translation());
  const Eigen::Matrix3d AbsR = R.cwiseAbs().array() + 1e-12;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t(i)) > a(i) + AbsR.row(i).dot(b)) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > AbsR.col(j).dot(a) + b(j)) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = a(i1) * AbsR(i2, j) + a(i2) * AbsR(i1, j);
      const double rb = b(j1) * AbsR(i, j2) + b(j2) * AbsR(i, j1);
      if (std::abs(t(i2) * R(i1, j) - t(i1) * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

static bool sphereBoxOverlap(const Eigen::Vector3d& c, double r, const Eigen::Isometry3d& B, const Eigen::Vector3d& b) {
  const Eigen::Vector3d local = B.inverse() * c;
  const Eigen::Vector3d closest = local.cwiseMax(-b).cwiseMin(b);
  return (local - closest).norm() <= r;
}

bool overlap(const Shape& a, const Shape& b) {
  const bool sa = a.type == urdf::Geometry::SPHERE, sb = b.type == urdf::Geometry::SPHERE;
  if (sa && sb) return (a.pose.translation() - b.pose.translation()).norm() <= a.half.x() + b.half.x();
  if (sa) return sphereBoxOverlap(a.pose.translation(), a.half.x(), b.pose, b.half);
  if (sb) return sphereBoxOverlap(b.pose.translation(), b.half.x(), a.pose, a.half);
  return boxesOverlap(a.pose, a.half, b.pose, b.half);
}

}  // namespace pb::test_robots
