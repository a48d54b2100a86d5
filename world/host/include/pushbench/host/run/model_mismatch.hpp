// The simulated robot differs from the controller's model (scenario section
// `model_mismatch:`, docs/scenarios.md "Model mismatch"): the world is built
// from a perturbed copy of the URDF (per-link mass scale, centre-of-mass
// offset, inertia scale, point payloads), while create() is handed the nominal
// URDF (pb_robot_description.urdf_text/urdf_path are the scenario's `robot:`).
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

// The perturbed URDF text. Each touched link's <inertial> is rewritten with its
// origin rotation folded into the inertia tensor (rpy 0); relative mesh file
// names are made absolute against `urdf_dir`. Throws ScenarioError "FILE: key:
// problem" for a link the URDF does not have or one without an <inertial>.
std::string perturbUrdf(const std::string& urdf_text, const std::string& urdf_dir, const ModelMismatchSettings& m,
                        const std::string& file);

}  // namespace pb::host
