// `model inspect`: runs it on a generated URDF, parses the JSON (yaml-cpp reads
// JSON) and checks it against the library and the URDF text.
#include "model_inspect.hpp"
#include "random_urdf.hpp"

#include <gtest/gtest.h>
#include <pushbench/model/model.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace pb::model;

namespace {

struct InspectRun {
  int code;
  std::string out, err;
};

InspectRun inspect(std::vector<std::string> args) {
  args.insert(args.begin(), "inspect");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  std::streambuf* o = std::cout.rdbuf(out.rdbuf());
  std::streambuf* e = std::cerr.rdbuf(err.rdbuf());
  const int code = pb::cli::runModelInspect(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(o);
  std::cerr.rdbuf(e);
  return {code, out.str(), err.str()};
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string csv(const Eigen::VectorXd& x) {
  std::ostringstream os;
  os.precision(17);
  for (Eigen::Index i = 0; i < x.size(); ++i) os << (i ? "," : "") << x[i];
  return os.str();
}

}  // namespace

TEST(ModelInspect, JsonMatchesLibrary) {
  const std::string xml = pb::model::test::randomTreeUrdf(31, {7, 0.3, false});
  const std::string path = writeTemp("inspect31.urdf", xml);
  const Model m = buildModelFromUrdfString(xml, path);
  Eigen::VectorXd q = m.neutral(), v(m.nv);
  q.head<3>() << 0.1, -0.2, 0.9;
  q.segment<4>(3) = Eigen::Vector4d(0.9, 0.1, -0.3, 0.2).normalized();
  for (int i = 0; i < m.nj; ++i) q[7 + i] = 0.3 * i - 0.5;
  for (int i = 0; i < m.nv; ++i) v[i] = 0.2 * i - 0.7;

  const InspectRun r = inspect({path, "--json", "--q", csv(q), "--v", csv(v)});
  ASSERT_EQ(r.code, 0) << r.err;
  const YAML::Node j = YAML::Load(r.out);
  EXPECT_EQ(j["nq"].as<int>(), m.nq);
  EXPECT_EQ(j["nv"].as<int>(), m.nv);
  ASSERT_EQ(j["joint_names"].size(), static_cast<std::size_t>(m.nj));
  for (int i = 0; i < m.nj; ++i) EXPECT_EQ(j["joint_names"][i].as<std::string>(), m.joint_names[i]);

  Data d(m);
  forwardKinematics(m, d, q, v);
  crba(m, d, q);
  nonLinearEffects(m, d, q, v);
  computeGravity(m, d, q);
  centerOfMass(m, d);
  centroidalMomentum(m, d);
  centroidalMomentumDerivativeWrtQ(m, d, q, v);
  // %.17g round-trips doubles exactly.
  EXPECT_EQ(j["mass"].as<double>(), m.total_mass);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(j["com"][i].as<double>(), d.com[i]);
  for (int r2 = 0; r2 < m.nv; ++r2) {
    EXPECT_EQ(j["b"][r2].as<double>(), d.b[r2]);
    EXPECT_EQ(j["g"][r2].as<double>(), d.g[r2]);
    for (int c = 0; c < m.nv; ++c) EXPECT_EQ(j["M"][r2][c].as<double>(), d.M(r2, c));
  }
  for (int r2 = 0; r2 < 6; ++r2)
    for (int c = 0; c < m.nv; ++c) {
      EXPECT_EQ(j["A_G"][r2][c].as<double>(), d.A_G(r2, c));
      EXPECT_EQ(j["H_G"][r2][c].as<double>(), d.H_G(r2, c));
    }
  ASSERT_EQ(j["frames"].size(), m.frames.size());
  // The root frame is the base pose given in --q.
  EXPECT_EQ(j["frames"][0]["name"].as<std::string>(), "L0");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["frames"][0]["position"][i].as<double>(), q[i], 1e-15);
  // Total mass independently: the sum of the URDF's <mass> values.
  double sum = 0;
  for (std::size_t p = xml.find("<mass value=\""); p != std::string::npos; p = xml.find("<mass value=\"", p + 1))
    sum += std::stod(xml.substr(p + 13));
  EXPECT_NEAR(j["mass"].as<double>(), sum, 1e-12 * sum);
}

TEST(ModelInspect, TextAndHelp) {
  const std::string path = writeTemp("inspect32.urdf", pb::model::test::randomTreeUrdf(32));
  const InspectRun r = inspect({path});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("total mass"), std::string::npos);
  EXPECT_NE(r.out.find("joint order"), std::string::npos);
  const InspectRun h = inspect({"--help"});
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("usage: pushbench model inspect"), std::string::npos);
  // Numbers for reading: the fewest digits that give the value back (0.1 + 0.2 is 0.30000000000000004,
  // 0.3 is 0.3, never 0.29999999999999999).
  const std::string masses = writeTemp("inspect_mass.urdf",
                                       "<robot name=\"m\"><link name=\"base\"><inertial><mass value=\"36.21\"/>"
                                       "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link></robot>\n");
  const InspectRun m = inspect({masses});
  EXPECT_EQ(m.code, 0) << m.out;
  EXPECT_NE(m.out.find("total mass 36.21 kg\n"), std::string::npos) << m.out;
}

