// URDF -> Model. The shared raw-document check (pushbench/urdf, docs/urdf.md)
// comes first: it words every defect the way the world does, and keeps what
// urdfdom loses, the document order of the joints (urdfdom keeps them in a
// name-sorted map). urdfdom then gives the tree.
//
// Bodies: the root link is the floating base; every revolute/continuous joint
// starts a new body; links attached through fixed joints are merged into their
// parent body (inertias summed exactly about the body origin, i.e. the
// parallel-axis theorem) and kept as Frames.
#include "spatial.hpp"

#include "pushbench/urdf/urdf_check.hpp"

#include <console_bridge/console.h>
#include <pushbench/sdk/input_file.hpp>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>

namespace pb::model {
namespace {

[[noreturn]] void fail(const std::string& src, const std::string& place, const std::string& problem) {
  throw ModelError(src + ": " + place + ": " + problem);
}

// Collects urdfdom's messages instead of printing them.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  std::string last;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && last.empty()) last = text;
  }
};

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

// Link inertia as a spatial inertia about the link origin, link axes.
SpatialInertia linkInertia(const urdf::Link& link) {
  SpatialInertia Y;
  if (!link.inertial) return Y;
  const urdf::Inertial& in = *link.inertial;
  Eigen::Matrix3d Ic;
  Ic << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Isometry3d T = toIsometry(in.origin);
  Inertia body;
  body.mass = in.mass;
  body.com = T.translation();
  body.inertia_com = T.linear() * Ic * T.linear().transpose();
  return detail::fromBodyInertia(body);
}

// The shared raw-document check; returns the document order of the joints (name -> index).
std::map<std::string, int> checkedJointOrder(const std::string& xml, const std::string& src) {
  std::map<std::string, int> joint_order;
  try {
    const urdf_check::Document doc = urdf_check::checkUrdf(xml);
    for (const urdf_check::Joint& j : doc.joints) joint_order.emplace(j.name, static_cast<int>(joint_order.size()));
    // The tree walk below recurses once per link of a chain: bound it as the world does.
    if (doc.links.size() > pb::sdk::kMaxLinks)
      fail(src, "urdf", std::to_string(doc.links.size()) + " links, beyond the limit of " + std::to_string(pb::sdk::kMaxLinks));
  } catch (const urdf_check::UrdfDefect& e) {
    fail(src, e.place(), e.problem());
  }
  return joint_order;
}

