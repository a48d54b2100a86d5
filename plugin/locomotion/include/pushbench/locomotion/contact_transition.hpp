// Contact-transition profiles (paper Section 4.3.1, eq. 39; docs/locomotion.md,
// "Contact transitions").
//
// Both feet always stay in the whole-body QP; a foot is unloaded by lowering
// its normal-force cap to 0 and loaded by raising it to the nominal cap, and
// the contact weight W_c moves between its stance and swing values by eq. (39),
// W_c = (1 - s) W_old + s W_new with s rising linearly from 0 to 1.
#pragma once

namespace pb::locomotion {

// Normal-force cap [N]: linear from the value it had at start() toward `to`
// at a fixed slope [N/s], then held. Starting from the current value (not from
// 0 or nominal) keeps the cap continuous when a transition interrupts another.
class CapRamp {
 public:
  void hold(double value) { start(0.0, value, value, 1.0); }
  // Precondition: slope > 0.
  void start(double t, double from, double to, double slope) {
    t0_ = t;
    from_ = from;
    to_ = to;
    slope_ = slope;
  }
  double value(double t) const;
  double target() const { return to_; }

 private:
  double t0_ = 0.0, from_ = 0.0, to_ = 0.0, slope_ = 1.0;
};

// Eq. (39) with s(t) = clamp((t - t0) / duration, 0, 1).
class WeightBlend {
 public:
  void hold(double w) { start(0.0, w, w, 0.0); }
  // duration <= 0 switches at t0.
  void start(double t, double w_old, double w_new, double duration) {
    t0_ = t;
    w_old_ = w_old;
    w_new_ = w_new;
    T_ = duration;
  }
  double s(double t) const;
  double value(double t) const { const double si = s(t); return (1.0 - si) * w_old_ + si * w_new_; }
  double target() const { return w_new_; }

 private:
  double t0_ = 0.0, w_old_ = 0.0, w_new_ = 0.0, T_ = 0.0;
};

}  // namespace pb::locomotion
