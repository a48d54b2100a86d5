// The walking state machine: phase sequence and timing of 5 steps + square-up,
// kinematic touchdown, replanning continuity, per-foot outputs, no allocation.
#include <gtest/gtest.h>

#include <alloc_counter.hpp>
#include <cmath>
#include <limits>
#include <pushbench/locomotion/telemetry.hpp>
#include <pushbench/locomotion/walking_generator.hpp>
#include <string>
#include <vector>

#include "walk_driver.hpp"

namespace loco = pb::locomotion;
using loco::Phase;

namespace {
struct Change {
  double t;
  Phase phase;
  int step, side;
};
std::vector<Change> phaseChanges(loco::WalkingGenerator& gen, const loco::WalkingInput& first, double dt, double t_end) {
  std::vector<Change> out;
  pbtest::walk(gen, first, dt, t_end, [&](const loco::WalkingReference& r) {
    if (out.empty() || out.back().phase != r.phase) out.push_back({r.time, r.phase, r.step, r.swing_side});
  });
  return out;
}
}  // namespace

TEST(LocomotionGenerator, FiveStepsAndSquareUpPhaseSequenceAndTiming) {
  loco::WalkingGenerator gen{loco::WalkingConfig()};
  const double dt = 1e-3, tw = 2.0;
  const auto ch = phaseChanges(gen, pbtest::standingInput(0.27, M_PI / 6), dt, 12.0);
  std::vector<Phase> expect{Phase::kInitialStand};
  for (int k = 0; k < 6; ++k)
    for (Phase p : {Phase::kTransfer, Phase::kLiftOff, Phase::kSwing}) expect.push_back(p);
  expect.push_back(Phase::kTransfer);
  expect.push_back(Phase::kFinalStand);
  ASSERT_EQ(ch.size(), expect.size());
  for (std::size_t i = 0; i < ch.size(); ++i) EXPECT_EQ(ch[i].phase, expect[i]) << i;
  // Swings L R L R L R in the windows t_w + [0.675 + 1.2 k, 1.425 + 1.2 k].
  for (int k = 0; k < 6; ++k) {
    const Change& lift = ch[static_cast<std::size_t>(2 + 3 * k)];
    const Change& swing = ch[static_cast<std::size_t>(3 + 3 * k)];
    const Change& land = ch[static_cast<std::size_t>(4 + 3 * k)];
    EXPECT_EQ(swing.side, k % 2 == 0 ? loco::kLeft : loco::kRight) << k;
    EXPECT_EQ(lift.side, swing.side);
    EXPECT_EQ(swing.step, k);
    // Observed at the first tick at or after the event.
    EXPECT_NEAR(lift.t, tw + 0.45 + 1.2 * k, 1.001e-3) << k;
    EXPECT_NEAR(swing.t, tw + 0.675 + 1.2 * k, 1.001e-3) << k;
    EXPECT_NEAR(land.t, tw + 1.425 + 1.2 * k, 1.001e-3) << k;
    EXPECT_NEAR(gen.liftoffTime(k), tw + 0.675 + 1.2 * k, 1e-12);
    EXPECT_NEAR(gen.touchdownTime(k), tw + 1.425 + 1.2 * k, 1e-12);
  }
  EXPECT_EQ(ch.front().step, -1);
  EXPECT_NEAR(ch.back().t, tw + 8.616, 1.5e-3);  // the walk ends when the plan has settled
  EXPECT_EQ(ch.back().step, 6);
  EXPECT_EQ(gen.reference().touchdowns_early, 0) << "a tracked swing lands on time";
  // The feet end where planned (held where measured, one tick before the swing's end);
  // the pelvis kept the walking heading.
  const auto& r = gen.reference();
  for (int s = 0; s < 2; ++s) {
    const auto& f = gen.footsteps()[s == loco::kLeft ? 4 : 5];
    EXPECT_LT((r.foot[s].pos - f.pose.position).norm(), 1e-5);
  }
  EXPECT_NEAR(loco::yawOf(loco::fromWxyz(r.pelvis_quat)), M_PI / 6, 1e-9);
  const Eigen::Vector3d goal = 0.5 * (r.foot[0].pos + r.foot[1].pos) + Eigen::Vector3d(0, 0, 1.015);
  EXPECT_LT((r.com.pos - goal).norm(), 0.02);
  EXPECT_LT((r.dcm.pos - goal).norm(), 1e-9);
}

