// World: the ODE "data" built from a SimModel — bodies at link CoMs, hinges,
// geoms, contacts with joint feedback, harness, and the fixed-period stepper.
#include "pushbench/world/world.hpp"

#include <ode/ode.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>

#include "contact_model.hpp"
#include "ode_runtime.hpp"
#include "pushbench/urdf/urdf_check.hpp"
#include "sim_model.hpp"

namespace pb::world {
namespace {

using detail::SimBody;
using detail::SimGeom;
using detail::SimModel;

std::string fmt(double v) { return pb::urdf_check::formatNumber(v); }

Eigen::Vector3d toEigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Matrix3d rotationOf(dBodyID b) {
  const dReal* r = dBodyGetRotation(b);  // 3x4, row major
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

void toOde(const Eigen::Matrix3d& m, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = m(i, j);
    out[4 * i + 3] = 0.0;
  }
}

struct PendingWrench {
  int body = -1;
  Eigen::Vector3d point_in_body = Eigen::Vector3d::Zero();  // relative to the body CoM, body axes
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

constexpr double kMaxLinearSpeed = 1e3;   // [m/s] beyond this a legged-robot run has diverged
constexpr double kMaxAngularSpeed = 1e5;  // [rad/s]

struct ContactRecord {
  int body = -1;
};

}  // namespace

struct World::Impl {
  SimModel model;
  PhysicsSettings physics;
  HarnessSettings harness;
  double h = 0.0;                 // physics step = control_period / substeps
  detail::ContactSoftness softness;

  dWorldID world = nullptr;
  dSpaceID robot_space = nullptr, env_space = nullptr;
  dJointGroupID contact_group = nullptr;
  std::vector<dBodyID> bodies;
  std::vector<dJointID> hinges;
  std::vector<dGeomID> robot_geoms;
  int env_geom_count = 0;

  std::uint64_t substep_count = 0;
  std::uint64_t rng_state = 0;
  Eigen::VectorXd tau, q, raw_angle;  // q: unwrapped hinge angles; raw_angle: ODE's (-pi, pi] reading
  std::vector<PendingWrench> wrenches;

  // Contact buffers, sized at construction (no allocation while stepping).
  std::vector<dContactGeom> contact_geoms;
  std::vector<dJointFeedback> feedback;
  std::vector<ContactRecord> records;
  int num_contacts = 0;
  std::vector<char> touched;  // per body, any substep of the last step

  Eigen::Vector3d anchor_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond anchor_orientation = Eigen::Quaterniond::Identity();
  Eigen::Matrix<double, 6, 1> harness_wrench = Eigen::Matrix<double, 6, 1>::Zero();

  std::uint64_t message_count = 0;
  std::string last_message;
  std::vector<Eigen::Isometry3d> fk;  // scratch for setInitialState
  std::vector<std::string> joint_names;

  ~Impl() {
    if (contact_group) dJointGroupDestroy(contact_group);
    if (robot_space) dSpaceDestroy(robot_space);  // destroys its geoms
    if (env_space) dSpaceDestroy(env_space);
    if (world) dWorldDestroy(world);  // destroys bodies and joints
  }

  [[noreturn]] void fail(const std::string& place, const std::string& problem) const {
    throw WorldError(model.path + ": " + place + ": " + problem);
  }

  int linkIndex(const std::string& name, const char* place) const {
    const int i = model.findLink(name);
    if (i < 0) fail(place, "unknown link '" + name + "'");
    return i;
  }

  // Owner-link frame of body b in the world.
  Eigen::Isometry3d ownerPose(int b) const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = rotationOf(bodies[b]);
    t.translation() = toEigen(dBodyGetPosition(bodies[b])) - t.linear() * model.bodies[b].com_in_link;
    return t;
  }

  Eigen::Isometry3d linkPose(int link) const {
    const auto& l = model.links[link];
    return ownerPose(l.body) * l.in_owner;
  }

