# Valkyrie stands under wblc_fixed (surface contacts, full contact wrench cone):
# the paper's nominal pose (D-FGA Main.cpp: legs -0.6 / 1.2 / -0.6, arms as given;
# docs/robots.md) with the pelvis at 1.0194 m, where the soles just touch the
# ground; a harness holds the pelvis while the contact caps ramp up over [0, 1] s
# and releases it at 1.5 s; the CoM moves over the mid-foot at 0.9665 m above the
# COP frames (robots/valkyrie/wblc.yaml). A starting point for paper 4.3 (walking),
# which is not implemented yet. Measured: completes, CoM d_max 3.0 mm over [2, 10] s,
# tick median ~102 us / p99 ~164 us; both ForearmYaw joints are commanded beyond their
# 26 N m limit in this arm pose for the whole run (up to ~130 N m) and are clamped by
# the host (summary.json `clamps`): the arm posture task needs work.
description: Valkyrie wblc_fixed - stand in the nominal pose, 10 s
robot: ../robots/valkyrie/valkyrie.urdf
controller_config: ../robots/valkyrie/wblc.yaml
duration: 10.0
initial:
  base_position: [0, 0, 1.0194]
  base_orientation: [1, 0, 0, 0]
  q: {leftHipPitch: -0.6, leftKneePitch: 1.2, leftAnklePitch: -0.6,
      rightHipPitch: -0.6, rightKneePitch: 1.2, rightAnklePitch: -0.6,
      rightShoulderPitch: 0.2, rightShoulderRoll: 1.1, rightElbowPitch: 0.4, rightForearmYaw: 1.5,
      leftShoulderPitch: 0.2, leftShoulderRoll: -1.1, leftElbowPitch: -0.4, leftForearmYaw: 1.5}
harness:
  enabled: true
  release_time: 1.5
physics:
  control_period: 0.001
  stepper: world
contacts:
  frames: [leftCOP_Frame, rightCOP_Frame]
termination:
  min_base_height: 0.7
  non_foot_contact: true
  end_on_fall: true
metrics:
  window: [2.0, 10.0]
  rms_window: [5.0, 10.0]
