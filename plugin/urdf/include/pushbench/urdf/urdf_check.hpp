// The raw-document check of a URDF, one for the controller's model
// (plugin/model) and the simulated world (world/sim): a defect is found and
// worded once, and both loaders report it the same way (docs/urdf.md lists
// every check and its message).
//
// urdfdom alone is too lenient for either loader: it reads an unparsable
// number as 0, accepts NaN and infinity, and keeps joints in a name-sorted
// map. checkUrdf reads the text with tinyxml and checks every number and every
// structural rule first; a loader then builds its own model from urdfdom's
// tree (origins, axes, geometry), knowing that every number in it is finite.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace pb::urdf_check {

// A URDF nests 4 deep (robot, link, inertial, origin); the XML parsers recurse
// per level, so a deeper document is refused before it is parsed.
constexpr std::size_t kMaxXmlDepth = 32;

// One defect of a URDF text. place() is where ("line 3", "link 'arm'",
// "joint 'j' origin", "urdf" for the document as a whole), problem() what is
// wrong; what() is "PLACE: PROBLEM". A loader prefixes the file name and
// throws its own error type.
class UrdfDefect : public std::runtime_error {
 public:
  UrdfDefect(const std::string& place, const std::string& problem)
      : std::runtime_error(place + ": " + problem), place_(place), problem_(problem) {}
  const std::string& place() const { return place_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string place_, problem_;
};

// <inertial> of a link as written.
struct Inertial {
  bool present = false;             // the link has an <inertial>
  double mass = 0.0;                // [kg], finite, >= 0
  std::array<double, 6> inertia{};  // ixx ixy ixz iyy iyz izz [kg m^2], finite; positive definite if mass > 0
};

struct Link {
  std::string name;
  Inertial inertial;
};

// A joint as written; `type` is "revolute", "continuous" or "fixed" (the
// types both loaders support).
struct Joint {
  std::string name, type, parent, child;
};

// What checkUrdf read, in document order.
struct Document {
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::string root;  // the one link that is no joint's child (the floating base)
};

// Checks a URDF text; returns its links and joints, or throws UrdfDefect at
// the first defect. Checks, in order: nesting depth, XML, the <robot> root;
// every link (name, <inertial> numbers, origins); every joint (name, type,
// parent and child, origin, axis, limits); one tree (a single root, every
// link reachable from it). Collision geometry is the world's to check.
Document checkUrdf(const std::string& xml);

// A number as the messages of the check and of both URDF loaders write it: six significant digits.
std::string formatNumber(double v);

// The 1-based line where the element nesting of an XML text first exceeds
// `limit`, or 0 if it never does. A linear scan that skips comments, CDATA,
// processing instructions, declarations and quoted values.
std::size_t xmlDepthBeyond(const std::string& xml, std::size_t limit);

}  // namespace pb::urdf_check
