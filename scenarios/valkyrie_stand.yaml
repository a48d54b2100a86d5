# Valkyrie stands for 20 s under wblc_fixed or wblc_adaptive (surface contacts, full
# contact wrench cone): the paper's nominal pose (legs -0.6 / 1.2 / -0.6, arms
# shoulder pitch 0.2, roll +-1.1, elbow +-0.4, forearm yaw 1.5; docs/robots.md) with the
# pelvis at 1.0194 m, where the soles just touch the ground; a harness holds the
# pelvis while the contact caps ramp up over [0, 1] s and releases it at 1.5 s; the CoM
# moves over the mid-foot at 0.9665 m above the COP frames (robots/valkyrie/wblc.yaml)
# and the posture task holds the arms in the nominal pose. No joint reaches its
# effort limit (docs/wblc.md "Valkyrie standing": the ForearmYaw damping).
description: Valkyrie - stand in the nominal pose, release at 1.5 s, 20 s
robot: ../robots/valkyrie/valkyrie.urdf
controller_config: ../robots/valkyrie/wblc.yaml
controller_configs: {wblc_adaptive: ../robots/valkyrie/wblc_adaptive.yaml}   # wblc.yaml + the adaptation section
duration: 20.0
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
  window: [2.0, 20.0]
  rms_window: [5.0, 20.0]