  void validateSettings() const {
    const PhysicsSettings& p = physics;
    auto require = [&](bool ok, const char* key, const std::string& what) {
      if (!ok) fail(std::string("physics.") + key, what);
    };
    require(std::isfinite(p.control_period) && p.control_period > 0.0, "control_period", "must be > 0 (got " + fmt(p.control_period) + ")");
    require(p.substeps >= 1 && p.substeps <= 1000, "substeps", "must be in [1, 1000] (got " + std::to_string(p.substeps) + ")");
    require(p.quickstep_iterations >= 1, "quickstep_iterations", "must be >= 1");
    require(p.gravity.allFinite(), "gravity", "must be finite");
    require(std::isfinite(p.friction) && p.friction >= 0.0, "friction", "must be >= 0 (got " + fmt(p.friction) + ")");
    require(std::isfinite(p.contact_stiffness) && p.contact_stiffness > 0.0, "contact_stiffness", "must be > 0 (got " + fmt(p.contact_stiffness) + ")");
    require(std::isfinite(p.contact_damping) && p.contact_damping >= 0.0, "contact_damping", "must be >= 0 (got " + fmt(p.contact_damping) + ")");
    require(p.max_contacts_per_pair >= 1 && p.max_contacts_per_pair <= 64, "max_contacts_per_pair", "must be in [1, 64]");
    require(std::isfinite(p.joint_erp) && p.joint_erp >= 0.0 && p.joint_erp <= 1.0, "joint_erp", "must be in [0, 1]");
    require(std::isfinite(p.joint_cfm) && p.joint_cfm >= 0.0, "joint_cfm", "must be >= 0");
    require(std::isfinite(p.joint_damping) && p.joint_damping >= 0.0, "joint_damping", "must be >= 0");
    for (const auto& t : p.terrain) {
      const std::string key = "terrain '" + t.name + "'";
      if (!(t.center.allFinite() && t.size.allFinite() && t.size.minCoeff() > 0.0))
        fail("physics." + key, "center must be finite and size > 0");
      const double n = t.orientation.coeffs().norm();
      if (!(std::isfinite(n) && std::abs(n - 1.0) < 1e-6)) fail("physics." + key, "orientation must be a unit quaternion");
    }
    const HarnessSettings& hs = harness;
    auto nonneg = [&](double v, const char* key) {
      if (!(std::isfinite(v) && v >= 0.0)) fail(std::string("harness.") + key, "must be finite and >= 0 (got " + fmt(v) + ")");
    };
    nonneg(hs.stiffness, "stiffness");
    nonneg(hs.damping, "damping");
    nonneg(hs.angular_stiffness, "angular_stiffness");
    nonneg(hs.angular_damping, "angular_damping");
    if (std::isnan(hs.release_time)) fail("harness.release_time", "is NaN");
  }

  void build() {
    world = dWorldCreate();
    dWorldSetGravity(world, physics.gravity.x(), physics.gravity.y(), physics.gravity.z());
    dWorldSetERP(world, physics.joint_erp);
    dWorldSetCFM(world, physics.joint_cfm);
    dWorldSetQuickStepNumIterations(world, physics.quickstep_iterations);
    dWorldSetAutoDisableFlag(world, 0);
    robot_space = dSimpleSpaceCreate(nullptr);  // simple spaces: fixed, insertion-ordered pair tests
    env_space = dSimpleSpaceCreate(nullptr);
    contact_group = dJointGroupCreate(0);

    // Bodies at their CoM, axes = owner link axes, in the zero pose (base at the origin).
    std::vector<Eigen::Isometry3d> zero;
    detail::forwardKinematics(model, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(model.joints.size()), zero);
    createBodies();
    placeBodies(zero);
    createHinges(zero);
    createEnvironment();
    reserveBuffers();
  }