TEST(LocomotionGenerator, PerFootOutputsFollowTheContactSchedule) {
  loco::WalkingGenerator gen{loco::WalkingConfig()};
  const auto& c = gen.config();
  const double ramp_up = c.alpha * c.t_ds, ramp_down = (1 - c.alpha) * c.t_ds;
  int checked = 0;
  pbtest::walk(gen, pbtest::standingInput(), 1e-3, 5.0, [&](const loco::WalkingReference& r) {
    const double tau = r.phase_time;
    for (int s = 0; s < 2; ++s) {
      const auto& f = r.foot[s];
      const bool swing_foot = r.swing_side == s;
      if (r.phase == Phase::kSwing && swing_foot) {
        EXPECT_EQ(f.in_contact, 0);
        EXPECT_EQ(f.normal_force_cap, 0.0);
        EXPECT_DOUBLE_EQ(f.contact_weight, c.w_contact_swing);
        EXPECT_DOUBLE_EQ(f.task_weight, c.w_foot_swing);
      } else {
        EXPECT_EQ(f.in_contact, 1);
        EXPECT_LT(f.lin_vel.norm() + f.ang_vel.norm() + f.lin_acc.norm(), 1e-15);
      }
      if (r.phase == Phase::kLiftOff && swing_foot) {
        const double s_lin = std::min(1.0, tau / ramp_down);
        EXPECT_NEAR(f.normal_force_cap, c.nominal_cap * (1 - s_lin), 1e-6);
        EXPECT_NEAR(f.contact_weight, (1 - s_lin) * c.w_contact_stance + s_lin * c.w_contact_swing, 1e-9);
        ++checked;
      }
      if (r.phase == Phase::kTransfer && r.step > 0 && s == gen.footsteps()[r.step - 1].side) {
        // The foot that just landed ramps from 0 to nominal in alpha t_ds.
        const double s_lin = std::min(1.0, tau / ramp_up);
        EXPECT_NEAR(f.normal_force_cap, c.nominal_cap * s_lin, 1e-6);
        EXPECT_NEAR(f.task_weight, (1 - s_lin) * c.w_foot_swing + s_lin * c.w_foot_stance, 1e-9);
        ++checked;
      } else if (r.phase == Phase::kTransfer) {
        // The other foot's ramp restarts from its current (nominal) cap: it stays loaded.
        EXPECT_DOUBLE_EQ(f.normal_force_cap, c.nominal_cap);
        EXPECT_DOUBLE_EQ(f.contact_weight, c.w_contact_stance);
      }
      if (r.phase == Phase::kInitialStand || (r.phase == Phase::kSwing && !swing_foot)) {
        EXPECT_EQ(f.normal_force_cap, c.nominal_cap);
      }
    }
  });
  EXPECT_GT(checked, 500);
}

// A foot that meets the ground early (at 60 % of its swing, 5 mm above the
// target) ends the swing there; one that is low before 50 % does not.
TEST(LocomotionGenerator, KinematicTouchdownEndsTheSwingEarly) {
  loco::WalkingConfig c;
  c.touchdown_tolerance = 0.005;
  loco::WalkingGenerator gen(c);
  const double swing0 = 2.675, t_ss = c.t_ss;
  double landed = -1;
  pbtest::walk(
      gen, pbtest::standingInput(), 1e-3, 3.6,
      [&](const loco::WalkingReference& r) {
        if (landed < 0 && r.phase == Phase::kTransfer && r.step == 1) landed = r.time;
      },
      [&](loco::WalkingInput& in) {
        const double tau = in.time - swing0;
        if (tau > 0.2 * t_ss && tau < 0.45 * t_ss) in.foot_pos[loco::kLeft].z() = 0.0;  // too soon: ignored
        if (tau >= 0.6 * t_ss && tau < t_ss) in.foot_pos[loco::kLeft].z() = 0.004;
      });
  EXPECT_NEAR(landed, swing0 + 0.6 * t_ss, 1.5e-3);
  EXPECT_EQ(gen.reference().touchdowns_early, 1);
  EXPECT_NEAR(gen.touchdownTime(0), landed, 1e-12);
  // The rest of the walk shifts with it: the next lift-off is alpha t_ds + (1-alpha) t_ds later.
  EXPECT_NEAR(gen.liftoffTime(1), landed + c.t_ds, 1.5e-3);
  // The landed foot is held where it was measured.
  EXPECT_NEAR(gen.reference().foot[loco::kLeft].pos.z(), 0.004, 1e-12);
}