TEST(ModelInspect, BadInputIsOneLineExitTwo) {
  const std::string path = writeTemp("inspect33.urdf", pb::model::test::randomTreeUrdf(33));
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{path, "--q", "1,2"},
                                             {path, "--v", "a,b"},
                                             {path, "--q"},
                                             {path, "--frobnicate"},
                                             {},
                                             {"/nonexistent/robot.urdf"}}) {
    const InspectRun r = inspect(args);
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.out.empty());
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
  }
}

namespace {

// A serial chain of `links` links joined by revolute joints.
std::string chainUrdf(int links) {
  std::ostringstream u;
  const char* inertial =
      "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  u << "<robot name=\"chain\">\n<link name=\"l0\">" << inertial << "</link>\n";
  for (int i = 1; i < links; ++i)
    u << "<link name=\"l" << i << "\">" << inertial << "</link>\n<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l"
      << i - 1 << "\"/><child link=\"l" << i << "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/>"
      << "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>\n";
  u << "</robot>\n";
  return u.str();
}

}  // namespace

// Deep XML, a long chain and a file that never ends are refused with one line
// (exit 2) before anything recurses or reads without end: 40,000 nested
// elements and a 6,500-link chain used to overflow the stack, /dev/zero to be
// read until memory ran out.
TEST(ModelInspect, DeepLongOrEndlessInputIsRefused) {
  std::string deep = "<robot name=\"r\">\n<link name=\"a\">";
  for (int i = 0; i < 40000; ++i) deep += "<x>";
  for (int i = 0; i < 40000; ++i) deep += "</x>";
  deep += "</link>\n</robot>\n";
  const std::string deep_path = writeTemp("inspect_deep.urdf", deep);
  const std::string long_path = writeTemp("inspect_chain6500.urdf", chainUrdf(6500));
  const std::string over_path = writeTemp("inspect_chain257.urdf", chainUrdf(257));
  const std::pair<std::string, std::string> cases[] = {
      {deep_path, deep_path + ": line 2: XML nested deeper than 32 elements"},
      {long_path, long_path + ": urdf: 6500 links, beyond the limit of 256"},
      {over_path, over_path + ": urdf: 257 links, beyond the limit of 256"},
      {"/dev/zero", "/dev/zero: file: cannot read: not a regular file (a device, FIFO or socket)"}};
  for (const auto& [path, message] : cases) {
    const InspectRun r = inspect({path, "--json"});
    EXPECT_EQ(r.code, 2) << path;
    EXPECT_TRUE(r.out.empty()) << path;
    EXPECT_EQ(r.err, "pushbench model inspect: " + message + "\n");
  }
  // The longest chain allowed is read and walked.
  const InspectRun ok = inspect({writeTemp("inspect_chain256.urdf", chainUrdf(256))});
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("nq 262, nv 261, actuated joints 255, bodies 256"), std::string::npos) << ok.out;
}
