// The largest constant push a linear inverted pendulum survives with given
// footholds and timing (docs/locomotion.md, "The LIP bound"): a linear program
// in the piecewise-constant centre of pressure, solved with GLPK.
//
// Model (one horizontal plane, the problem's own frame; y is "lateral"):
//   c'' = w^2 (c - p) + a(t),   w^2 = g / h,
//   a(t) = f g u  on [push_t0, push_t1), else 0,
// with c the CoM, p the CoP, u the unit push direction and f = F / (m g) the
// push as a fraction of the weight. The CoP is constant on each control
// interval (at most `dt` long, the support and push edges are interval edges)
// and the state is propagated by the exact solution on the interval, so the
// state at every sample is linear in the CoP samples and f.
//
// Constraints, every interval: the CoP lies in the convex hull of the
// interval's sole rectangles (exact, by the lifted form p = sum_s q_s,
// q_s in lambda_s R_s, sum lambda_s = 1); the CoM's lateral coordinate lies in
// [lateral_min, lateral_max] at both ends of the interval. At the end of the
// horizon the DCM c + c'/w lies in the hull of the last interval's soles and
// in its lateral band: from there the CoP can be held on the DCM and the CoM
// converges to it without leaving the band (a capturable, bounded end state).
// Objective: maximise f.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace pb::locomotion {

// A sole rectangle in the problem's plane: centre, heading of its length axis,
// half extents along its own axes.
struct SoleRectangle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // [m]
  double yaw = 0.0;                                  // [rad]
  double half_length = 0.0, half_width = 0.0;        // [m]
};

// The feet in contact on [t0, t1) and the band the CoM's lateral coordinate keeps.
struct SupportInterval {
  double t0 = 0.0, t1 = 0.0;          // [s]
  std::vector<SoleRectangle> soles;   // >= 1; the CoP may lie anywhere in their convex hull
  double lateral_min = -std::numeric_limits<double>::infinity();  // [m] CoM y
  double lateral_max = std::numeric_limits<double>::infinity();   // [m]
};

struct LipBoundProblem {
  double mass = 0.0;     // [kg] only to express the answer in N
  double gravity = 9.81; // [m/s^2]
  double height = 1.0;   // [m] CoM above the plane of the soles
  // Contiguous (t1 of one = t0 of the next); the horizon is [front.t0, back.t1).
  std::vector<SupportInterval> support;
  Eigen::Vector2d com0 = Eigen::Vector2d::Zero(), vel0 = Eigen::Vector2d::Zero();  // state at front.t0
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // push direction (normalised here)
  double push_t0 = 0.0, push_t1 = 0.0;                    // [s] the push acts on [push_t0, push_t1)
  double dt = 0.01;                                       // [s] longest control interval
  double max_fraction = 10.0;                             // cap on f = F / (m g); reported when reached
};

enum class LipBoundStatus {
  kOptimal = 0,       // `force` is the largest push
  kAtCap = 1,         // the push reached max_fraction m g: the bound is at least `force`
  kInfeasible = 2,    // not even f = 0 (or the fixed f) satisfies the constraints
  kSolverFailure = 3, // GLPK stopped without an answer (message in `message`)
};
const char* toString(LipBoundStatus s);

struct LipBoundResult {
  LipBoundStatus status = LipBoundStatus::kSolverFailure;
  double force = 0.0;      // [N] the bound (or the fixed push) m g f
  double fraction = 0.0;   // f
  std::string message;
  int rows = 0, columns = 0, nonzeros = 0;  // LP size
  // The solution, per sample k = 0..N (time t[k]); cop[k] holds on [t[k], t[k+1]).
  std::vector<double> t;
  std::vector<Eigen::Vector2d> com, vel, cop;  // cop has N entries
};

// Throws std::invalid_argument naming the first inconsistent field.
void checkLipBoundProblem(const LipBoundProblem& p);

// The largest push (f free in [0, max_fraction]).
LipBoundResult maximalPush(const LipBoundProblem& p);
// Feasibility of one push magnitude [N] (the same LP with f fixed): kOptimal or kInfeasible.
LipBoundResult pushFeasible(const LipBoundProblem& p, double force);

// The exact LIP step over tau with CoP p and push acceleration a held constant (per axis).
void lipStep(double omega, double tau, double p, double a, double& c, double& v);

}  // namespace pb::locomotion