// touchdown: force (the authors' rule): after half the swing a measured |Fz| of at least
// touchdown_force (10 N) ends it. Before half the swing, below 10 N, or with the foot low
// but unloaded it goes on; without a measurement the swing ends at its planned time.
TEST(LocomotionGenerator, ForceTouchdownEndsTheSwingAfterHalfAtTenNewtons) {
  const double swing0 = 2.675, t_ss = 0.75;
  auto landing = [&](loco::Touchdown mode, bool measured, int& early) {
    loco::WalkingConfig c;
    c.touchdown = mode;
    c.touchdown_tolerance = 0.005;
    loco::WalkingGenerator gen(c);
    pbtest::walk(
        gen, pbtest::standingInput(), 1e-3, 3.6, [](const loco::WalkingReference&) {},
        [&](loco::WalkingInput& in) {
          const double tau = in.time - swing0;
          double fz = 0.0;
          if (tau > 0.2 * t_ss && tau < 0.45 * t_ss) fz = 50.0;  // too soon: ignored
          if (tau >= 0.52 * t_ss && tau < 0.6 * t_ss) {
            fz = 9.99;                               // below the threshold: ignored
            in.foot_pos[loco::kLeft].z() = 0.004;    // low, but no force: no touchdown by force
          }
          if (tau >= 0.65 * t_ss && tau < t_ss) fz = -10.0;  // |Fz| = 10 N: landed (either sign)
          in.foot_normal_force[loco::kLeft] = measured ? fz : std::numeric_limits<double>::quiet_NaN();
          in.foot_normal_force[loco::kRight] = measured ? 700.0 : std::numeric_limits<double>::quiet_NaN();
        });
    early = gen.reference().touchdowns_early;
    return gen.touchdownTime(0);
  };
  int early = -1;
  EXPECT_NEAR(landing(loco::Touchdown::kForce, true, early), swing0 + 0.65 * t_ss, 1.5e-3);
  EXPECT_EQ(early, 1);
  EXPECT_NEAR(landing(loco::Touchdown::kForce, false, early), swing0 + t_ss, 1e-12) << "not measured: on time";
  EXPECT_EQ(early, 0);
  // The same input under touchdown: time lands on the height at 52 % instead.
  EXPECT_NEAR(landing(loco::Touchdown::kTime, true, early), swing0 + 0.52 * t_ss, 1.5e-3);
  EXPECT_EQ(early, 1);
}

// A foot still above the band at the planned end (held 1 cm up until 50 ms past
// it): by default it lands on time, in the air; with touchdown_extension the
// swing waits, holding the target, until the foot is down or the extension runs out.
TEST(LocomotionGenerator, TouchdownExtensionWaitsForALateFoot) {
  const double swing0 = 2.675, end = swing0 + 0.75;
  auto landing = [&](double extension, int& late, double& held_z) {
    loco::WalkingConfig c;
    c.touchdown_extension = extension;
    loco::WalkingGenerator gen(c);
    pbtest::walk(
        gen, pbtest::standingInput(), 1e-3, 3.6,
        [&](const loco::WalkingReference& r) {
          if (r.phase == Phase::kSwing && r.step == 0 && r.time > end) {
            // Waiting: the reference holds the target at rest.
            EXPECT_LT(r.foot[loco::kLeft].pos.z(), 1e-12);
            EXPECT_LT(r.foot[loco::kLeft].lin_vel.norm(), 1e-12);
          }
        },
        [&](loco::WalkingInput& in) {
          const double tau = in.time - end;
          if (tau > -0.1 && tau < 0.05) in.foot_pos[loco::kLeft].z() = 0.01;
        });
    late = gen.reference().touchdowns_late;
    held_z = gen.reference().foot[loco::kLeft].pos.z();
    return gen.touchdownTime(0);
  };
  int late = -1;
  double z = -1;
  EXPECT_NEAR(landing(0.0, late, z), end, 1e-12);
  EXPECT_EQ(late, 0);
  EXPECT_NEAR(z, 0.01, 1e-12) << "without the extension the foot is held in the air";
  EXPECT_NEAR(landing(0.1, late, z), end + 0.05, 1.5e-3);
  EXPECT_EQ(late, 1);
  EXPECT_LT(z, 1e-3) << "with it the foot is held where it came down";
  EXPECT_NEAR(landing(0.02, late, z), end + 0.02, 1.5e-3);
  EXPECT_EQ(late, 1);
}