  // One ODE body per model body, with its collision geoms.
  void createBodies() {
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      const SimBody& sb = model.bodies[b];
      dBodyID body = dBodyCreate(world);
      dMass m;
      dMassSetParameters(&m, sb.mass, 0, 0, 0, sb.inertia(0, 0), sb.inertia(1, 1), sb.inertia(2, 2), sb.inertia(0, 1),
                         sb.inertia(0, 2), sb.inertia(1, 2));
      dBodySetMass(body, &m);
      bodies.push_back(body);
      for (const SimGeom& g : sb.geoms) {
        dGeomID geom = nullptr;
        switch (g.kind) {
          case SimGeom::Kind::Box: geom = dCreateBox(robot_space, g.size.x(), g.size.y(), g.size.z()); break;
          case SimGeom::Kind::Sphere: geom = dCreateSphere(robot_space, g.size.x()); break;
          case SimGeom::Kind::Cylinder: geom = dCreateCylinder(robot_space, g.size.x(), g.size.y()); break;
        }
        dGeomSetBody(geom, body);
        const Eigen::Vector3d p = g.pose_in_link.translation() - sb.com_in_link;
        dGeomSetOffsetPosition(geom, p.x(), p.y(), p.z());
        dMatrix3 r;
        toOde(g.pose_in_link.linear(), r);
        dGeomSetOffsetRotation(geom, r);
        dGeomSetData(geom, reinterpret_cast<void*>(static_cast<std::intptr_t>(b)));
        robot_geoms.push_back(geom);
      }
    }

  }

  void createHinges(const std::vector<Eigen::Isometry3d>& zero) {
    // Hinges set up in the zero pose, so ODE's zero angle is the URDF zero pose.
    // Attached (child, parent): ODE's angle and torque are then the child's rotation
    // about the axis relative to the parent, the URDF sign.
    for (const auto& j : model.joints) {
      const auto& child = model.links[j.child_link];
      const auto& parent = model.links[j.parent_link];
      dJointID hinge = dJointCreateHinge(world, nullptr);
      dJointAttach(hinge, bodies[child.body], bodies[parent.body]);
      const Eigen::Isometry3d& frame = zero[j.child_link];
      const Eigen::Vector3d a = frame.translation();
      const Eigen::Vector3d axis = frame.linear() * j.axis;
      dJointSetHingeAnchor(hinge, a.x(), a.y(), a.z());
      dJointSetHingeAxis(hinge, axis.x(), axis.y(), axis.z());
      // ODE ignores stops outside [-pi, pi]; a limit there is left open (docs/world.md).
      if (!j.continuous) {
        if (j.lower >= -M_PI) dJointSetHingeParam(hinge, dParamLoStop, j.lower);
        if (j.upper <= M_PI) dJointSetHingeParam(hinge, dParamHiStop, j.upper);
        dJointSetHingeParam(hinge, dParamStopERP, physics.joint_erp);
        dJointSetHingeParam(hinge, dParamStopCFM, physics.joint_cfm);
      }
      hinges.push_back(hinge);
    }

  }

  void createEnvironment() {
    // Environment: static geoms (no body).
    if (physics.ground_plane) {
      dCreatePlane(env_space, 0, 0, 1, 0);
      ++env_geom_count;
    }
    for (const auto& t : physics.terrain) {
      dGeomID g = dCreateBox(env_space, t.size.x(), t.size.y(), t.size.z());
      dGeomSetPosition(g, t.center.x(), t.center.y(), t.center.z());
      const Eigen::Quaterniond o = t.orientation.normalized();
      dQuaternion oq = {o.w(), o.x(), o.y(), o.z()};
      dGeomSetQuaternion(g, oq);
      ++env_geom_count;
    }

  }

