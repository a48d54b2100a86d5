#include "pushbench/host/run/model_mismatch.hpp"

#include <tinyxml.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <sstream>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/util/format.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

Eigen::Vector3d triple(const char* text) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (text) {
    std::istringstream in(text);
    in >> v[0] >> v[1] >> v[2];
  }
  return v;
}

std::string tripleText(const Eigen::Vector3d& v) {
  return formatNumber(v[0]) + " " + formatNumber(v[1]) + " " + formatNumber(v[2]);
}

double attr(const TiXmlElement* e, const char* name) {
  double v = 0;
  if (e) e->QueryDoubleAttribute(name, &v);
  return v;
}

// A link's inertial: mass, centre of mass and inertia about it, in the link frame.
struct Inertial {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

Inertial readInertial(TiXmlElement* in) {
  Inertial r;
  const TiXmlElement* origin = in->FirstChildElement("origin");
  r.com = triple(origin ? origin->Attribute("xyz") : nullptr);
  const Eigen::Vector3d rpy = triple(origin ? origin->Attribute("rpy") : nullptr);
  r.mass = attr(in->FirstChildElement("mass"), "value");
  const TiXmlElement* I = in->FirstChildElement("inertia");
  Eigen::Matrix3d local;
  local << attr(I, "ixx"), attr(I, "ixy"), attr(I, "ixz"), attr(I, "ixy"), attr(I, "iyy"), attr(I, "iyz"), attr(I, "ixz"),
      attr(I, "iyz"), attr(I, "izz");
  // URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX())).toRotationMatrix();
  r.inertia = R * local * R.transpose();
  return r;
}

void writeInertial(TiXmlElement* in, const Inertial& r) {
  in->Clear();
  TiXmlElement origin("origin");
  origin.SetAttribute("xyz", tripleText(r.com));
  origin.SetAttribute("rpy", "0 0 0");
  in->InsertEndChild(origin);
  TiXmlElement mass("mass");
  mass.SetAttribute("value", formatNumber(r.mass));
  in->InsertEndChild(mass);
  TiXmlElement I("inertia");
  const char* names[3][3] = {{"ixx", "ixy", "ixz"}, {nullptr, "iyy", "iyz"}, {nullptr, nullptr, "izz"}};
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) I.SetAttribute(names[i][j], formatNumber(r.inertia(i, j)));
  in->InsertEndChild(I);
}

TiXmlElement* findLink(TiXmlElement* robot, const std::string& name) {
  for (TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    if (l->Attribute("name") && name == l->Attribute("name")) return l;
  return nullptr;
}

void absoluteMeshes(TiXmlElement* e, const std::string& dir) {
  for (TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Value()) == "mesh" && c->Attribute("filename")) {
      const std::string f = c->Attribute("filename");
      if (f.find("://") == std::string::npos && fs::path(f).is_relative())
        c->SetAttribute("filename", (fs::path(dir) / f).lexically_normal().string());
    }
    absoluteMeshes(c, dir);
  }
}

}  // namespace

std::string perturbUrdf(const std::string& text, const std::string& urdf_dir, const ModelMismatchSettings& m,
                        const std::string& file) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) throw ScenarioError(file + ": model_mismatch: the robot URDF does not parse: " + doc.ErrorDesc());
  TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ScenarioError(file + ": model_mismatch: the robot URDF has no <robot>");
  auto inertialOf = [&](const std::string& link, const std::string& key) {
    TiXmlElement* l = findLink(robot, link);
    if (!l) throw ScenarioError(file + ": " + key + ": no link '" + link + "' in the robot URDF");
    TiXmlElement* in = l->FirstChildElement("inertial");
    if (!in) throw ScenarioError(file + ": " + key + ": link '" + link + "' has no <inertial> (no mass to perturb)");
    return in;
  };
  for (const auto& lm : m.links) {
    TiXmlElement* in = inertialOf(lm.link, "model_mismatch.links." + lm.link);
    Inertial r = readInertial(in);
    r.mass *= lm.mass_scale;
    r.inertia *= lm.inertia_scale;
    r.com += lm.com_offset;
    writeInertial(in, r);
  }
  for (std::size_t i = 0; i < m.payloads.size(); ++i) {
    const Payload& p = m.payloads[i];
    TiXmlElement* in = inertialOf(p.link, "model_mismatch.payloads." + std::to_string(i) + ".link");
    Inertial r = readInertial(in);
    // Combined body: masses add, the centre of mass is the weighted mean, and both
    // inertias move to it by the parallel-axis theorem (the payload is a point).
    const double M = r.mass + p.mass;
    const Eigen::Vector3d c = (r.mass * r.com + p.mass * p.offset) / M;
    auto shift = [](double mass, const Eigen::Vector3d& d) {
      return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
    };
    r.inertia = r.inertia + shift(r.mass, r.com - c) + shift(p.mass, p.offset - c);
    r.mass = M;
    r.com = c;
    writeInertial(in, r);
  }
  absoluteMeshes(robot, urdf_dir);
  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc.Accept(&printer);
  return printer.CStr();
}

}  // namespace pb::host
