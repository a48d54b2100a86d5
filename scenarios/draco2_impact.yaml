# Paper 4.1.3: Draco2 stands and is hit laterally: -700 N along world y on the Torso
# origin for 0.01 s at t = 10 s (a 7 N s impulse, constant over the 10 ms window as
# the paper describes it). Metrics over [10, 15] s (IAE, eq. 36) and the CoM
# settling time after the hit (band in docs/scenarios.md); run long enough to settle.
description: Draco2 - stand, -700 N lateral impact on the Torso for 0.01 s at t = 10 s (paper 4.1.3)
robot: ../robots/draco2/draco2.urdf
# The `paper` configuration (docs/wblc.md); the `stiff` one:
#   --set controller_config=../robots/draco2/wblc.yaml --set controller_configs.wblc_adaptive=../robots/draco2/wblc_adaptive.yaml
controller_config: ../robots/draco2/paper/wblc.yaml
controller_configs: {wblc_adaptive: ../robots/draco2/paper/wblc_adaptive.yaml}   # wblc.yaml + the adaptation section
controller:
  reference:
    com:
      move: {start: 6.0, duration: 3.0, shape: min_jerk}
duration: 30.0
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
  - {link: Torso, point: [0, 0, 0], force: [0, -700, 0], shape: constant, start: 10.0, duration: 0.01}
metrics:
  window: [10.0, 15.0]
