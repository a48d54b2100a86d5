// The simulated robot differs from the controller's model (scenario section
// `model_mismatch:`, docs/scenarios.md "Model mismatch"): the world is built
// from a perturbed copy of the URDF (per-link mass scale, centre-of-mass
// offset, inertia scale, point payloads), while create() is handed the nominal
// URDF (pb_robot_description.urdf_text/urdf_path are the scenario's `robot:`).
#pragma once

#include <string>

#include "pushbench/host/scenario/model_mismatch_settings.hpp"

namespace pb::host {

// The perturbed URDF text. Each touched link's <inertial> is rewritten with its
// origin rotation folded into the inertia tensor (rpy 0); relative mesh file
// names are made absolute against `urdf_dir`. Throws ScenarioError "FILE: key:
// problem" for a link the URDF does not have or one without an <inertial>.
std::string perturbUrdf(const std::string& urdf_text, const std::string& urdf_dir, const ModelMismatchSettings& m,
                        const std::string& file);

}  // namespace pb::host
