# Draco2 stands up under wblc_fixed (paper Section 4 set-up).
# Hanging start: the hang pose with the base at 0.8402 m, the height at which the
# front contact points (the bottoms of the r = 0.01 foot spheres) just touch the
# ground (docs/robots.md: front points 0.8402 m below the Torso in this pose, heels
# 2.1 mm higher). The harness releases at t = 6 s like the paper; the CoM then moves
# (min-jerk, 3 s) to the target between the feet, 0.70 m above the contact points,
# and holds it to t = 40 s. Pass: no fall, CoM error RMS <= 5 mm over [20, 40] s.
description: Draco2 wblc_fixed - release at 6 s, stand up to CoM 0.70 m, hold 31 s
robot: ../robots/draco2/draco2.urdf
controller_config: ../robots/draco2/wblc.yaml
controller_configs: {wblc_adaptive: ../robots/draco2/wblc_adaptive.yaml}   # wblc.yaml + the adaptation section
controller:
  reference:
    com:
      move: {start: 6.0, duration: 3.0, shape: min_jerk}
duration: 40.0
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
metrics:
  window: [6.0, 40.0]
  rms_window: [20.0, 40.0]
