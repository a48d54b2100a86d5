// DCM and CoM on one piece of the plan.
//
// The CoM follows xdot = (xi - x) / b (eq. 37 solved for xdot; eq. 38 is its
// forward-Euler form). On a piece with known xi(tau) the solution is
//   x(tau) = x_p(tau) + (x(0) - x_p(0)) exp(-tau / b)
// with a particular solution x_p:
//   polynomial xi = p:          x_p = p - b p' + b^2 p'' - b^3 p'''
//   exponential xi = r + k e^{tau/b}:  x_p = r + (k / 2) e^{tau/b}
// (substitute: x_p + b x_p' = xi in both cases). Then xdot = (xi - x) / b and
// xddot = (xi_dot - xdot) / b exactly.
#include <cmath>
#include <pushbench/locomotion/dcm_planner.hpp>

namespace pb::locomotion {

void dcmOnSegment(const DcmSegment& s, double b, double tau, DcmState& out) {
  if (s.kind == DcmSegment::kPolynomial) {
    out.pos = s.c0 + tau * (s.c1 + tau * (s.c2 + tau * s.c3));
    out.vel = s.c1 + tau * (2.0 * s.c2 + 3.0 * tau * s.c3);
  } else {
    const double e = std::exp(tau / b);
    out.pos = s.r + e * s.k;
    out.vel = (e / b) * s.k;
  }
}

void comOnSegment(const DcmSegment& s, double b, double tau, ComState& out) {
  Eigen::Vector3d xp, xp0;
  if (s.kind == DcmSegment::kPolynomial) {
    const Eigen::Vector3d d1 = s.c1 + tau * (2.0 * s.c2 + 3.0 * tau * s.c3);
    const Eigen::Vector3d d2 = 2.0 * s.c2 + 6.0 * tau * s.c3;
    const Eigen::Vector3d d3 = 6.0 * s.c3;
    const Eigen::Vector3d p = s.c0 + tau * (s.c1 + tau * (s.c2 + tau * s.c3));
    xp = p - b * d1 + b * b * d2 - b * b * b * d3;
    xp0 = s.c0 - b * s.c1 + 2.0 * b * b * s.c2 - b * b * b * d3;
  } else {
    xp = s.r + 0.5 * std::exp(tau / b) * s.k;
    xp0 = s.r + 0.5 * s.k;
  }
  DcmState xi;
  dcmOnSegment(s, b, tau, xi);
  out.pos = xp + std::exp(-tau / b) * (s.com0 - xp0);
  out.vel = (xi.pos - out.pos) / b;
  out.acc = (xi.vel - out.vel) / b;
}

}  // namespace pb::locomotion
