// Invariance of the gain adaptation under changes that physics does not see:
//   axis flip  the same robot with some joint axes reversed (q_j -> -q_j);
//   mirror     a left/right-symmetric robot in the mirrored state.
// Same physical inputs, reparametrised, must give the same physical gains.
// The paper's law (20) fails both (its z_j flips sign with the joint's
// convention); the `invariant`, `coupling` and `stiffness` laws, and the
// invariant law with the support weight (robot or per foot, with lifting
// contacts), must pass them exactly (to rounding).
// docs/adaptation.md, "Laws".
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <pushbench/adaptation/adaptation.hpp>
#include <string>
#include <vector>

#include "tiny_robot.hpp"

using namespace pb;
using adaptation::AdaptationData;
using adaptation::AdaptationModel;
using adaptation::Config;
using adaptation::Snapshot;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Law = Config::Law;

namespace {

const char* lawName(Law law) {
  switch (law) {
    case Law::Paper: return "paper";
    case Law::Invariant: return "invariant";
    case Law::Coupling: return "coupling";
    case Law::Stiffness: return "stiffness";
  }
  return "?";
}

// ||a - b||_inf / ||a||_inf (0 when both vanish).
double relDiff(const VectorXd& a, const VectorXd& b) {
  const double scale = std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
  return scale == 0.0 ? 0.0 : (a - b).cwiseAbs().maxCoeff() / scale;
}

// Everything the adaptation sees at one tick, and what it returned.
struct Record {
  std::vector<model::Vector6d> F_hat;
  std::vector<VectorXd> z_p, z_d, kp_h, kd_h;
  std::vector<double> support;  // support weight (1 with the option off)
  std::vector<VectorXd> joint_support;  // per-joint weights (support_scope foot), in A's joint order
};

// Two robots (or one robot in two states) related by a map of the inputs:
// `mapQ`, `mapV` take robot A's configuration and velocity to robot B's,
// `mapWorld` a world vector (forces, points), `joint_to_b` and `sign` relate
// B's joint j' = joint_to_b[j] coordinate to A's joint j: q_B[j'] = sign[j] q_A[j].
struct Correspondence {
  std::function<VectorXd(const VectorXd&)> mapQ, mapV;
  Matrix3d world = Matrix3d::Identity();   // S: world vectors of A -> B
  std::vector<int> contact_to_b;           // contact l of A is contact contact_to_b[l] of B
  std::vector<int> joint_to_b;
  std::vector<double> sign;
};

// Run `ticks` adaptation ticks on robot A along a generic trajectory and on
// robot B along its image, both with the same law.
void runPair(const model::Model& ma, const model::Model& mb, const Correspondence& c, Law law, Record& ra,
             Record& rb, double damping_ratio, bool support_weight, bool grounded, int ticks = 40) {
  Config cfg;
  cfg.law = law;
  cfg.damping_ratio = damping_ratio;  // 0: `nominal`
  cfg.support_weight = support_weight;
  if (grounded) {
    // Per-foot weights of contacts that lift off by up to 1.2 mm (support_lift 1 mm).
    cfg.support_scope = Config::SupportScope::Foot;
    cfg.support_lift = 1e-3;
  }
  cfg.disturbance_frame = "torso";
  cfg.disturbance_offset = Vector3d(0.05, 0.0, 0.2);  // on the symmetry plane for the mirror case
  cfg.eps_p_min = cfg.eps_d_min = -1e6;                // no clamp: compare the raw law
  cfg.eps_p_max = cfg.eps_d_max = 1e6;
  cfg.gate_condition1 = cfg.gate_condition2 = false;
  const double dt = 1e-3;
  // Two point contacts per foot (front, back), as Draco2's line feet.
  const std::vector<adaptation::SupportContact> contacts = {{"l_foot"}, {"l_foot"}, {"r_foot"}, {"r_foot"}};
  AdaptationModel ama(ma, cfg, dt, "a", contacts), amb(mb, cfg, dt, "b", contacts);
  AdaptationData ada(ama), adb(amb);
  Snapshot sa[2] = {Snapshot(ma, ama), Snapshot(ma, ama)}, sb[2] = {Snapshot(mb, amb), Snapshot(mb, amb)};
  const int nj = ma.nj;
  const VectorXd kp = VectorXd::Constant(nj, 100.0), kd = VectorXd::Constant(nj, 20.0);
  const VectorXd kph = VectorXd::Constant(nj, 150.0), kdh = VectorXd::Constant(nj, 10.0);

  // A generic, smooth trajectory of A (no symmetry, large enough increments).
  VectorXd q = ma.neutral();
  q.head<3>() = Vector3d(0.03, -0.04, 0.8);
  const Eigen::Quaterniond r(Eigen::AngleAxisd(0.2, Vector3d(0.3, 1.0, -0.5).normalized()));
  q[3] = r.w(), q[4] = r.x(), q[5] = r.y(), q[6] = r.z();
  for (int j = 0; j < nj; ++j) q[7 + j] = 0.3 * std::sin(1.7 * j + 0.4);
  VectorXd v(ma.nv);
  for (int i = 0; i < ma.nv; ++i) v[i] = 0.6 * std::cos(2.3 * i + 0.1);
  const int nc = 4;
  const int feet[4] = {ma.frameId("l_foot"), ma.frameId("l_foot"), ma.frameId("r_foot"), ma.frameId("r_foot")};
  Eigen::Matrix3Xd Fa(3, nc), Pa(3, nc), Fb(3, nc), Pb(3, nc);
  adaptation::PlannedContacts pca{&Fa, &Pa, nullptr}, pcb{&Fb, &Pb, nullptr};
  for (int k = 0; k < ticks; ++k) {
    const double t = k * dt;
    VectorXd dq(ma.nv);
    for (int i = 0; i < ma.nv; ++i) dq[i] = 0.02 * std::sin(3.1 * i + 40.0 * t) + 0.01;
    const VectorXd q_des = model::integrate(ma, q, dq, 1.0);
    adaptation::evaluateSnapshot(ma, ama, sa[k % 2], q, v);
    adaptation::evaluateSnapshot(mb, amb, sb[k % 2], c.mapQ(q), c.mapV(v));
    // Planned contact forces of the last interval (any values; the same physical ones for B).
    for (int l = 0; l < nc; ++l) {
      // Normal loads that shift between front and back (support weight well inside (0, 1)).
      Fa.col(l) = Vector3d(8.0 * std::sin(5 * t + l), 5.0 * std::cos(3 * t) - 3.0 * l,
                           60.0 + 10.0 * l + (l % 2 == 0 ? 50.0 : -50.0) * std::sin(60.0 * t + 0.3 * l));
      // With `grounded` the front contacts are down half of the time and rise up to 1.2 mm above
      // the back ones the other half.
      const double lift = grounded && l % 2 == 0 ? std::max(0.0, 1.2e-3 * std::sin(90.0 * t + 1.3 * l)) : 0.0;
      Pa.col(l) = model::framePlacement(ma, sa[(k + 1) % 2].data, feet[l]).translation() +
                  Vector3d(l % 2 == 0 ? 0.06 : -0.07, 0.0, lift);
      Fb.col(c.contact_to_b[l]) = c.world * Fa.col(l);
      Pb.col(c.contact_to_b[l]) = c.world * Pa.col(l);
    }
    adaptation::adaptGains(ma, ama, ada, sa[(k + 1) % 2], sa[k % 2], q_des, pca, kp, kd, kph, kdh);
    adaptation::adaptGains(mb, amb, adb, sb[(k + 1) % 2], sb[k % 2], c.mapQ(q_des), pcb, kp, kd, kph, kdh);
    // B's outputs back in A's joint order (gains are scalars per joint: no sign).
    VectorXd zp(nj), zd(nj), kph_b(nj), kdh_b(nj);
    for (int j = 0; j < nj; ++j) {
      const int jb = c.joint_to_b[j];
      zp[j] = adb.z_p[jb], zd[j] = adb.z_d[jb], kph_b[j] = adb.kp_h[jb], kdh_b[j] = adb.kd_h[jb];
    }
    model::Vector6d Fb_in_a;
    const double det = c.world.determinant();  // the torque is a pseudo-vector
    Fb_in_a << c.world.transpose() * adb.F_hat.head<3>(), det * (c.world.transpose() * adb.F_hat.tail<3>());
    ra.F_hat.push_back(ada.F_hat), rb.F_hat.push_back(Fb_in_a);
    ra.z_p.push_back(ada.z_p), rb.z_p.push_back(zp);
    ra.z_d.push_back(ada.z_d), rb.z_d.push_back(zd);
    ra.kp_h.push_back(ada.kp_h), rb.kp_h.push_back(kph_b);
    ra.kd_h.push_back(ada.kd_h), rb.kd_h.push_back(kdh_b);
    ra.support.push_back(ada.support_weight), rb.support.push_back(adb.support_weight);
    VectorXd js_b(nj);
    for (int j = 0; j < nj; ++j) js_b[j] = adb.joint_support[c.joint_to_b[j]];
    ra.joint_support.push_back(ada.joint_support), rb.joint_support.push_back(js_b);
    model::integrateInPlace(ma, q, v, dt);
    for (int i = 0; i < ma.nv; ++i) v[i] += dt * 3.0 * std::sin(i + 7.0 * t);
  }
}

struct Diffs {
  double F = 0, kp = 0, kd = 0, z = 0, z_scale = 0;
  double w = 0, w_min = 1, w_max = 0;  // support weight: max |w_A - w_B|, range of w_A
  double z_signed = 0;  // max |z_B - sign z_A|: the paper's predicted relation
  double js = 0, js_spread = 0;  // per-joint weights: max |A - B|, max |weight_j - w| of A
};

Diffs compare(const Record& ra, const Record& rb, const std::vector<double>& sign) {
  Diffs d;
  for (std::size_t k = 1; k < ra.kp_h.size(); ++k) {  // tick 0 has no previous sample
    d.F = std::max(d.F, relDiff(ra.F_hat[k], rb.F_hat[k]));
    d.kp = std::max(d.kp, relDiff(ra.kp_h[k], rb.kp_h[k]));
    d.kd = std::max(d.kd, relDiff(ra.kd_h[k], rb.kd_h[k]));
    d.z = std::max(d.z, std::max(relDiff(ra.z_p[k], rb.z_p[k]), relDiff(ra.z_d[k], rb.z_d[k])));
    d.z_scale = std::max(d.z_scale, ra.z_p[k].cwiseAbs().maxCoeff());
    d.w = std::max(d.w, std::abs(ra.support[k] - rb.support[k]));
    d.w_min = std::min(d.w_min, ra.support[k]), d.w_max = std::max(d.w_max, ra.support[k]);
    d.js = std::max(d.js, (ra.joint_support[k] - rb.joint_support[k]).cwiseAbs().maxCoeff());
    d.js_spread = std::max(d.js_spread, (ra.joint_support[k].array() - ra.support[k]).abs().maxCoeff());
    VectorXd signed_za = ra.z_p[k];
    for (int j = 0; j < signed_za.size(); ++j) signed_za[j] *= sign[static_cast<std::size_t>(j)];
    d.z_signed = std::max(d.z_signed, relDiff(signed_za, rb.z_p[k]));
  }
  return d;
}

// Checks shared by both properties: exact for the invariant laws, a
// measurable difference (with the predicted sign relation) for the paper's.
void expectInvariance(const model::Model& ma, const model::Model& mb, const Correspondence& c, const char* what) {
  // Every law with the reference damping ratio, the invariant law and the paper's with `nominal` (0),
  // and both with the support weight.
  // `grounded`: the support weight per foot, of contacts that lift (support_scope foot, support_lift).
  struct Case {
    Law law;
    double damping_ratio;
    bool support_weight;
    bool grounded;
  };
  const Case cases[] = {{Law::Paper, 1.5, false, false},     {Law::Invariant, 1.5, false, false},
                        {Law::Coupling, 1.5, false, false},  {Law::Stiffness, 1.5, false, false},
                        {Law::Invariant, 0.0, false, false}, {Law::Paper, 0.0, false, false},
                        {Law::Invariant, 1.5, true, false},  {Law::Paper, 1.5, true, false},
                        {Law::Invariant, 1.5, true, true},   {Law::Paper, 1.5, true, true}};
  for (const auto& [law, damping_ratio, support_weight, grounded] : cases) {
    Record ra, rb;
    runPair(ma, mb, c, law, ra, rb, damping_ratio, support_weight, grounded);
    const Diffs d = compare(ra, rb, c.sign);
    std::printf("[ info ] %s, law %s, damping_ratio %g, support_weight %d, grounded %d: max rel diff F^ %.1e, kp_h %.1e, "
                "kd_h %.1e, z %.1e (|z| up to %.3g), w diff %.1e (w in [%.2f, %.2f]), joint weights diff %.1e (spread %.2f)\n",
                what, lawName(law), damping_ratio, support_weight, grounded, d.F, d.kp, d.kd, d.z, d.z_scale, d.w, d.w_min,
                d.w_max, d.js, d.js_spread);
    if (support_weight) {
      EXPECT_LT(d.w, 1e-12) << what;  // the weight itself is a physical quantity
      EXPECT_LT(d.w_min, 0.5) << what << ": degenerate test, the support weight hardly varies";
      EXPECT_GT(d.w_max, 0.8) << what;
    }
    if (grounded) {
      EXPECT_LT(d.js, 1e-12) << what;  // so are the per-joint weights, carried to the mirror joints
      EXPECT_GT(d.js_spread, 0.1) << what << ": degenerate test, the legs are weighted alike";
    }
    // The estimate is a physical quantity under every law. (15) divides CoM
    // differences by dt^2, so the rounding of a model evaluated in another
    // order (the mirror: right leg first) reaches M_r eps |p| / dt^2 ~ 1e-9 N
    // (measured 2.4e-9 relative); the axis flip is exact (measured 0).
    EXPECT_LT(d.F, 1e-7) << what << " " << lawName(law);
    EXPECT_GT(d.z_scale, 1.0) << what << " " << lawName(law) << ": degenerate test, z is tiny";
    if (law == Law::Paper) {
      // z_j -> sign_j z_j exactly, so the gains differ wherever sign_j = -1.
      EXPECT_LT(d.z_signed, 1e-9) << what;
      EXPECT_GT(d.kp, 1e-3) << what << ": the paper's law should depend on the convention";
      EXPECT_GT(d.z, 1e-2) << what;
    } else {
      EXPECT_LT(d.z, 1e-9) << what << " " << lawName(law);
      EXPECT_LT(d.kp, 1e-9) << what << " " << lawName(law);
      EXPECT_LT(d.kd, 1e-9) << what << " " << lawName(law);
    }
  }
}

// Replace the unique occurrence of `from` in `s`.
std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos || s.find(from, at + 1) != std::string::npos)
    throw std::runtime_error("replaceOnce: '" + from + "' is not unique");
  return s.replace(at, from.size(), to);
}

}  // namespace

