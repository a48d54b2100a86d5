#include "scenario_physics.hpp"

#include "scenario_values.hpp"

namespace pb::host {

namespace {

pb::world::TerrainBox parseTerrainBox(const Value& b, std::size_t i) {
  b.allowKeys({"name", "center", "size", "orientation"});
  pb::world::TerrainBox box;
  box.name = b.text("name", "box" + std::to_string(i));
  box.center = vec3(b, "center", box.center);
  box.size = vec3(b, "size", box.size);
  if ((box.size.array() <= 0).any()) b["size"].fail("every extent must be > 0");
  box.orientation = quat(b, "orientation");
  return box;
}

}  // namespace

pb::world::PhysicsSettings parsePhysics(const Value& ph) {
  using namespace pb::config;
  pb::world::PhysicsSettings P;
  if (!ph.defined()) return P;
  ph.allowKeys({"control_period", "substeps", "stepper", "quickstep_iterations", "gravity", "friction",
                "contact_stiffness", "contact_damping", "max_contacts_per_pair", "joint_erp", "joint_cfm",
                "joint_damping", "ground_plane", "terrain", "seed", "skip_mesh_collisions"});
  P.control_period = ph.number("control_period", P.control_period, aboveUpTo(0.0, 0.1));
  P.substeps = static_cast<int>(ph.integer("substeps", P.substeps, 1, 1000));
  if (ph["stepper"].defined())
    P.stepper = ph["stepper"].oneOf({"world", "quick"}) == "world" ? pb::world::Stepper::WorldStep
                                                                   : pb::world::Stepper::QuickStep;
  P.quickstep_iterations = static_cast<int>(ph.integer("quickstep_iterations", P.quickstep_iterations, 1, 100000));
  P.gravity = vec3(ph, "gravity", P.gravity);
  P.friction = ph.number("friction", P.friction, atLeast(0.0));
  P.contact_stiffness = ph.number("contact_stiffness", P.contact_stiffness, above(0.0));
  P.contact_damping = ph.number("contact_damping", P.contact_damping, atLeast(0.0));
  P.max_contacts_per_pair = static_cast<int>(ph.integer("max_contacts_per_pair", P.max_contacts_per_pair, 1, 64));
  P.joint_erp = ph.number("joint_erp", P.joint_erp, between(0.0, 1.0));
  P.joint_cfm = ph.number("joint_cfm", P.joint_cfm, atLeast(0.0));
  P.joint_damping = ph.number("joint_damping", P.joint_damping, atLeast(0.0));
  P.ground_plane = ph.boolean("ground_plane", P.ground_plane);
  P.skip_mesh_collisions = ph.boolean("skip_mesh_collisions", P.skip_mesh_collisions);
  P.seed = static_cast<uint32_t>(ph.integer("seed", P.seed, 0, 4294967295L));
  if (const Value tr = ph["terrain"]; tr.defined()) {
    if (!tr.isList()) tr.fail("must be a list of boxes, got " + describe(tr.node()));
    for (std::size_t i = 0; i < tr.size(); ++i) P.terrain.push_back(parseTerrainBox(tr[i], i));
  }
  return P;
}

}  // namespace pb::host
