// The scenario section `model_mismatch:` as plain data (docs/scenarios.md
// "Model mismatch"): how the simulated robot differs from `robot:`, which
// perturbUrdf() (run/model_mismatch.hpp) applies.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace pb::host {

struct LinkMismatch {
  std::string link;
  double mass_scale = 1.0;     // the link's mass times this
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();  // [m] added to its inertial origin (link frame)
  double inertia_scale = 1.0;  // its rotational inertia about its centre of mass times this
};

// A point mass rigidly added to a link (a carried box, a battery).
struct Payload {
  std::string link;
  double mass = 0.0;                                 // [kg]
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // [m] link frame
};

struct ModelMismatchSettings {
  std::vector<LinkMismatch> links;
  std::vector<Payload> payloads;
  bool enabled() const { return !links.empty() || !payloads.empty(); }
};

}  // namespace pb::host