// The tiny robot with three axes reversed (l_hip, r_hip, waist: limits are
// symmetric, so only the sign of q changes). Joint order is unchanged.
TEST(Invariance, AxisFlipGivesTheSamePhysicalGains) {
  const model::Model ma = model::buildModelFromUrdfString(pbtest::kTinyUrdf, "tiny.urdf");
  std::string flipped = pbtest::kTinyUrdf;
  flipped = replaceOnce(flipped, "<axis xyz=\"1 0 0\"/>", "<axis xyz=\"-1 0 0\"/>");
  flipped = replaceOnce(flipped, "<axis xyz=\"0.8 0 0.6\"/>", "<axis xyz=\"-0.8 0 -0.6\"/>");
  flipped = replaceOnce(flipped, "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 -1\"/>");
  const model::Model mb = model::buildModelFromUrdfString(flipped, "tiny_flipped.urdf");
  ASSERT_EQ(ma.joint_names, mb.joint_names);
  Correspondence c;
  c.sign.assign(static_cast<std::size_t>(ma.nj), 1.0);
  for (const char* j : {"l_hip", "r_hip", "waist"}) c.sign[static_cast<std::size_t>(ma.jointId(j))] = -1.0;
  for (int j = 0; j < ma.nj; ++j) c.joint_to_b.push_back(j);
  c.contact_to_b = {0, 1, 2, 3};
  c.mapQ = [&](const VectorXd& q) {
    VectorXd out = q;
    for (int j = 0; j < ma.nj; ++j) out[7 + j] *= c.sign[static_cast<std::size_t>(j)];
    return out;
  };
  c.mapV = [&](const VectorXd& v) {
    VectorXd out = v;
    for (int j = 0; j < ma.nj; ++j) out[6 + j] *= c.sign[static_cast<std::size_t>(j)];
    return out;
  };
  expectInvariance(ma, mb, c, "axis flip");
}