  // Sized once, so that stepping does not allocate.
  void reserveBuffers() {
    const int cap = physics.max_contacts_per_pair * static_cast<int>(robot_geoms.size()) * env_geom_count;
    contact_geoms.resize(physics.max_contacts_per_pair);
    feedback.resize(cap);
    records.resize(cap);
    touched.assign(bodies.size(), 0);
    tau = Eigen::VectorXd::Zero(model.joints.size());
    q = Eigen::VectorXd::Zero(model.joints.size());
    raw_angle = Eigen::VectorXd::Zero(model.joints.size());
    wrenches.reserve(16);

    // No allocation while stepping: ODE's contact-joint pool (an obstack that keeps
    // its blocks when emptied) is grown once to the largest possible contact count,
    // and the step arena is reserved generously so a new contact maximum does not
    // reallocate it.
    if (cap > 0) {
      dContact c{};
      c.geom.normal[2] = 1.0;
      for (int i = 0; i < cap; ++i) dJointCreateContact(world, contact_group, &c);
      dJointGroupEmpty(contact_group);
    }
    dWorldStepReserveInfo reserve{};
    reserve.struct_size = sizeof(reserve);
    reserve.reserve_factor = 1.5f;
    reserve.reserve_minimum = 1u << 20;  // [bytes]
    dWorldSetStepMemoryReservationPolicy(world, &reserve);
    fk.reserve(model.links.size());
  }

  void placeBodies(const std::vector<Eigen::Isometry3d>& frames) {
    for (size_t b = 0; b < bodies.size(); ++b) {
      const int owner = model.findLink(model.bodies[b].link);
      const Eigen::Isometry3d& t = frames[owner];
      const Eigen::Vector3d p = t * model.bodies[b].com_in_link;
      dBodySetPosition(bodies[b], p.x(), p.y(), p.z());
      dMatrix3 r;
      toOde(t.linear(), r);
      dBodySetRotation(bodies[b], r);
      dBodySetLinearVel(bodies[b], 0, 0, 0);
      dBodySetAngularVel(bodies[b], 0, 0, 0);
      dBodySetForce(bodies[b], 0, 0, 0);
      dBodySetTorque(bodies[b], 0, 0, 0);
    }
  }

