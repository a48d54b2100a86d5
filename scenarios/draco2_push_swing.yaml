# Paper 4.1.2: Draco2 swings its CoM laterally (sinusoid 0.03 m, 0.5 Hz along y,
# added to the standing target from t = 9 s, when the stand-up move has ended) and
# is pushed with -12 N along world y on the Torso origin during [10, 15] s.
# IAE (eq. 36) against the swinging CoM reference over the push window.
description: Draco2 - CoM sinusoid 0.03 m 0.5 Hz lateral + -12 N push in [10, 15] s (paper 4.1.2)
robot: ../robots/draco2/draco2.urdf
controller_config: ../robots/draco2/wblc.yaml
controller_configs: {wblc_adaptive: ../robots/draco2/wblc_adaptive.yaml}   # wblc.yaml + the adaptation section
controller:
  reference:
    com:
      move: {start: 6.0, duration: 3.0, shape: min_jerk}
      sinusoid: {amplitude: 0.03, frequency: 0.5, axis: y, start: 9.0}
duration: 25.0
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
termination:
  min_base_height: 0.5
  non_foot_contact: true
  end_on_fall: true
disturbances:
  - {link: Torso, point: [0, 0, 0], force: [0, -12, 0], shape: constant, start: 10.0, duration: 5.0}
metrics:
  window: [10.0, 15.0]