// urdfdom's tree of the document, its message (one line) as the error if it refuses it.
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, const std::string& src) {
  // urdfdom reports through console_bridge: capture instead of printing. The
  // handler is static because console_bridge keeps a pointer to it as its
  // "previous" handler after the restore; the mutex serialises the global state.
  static std::mutex console_mutex;
  static CaptureHandler capture;
  urdf::ModelInterfaceSharedPtr urdf_model;
  std::string urdf_message;
  {
    std::lock_guard<std::mutex> lock(console_mutex);
    capture.last.clear();
    const console_bridge::LogLevel old_level = console_bridge::getLogLevel();
    console_bridge::useOutputHandler(&capture);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
    try {
      urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      capture.last = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    console_bridge::setLogLevel(old_level);
    urdf_message = capture.last;
  }
  if (!urdf_model) {
    std::string msg = urdf_message.empty() ? "urdfdom could not parse the document" : urdf_message;
    for (char& c : msg)
      if (c == '\n' || c == '\r') c = ' ';
    fail(src, "urdf", msg);
  }
  return urdf_model;
}

// The bodies, frames and joints of the model from the link tree, depth first, each link's
// child joints in document order; `Y` receives each body's spatial inertia about its origin.
class BodyTree {
 public:
  BodyTree(const urdf::ModelInterface& urdf, const std::map<std::string, int>& joint_order, const std::string& src,
           Model& model, std::vector<SpatialInertia>& Y)
      : urdf_(urdf), joint_order_(joint_order), src_(src), model_(model), Y_(Y) {}

  void build(const urdf::Link& root) {
    model_.body_names.push_back(root.name);
    model_.parent.push_back(-1);
    model_.joint_placement.push_back(Eigen::Isometry3d::Identity());
    model_.joint_axis.push_back(Eigen::Vector3d::Zero());
    Y_.emplace_back();
    visit(root, 0, Eigen::Isometry3d::Identity());
  }

 private:
  int docIndex(const std::string& joint) const {
    auto it = joint_order_.find(joint);
    return it == joint_order_.end() ? 0 : it->second;
  }

  // `link` is part of `body`, at bTl from its origin.
  void visit(const urdf::Link& link, int body, const Eigen::Isometry3d& bTl) {
    Frame fr;
    fr.name = link.name;
    fr.body = body;
    fr.placement = bTl;
    model_.frames.push_back(fr);
    detail::addInertiaToParent(bTl, linkInertia(link), Y_[body]);

    std::vector<urdf::JointSharedPtr> joints = link.child_joints;
    std::sort(joints.begin(), joints.end(), [&](const urdf::JointSharedPtr& a, const urdf::JointSharedPtr& b) {
      return docIndex(a->name) < docIndex(b->name);
    });
    for (const urdf::JointSharedPtr& j : joints) visitJoint(*j, body, bTl);
  }

  void visitJoint(const urdf::Joint& j, int body, const Eigen::Isometry3d& bTl) {
    const urdf::LinkConstSharedPtr child = urdf_.getLink(j.child_link_name);
    if (!child) fail(src_, "joint '" + j.name + "'", "child link '" + j.child_link_name + "' not found");
    const Eigen::Isometry3d bTj = bTl * toIsometry(j.parent_to_joint_origin_transform);
    switch (j.type) {
      case urdf::Joint::FIXED:
        visit(*child, body, bTj);
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: {
        const Eigen::Vector3d axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
        const int nb = static_cast<int>(model_.body_names.size());
        model_.body_names.push_back(child->name);
        model_.parent.push_back(body);
        model_.joint_placement.push_back(bTj);
        model_.joint_axis.push_back(axis);
        model_.joint_names.push_back(j.name);
        Y_.emplace_back();
        visit(*child, nb, Eigen::Isometry3d::Identity());
        break;
      }
      default:  // checkUrdf lets only revolute, continuous and fixed joints through
        fail(src_, "joint '" + j.name + "'", "unsupported joint type");
    }
  }

  const urdf::ModelInterface& urdf_;
  const std::map<std::string, int>& joint_order_;
  const std::string& src_;
  Model& model_;
  std::vector<SpatialInertia>& Y_;
};

// Sizes and limits in joint order (looked up again by name: the body order is DFS).
void setJointLimits(const urdf::ModelInterface& urdf, Model& model) {
  model.nj = static_cast<int>(model.joint_names.size());
  model.nq = 7 + model.nj;
  model.nv = 6 + model.nj;
  model.lower.resize(model.nj);
  model.upper.resize(model.nj);
  model.velocity_limit.resize(model.nj);
  model.effort_limit.resize(model.nj);
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < model.nj; ++k) {
    const urdf::JointConstSharedPtr j = urdf.getJoint(model.joint_names[k]);
    const bool bounded = j->type == urdf::Joint::REVOLUTE && j->limits;
    model.lower[k] = bounded ? j->limits->lower : -inf;
    model.upper[k] = bounded ? j->limits->upper : inf;
    model.velocity_limit[k] = (j->limits && j->limits->velocity > 0) ? j->limits->velocity : inf;
    model.effort_limit[k] = j->limits ? j->limits->effort : inf;  // > 0 (checkUrdf)
  }
}

// Body inertias back to (mass, CoM, inertia about the CoM), and the total mass.
void setBodyInertias(const std::vector<SpatialInertia>& Y, const std::string& src, Model& model) {
  model.inertias.resize(Y.size());
  model.total_mass = 0;
  for (std::size_t i = 0; i < Y.size(); ++i) {
    Inertia& in = model.inertias[i];
    in.mass = Y[i].mass;
    in.com = in.mass > 0 ? Eigen::Vector3d(Y[i].h / in.mass) : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d C = detail::skew(in.com);
    in.inertia_com = Y[i].I + in.mass * C * C;
    in.inertia_com = 0.5 * (in.inertia_com + in.inertia_com.transpose());
    model.total_mass += in.mass;
  }
  if (!(model.total_mass > 0)) fail(src, "urdf", "total mass is zero");
}

}  // namespace

Model buildModelFromUrdfString(const std::string& xml, const std::string& src) {
  const std::map<std::string, int> joint_order = checkedJointOrder(xml, src);
  const urdf::ModelInterfaceSharedPtr urdf_model = parseWithUrdfdom(xml, src);
  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) fail(src, "urdf", "no root link");
  Model model;
  std::vector<SpatialInertia> Y;  // per body, about the body origin
  BodyTree(*urdf_model, joint_order, src, model, Y).build(*root);
  setJointLimits(*urdf_model, model);
  setBodyInertias(Y, src, model);
  return model;
}

Model buildModelFromUrdfFile(const std::string& path) {
  std::string text, problem;
  if (!pb::sdk::readInputFile(path, text, problem)) fail(path, "file", "cannot read: " + problem);
  return buildModelFromUrdfString(text, path);
}

}  // namespace pb::model
