// Random kinematic trees as URDF text, for the model tests: revolute,
// continuous and fixed joints (fixed ones in the middle of chains and at
// leaves), random placements, axes and physically valid inertias with rotated
// inertial frames. Joint elements are written in a shuffled document order so
// that the model's depth-first order differs from both name and document order.
#pragma once

#include <Eigen/Geometry>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace pb::model::test {

struct RandomTreeOptions {
  int links = 8;            // including the root
  double fixed_ratio = 0.25;
  bool chain = false;       // a single chain instead of a random tree
};

inline std::string randomTreeUrdf(unsigned seed, const RandomTreeOptions& opt = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  std::ostringstream os;
  os.precision(17);
  auto vec3 = [&](double s) {
    std::ostringstream v;
    v.precision(17);
    v << s * U(rng) << ' ' << s * U(rng) << ' ' << s * U(rng);
    return v.str();
  };
  os << "<?xml version=\"1.0\"?>\n<robot name=\"random_" << seed << "\">\n";
  for (int i = 0; i < opt.links; ++i) {
    // Principal moments satisfying the triangle inequality, then a random rotation.
    const double m = 0.5 + 4.5 * P(rng);
    double a = 0.05 + 0.3 * P(rng), b = 0.05 + 0.3 * P(rng), c = 0.05 + 0.3 * P(rng);
    Eigen::Vector3d d(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12);
    Eigen::Quaterniond qr(P(rng) + 0.1, U(rng), U(rng), U(rng));
    qr.normalize();
    const Eigen::Matrix3d I = qr.toRotationMatrix() * d.asDiagonal() * qr.toRotationMatrix().transpose();
    os << "  <link name=\"L" << i << "\">\n    <inertial>\n      <origin xyz=\"" << vec3(0.15) << "\" rpy=\""
       << vec3(3.0) << "\"/>\n      <mass value=\"" << m << "\"/>\n      <inertia ixx=\"" << I(0, 0) << "\" ixy=\""
       << I(0, 1) << "\" ixz=\"" << I(0, 2) << "\" iyy=\"" << I(1, 1) << "\" iyz=\"" << I(1, 2) << "\" izz=\""
       << I(2, 2) << "\"/>\n    </inertial>\n  </link>\n";
  }
  std::vector<std::string> joints;
  for (int i = 1; i < opt.links; ++i) {
    const int parent = opt.chain ? i - 1 : static_cast<int>(rng() % i);
    const double r = P(rng);
    const bool fixed = r < opt.fixed_ratio;
    const bool continuous = !fixed && P(rng) < 0.3;
    std::ostringstream j;
    j.precision(17);
    Eigen::Vector3d axis(U(rng), U(rng), U(rng));
    axis.normalize();
    j << "  <joint name=\"J" << (rng() % 1000) << "_" << i << "\" type=\""
      << (fixed ? "fixed" : continuous ? "continuous" : "revolute") << "\">\n    <parent link=\"L" << parent
      << "\"/>\n    <child link=\"L" << i << "\"/>\n    <origin xyz=\"" << vec3(0.3) << "\" rpy=\"" << vec3(3.0)
      << "\"/>\n";
    if (!fixed) {
      j << "    <axis xyz=\"" << axis.x() << ' ' << axis.y() << ' ' << axis.z() << "\"/>\n";
      j << "    <limit lower=\"-2\" upper=\"2\" effort=\"100\" velocity=\"10\"/>\n";
    }
    j << "  </joint>\n";
    joints.push_back(j.str());
  }
  std::shuffle(joints.begin(), joints.end(), rng);
  for (const std::string& j : joints) os << j;
  os << "</robot>\n";
  return os.str();
}

}  // namespace pb::model::test
