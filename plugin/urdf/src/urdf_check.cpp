// checkUrdf: the raw-document URDF check (docs/urdf.md). One pass over the
// tinyxml tree; each rule throws UrdfDefect with its one wording.
#include "pushbench/urdf/urdf_check.hpp"

#include <tinyxml.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

namespace pb::urdf_check {
namespace {

[[noreturn]] void fail(const std::string& place, const std::string& problem) { throw UrdfDefect(place, problem); }

std::string fmt(double v) { return formatNumber(v); }

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Up to `n` numbers from `text` (finite or not); the count read, or -1 if a
// token is not a number or more than `n` are given.
int readNumbers(const char* text, int n, double* out) {
  const char* s = text;
  int k = 0;
  while (true) {
    while (isSpace(*s)) ++s;
    if (*s == '\0') return k;
    if (k == n) return -1;
    char* end = nullptr;
    out[k] = std::strtod(s, &end);
    if (end == s || !(*end == '\0' || isSpace(*end))) return -1;
    ++k;
    s = end;
  }
}

// The one number of attribute `attr` of `e`: a defect unless present (when
// `required`), a number and finite. `what` names it in the message ("mass").
bool number(const std::string& place, const TiXmlElement* e, const char* attr, const std::string& what, bool required,
            double& out) {
  const char* text = e->Attribute(attr);
  if (text == nullptr) {
    if (required) fail(place, std::string("<") + e->Value() + "> has no '" + attr + "'");
    return false;
  }
  if (readNumbers(text, 1, &out) != 1) fail(place, what + " '" + text + "' is not a number");
  if (std::isnan(out)) fail(place, what + " is NaN");
  if (std::isinf(out)) fail(place, what + " is infinite");
  return true;
}

// An optional three-number attribute (xyz, rpy): three finite numbers if given.
void vector3(const std::string& place, const TiXmlElement* e, const char* attr) {
  const char* text = e->Attribute(attr);
  if (text == nullptr) return;
  double v[3];
  if (readNumbers(text, 3, v) != 3 || !(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
    fail(place, std::string(attr) + " '" + text + "' is not 3 finite numbers");
}

void origin(const std::string& place, const TiXmlElement* parent) {
  if (const TiXmlElement* o = parent->FirstChildElement("origin")) {
    vector3(place + " origin", o, "xyz");
    vector3(place + " origin", o, "rpy");
  }
}

// Names become log column headers and JSON keys: a comma, a quote or a
// control character (a newline) would break them.
std::string name(const TiXmlElement* e, const char* what) {
  const char* n = e->Attribute("name");
  if (n == nullptr || *n == '\0') fail(what, std::string("a <") + what + "> has no name");
  for (const char* c = n; *c; ++c)
    if (*c == ',' || *c == '"' || static_cast<unsigned char>(*c) < 0x20)
      fail(std::string(what) + " '" + n + "'", "a name may not hold a comma, a quote or a control character");
  return n;
}

Inertial readInertial(const std::string& place, const TiXmlElement* link) {
  Inertial r;
  const TiXmlElement* inertial = link->FirstChildElement("inertial");
  if (inertial == nullptr) return r;
  r.present = true;
  origin(place + " inertial", inertial);
  const TiXmlElement* mass = inertial->FirstChildElement("mass");
  if (mass == nullptr) fail(place, "<inertial> has no <mass>");
  number(place, mass, "value", "mass", true, r.mass);
  if (r.mass < 0.0) fail(place, "mass is negative (" + fmt(r.mass) + ")");
  const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
  if (inertia == nullptr) fail(place, "<inertial> has no <inertia>");
  const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  for (int i = 0; i < 6; ++i) number(place, inertia, names[i], std::string("inertia ") + names[i], true, r.inertia[i]);
  if (r.mass > 0.0) {
    // Positive definite; the triangle inequality is not enforced (many
    // published URDFs violate it slightly).
    const auto& v = r.inertia;
    Eigen::Matrix3d I;
    I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
    if (!(ev.minCoeff() > 0.0))
      fail(place, "inertia is not positive definite (eigenvalues " + fmt(ev[0]) + ", " + fmt(ev[1]) + ", " +
                      fmt(ev[2]) + ")");
  }
  return r;
}

void readLinks(const TiXmlElement* robot, Document& doc) {
  std::set<std::string> seen;
  for (const TiXmlElement* el = robot->FirstChildElement("link"); el; el = el->NextSiblingElement("link")) {
    Link l;
    l.name = name(el, "link");
    const std::string place = "link '" + l.name + "'";
    if (!seen.insert(l.name).second) fail(place, "defined twice");
    l.inertial = readInertial(place, el);
    for (const char* part : {"visual", "collision"})
      for (const TiXmlElement* p = el->FirstChildElement(part); p; p = p->NextSiblingElement(part))
        origin(place + " " + part, p);
    doc.links.push_back(l);
  }
  if (doc.links.empty()) fail("urdf", "no <link>");
}

// <limit> of a moving joint. urdfdom requires effort and velocity; a revolute
// joint also needs its range. An effort limit of 0 is refused rather than
// read either as "no torque" or as "unlimited" (docs/urdf.md).
void readLimit(const std::string& place, const TiXmlElement* joint, bool revolute) {
  const TiXmlElement* lim = joint->FirstChildElement("limit");
  if (lim == nullptr) {
    if (revolute) fail(place, "a revolute joint needs <limit lower=... upper=... effort=... velocity=...>");
    return;
  }
  const std::string at = place + " limit";
  double effort = 0, velocity = 0, lower = 0, upper = 0;
  number(at, lim, "effort", "effort", true, effort);
  number(at, lim, "velocity", "velocity", true, velocity);
  if (effort < 0.0) fail(at, "effort must be > 0 [N m] (got " + fmt(effort) + ")");
  if (effort == 0.0)
    fail(at, "effort is 0: give the joint's torque limit [N m] (0 would allow no torque; only a continuous "
             "joint without <limit> is unlimited)");
  if (velocity < 0.0) fail(at, "velocity must be >= 0 [rad/s] (got " + fmt(velocity) + ")");
  if (!revolute) return;
  number(at, lim, "lower", "lower", true, lower);
  number(at, lim, "upper", "upper", true, upper);
  if (!(lower <= upper)) fail(at, "lower > upper (" + fmt(lower) + " > " + fmt(upper) + ")");
}

std::string linkOf(const std::string& place, const TiXmlElement* joint, const char* which) {
  const TiXmlElement* e = joint->FirstChildElement(which);
  const char* l = e ? e->Attribute("link") : nullptr;
  if (l == nullptr) fail(place, std::string("no <") + which + " link=...>");
  return l;
}

void readJoints(const TiXmlElement* robot, Document& doc) {
  std::set<std::string> links, seen;
  for (const Link& l : doc.links) links.insert(l.name);
  std::map<std::string, std::string> parent_of;  // child link -> joint
  static const std::set<std::string> known = {"revolute", "continuous", "prismatic", "fixed", "floating", "planar"};
  for (const TiXmlElement* el = robot->FirstChildElement("joint"); el; el = el->NextSiblingElement("joint")) {
    Joint j;
    j.name = name(el, "joint");
    const std::string place = "joint '" + j.name + "'";
    if (!seen.insert(j.name).second) fail(place, "defined twice");
    const char* t = el->Attribute("type");
    j.type = t ? t : "";
    if (!known.count(j.type)) fail(place, "unknown joint type '" + j.type + "'");
    if (j.type != "revolute" && j.type != "continuous" && j.type != "fixed")
      fail(place, "joint type '" + j.type + "' is not supported (revolute, continuous, fixed only)");
    j.parent = linkOf(place, el, "parent");
    j.child = linkOf(place, el, "child");
    if (!links.count(j.parent)) fail(place, "parent link '" + j.parent + "' does not exist");
    if (!links.count(j.child)) fail(place, "child link '" + j.child + "' does not exist");
    if (parent_of.count(j.child))
      fail(place, "link '" + j.child + "' is already the child of joint '" + parent_of[j.child] + "'");
    parent_of[j.child] = j.name;
    origin(place, el);
    if (j.type != "fixed") {
      // urdfdom's default axis is x when <axis> is absent.
      if (const TiXmlElement* a = el->FirstChildElement("axis")) {
        vector3(place + " axis", a, "xyz");
        double v[3] = {1, 0, 0};
        if (const char* text = a->Attribute("xyz")) readNumbers(text, 3, v);
        if (!(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) > 1e-9)) fail(place, "axis is zero");
      }
      readLimit(place, el, j.type == "revolute");
    }
    doc.joints.push_back(j);
  }
}

// One tree: a single root, and every link reachable from it.
void findRoot(Document& doc) {
  std::set<std::string> children;
  std::map<std::string, std::vector<std::string>> below;
  for (const Joint& j : doc.joints) {
    children.insert(j.child);
    below[j.parent].push_back(j.child);
  }
  std::vector<std::string> roots;
  for (const Link& l : doc.links)
    if (!children.count(l.name)) roots.push_back(l.name);
  if (roots.empty()) fail("urdf", "no root link (every link is the child of a joint)");
  if (roots.size() > 1)
    fail("urdf", "several root links ('" + roots[0] + "', '" + roots[1] + "'): the robot must be one tree");
  doc.root = roots[0];
  std::set<std::string> reached = {doc.root};
  std::vector<std::string> todo = {doc.root};
  while (!todo.empty()) {
    const std::string l = todo.back();
    todo.pop_back();
    for (const std::string& c : below[l])
      if (reached.insert(c).second) todo.push_back(c);
  }
  for (const Link& l : doc.links)
    if (!reached.count(l.name)) fail("link '" + l.name + "'", "is not connected to the root '" + doc.root + "' (a cycle?)");
}

}  // namespace

Document checkUrdf(const std::string& xml) {
  if (const std::size_t line = xmlDepthBeyond(xml, kMaxXmlDepth))
    fail("line " + std::to_string(line), "XML nested deeper than " + std::to_string(kMaxXmlDepth) + " elements");
  TiXmlDocument xdoc;
  xdoc.Parse(xml.c_str());
  if (xdoc.Error()) fail("line " + std::to_string(xdoc.ErrorRow()), std::string("XML error: ") + xdoc.ErrorDesc());
  const TiXmlElement* robot = xdoc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") fail("urdf", "root element is not <robot>");
  Document doc;
  readLinks(robot, doc);
  readJoints(robot, doc);
  findRoot(doc);
  return doc;
}

std::size_t xmlDepthBeyond(const std::string& x, std::size_t limit) {
  std::size_t depth = 0, line = 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] == '\n') ++line;
    if (x[i] != '<') continue;
    auto skipTo = [&](const char* end) {
      const std::size_t e = x.find(end, i);
      const std::size_t stop = e == std::string::npos ? x.size() : e + std::strlen(end) - 1;
      for (std::size_t k = i; k < stop && k < x.size(); ++k)
        if (x[k] == '\n') ++line;
      i = stop;
    };
    if (x.compare(i, 4, "<!--") == 0) {
      skipTo("-->");
      continue;
    }
    if (x.compare(i, 9, "<![CDATA[") == 0) {
      skipTo("]]>");
      continue;
    }
    if (i + 1 < x.size() && (x[i + 1] == '?' || x[i + 1] == '!')) {
      skipTo(">");
      continue;
    }
    const bool closing = i + 1 < x.size() && x[i + 1] == '/';
    // To the end of the tag, past quoted attribute values.
    char quote = 0;
    std::size_t k = i + 1;
    for (; k < x.size(); ++k) {
      if (x[k] == '\n') ++line;
      if (quote) {
        if (x[k] == quote) quote = 0;
      } else if (x[k] == '"' || x[k] == '\'') {
        quote = x[k];
      } else if (x[k] == '>') {
        break;
      }
    }
    const bool self_closing = k < x.size() && k > i && x[k - 1] == '/';
    if (closing) {
      if (depth > 0) --depth;
    } else if (!self_closing && ++depth > limit) {
      return line;
    }
    i = k;
  }
  return 0;
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace pb::urdf_check