// At every touchdown the DCM is replanned. From the running reference the DCM
// is continuous in position and velocity; from a perturbed measurement the CoM
// reference stays continuous (com_restart: reference, and measured_dcm, the
// authors' restart with its seed corrected) while seeding it with the measured
// DCM, as the authors' code does (measured_dcm_literal), jumps by about b xdot.
TEST(LocomotionGenerator, ReplanningContinuity) {
  const double dt = 1e-3;
  auto maxJumps = [&](loco::WalkingConfig c, bool perturb, double& dcm_pos, double& dcm_vel, double& com_pos,
                      double& com_vel) {
    loco::WalkingGenerator gen(c);
    loco::WalkingReference prev;
    bool have = false;
    dcm_pos = dcm_vel = com_pos = com_vel = 0;
    pbtest::walk(
        gen, pbtest::standingInput(), dt, 11.0,
        [&](const loco::WalkingReference& r) {
          if (have && r.step != prev.step) {  // a touchdown or the walk start happened in this tick
            dcm_pos = std::max(dcm_pos, (r.dcm.pos - prev.dcm.pos).norm());
            dcm_vel = std::max(dcm_vel, (r.dcm.vel - prev.dcm.vel).norm());
            com_pos = std::max(com_pos, (r.com.pos - prev.com.pos).norm());
            com_vel = std::max(com_vel, (r.com.vel - prev.com.vel).norm());
          }
          prev = r;
          have = true;
        },
        [&](loco::WalkingInput& in) {
          if (perturb) in.com_pos.y() += 0.01;  // a 1 cm lateral tracking error
        });
  };
  double dp, dv, cp, cv;
  loco::WalkingConfig ref;
  ref.replan_from = loco::ReplanFrom::kReference;
  maxJumps(ref, true, dp, dv, cp, cv);
  // One tick of motion: |xi_dot| < 1 m/s, |xi_ddot| < 10 m/s^2.
  EXPECT_LT(dp, 1e-3);
  EXPECT_LT(dv, 1e-2);
  EXPECT_LT(cp, 1e-3);
  EXPECT_LT(cv, 1e-2);

  loco::WalkingConfig meas;  // replan from the measured DCM, CoM restarts at its reference
  maxJumps(meas, true, dp, dv, cp, cv);
  EXPECT_GT(dp, 5e-3) << "the DCM reference restarts at the measurement";
  EXPECT_LT(cp, 1e-3) << "but the CoM reference stays continuous";

  loco::WalkingConfig authors;  // the measured DCM, seed corrected
  authors.com_restart = loco::ComRestart::kMeasuredDcm;
  maxJumps(authors, false, dp, dv, cp, cv);
  EXPECT_LT(cp, 1e-3) << "perfect tracking: no step";
  maxJumps(authors, true, dp, dv, cp, cv);
  EXPECT_GT(dp, 5e-3) << "the DCM reference restarts at the measurement";
  EXPECT_LT(cp, 1e-3) << "the CoM position does not";

  loco::WalkingConfig pitfall;
  pitfall.com_restart = loco::ComRestart::kMeasuredDcmLiteral;
  maxJumps(pitfall, false, dp, dv, cp, cv);
  EXPECT_GT(cp, 0.06) << "seeding the CoM with the DCM steps it by b xdot (6.6 cm)";
  EXPECT_LT(cp, 0.07);
}

