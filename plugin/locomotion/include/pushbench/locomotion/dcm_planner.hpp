// DCM planner (paper Section 4.3.1, eqs. 37-38; Englsberger et al. 2013, 2015)
// and the CoM reference it implies (docs/locomotion.md, "DCM plan" and "CoM reference").
//
// The DCM xi = x + b xdot (37) follows xi_dot = (xi - r) / b around a virtual
// repellent point r. A plan is a list of VRP intervals i = 0..n:
//   i = 0       transfer, r_0 = the DCM the plan starts from, T_0 = first_transfer + t_ds
//   i = 1..n-1  swing, r_i = Dz above the i-th stance foot,  T_i = t_ss + t_ds
//   i = n       end, r_n = the final VRP (mid-feet + Dz),     T_n = (1 - alpha) t_ds
// End-of-step DCMs come from the backward recursion xi_eos,n = r_n,
// xi_eos,i-1 = xi_ini,i = r_i + exp(-T_i / b) (xi_eos,i - r_i). In time the DCM is
// exponential in single support and a cubic Hermite (position and velocity) in
// each double support, which spans alpha t_ds before a boundary and
// (1 - alpha) t_ds after it; the first double support runs from the start state
// (xi0, xi_dot0) to the end of the double support of boundary 1; the last ends
// at r_n with zero velocity. After sum T_i the DCM rests at r_n (settling).
//
// The CoM reference solves the continuous form of eq. (38), xdot = (xi - x) / b,
// in closed form on each piece from x(0) = com0 (docs/locomotion.md explains
// the choice and tests it against eq. (38)'s Euler recursion).
//
// plan() allocates nothing once constructed; queries never allocate.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace pb::locomotion {

struct DcmTiming {
  double b = 0.32166;     // [s] time constant sqrt(Dz / g)
  double t_ss = 0.75;     // [s]
  double t_ds = 0.45;     // [s]
  double alpha = 0.5;     // double-support split, in (0, 1)
  double settle = 0.741;  // [s] time appended after the last interval
};

struct DcmState {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();  // [m] DCM
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();  // [m/s]
};

struct ComState {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();  // [m/s]
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();  // [m/s^2]
};

// One piece of the DCM reference on plan time [t0, t1].
struct DcmSegment {
  enum Kind { kPolynomial, kExponential };
  Kind kind = kPolynomial;
  bool double_support = true;      // a DS polynomial (false: SS exponential or settling)
  double t0 = 0.0, t1 = 0.0;       // [s] plan time
  // kPolynomial: xi(tau) = c0 + c1 tau + c2 tau^2 + c3 tau^3, tau = t - t0.
  Eigen::Vector3d c0 = Eigen::Vector3d::Zero(), c1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d c2 = Eigen::Vector3d::Zero(), c3 = Eigen::Vector3d::Zero();
  // kExponential: xi(tau) = r + k exp(tau / b).
  Eigen::Vector3d r = Eigen::Vector3d::Zero(), k = Eigen::Vector3d::Zero();
  Eigen::Vector3d com0 = Eigen::Vector3d::Zero();  // [m] CoM reference at t0
};

// DCM and CoM on one segment at local time tau (com_from_dcm.cpp).
void dcmOnSegment(const DcmSegment& s, double b, double tau, DcmState& out);
void comOnSegment(const DcmSegment& s, double b, double tau, ComState& out);

class DcmPlanner {
 public:
  // Capacity for plans of up to max_vrps VRPs after r_0 (n <= max_vrps).
  explicit DcmPlanner(int max_vrps);

  // vrps[0..n-1] are r_1..r_n (the last is the final VRP), n >= 1.
  // first_transfer > (alpha - 1) t_ds so that T_0 > 0. Throws std::invalid_argument
  // on a violated precondition.
  void plan(const DcmTiming& timing, const Eigen::Vector3d& xi0, const Eigen::Vector3d& xi_dot0,
            const Eigen::Vector3d& com0, double first_transfer, const Eigen::Vector3d* vrps, int n);

  // t is plan time (0 = plan start); before 0 it clamps, after duration() it rests.
  void dcm(double t, DcmState& out) const;
  void com(double t, ComState& out) const;

  int intervalCount() const { return n_ + 1; }            // i = 0..n
  const Eigen::Vector3d& vrp(int i) const { return vrp_[static_cast<std::size_t>(i)]; }
  const Eigen::Vector3d& endOfStep(int i) const { return eos_[static_cast<std::size_t>(i)]; }
  double intervalStart(int i) const { return tstart_[static_cast<std::size_t>(i)]; }
  double intervalDuration(int i) const { return dur_[static_cast<std::size_t>(i)]; }
  double endTime() const { return tstart_[static_cast<std::size_t>(n_)] + dur_[static_cast<std::size_t>(n_)]; }
  double duration() const { return endTime() + timing_.settle; }  // plan time including settling
  const DcmTiming& timing() const { return timing_; }
  int segmentCount() const { return static_cast<int>(seg_.size()); }
  const DcmSegment& segment(int i) const { return seg_[static_cast<std::size_t>(i)]; }

 private:
  int findSegment(double t) const;
  void pushPolynomial(double t0, double t1, const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                      const Eigen::Vector3d& p1, const Eigen::Vector3d& v1, bool ds);
  void pushExponential(double t0, double t1, const Eigen::Vector3d& r, const Eigen::Vector3d& k);

  int capacity_;
  int n_ = 0;
  DcmTiming timing_;
  std::vector<Eigen::Vector3d> vrp_, eos_;
  std::vector<double> tstart_, dur_;
  std::vector<DcmSegment> seg_;
};

}  // namespace pb::locomotion
