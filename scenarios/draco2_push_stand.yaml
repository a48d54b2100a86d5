# Paper 4.1.1: Draco2 stands (release at 6 s, CoM to 0.70 m between the feet over
# [6, 9] s) and is pushed laterally with -12 N along world y on the Torso origin
# during [10, 15] s. Metrics (IAE eq. 36, d_max^CoM, settling) over the push window.
# The default scenario of `pushbench compare` in the README. Amplitude sweeps (4.1.4):
#   pushbench sweep scenarios/draco2_push_stand.yaml --set disturbances.0.force=[0,-10,0],[0,-12,0],...
description: Draco2 - stand, -12 N lateral push on the Torso in [10, 15] s (paper 4.1.1)
robot: ../robots/draco2/draco2.urdf
# The `paper` configuration (docs/wblc.md); the `stiff` one:
#   --set controller_config=../robots/draco2/wblc.yaml --set controller_configs.wblc_adaptive=../robots/draco2/wblc_adaptive.yaml
controller_config: ../robots/draco2/paper/wblc.yaml
controller_configs: {wblc_adaptive: ../robots/draco2/paper/wblc_adaptive.yaml}   # wblc.yaml + the adaptation section
controller:
  reference:
    com:
      move: {start: 6.0, duration: 3.0, shape: min_jerk}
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