// The corrected measured-DCM restart splits the measured DCM into the running CoM
// position and a velocity, which is what the default restart does: the same
// reference, bit for bit, on a perturbed walk.
TEST(LocomotionGenerator, MeasuredDcmRestartIsTheContinuousOne) {
  const double dt = 1e-3;
  loco::WalkingConfig a, b;
  b.com_restart = loco::ComRestart::kMeasuredDcm;
  loco::WalkingGenerator ga(a), gb(b);
  std::vector<loco::WalkingReference> ra;
  auto lateral = [](loco::WalkingInput& in) { in.com_pos.y() += 0.01 * std::sin(3.0 * in.time); };
  pbtest::walk(ga, pbtest::standingInput(), dt, 11.0, [&](const loco::WalkingReference& r) { ra.push_back(r); }, lateral);
  std::size_t k = 0, replans = 0;
  int step = -1;
  pbtest::walk(
      gb, pbtest::standingInput(), dt, 11.0,
      [&](const loco::WalkingReference& r) {
        ASSERT_LT(k, ra.size());
        const loco::WalkingReference& q = ra[k++];
        for (int i = 0; i < 3; ++i) {
          EXPECT_EQ(r.com.pos[i], q.com.pos[i]);
          EXPECT_EQ(r.com.vel[i], q.com.vel[i]);
          EXPECT_EQ(r.com.acc[i], q.com.acc[i]);
          EXPECT_EQ(r.dcm.pos[i], q.dcm.pos[i]);
        }
        replans += r.step != step;
        step = r.step;
      },
      lateral);
  EXPECT_EQ(k, ra.size());
  EXPECT_EQ(replans, 7u);  // the walk start and 6 touchdowns
}

TEST(LocomotionGenerator, QueryAndTelemetryDoNotAllocate) {
  loco::WalkingConfig c;
  c.touchdown_tolerance = 0.003;  // the kinematic touchdown test runs every swing tick
  loco::WalkingGenerator gen(c);
  loco::WalkingInput in = pbtest::standingInput(0.27, 0.4);
  gen.update(in);  // any first-tick work outside the count is allowed, yet none is expected
  double sink = 0;
  std::vector<double> channels(loco::walkingChannelCount());
  pbtest::startCountingAllocations();
  for (long k = 1; k <= 12000; ++k) {
    in = pbtest::trackedInput(static_cast<double>(k) * 1e-3, gen.reference());
    const auto& r = gen.update(in);
    loco::writeWalkingChannels(r, channels.data());
    sink += r.com.acc.x() + r.foot[0].normal_force_cap + channels[0];
  }
  const std::size_t n = pbtest::stopCountingAllocations();
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(gen.reference().phase, Phase::kFinalStand);
  EXPECT_TRUE(std::isfinite(sink));
  // reset() and a second walk reuse the storage.
  gen.reset();
  pbtest::startCountingAllocations();
  in = pbtest::standingInput();
  gen.update(in);
  for (long k = 1; k <= 12000; ++k) gen.update(pbtest::trackedInput(static_cast<double>(k) * 1e-3, gen.reference()));
  EXPECT_EQ(pbtest::stopCountingAllocations(), 0u);
  EXPECT_EQ(gen.reference().phase, Phase::kFinalStand);
}

TEST(LocomotionGenerator, InitialStandMovesTheComToMidFeetAndIsContinuousIntoTheWalk) {
  loco::WalkingGenerator gen{loco::WalkingConfig()};
  loco::WalkingInput first = pbtest::standingInput();
  first.com_pos += Eigen::Vector3d(0.03, -0.02, -0.04);
  loco::WalkingReference prev;
  double worst = 0;
  bool have = false;
  pbtest::walk(gen, first, 1e-3, 3.0, [&](const loco::WalkingReference& r) {
    if (have) worst = std::max(worst, (r.com.pos - prev.com.pos).norm());
    if (std::abs(r.time - 1.5) < 1e-9) {
      EXPECT_LT((r.com.pos - Eigen::Vector3d(0, 0, 1.015)).norm(), 1e-12);
      EXPECT_LT(r.com.vel.norm(), 1e-12);
    }
    prev = r;
    have = true;
  });
  EXPECT_LT(worst, 1e-3);
  EXPECT_THROW(loco::WalkingGenerator(loco::WalkingConfig(), 0.0), loco::WalkingConfigError);
}

