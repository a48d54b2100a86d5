// The settings of the simulated world as plain data (scenario sections
// `physics:` and `harness:`, docs/scenarios.md): what a scenario fills in and
// World is built from, apart from the World class so that a reader of
// settings need not see the simulator.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace pb::world {

struct TerrainBox {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        // [m] world
  Eigen::Vector3d size = Eigen::Vector3d::Ones();          // [m] full extents
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

enum class Stepper { WorldStep, QuickStep };

struct PhysicsSettings {
  double control_period = 1e-3;       // [s] one World::step()
  int substeps = 1;                   // ODE steps per control period
  Stepper stepper = Stepper::WorldStep;
  int quickstep_iterations = 50;
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
  double friction = 0.9;              // Coulomb coefficient, robot-ground
  // Contact softness as a spring-damper per contact point, mapped to ODE's
  // ERP/CFM for the physics step (docs/world.md).
  double contact_stiffness = 1e6;     // [N/m]
  double contact_damping = 2e3;       // [N s/m]
  int max_contacts_per_pair = 4;
  double joint_erp = 0.2;             // joint-limit / joint constraint ERP
  double joint_cfm = 1e-10;
  double joint_damping = 0.0;         // [N m s/rad] viscous damping in every joint
  bool ground_plane = true;
  std::vector<TerrainBox> terrain;
  uint32_t seed = 1;                  // ODE RNG seed, set at construction
  // A <collision> mesh is an error by default; true drops mesh collisions (the link then has no geom).
  bool skip_mesh_collisions = false;
};

// A virtual spring-damper holding the base at its initial pose until release.
struct HarnessSettings {
  bool enabled = false;
  double release_time = std::numeric_limits<double>::infinity();  // [s]
  double stiffness = 2e4;             // [N/m]
  double damping = 2e3;               // [N s/m]
  double angular_stiffness = 2e3;     // [N m/rad]
  double angular_damping = 2e2;       // [N m s/rad]
};

}  // namespace pb::world
