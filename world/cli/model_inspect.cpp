// `pushbench model inspect`: prints a URDF's model as pb_model sees it, and
// with --json every model quantity at one state, so that the library can be
// checked from outside (docs/model.md).
#include "model_inspect.hpp"

#include <pushbench/model/model.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

namespace pb::cli {
namespace {

using pb::model::ModelError;

Eigen::VectorXd parseList(const std::string& opt, const std::string& text, int expected) {
  std::vector<double> vals;
  const char* s = text.c_str();
  while (true) {
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(s, &end);
    if (end == s || errno == ERANGE || !std::isfinite(x))
      throw ModelError("model inspect: " + opt + ": '" + text + "' is not a list of finite numbers");
    vals.push_back(x);
    s = end;
    if (*s == '\0') break;
    if (*s != ',') throw ModelError("model inspect: " + opt + ": '" + text + "' is not comma-separated numbers");
    ++s;
  }
  if (static_cast<int>(vals.size()) != expected)
    throw ModelError("model inspect: " + opt + ": expected " + std::to_string(expected) + " values, got " +
                     std::to_string(vals.size()));
  return Eigen::Map<Eigen::VectorXd>(vals.data(), static_cast<Eigen::Index>(vals.size()));
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// For reading: the fewest digits that give back the same double (36.21, not 36.210000000000001).
std::string shortest(double x) {
  char buf[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x || !std::isfinite(x)) break;
  }
  return buf;
}

std::string str(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

template <typename Derived>
std::string vec(const Eigen::MatrixBase<Derived>& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + num(v(i));
  return out + "]";
}

template <typename Derived>
std::string mat(const Eigen::MatrixBase<Derived>& m) {
  std::string out = "[";
  for (Eigen::Index r = 0; r < m.rows(); ++r) out += (r ? ",\n    " : "") + vec(m.row(r));
  return out + "]";
}

int run(const ModelInspectArgs& a) {
  const std::string& urdf = a.urdf;
  const bool json = a.json, have_q = !a.q.empty(), have_v = !a.v.empty();
  const std::string &q_text = a.q, &v_text = a.v;
  const pb::model::Model m = pb::model::buildModelFromUrdfFile(urdf);
  const Eigen::VectorXd q = have_q ? parseList("--q", q_text, m.nq) : m.neutral();
  const Eigen::VectorXd v = have_v ? parseList("--v", v_text, m.nv) : Eigen::VectorXd::Zero(m.nv);

  pb::model::Data d(m);
  pb::model::forwardKinematics(m, d, q, v);
  pb::model::crba(m, d, q);
  pb::model::nonLinearEffects(m, d, q, v);
  pb::model::computeGravity(m, d, q);
  pb::model::centerOfMass(m, d);
  pb::model::centroidalMomentum(m, d);
  pb::model::centroidalMomentumDerivativeWrtQ(m, d, q, v);

  if (!json) {
    std::cout << "model " << urdf << "\n"
              << "  nq " << m.nq << ", nv " << m.nv << ", actuated joints " << m.nj << ", bodies "
              << m.body_names.size() << ", frames " << m.frames.size() << "\n"
              << "  floating base: " << m.body_names[0] << "\n"
              << "  total mass " << shortest(m.total_mass) << " kg\n"
              << "  CoM (world) " << shortest(d.com.x()) << " " << shortest(d.com.y())
              << " " << shortest(d.com.z()) << " m\n"
              << "  joint order (v index: name [lower, upper]):\n";
    for (int j = 0; j < m.nj; ++j)
      std::cout << "    " << 6 + j << ": " << m.joint_names[j] << " [" << m.lower[j] << ", " << m.upper[j] << "]\n";
    return 0;
  }
  std::ostringstream os;
  os << "{\n  \"urdf\": " << str(urdf) << ",\n  \"nq\": " << m.nq << ",\n  \"nv\": " << m.nv
     << ",\n  \"nj\": " << m.nj << ",\n  \"joint_names\": [";
  for (int j = 0; j < m.nj; ++j) os << (j ? ", " : "") << str(m.joint_names[j]);
  os << "],\n  \"q\": " << vec(q) << ",\n  \"v\": " << vec(v) << ",\n  \"mass\": " << num(m.total_mass)
     << ",\n  \"com\": " << vec(d.com) << ",\n  \"vcom\": " << vec(d.vcom) << ",\n  \"M\": " << mat(d.M)
     << ",\n  \"b\": " << vec(d.b) << ",\n  \"g\": " << vec(d.g) << ",\n  \"J_com\": " << mat(d.J_com)
     << ",\n  \"dJcom_v\": " << vec(d.dJcom_v) << ",\n  \"A_G\": " << mat(d.A_G) << ",\n  \"h_G\": " << vec(d.h_G)
     << ",\n  \"dAG_v\": " << vec(d.dAG_v) << ",\n  \"H_G\": " << mat(d.H_G) << ",\n  \"frames\": [";
  pb::model::Matrix6Xd J(6, m.nv);
  for (int f = 0; f < static_cast<int>(m.frames.size()); ++f) {
    const Eigen::Isometry3d T = pb::model::framePlacement(m, d, f);
    const Eigen::Quaterniond qt(T.linear());
    pb::model::frameJacobian(m, d, f, J);
    os << (f ? ",\n    " : "\n    ") << "{\"name\": " << str(m.frames[f].name) << ", \"body\": " << m.frames[f].body
       << ", \"position\": " << vec(T.translation()) << ", \"quaternion\": "
       << vec(Eigen::Vector4d(qt.w(), qt.x(), qt.y(), qt.z())) << ", \"J\": " << mat(J)
       << ", \"JdotV\": " << vec(pb::model::frameJdotV(m, d, f)) << "}";
  }
  os << "]\n}\n";
  std::cout << os.str();
  return 0;
}

}  // namespace

void addModelInspectOptions(CLI::App& cmd, ModelInspectArgs& args) {
  cmd.description(
      "print the controller model built from URDF: DoF, joint order, total mass and CoM (docs/model.md)");
  cmd.add_option("URDF", args.urdf, "robot description")->required();
  cmd.add_option("--q", args.q,
                 "configuration, nq comma-separated values: base position (3), base quaternion (w, x, y, z), joints in "
                 "the printed order (default: neutral)")
      ->type_name("v1,v2,...");
  cmd.add_option("--v", args.v,
                 "velocity, nv values: base linear and angular velocity in the BASE frame, then joint velocities "
                 "(default: zero)")
      ->type_name("v1,v2,...");
  cmd.add_flag("--json", args.json,
               "print the model quantities at (q, v) as one JSON object: joint_names, q, v, nq, nv, nj, mass, com, "
               "vcom, M, b, g, J_com, dJcom_v, A_G, h_G, dAG_v, H_G, frames (name, body, position, quaternion w x y z, "
               "J, JdotV)");
  cmd.footer("examples:\n  pushbench model inspect robots/draco2/draco2.urdf\n\nexit codes: 0 ok, 2 bad input");
}

int modelInspect(const ModelInspectArgs& args) {
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::string msg = e.what();
    for (char& c : msg)
      if (c == '\n') c = ' ';
    std::cerr << "pushbench model inspect: " << msg << "\n";
    return 2;
  }
}

int runModelInspect(int argc, char** argv) {
  CLI::App app("", "pushbench model inspect");
  app.get_formatter()->label("Usage", "usage");
  ModelInspectArgs args;
  addModelInspectOptions(app, args);
  try {
    app.parse(argc, argv);  // argv[0] ("inspect") is the program name
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "pushbench model inspect: arguments: " << e.what() << " (see --help)\n";
    return 2;
  }
  return modelInspect(args);
}

}  // namespace pb::cli