// ---- mirror ----------------------------------------------------------------

namespace {

// A left/right-symmetric floating robot: a waist yaw joint on the symmetry
// plane and two legs (hip yaw z, hip roll x, hip pitch y, knee y), the right
// leg the exact mirror image of the left one (y -> -y; ixy, iyz negated).
// Both legs use the same axis directions, as Draco2 does, so the mirror maps
// left roll/yaw to minus right roll/yaw and pitch/knee to plus.
std::string symmetricUrdf() {
  auto num = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", x);
    return std::string(b);
  };
  auto inertial = [&](double m, Vector3d c, double ixx, double ixy, double ixz, double iyy, double iyz, double izz) {
    return "<inertial><origin xyz=\"" + num(c.x()) + " " + num(c.y()) + " " + num(c.z()) + "\"/><mass value=\"" +
           num(m) + "\"/><inertia ixx=\"" + num(ixx) + "\" ixy=\"" + num(ixy) + "\" ixz=\"" + num(ixz) + "\" iyy=\"" +
           num(iyy) + "\" iyz=\"" + num(iyz) + "\" izz=\"" + num(izz) + "\"/></inertial>";
  };
  auto joint = [&](const std::string& name, const std::string& parent, const std::string& child, Vector3d o,
                   const char* axis) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
           "\"/><origin xyz=\"" + num(o.x()) + " " + num(o.y()) + " " + num(o.z()) + "\"/><axis xyz=\"" + axis +
           "\"/><limit lower=\"-2\" upper=\"2\" effort=\"100\" velocity=\"10\"/></joint>";
  };
  std::string s = "<?xml version=\"1.0\"?><robot name=\"sym\">";
  s += "<link name=\"base\">" + inertial(5.0, {0.01, 0, 0.02}, 0.05, 0, -0.002, 0.04, 0, 0.03) + "</link>";
  s += joint("waist", "base", "torso", {0, 0, 0.1}, "0 0 1");
  s += "<link name=\"torso\">" + inertial(2.0, {0.02, 0, 0.15}, 0.02, 0, 0.001, 0.018, 0, 0.008) + "</link>";
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 1.0 : -1.0;
    const std::string p = side == 0 ? "l_" : "r_";
    s += joint(p + "hip_yaw", "base", p + "yaw_link", {0.01, 0.1 * y, -0.05}, "0 0 1");
    s += "<link name=\"" + p + "yaw_link\">" +
         inertial(0.6, {0.01, 0.02 * y, -0.02}, 0.001, 0.0002 * y, 0.0001, 0.0012, 0.00015 * y, 0.0009) + "</link>";
    s += joint(p + "hip_roll", p + "yaw_link", p + "roll_link", {0, 0.02 * y, -0.04}, "1 0 0");
    s += "<link name=\"" + p + "roll_link\">" +
         inertial(0.4, {0.005, 0.01 * y, -0.01}, 0.0006, -0.0001 * y, 0, 0.0005, 0.0001 * y, 0.0004) + "</link>";
    s += joint(p + "hip_pitch", p + "roll_link", p + "thigh", {0, 0.01 * y, -0.03}, "0 1 0");
    s += "<link name=\"" + p + "thigh\">" +
         inertial(1.2, {0.01, 0.015 * y, -0.1}, 0.006, 0.0001 * y, 0.0002, 0.005, -0.0002 * y, 0.001) + "</link>";
    s += joint(p + "knee", p + "thigh", p + "shank", {0, 0, -0.2}, "0 1 0");
    s += "<link name=\"" + p + "shank\">" +
         inertial(0.8, {0.02, -0.005 * y, -0.1}, 0.004, 0, 0.0003, 0.004, 0.0001 * y, 0.0008) + "</link>";
    s += "<joint name=\"" + p + "sole\" type=\"fixed\"><parent link=\"" + p + "shank\"/><child link=\"" + p +
         "foot\"/><origin xyz=\"0.03 0 -0.2\"/></joint><link name=\"" + p + "foot\"/>";
  }
  return s + "</robot>";
}

}  // namespace