  // Rest pose from FK, harness anchor, clock and per-run buffers reset (no limit checks).
  void place(const Eigen::Vector3d& base_position, const Eigen::Quaterniond& base_orientation, const Eigen::VectorXd& q_init) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.linear() = base_orientation.toRotationMatrix();
    base.translation() = base_position;
    detail::forwardKinematics(model, base, q_init, fk);
    placeBodies(fk);
    q = q_init;
    for (size_t j = 0; j < hinges.size(); ++j) raw_angle[j] = dJointGetHingeAngle(hinges[j]);
    anchor_position = base_position;
    anchor_orientation = base_orientation;
    substep_count = 0;
    rng_state = physics.seed;
    wrenches.clear();
    dJointGroupEmpty(contact_group);
    num_contacts = 0;
    std::fill(touched.begin(), touched.end(), 0);
    harness_wrench.setZero();
  }

  static void nearCallback(void* data, dGeomID a, dGeomID b) {
    static_cast<Impl*>(data)->collide(a, b);
  }

  void collide(dGeomID a, dGeomID b) {
    // dSpaceCollide2(robot, env): one geom of each; make `a` the robot geom.
    if (dGeomGetSpace(a) != robot_space) std::swap(a, b);
    if (dGeomGetSpace(a) != robot_space || dGeomGetSpace(b) != env_space) return;
    const int body = static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(a)));
    const int n = dCollide(a, b, physics.max_contacts_per_pair, contact_geoms.data(), sizeof(dContactGeom));
    for (int i = 0; i < n && num_contacts < static_cast<int>(feedback.size()); ++i) {
      dContact c;
      c.surface = detail::contactSurface(physics.friction, softness);
      c.geom = contact_geoms[i];
      c.fdir1[0] = c.fdir1[1] = c.fdir1[2] = c.fdir1[3] = 0.0;
      dJointID j = dJointCreateContact(world, contact_group, &c);
      dJointAttach(j, bodies[body], nullptr);
      dJointSetFeedback(j, &feedback[num_contacts]);
      records[num_contacts].body = body;
      ++num_contacts;
      touched[body] = 1;
    }
  }

  // Spring-damper on the base link origin, integrated implicitly (backward Euler
  // on the base body alone, the same scheme ODE's ERP/CFM applies to contacts):
  //   F = -k x - (h k + c) v+,  v+ = (v + h (g - k x / m)) / (1 + h (c + h k) / m),
  // so the static force is exactly k x and the damping stays stable even when c h
  // exceeds the base's own mass or inertia (explicit damping blew up QuickStep).
  void applyHarness(double t) {
    if (!harness.enabled || !(t < harness.release_time)) return;
    dBodyID base = bodies[0];
    const Eigen::Isometry3d pose = linkPose(0);
    const Eigen::Vector3d origin = pose.translation();
    dVector3 v;
    dBodyGetPointVel(base, origin.x(), origin.y(), origin.z(), v);
    const double m = model.bodies[0].mass;
    const double k = harness.stiffness, c = harness.damping;
    const Eigen::Vector3d x = origin - anchor_position;
    const Eigen::Vector3d v_next = (toEigen(v) + h * (physics.gravity - k * x / m)) / (1.0 + h * (c + h * k) / m);
    const Eigen::Vector3d force = -k * x - (h * k + c) * v_next;

    const double ka = harness.angular_stiffness, ca = harness.angular_damping;
    const Eigen::AngleAxisd dev(Eigen::Quaterniond(pose.linear()) * anchor_orientation.conjugate());
    const Eigen::Vector3d theta = dev.angle() * dev.axis();  // rotation from the anchor, world frame
    const Eigen::Matrix3d r = pose.linear();
    const Eigen::Matrix3d inertia = r * model.bodies[0].inertia * r.transpose();
    const Eigen::Vector3d w = toEigen(dBodyGetAngularVel(base));
    const Eigen::Vector3d w_next =
        (inertia + h * (ca + h * ka) * Eigen::Matrix3d::Identity()).ldlt().solve(inertia * w - h * ka * theta);
    const Eigen::Vector3d torque = -ka * theta - (h * ka + ca) * w_next;
    dBodyAddForceAtPos(base, force.x(), force.y(), force.z(), origin.x(), origin.y(), origin.z());
    dBodyAddTorque(base, torque.x(), torque.y(), torque.z());
    harness_wrench << force, torque;
  }

  void readJoints() {
    for (size_t j = 0; j < hinges.size(); ++j) {
      const double raw = dJointGetHingeAngle(hinges[j]);
      double d = raw - raw_angle[j];  // unwrap across ODE's +-pi seam (continuous joints)
      if (d > M_PI) d -= 2 * M_PI;
      if (d < -M_PI) d += 2 * M_PI;
      q[j] += d;
      raw_angle[j] = raw;
    }
  }

  void substep() {
    const double t = static_cast<double>(substep_count) * h;
    dJointGroupEmpty(contact_group);
    num_contacts = 0;
    dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space), reinterpret_cast<dGeomID>(env_space), this, &nearCallback);

    applyHarness(t);
    for (size_t j = 0; j < hinges.size(); ++j) {
      const double damping = physics.joint_damping * dJointGetHingeAngleRate(hinges[j]);
      dJointAddHingeTorque(hinges[j], tau[j] - damping);
    }
    for (const PendingWrench& w : wrenches) {
      dBodyID body = bodies[w.body];
      const Eigen::Vector3d p = toEigen(dBodyGetPosition(body)) + rotationOf(body) * w.point_in_body;
      dBodyAddForceAtPos(body, w.force.x(), w.force.y(), w.force.z(), p.x(), p.y(), p.z());
      dBodyAddTorque(body, w.torque.x(), w.torque.y(), w.torque.z());
    }
    const int ok = physics.stepper == Stepper::QuickStep ? dWorldQuickStep(world, h) : dWorldStep(world, h);
    if (!ok) fail("step", "ODE could not allocate its step memory");
    ++substep_count;
    readJoints();
  }
};

