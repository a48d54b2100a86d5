// URDF -> SimModel: the shared raw-document check (pushbench/urdf, which also
// keeps the document order urdfdom loses), kinematics and geometry from
// urdfdom, then the fixed-joint merge into rigid bodies (parallel-axis theorem).
#include "sim_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "pushbench/urdf/urdf_check.hpp"
#include "pushbench/world/input_file.hpp"
#include "pushbench/world/world.hpp"

namespace pb::world::detail {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& place, const std::string& problem) {
  throw WorldError(file + ": " + place + ": " + problem);
}

std::string fmt(double v) { return pb::urdf_check::formatNumber(v); }

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond r(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  t.linear() = r.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

// A link's own inertia is checked by checkUrdf; this is for the combined body.
void requirePositiveDefinite(const std::string& file, const std::string& place, const Eigen::Matrix3d& inertia,
                             const std::string& what) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev.minCoeff() > 0.0))
    fail(file, place,
         what + " is not positive definite (eigenvalues " + fmt(ev[0]) + ", " + fmt(ev[1]) + ", " + fmt(ev[2]) + ")");
}

// The <inertial> of a link as a mass and an inertia matrix (zero if none).
struct RawInertial {
  bool present = false;
  double mass = 0.0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

SimGeom readGeometry(const std::string& file, const std::string& link, const urdf::Collision& c, bool skip_mesh,
                     bool& skipped) {
  skipped = false;
  SimGeom g;
  g.link = link;
  const std::string place = "link '" + link + "'";
  if (!c.geometry) fail(file, place, "<collision> has no <geometry>");
  auto positive = [&](double v, const char* what) {
    if (!(std::isfinite(v) && v > 0.0)) fail(file, place, std::string("collision ") + what + " must be > 0 (got " + fmt(v) + ")");
  };
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      positive(b.dim.x, "box size x");
      positive(b.dim.y, "box size y");
      positive(b.dim.z, "box size z");
      g.kind = SimGeom::Kind::Box;
      g.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*c.geometry);
      positive(s.radius, "sphere radius");
      g.kind = SimGeom::Kind::Sphere;
      g.size = Eigen::Vector3d(s.radius, 0, 0);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& s = static_cast<const urdf::Cylinder&>(*c.geometry);
      positive(s.radius, "cylinder radius");
      positive(s.length, "cylinder length");
      g.kind = SimGeom::Kind::Cylinder;
      g.size = Eigen::Vector3d(s.radius, s.length, 0);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      if (skip_mesh) {
        skipped = true;
        return g;
      }
      fail(file, place,
           "collision mesh '" + m.filename +
               "' is not supported (box, sphere, cylinder only; the scenario key physics.skip_mesh_collisions: true drops mesh collisions)");
    }
    default:
      fail(file, place, "unknown collision geometry type");
  }
  g.pose_in_link = toIsometry(c.origin);
  return g;
}

}  // namespace

