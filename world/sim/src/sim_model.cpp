// URDF -> SimModel: raw validation with tinyxml (urdfdom hides bad numbers and
// loses document order), kinematics and geometry from urdfdom, then the fixed-
// joint merge into rigid bodies (parallel-axis theorem).
#include "sim_model.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "pushbench/world/input_file.hpp"
#include "pushbench/world/world.hpp"

namespace pb::world::detail {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& place, const std::string& problem) {
  throw WorldError(file + ": " + place + ": " + problem);
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A raw attribute as a finite-or-not double; returns false if it is not a number at all.
bool parseNumber(const char* text, double& out) {
  if (text == nullptr) return false;
  char* end = nullptr;
  out = std::strtod(text, &end);
  if (end == text) return false;
  while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r') ++end;
  return *end == '\0';
}

std::string describeNonFinite(double v) { return std::isnan(v) ? "NaN" : "infinite"; }

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond r(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  t.linear() = r.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

struct RawInertial {
  bool present = false;
  double mass = 0.0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

struct RawJoint {
  std::string name, type, parent, child;
};

// Checks the raw <inertial> of one link; the numbers urdfdom would have mangled.
RawInertial readInertial(const std::string& file, const std::string& link, const TiXmlElement* el) {
  RawInertial r;
  const TiXmlElement* inertial = el->FirstChildElement("inertial");
  if (inertial == nullptr) return r;
  r.present = true;
  const std::string place = "link '" + link + "'";
  const TiXmlElement* mass = inertial->FirstChildElement("mass");
  if (mass == nullptr || mass->Attribute("value") == nullptr) fail(file, place, "<inertial> has no <mass value=...>");
  const char* mtext = mass->Attribute("value");
  if (!parseNumber(mtext, r.mass)) fail(file, place, std::string("mass '") + mtext + "' is not a number");
  if (!std::isfinite(r.mass)) fail(file, place, "mass is " + describeNonFinite(r.mass));
  if (r.mass < 0.0) fail(file, place, "mass is negative (" + fmt(r.mass) + ")");
  const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
  if (inertia == nullptr) fail(file, place, "<inertial> has no <inertia>");
  const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  double v[6];
  for (int i = 0; i < 6; ++i) {
    const char* t = inertia->Attribute(names[i]);
    if (t == nullptr) fail(file, place, std::string("<inertia> has no '") + names[i] + "'");
    if (!parseNumber(t, v[i])) fail(file, place, std::string("inertia ") + names[i] + " '" + t + "' is not a number");
    if (!std::isfinite(v[i])) fail(file, place, std::string("inertia ") + names[i] + " is " + describeNonFinite(v[i]));
  }
  r.inertia << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  return r;
}

void requirePositiveDefinite(const std::string& file, const std::string& place, const Eigen::Matrix3d& inertia,
                             const std::string& what) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev.minCoeff() > 0.0))
    fail(file, place,
         what + " is not positive definite (eigenvalues " + fmt(ev[0]) + ", " + fmt(ev[1]) + ", " + fmt(ev[2]) + ")");
}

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

// Names become log.csv column headers and JSON keys: a comma, a quote or a
// control character (a newline) would break the header, so they are refused.
void checkName(const std::string& file, const char* what, const std::string& n) {
  for (char ch : n)
    if (ch == ',' || ch == '"' || static_cast<unsigned char>(ch) < 0x20)
      fail(file, std::string(what) + " '" + n + "'", "a name may not hold a comma, a quote or a control character");
}

// 1a. <link> elements: names in document order and their raw inertials.
std::map<std::string, RawInertial> readLinks(const std::string& file, const TiXmlElement* robot, SimModel& model) {
  std::map<std::string, RawInertial> inertials;
  for (const TiXmlElement* el = robot->FirstChildElement("link"); el; el = el->NextSiblingElement("link")) {
    const char* n = el->Attribute("name");
    if (n == nullptr || *n == '\0') fail(file, "link", "a <link> has no name");
    if (inertials.count(n)) fail(file, std::string("link '") + n + "'", "defined twice");
    checkName(file, "link", n);
    inertials[n] = readInertial(file, n, el);
    model.link_names.emplace_back(n);
  }
  if (model.link_names.empty()) fail(file, "urdf", "no <link>");
  if (model.link_names.size() > kMaxLinks)
    fail(file, "urdf", std::to_string(model.link_names.size()) + " links, beyond the limit of " + std::to_string(kMaxLinks));

  return inertials;
}