World::World(const std::string& urdf_path, const PhysicsSettings& physics, const HarnessSettings& harness)
    : impl_(std::make_unique<Impl>()) {
  detail::ensureOdeReady();
  Impl& m = *impl_;
  m.model = detail::loadSimModel(urdf_path, physics.skip_mesh_collisions);
  m.physics = physics;
  m.harness = harness;
  m.validateSettings();
  m.h = physics.control_period / physics.substeps;
  m.softness = detail::softnessFromSpringDamper(m.h, physics.contact_stiffness, physics.contact_damping);
  m.build();
  for (const auto& j : m.model.joints) m.joint_names.push_back(j.name);
  dRandSetSeed(physics.seed);
  m.rng_state = physics.seed;
  // The URDF zero pose, base at the origin (it may violate joint limits: setInitialState sets the real start).
  m.place(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), Eigen::VectorXd::Zero(m.model.joints.size()));
}

World::~World() = default;

const std::string& World::urdfPath() const { return impl_->model.path; }
const std::string& World::urdfText() const { return impl_->model.text; }

const std::vector<std::string>& World::jointNames() const { return impl_->joint_names; }
const std::vector<std::string>& World::linkNames() const { return impl_->model.link_names; }

Eigen::VectorXd World::effortLimits() const {
  Eigen::VectorXd e(impl_->model.joints.size());
  for (size_t j = 0; j < impl_->model.joints.size(); ++j) e[j] = impl_->model.joints[j].effort;
  return e;
}

Eigen::VectorXd World::jointLowerLimits() const {
  Eigen::VectorXd e(impl_->model.joints.size());
  for (size_t j = 0; j < impl_->model.joints.size(); ++j) {
    const auto& sj = impl_->model.joints[j];
    e[j] = sj.continuous ? -std::numeric_limits<double>::infinity() : sj.lower;
  }
  return e;
}

Eigen::VectorXd World::jointUpperLimits() const {
  Eigen::VectorXd e(impl_->model.joints.size());
  for (size_t j = 0; j < impl_->model.joints.size(); ++j) {
    const auto& sj = impl_->model.joints[j];
    e[j] = sj.continuous ? std::numeric_limits<double>::infinity() : sj.upper;
  }
  return e;
}

double World::totalMass() const { return impl_->model.total_mass; }

std::vector<BodyInfo> World::bodies() const {
  const Impl& m = *impl_;
  std::vector<BodyInfo> out;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    BodyInfo info;
    info.link = m.model.bodies[b].link;
    info.merged = m.model.bodies[b].merged;
    info.mass = m.model.bodies[b].mass;
    info.com_world = toEigen(dBodyGetPosition(m.bodies[b]));
    const Eigen::Matrix3d r = rotationOf(m.bodies[b]);
    info.inertia_world = r * m.model.bodies[b].inertia * r.transpose();
    info.com_velocity_world = toEigen(dBodyGetLinearVel(m.bodies[b]));
    info.angular_velocity_world = toEigen(dBodyGetAngularVel(m.bodies[b]));
    out.push_back(info);
  }
  return out;
}

void World::setInitialState(const Eigen::Vector3d& base_position, const Eigen::Quaterniond& base_orientation,
                            const Eigen::VectorXd& q) {
  Impl& m = *impl_;
  if (!base_position.allFinite()) m.fail("setInitialState", "base position is not finite");
  const double n = base_orientation.coeffs().norm();
  if (!(std::isfinite(n) && std::abs(n - 1.0) < 1e-6))
    m.fail("setInitialState", "base orientation is not a unit quaternion (norm " + fmt(n) + ")");
  if (q.size() != static_cast<Eigen::Index>(m.model.joints.size()))
    m.fail("setInitialState", "expected " + std::to_string(m.model.joints.size()) + " joint positions, got " + std::to_string(q.size()));
  for (size_t j = 0; j < m.model.joints.size(); ++j) {
    const auto& sj = m.model.joints[j];
    if (!std::isfinite(q[j])) m.fail("setInitialState", "joint '" + sj.name + "': position is not finite");
    if (!sj.continuous && (q[j] < sj.lower - 1e-9 || q[j] > sj.upper + 1e-9))
      m.fail("setInitialState", "joint '" + sj.name + "': position " + fmt(q[j]) + " is outside the limits [" +
                                    fmt(sj.lower) + ", " + fmt(sj.upper) + "]");
  }
  m.place(base_position, base_orientation.normalized(), q);
}

