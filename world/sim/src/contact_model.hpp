// Contact model: a spring-damper per contact point expressed as ODE's per-contact
// ERP/CFM, and the friction surface (docs/world.md).
#pragma once

#include <ode/ode.h>

namespace pb::world::detail {

struct ContactSoftness {
  double erp = 0.2;
  double cfm = 0.0;
};

// For a physics step h, ODE's implicit constraint update reproduces a spring k
// and damper c exactly with ERP = h k / (h k + c), CFM = 1 / (h k + c).
inline ContactSoftness softnessFromSpringDamper(double h, double k, double c) {
  ContactSoftness s;
  s.erp = h * k / (h * k + c);
  s.cfm = 1.0 / (h * k + c);
  return s;
}

// Coulomb friction mu as ODE's friction pyramid (dContactApprox1: each of the two
// tangent directions bounded by mu times the normal force), soft normal.
inline dSurfaceParameters contactSurface(double mu, const ContactSoftness& s) {
  dSurfaceParameters p{};
  p.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  p.mu = mu;
  p.soft_erp = s.erp;
  p.soft_cfm = s.cfm;
  return p;
}

}  // namespace pb::world::detail