// 1b. <joint> elements: type, parent and child, limits; the tree property per child.
std::vector<RawJoint> readJoints(const std::string& file, const TiXmlElement* robot,
                                 const std::map<std::string, RawInertial>& inertials) {
  std::vector<RawJoint> raw_joints;
  std::map<std::string, std::string> parent_of;  // child link -> joint name
  for (const TiXmlElement* el = robot->FirstChildElement("joint"); el; el = el->NextSiblingElement("joint")) {
    RawJoint j;
    const char* n = el->Attribute("name");
    if (n == nullptr || *n == '\0') fail(file, "joint", "a <joint> has no name");
    j.name = n;
    checkName(file, "joint", j.name);
    const std::string place = "joint '" + j.name + "'";
    const char* t = el->Attribute("type");
    j.type = t ? t : "";
    static const std::set<std::string> known = {"revolute", "continuous", "prismatic", "fixed", "floating", "planar"};
    if (!known.count(j.type)) fail(file, place, "unknown joint type '" + j.type + "'");
    if (j.type != "revolute" && j.type != "continuous" && j.type != "fixed")
      fail(file, place, "joint type '" + j.type + "' is not supported (revolute, continuous, fixed only)");
    const TiXmlElement* p = el->FirstChildElement("parent");
    const TiXmlElement* c = el->FirstChildElement("child");
    if (!p || !p->Attribute("link")) fail(file, place, "no <parent link=...>");
    if (!c || !c->Attribute("link")) fail(file, place, "no <child link=...>");
    j.parent = p->Attribute("link");
    j.child = c->Attribute("link");
    if (!inertials.count(j.parent)) fail(file, place, "parent link '" + j.parent + "' does not exist");
    if (!inertials.count(j.child)) fail(file, place, "child link '" + j.child + "' does not exist");
    if (parent_of.count(j.child))
      fail(file, place, "link '" + j.child + "' is already the child of joint '" + parent_of[j.child] + "'");
    parent_of[j.child] = j.name;
    if (j.type == "revolute") {
      const TiXmlElement* lim = el->FirstChildElement("limit");
      double lo = 0, hi = 0;
      if (!lim || !parseNumber(lim->Attribute("lower"), lo) || !parseNumber(lim->Attribute("upper"), hi))
        fail(file, place, "revolute joint needs <limit lower=... upper=...>");
      if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi))
        fail(file, place, "limits must be finite with lower <= upper (got " + fmt(lo) + ", " + fmt(hi) + ")");
    }
    for (const auto& other : raw_joints)
      if (other.name == j.name) fail(file, place, "defined twice");
    raw_joints.push_back(j);
  }

  return raw_joints;
}

// 1c. The one root link (the floating base).
std::string rootLink(const std::string& file, const SimModel& model, const std::vector<RawJoint>& raw_joints) {
  std::set<std::string> children;
  for (const auto& j : raw_joints) children.insert(j.child);
  std::vector<std::string> roots;
  for (const auto& n : model.link_names)
    if (!children.count(n)) roots.push_back(n);
  if (roots.empty()) fail(file, "urdf", "no root link (every link is the child of a joint)");
  if (roots.size() > 1) fail(file, "urdf", "several root links ('" + roots[0] + "', '" + roots[1] + "'): the robot must be one tree");

  return roots[0];
}

// 3. Tree in topological order (breadth first, children in document order).
void buildTree(const std::string& file, const std::vector<RawJoint>& raw_joints, const std::string& root,
               const urdf::ModelInterface& urdf_model, SimModel& model) {
  std::map<std::string, std::vector<const RawJoint*>> children;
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
    for (const RawJoint* rj : children[parent_name]) {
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
        if (!(axis.allFinite() && axis.norm() > 1e-9)) fail(file, "joint '" + rj->name + "'", "axis is zero or not finite");
        sj.axis = axis.normalized();
        sj.effort = std::numeric_limits<double>::infinity();
        if (uj->limits) {
          if (!sj.continuous) {
            sj.lower = uj->limits->lower;
            sj.upper = uj->limits->upper;
          }
          sj.effort = uj->limits->effort;
          if (!(std::isfinite(sj.effort) && sj.effort >= 0.0))
            fail(file, "joint '" + rj->name + "'", "effort limit must be finite and >= 0 (got " + fmt(sj.effort) + ")");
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
    requirePositiveDefinite(file, "link '" + l.name + "'", ri.inertia, "inertia");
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
  if (const std::size_t line = xmlDepthBeyond(model.text, kMaxXmlDepth))
    fail(file, "line " + std::to_string(line), "XML nested deeper than " + std::to_string(kMaxXmlDepth) + " elements");

  // 1. XML and raw numbers (tinyxml keeps document order and the attribute text).
  TiXmlDocument doc;
  doc.Parse(model.text.c_str());
  if (doc.Error())
    fail(file, "line " + std::to_string(doc.ErrorRow()), std::string("XML error: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") fail(file, "urdf", "root element is not <robot>");
  std::map<std::string, RawInertial> inertials = readLinks(file, robot, model);
  const std::vector<RawJoint> raw_joints = readJoints(file, robot, inertials);
  const std::string root = rootLink(file, model, raw_joints);

  // 2. Kinematics and geometry from urdfdom (its own messages silenced: we report ours).
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  urdf::ModelInterfaceSharedPtr urdf_model;
  try {
    urdf_model = urdf::parseURDF(model.text);
  } catch (const std::exception& e) {
    fail(file, "urdf", std::string("urdfdom rejected the file: ") + e.what());
  }
  if (!urdf_model) fail(file, "urdf", "urdfdom rejected the file (malformed origin, axis, limit or geometry)");

  buildTree(file, raw_joints, root, *urdf_model, model);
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