int SimModel::findLink(const std::string& name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

// The steps of loadSimModel, in order; each reads what the previous ones built.
namespace {

// 1. The checked document: link names in document order, raw inertials, joints.
std::map<std::string, RawInertial> readDocument(const std::string& file, const urdf_check::Document& doc,
                                                SimModel& model) {
  if (doc.links.size() > kMaxLinks)
    fail(file, "urdf", std::to_string(doc.links.size()) + " links, beyond the limit of " + std::to_string(kMaxLinks));
  std::map<std::string, RawInertial> inertials;
  for (const urdf_check::Link& l : doc.links) {
    model.link_names.push_back(l.name);
    RawInertial& r = inertials[l.name];
    r.present = l.inertial.present;
    r.mass = l.inertial.mass;
    const auto& v = l.inertial.inertia;
    r.inertia << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  }
  return inertials;
}

// 3. Tree in topological order (breadth first, children in document order).
void buildTree(const std::string& file, const std::vector<urdf_check::Joint>& raw_joints, const std::string& root,
               const urdf::ModelInterface& urdf_model, SimModel& model) {
  std::map<std::string, std::vector<const urdf_check::Joint*>> children;
  for (const auto& j : raw_joints) children[j.parent].push_back(&j);
  std::map<std::string, int> index;
  model.links.push_back(SimLink{});
  model.links[0].name = root;
  index[root] = 0;
  std::map<std::string, int> joint_index;
  {
    int k = 0;
    for (const auto& j : raw_joints)
      if (j.type != "fixed") joint_index[j.name] = k++;
    model.joints.resize(k);
  }
  for (size_t i = 0; i < model.links.size(); ++i) {
    const std::string parent_name = model.links[i].name;
    for (const urdf_check::Joint* rj : children[parent_name]) {
      const urdf::JointConstSharedPtr uj = urdf_model.getJoint(rj->name);
      if (!uj) fail(file, "joint '" + rj->name + "'", "missing after parsing");
      SimLink l;
      l.name = rj->child;
      l.parent = static_cast<int>(i);
      l.origin = toIsometry(uj->parent_to_joint_origin_transform);
      if (rj->type != "fixed") {
        l.joint = joint_index[rj->name];
        SimJoint& sj = model.joints[l.joint];
        sj.name = rj->name;
        sj.continuous = rj->type == "continuous";
        sj.parent_link = static_cast<int>(i);
        sj.child_link = static_cast<int>(model.links.size());
        Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
        sj.axis = axis.normalized();
        sj.effort = std::numeric_limits<double>::infinity();
        if (uj->limits) {
          if (!sj.continuous) {
            sj.lower = uj->limits->lower;
            sj.upper = uj->limits->upper;
          }
          sj.effort = uj->limits->effort;
        }
      }
      index[l.name] = static_cast<int>(model.links.size());
      model.links.push_back(l);
    }
  }
  if (model.links.size() != model.link_names.size()) {
    for (const auto& n : model.link_names)
      if (!index.count(n)) fail(file, "link '" + n + "'", "is not connected to the root '" + root + "' (cycle?)");
  }

}

// 4. Bodies: a link owns a body if it is the root or the child of a moving joint;
//    otherwise it is merged into its parent's body with a fixed offset.
void assignBodies(SimModel& model) {
  for (auto& l : model.links) {
    if (l.parent < 0 || l.joint >= 0) {
      l.body = static_cast<int>(model.bodies.size());
      l.in_owner = Eigen::Isometry3d::Identity();
      SimBody b;
      b.link = l.name;
      model.bodies.push_back(b);
    } else {
      const SimLink& p = model.links[l.parent];
      l.body = p.body;
      l.in_owner = p.in_owner * l.origin;
      model.bodies[l.body].merged.push_back(l.name);
    }
  }

}

// Combined mass, CoM and inertia (parallel-axis theorem, all in the owner link frame).
void combineInertia(const std::string& file, std::map<std::string, RawInertial>& inertials,
                    const urdf::ModelInterface& urdf_model, SimModel& model) {
  std::vector<Eigen::Vector3d> first_moment(model.bodies.size(), Eigen::Vector3d::Zero());
  for (const auto& l : model.links) {
    const RawInertial& ri = inertials[l.name];
    if (!ri.present || ri.mass == 0.0) continue;
    const auto ui = urdf_model.getLink(l.name)->inertial;
    const Eigen::Isometry3d t = l.in_owner * (ui ? toIsometry(ui->origin) : Eigen::Isometry3d::Identity());
    SimBody& b = model.bodies[l.body];
    b.mass += ri.mass;
    first_moment[l.body] += ri.mass * t.translation();
  }
  for (size_t k = 0; k < model.bodies.size(); ++k) {
    SimBody& b = model.bodies[k];
    if (!(b.mass > 0.0))
      fail(file, "link '" + b.link + "'",
           "mass is zero but the link owns a body (it is the root or the child of a moving joint, and nothing with "
           "mass is fixed to it)");
    b.com_in_link = first_moment[k] / b.mass;
  }
  for (const auto& l : model.links) {
    const RawInertial& ri = inertials[l.name];
    if (!ri.present || ri.mass == 0.0) continue;
    const auto ui = urdf_model.getLink(l.name)->inertial;
    const Eigen::Isometry3d t = l.in_owner * (ui ? toIsometry(ui->origin) : Eigen::Isometry3d::Identity());
    SimBody& b = model.bodies[l.body];
    const Eigen::Matrix3d r = t.linear();
    const Eigen::Vector3d d = t.translation() - b.com_in_link;
    b.inertia += r * ri.inertia * r.transpose() + ri.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  for (auto& b : model.bodies) {
    b.inertia = 0.5 * (b.inertia + b.inertia.transpose());
    requirePositiveDefinite(file, "link '" + b.link + "'", b.inertia, "combined body inertia");
    model.total_mass += b.mass;
  }

}

// 5. Collision geometry, placed in the owner link frame.
void readCollisions(const std::string& file, const urdf::ModelInterface& urdf_model, bool skip_mesh_collisions,
                    SimModel& model) {
  for (const auto& l : model.links) {
    const auto ul = urdf_model.getLink(l.name);
    for (const auto& c : ul->collision_array) {
      if (!c) continue;
      bool skipped = false;
      SimGeom g = readGeometry(file, l.name, *c, skip_mesh_collisions, skipped);
      if (skipped) continue;
      g.pose_in_link = l.in_owner * g.pose_in_link;
      model.bodies[l.body].geoms.push_back(g);
    }
  }
}

}  // namespace

SimModel loadSimModel(const std::string& path, bool skip_mesh_collisions) {
  SimModel model;
  model.path = path;
  const std::string& file = path;

  std::string problem;
  if (!readInputFile(path, model.text, problem)) fail(file, "urdf", "cannot read the file: " + problem);
  urdf_check::Document doc;
  try {
    doc = urdf_check::checkUrdf(model.text);
  } catch (const urdf_check::UrdfDefect& e) {
    fail(file, e.place(), e.problem());
  }
  std::map<std::string, RawInertial> inertials = readDocument(file, doc, model);

  // 2. Kinematics and geometry from urdfdom (its own messages silenced: we report ours).
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  urdf::ModelInterfaceSharedPtr urdf_model;
  try {
    urdf_model = urdf::parseURDF(model.text);
  } catch (const std::exception& e) {
    fail(file, "urdf", std::string("urdfdom rejected the file: ") + e.what());
  }
  if (!urdf_model) fail(file, "urdf", "urdfdom rejected the file (malformed origin, axis, limit or geometry)");

  buildTree(file, doc.joints, doc.root, *urdf_model, model);
  assignBodies(model);
  combineInertia(file, inertials, *urdf_model, model);
  readCollisions(file, *urdf_model, skip_mesh_collisions, model);
  return model;
}

void forwardKinematics(const SimModel& model, const Eigen::Isometry3d& base, const Eigen::VectorXd& q,
                       std::vector<Eigen::Isometry3d>& out) {
  out.resize(model.links.size());
  for (size_t i = 0; i < model.links.size(); ++i) {
    const SimLink& l = model.links[i];
    if (l.parent < 0) {
      out[i] = base;
      continue;
    }
    out[i] = out[l.parent] * l.origin;
    if (l.joint >= 0) out[i].linear() = out[i].linear() * Eigen::AngleAxisd(q[l.joint], model.joints[l.joint].axis).toRotationMatrix();
  }
}

}  // namespace pb::world::detail