// Other plan shapes through the whole state machine: one step with and without
// square-up, a right-first heading-turned walk, a different alpha with an extra
// initial transfer. Each reaches its final stand on time, with every swing
// landed on its footstep, the references continuous from tick to tick, and the
// CoM over the final feet centre.
TEST(LocomotionGenerator, OtherPlanShapesWalkThrough) {
  struct Case {
    int steps;
    bool square_up;
    loco::Side first;
    double yaw, alpha, initial_transfer;
  };
  const Case cases[] = {{1, false, loco::kLeft, 0.0, 0.5, 0.0},
                        {1, true, loco::kRight, 0.0, 0.5, 0.0},
                        {3, true, loco::kRight, 0.3, 0.5, 0.0},
                        {2, false, loco::kLeft, -0.2, 0.3, 0.5}};
  for (const Case& k : cases) {
    loco::WalkingConfig c;
    c.steps = k.steps;
    c.square_up = k.square_up;
    c.first_side = k.first;
    c.yaw = k.yaw;
    c.alpha = k.alpha;
    c.initial_transfer = k.initial_transfer;
    c.replan_from = loco::ReplanFrom::kReference;
    loco::WalkingGenerator gen(c);
    const int swings = loco::footstepCount(c);
    const double settle = -gen.timeConstant() * std::log(1 - c.settle);
    const double t_final =
        c.start_time + c.initial_transfer + c.t_ds + swings * (c.t_ss + c.t_ds) + (1 - c.alpha) * c.t_ds + settle;
    double t_final_seen = -1, worst_com = 0, worst_dcm = 0;
    int swings_seen = 0;
    loco::WalkingReference prev;
    bool have = false;
    pbtest::walk(gen, pbtest::standingInput(0.27, 0.7), 1e-3, t_final + 2.0, [&](const loco::WalkingReference& r) {
      if (have) {
        worst_com = std::max(worst_com, (r.com.pos - prev.com.pos).norm());
        worst_dcm = std::max(worst_dcm, (r.dcm.pos - prev.dcm.pos).norm());
        if (r.phase == Phase::kSwing && prev.phase != Phase::kSwing) ++swings_seen;
        if (r.phase == Phase::kFinalStand && prev.phase != Phase::kFinalStand) t_final_seen = r.time;
      }
      prev = r;
      have = true;
    });
    const std::string label = "steps " + std::to_string(k.steps) + (k.square_up ? " +square-up" : "");
    EXPECT_EQ(swings_seen, swings) << label;
    EXPECT_NEAR(t_final_seen, t_final, 1.5e-3) << label;
    EXPECT_LT(worst_com, 1e-3) << label;  // < 1 m/s for one tick
    EXPECT_LT(worst_dcm, 1e-3) << label;
    for (int i = 0; i < swings; ++i) {
      const auto& f = gen.footsteps()[static_cast<std::size_t>(i)];
      if (i >= swings - 2) {  // the last foot of each side is still where it landed
        EXPECT_LT((gen.reference().foot[f.side].pos - f.pose.position).norm(), 1e-4) << label << " swing " << i;
      }
    }
    const auto& r = gen.reference();
    const Eigen::Vector3d centre = 0.5 * (r.foot[0].pos + r.foot[1].pos);
    EXPECT_LT((r.com.pos.head<2>() - centre.head<2>()).norm(), 2e-3) << label;
    EXPECT_NEAR(loco::yawOf(loco::fromWxyz(r.pelvis_quat)), 0.7 + k.yaw, 1e-6) << label;
  }
}

// Lean (docs/locomotion.md "Lean"): a constant external acceleration a shifts the DCM reference by
// -b^2 a at once and the CoM reference by -b^2 a (1 - exp(-t/b)), the solution of (38) for the
// shifted DCM; the replans at later touchdowns start from the measured state less the lean, so
// they neither drop nor double it. The perfectly tracking robot of pbtest::walk.
TEST(LocomotionGenerator, LeanShiftsTheReferenceIntoAConstantPush) {
  const double dt = 1e-3, onset = 3.0;  // mid first swing: the next replan is at 3.425 s
  const Eigen::Vector3d a(0.2, -0.7, 0.5);  // the vertical part is ignored
  loco::WalkingConfig c;
  loco::WalkingGenerator plain(c), leaning(c);
  std::vector<loco::WalkingReference> ref;
  pbtest::walk(plain, pbtest::standingInput(), dt, 6.0, [&](const loco::WalkingReference& r) { ref.push_back(r); });
  const double b = leaning.timeConstant();
  const Eigen::Vector3d shift(-b * b * a.x(), -b * b * a.y(), 0.0);
  double worst_dcm = 0, worst_com = 0;
  std::size_t k = 0;
  pbtest::walk(
      leaning, pbtest::standingInput(), dt, 6.0,
      [&](const loco::WalkingReference& r) {
        const loco::WalkingReference& p = ref[k++];
        ASSERT_EQ(r.phase, p.phase) << "at " << r.time;
        if (r.time < onset - 0.5 * dt) {
          ASSERT_EQ(r.com.pos, p.com.pos) << "before the push the reference is the plan's, bit for bit";
          return;
        }
        const double since = r.time - onset;
        // The DCM's velocity filter sees the step of the measured DCM for a few ticks; later
        // replans start from a settled one.
        worst_dcm = std::max(worst_dcm, (r.dcm.pos - p.dcm.pos - shift).norm());
        const Eigen::Vector3d com_shift = shift * (1.0 - std::exp(-(since + dt) / b));
        worst_com = std::max(worst_com, (r.com.pos - p.com.pos - com_shift).norm());
        EXPECT_NEAR((r.lean - shift).norm(), 0.0, 1e-12);
      },
      [&](loco::WalkingInput& in) {
        if (in.time >= onset - 0.5 * dt) in.external_acceleration = a;
      });
  EXPECT_LT(worst_dcm, 1e-6);
  EXPECT_LT(worst_com, 1e-4 * shift.norm());
}