// The symmetric robot in a generic state against the same robot in the
// mirrored state (world y -> -y, left <-> right): the gains of joint j in
// one must equal those of its mirror joint in the other.
TEST(Invariance, MirroredStateGivesMirroredGains) {
  const model::Model m = model::buildModelFromUrdfString(symmetricUrdf(), "sym.urdf");
  Correspondence c;
  c.world = Eigen::Vector3d(1, -1, 1).asDiagonal();
  c.contact_to_b = {2, 3, 0, 1};  // left front/back <-> right front/back
  c.sign.assign(static_cast<std::size_t>(m.nj), 1.0);
  c.joint_to_b.assign(static_cast<std::size_t>(m.nj), -1);
  for (int j = 0; j < m.nj; ++j) {
    const std::string& n = m.joint_names[static_cast<std::size_t>(j)];
    std::string mirror = n;
    if (n.rfind("l_", 0) == 0) mirror[0] = 'r';
    if (n.rfind("r_", 0) == 0) mirror[0] = 'l';
    c.joint_to_b[static_cast<std::size_t>(j)] = m.jointId(mirror);
    // Rotations about x and z reverse under the mirror, about y they do not.
    if (n.find("yaw") != std::string::npos || n.find("roll") != std::string::npos || n == "waist")
      c.sign[static_cast<std::size_t>(j)] = -1.0;
  }
  c.mapQ = [&](const VectorXd& q) {
    VectorXd out = q;
    out[1] = -q[1];                                                 // base y
    out[4] = -q[4], out[6] = -q[6];                                 // quaternion (w, x, y, z) -> (w, -x, y, -z)
    for (int j = 0; j < m.nj; ++j) out[7 + c.joint_to_b[static_cast<std::size_t>(j)]] = c.sign[static_cast<std::size_t>(j)] * q[7 + j];
    return out;
  };
  c.mapV = [&](const VectorXd& v) {
    VectorXd out = v;
    out[1] = -v[1];                  // base-frame linear velocity: a vector
    out[3] = -v[3], out[5] = -v[5];  // angular velocity: a pseudo-vector
    for (int j = 0; j < m.nj; ++j) out[6 + c.joint_to_b[static_cast<std::size_t>(j)]] = c.sign[static_cast<std::size_t>(j)] * v[6 + j];
    return out;
  };
  // The model itself is symmetric: the mirrored state has the mirrored CoM.
  {
    model::Data d(m);
    VectorXd q = m.neutral();
    for (int j = 0; j < m.nj; ++j) q[7 + j] = 0.2 * std::sin(2.0 * j + 1.0);
    model::forwardKinematics(m, d, q, VectorXd::Zero(m.nv));
    model::centerOfMass(m, d);
    const Vector3d p = d.com;
    model::forwardKinematics(m, d, c.mapQ(q), VectorXd::Zero(m.nv));
    model::centerOfMass(m, d);
    EXPECT_LT((d.com - c.world * p).norm(), 1e-15);
  }
  expectInvariance(m, m, c, "mirror");
}