void World::setJointTorques(const Eigen::VectorXd& tau) {
  Impl& m = *impl_;
  if (tau.size() != m.tau.size())
    m.fail("setJointTorques", "expected " + std::to_string(m.tau.size()) + " torques, got " + std::to_string(tau.size()));
  for (Eigen::Index j = 0; j < tau.size(); ++j)
    if (!std::isfinite(tau[j])) m.fail("setJointTorques", "joint '" + m.joint_names[j] + "': torque is not finite");
  m.tau = tau;
}

void World::addExternalWrench(const ExternalWrench& w) {
  Impl& m = *impl_;
  const int link = m.linkIndex(w.link, "addExternalWrench");
  if (!(w.point_in_link.allFinite() && w.force_world.allFinite() && w.torque_world.allFinite()))
    m.fail("addExternalWrench", "link '" + w.link + "': wrench or point is not finite");
  const auto& l = m.model.links[link];
  PendingWrench p;
  p.body = l.body;
  p.point_in_body = l.in_owner * w.point_in_link - m.model.bodies[l.body].com_in_link;
  p.force = w.force_world;
  p.torque = w.torque_world;
  m.wrenches.push_back(p);
}

void World::step() {
  Impl& m = *impl_;
  detail::ensureOdeReady();
  const std::uint64_t messages_before = detail::odeMessageCount();
  // Per-world RNG stream (QuickStep reorders constraints randomly), so several
  // worlds interleaved in one process stay each deterministic.
  dRandSetSeed(static_cast<unsigned long>(m.rng_state));
  std::fill(m.touched.begin(), m.touched.end(), 0);
  m.harness_wrench.setZero();
  for (int s = 0; s < m.physics.substeps; ++s) m.substep();
  m.rng_state = dRandGetSeed();
  m.wrenches.clear();
  const std::uint64_t messages = detail::odeMessageCount() - messages_before;
  if (messages > 0) {
    m.message_count += messages;
    m.last_message = detail::odeLastMessage();
  }
  // A blown-up solve is an error, not a state: non-finite or absurd speeds.
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const Eigen::Vector3d p = toEigen(dBodyGetPosition(m.bodies[b]));
    const Eigen::Vector3d v = toEigen(dBodyGetLinearVel(m.bodies[b]));
    const Eigen::Vector3d w = toEigen(dBodyGetAngularVel(m.bodies[b]));
    if (!(p.allFinite() && v.allFinite() && w.allFinite() && v.norm() < kMaxLinearSpeed && w.norm() < kMaxAngularSpeed))
      m.fail("step", "simulation diverged (link '" + m.model.bodies[b].link + "' speed " + fmt(v.norm()) + " m/s, " +
                         fmt(w.norm()) + " rad/s) at t = " + fmt(time()));
  }
}

double World::time() const { return static_cast<double>(impl_->substep_count) * impl_->h; }