// The lean starts with the walk: before it the robot may be held (a harness is an external force
// that grows as the robot leans into it), so an acceleration during the initial stand is ignored.
TEST(LocomotionGenerator, NoLeanBeforeTheWalkStarts) {
  const double dt = 1e-3;
  loco::WalkingConfig c;
  loco::WalkingGenerator plain(c), held(c);
  std::vector<loco::WalkingReference> ref;
  pbtest::walk(plain, pbtest::standingInput(), dt, 4.0, [&](const loco::WalkingReference& r) { ref.push_back(r); });
  std::size_t k = 0;
  pbtest::walk(
      held, pbtest::standingInput(), dt, 4.0,
      [&](const loco::WalkingReference& r) {
        const loco::WalkingReference& p = ref[k++];
        EXPECT_EQ(r.com.pos, p.com.pos) << "at " << r.time;
        EXPECT_EQ(r.dcm.pos, p.dcm.pos) << "at " << r.time;
      },
      [&](loco::WalkingInput& in) {
        if (in.time < c.start_time - 0.5 * dt) in.external_acceleration = Eigen::Vector3d(0, 1.0, 0);
      });
}

// With the soles known, the lean keeps the leaned DCM lean_margin inside the stance sole in single
// support while the plan's own DCM is on that sole (a push that stops must leave the robot catchable
// there); elsewhere it is the full -b^2 a. The perfectly tracking robot, a lateral acceleration far
// beyond what a sole holds.
TEST(LocomotionGenerator, TheSoleBoundsTheLeanInSingleSupport) {
  const double dt = 1e-3, onset = 2.2;  // before the first lift-off
  loco::WalkingConfig c;
  c.lean_margin = 0.01;
  loco::WalkingGenerator gen(c);
  loco::Sole sole;
  sole.half_length = 0.135;
  sole.half_width = 0.08;
  gen.setSoles(sole, sole);
  const double b = gen.timeConstant();
  const Eigen::Vector3d a(0.0, -3.0, 0.0);  // lean 0.31 m: far outside any sole
  double worst_outside = -1.0;
  bool bounded = false, full_in_double_support = false;
  pbtest::walk(
      gen, pbtest::standingInput(), dt, 5.0,
      [&](const loco::WalkingReference& r) {
        if (r.time < onset) return;
        if (r.phase == loco::Phase::kSwing) {
          const int stance = 1 - r.swing_side;
          // The stance foot is held where it landed: its reference position.
          const Eigen::Vector3d foot = r.foot[stance].pos;
          // Where the plan's own DCM is on the sole less its margin, the leaned one stays there too.
          const double h = sole.half_width - c.lean_margin;
          const double plan = std::abs(r.dcm.pos.y() - r.lean.y() - foot.y());
          if (plan <= h) worst_outside = std::max(worst_outside, std::abs(r.dcm.pos.y() - foot.y()) - h);
          bounded = bounded || std::abs(r.lean.y()) < b * b * 3.0 - 1e-6;
        } else if (r.phase == loco::Phase::kTransfer) {
          full_in_double_support = full_in_double_support || std::abs(r.lean.y() - b * b * 3.0) < 1e-12;
        }
      },
      [&](loco::WalkingInput& in) {
        if (in.time >= onset) in.external_acceleration = a;
      });
  EXPECT_TRUE(bounded);
  EXPECT_TRUE(full_in_double_support);
  EXPECT_LE(worst_outside, 1e-9) << "the leaned DCM left the stance sole less its margin";
}
