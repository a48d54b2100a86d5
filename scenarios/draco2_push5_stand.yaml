# Draco2 standing under wblc_fixed is pushed laterally: -5 N along world y on the
# Torso origin during [10, 15] s (paper 4.1.1 uses -12 N; this is a milder
# check). Pass: no fall. IAE over the push window as in paper eq. (36).
description: Draco2 wblc_fixed - stand, -5 N lateral push on the Torso in [10, 15] s
robot: ../robots/draco2/draco2.urdf
controller_config: ../robots/draco2/wblc.yaml
controller_configs: {wblc_adaptive: ../robots/draco2/wblc_adaptive.yaml}   # wblc.yaml + the adaptation section
controller:
  reference:
    com:
      move: {start: 6.0, duration: 3.0, shape: min_jerk}
duration: 20.0
initial:
  base_position: [0, 0, 0.8402]
  base_orientation: [1, 0, 0, 0]
  q: {lHipPitch: -0.87, lKnee: 1.4565, lAnkle: 1.0,
      rHipPitch: -0.87, rKnee: 1.4565, rAnkle: 1.0}
harness:
  enabled: true
  release_time: 6.0
physics:
  control_period: 0.001
  stepper: world
contacts:
  frames: [lFootFront, lFootBack, rFootFront, rFootBack]
disturbances:
  - {link: Torso, point: [0, 0, 0], force: [0, -5, 0], shape: constant, start: 10.0, duration: 5.0}
termination:
  min_base_height: 0.5
  non_foot_contact: true
  end_on_fall: true
metrics:
  window: [10.0, 15.0]