void World::readState(RobotState& out) const {
  const Impl& m = *impl_;
  out.time = time();
  const Eigen::Isometry3d base = m.linkPose(0);
  out.base_position = base.translation();
  out.base_orientation = Eigen::Quaterniond(base.linear());
  // Velocity of the link origin, not of the CoM: v_o = v_com + w x (p_o - p_com).
  const Eigen::Vector3d w = toEigen(dBodyGetAngularVel(m.bodies[0]));
  const Eigen::Vector3d v_com = toEigen(dBodyGetLinearVel(m.bodies[0]));
  const Eigen::Vector3d p_com = toEigen(dBodyGetPosition(m.bodies[0]));
  out.base_linear_velocity = v_com + w.cross(base.translation() - p_com);
  out.base_angular_velocity = w;
  out.q.resize(m.q.size());
  out.qd.resize(m.q.size());
  out.q = m.q;
  for (size_t j = 0; j < m.hinges.size(); ++j) out.qd[j] = dJointGetHingeAngleRate(m.hinges[j]);
}

RobotState World::state() const {
  RobotState s;
  readState(s);
  return s;
}

Eigen::Vector3d World::centerOfMass() const {
  const Impl& m = *impl_;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t b = 0; b < m.bodies.size(); ++b) c += m.model.bodies[b].mass * toEigen(dBodyGetPosition(m.bodies[b]));
  return c / m.model.total_mass;
}

Eigen::Vector3d World::centerOfMassVelocity() const {
  const Impl& m = *impl_;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t b = 0; b < m.bodies.size(); ++b) c += m.model.bodies[b].mass * toEigen(dBodyGetLinearVel(m.bodies[b]));
  return c / m.model.total_mass;
}

Eigen::Isometry3d World::linkPose(const std::string& link) const {
  return impl_->linkPose(impl_->linkIndex(link, "linkPose"));
}

int World::linkId(const std::string& link) const { return impl_->linkIndex(link, "linkId"); }

int World::bodyOfLink(int link_id) const { return impl_->model.links.at(static_cast<std::size_t>(link_id)).body; }

Eigen::Isometry3d World::linkPose(int link_id) const { return impl_->linkPose(link_id); }

void World::readContact(int link, ContactReading& r) const {
  const Impl& m = *impl_;
  const int body = m.model.links[link].body;
  r.num_points = 0;
  r.force_world.setZero();
  Eigen::Vector3d torque_com = Eigen::Vector3d::Zero();
  for (int c = 0; c < m.num_contacts; ++c) {
    if (m.records[c].body != body) continue;
    ++r.num_points;
    r.force_world += toEigen(m.feedback[c].f1);
    torque_com += toEigen(m.feedback[c].t1);
  }
  r.in_contact = r.num_points > 0;
  // ODE reports the torque about the body CoM; move it to the link origin.
  const Eigen::Vector3d p_com = toEigen(dBodyGetPosition(m.bodies[body]));
  const Eigen::Isometry3d pose = m.linkPose(link);
  r.torque_world = torque_com + (p_com - pose.translation()).cross(r.force_world);
  r.force_link.noalias() = pose.linear().transpose() * r.force_world;
  r.torque_link.noalias() = pose.linear().transpose() * r.torque_world;
}

std::vector<ContactReading> World::contacts(const std::vector<std::string>& links) const {
  std::vector<ContactReading> out;
  for (const auto& name : links) {
    ContactReading r;
    r.link = name;
    readContact(impl_->linkIndex(name, "contacts"), r);
    out.push_back(r);
  }
  return out;
}

const std::vector<char>& World::bodiesTouchingGround() const { return impl_->touched; }

std::vector<std::string> World::linksTouchingGround() const {
  const Impl& m = *impl_;
  std::vector<std::string> out;
  for (size_t b = 0; b < m.bodies.size(); ++b)
    if (m.touched[b]) out.push_back(m.model.bodies[b].link);
  return out;
}

bool World::harnessActive() const { return impl_->harness.enabled && time() < impl_->harness.release_time; }

Eigen::Matrix<double, 6, 1> World::harnessWrench() const { return impl_->harness_wrench; }

std::uint64_t World::solverMessageCount() const { return impl_->message_count; }
std::string World::lastSolverMessage() const { return impl_->last_message; }

}  // namespace pb::world
