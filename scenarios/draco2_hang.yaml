# Draco2 hanging in the harness (never released) while joint_pd holds the
# hang pose. The feet stay clear of the ground: the harness carries the whole
# weight, so its vertical force settles at m g.
description: Draco2 held by the harness, joint_pd holding the hang pose
robot: ../robots/draco2/draco2.urdf
controller_configs: {joint_pd: ../robots/draco2/joint_pd.yaml}   # other controllers get only `controller:`
duration: 5.0
initial:
  base_position: [0, 0, 1.1]      # feet ~0.2 m above the ground in this pose
  base_orientation: [1, 0, 0, 0]
  q: {lHipPitch: -0.87, lKnee: 1.4565, lAnkle: 1.0,
      rHipPitch: -0.87, rKnee: 1.4565, rAnkle: 1.0}
harness:
  enabled: true
  release_time: .inf              # never released
physics:
  control_period: 0.001
  stepper: world
contacts:
  frames: [lFootFront, lFootBack, rFootFront, rFootBack]
termination:
  min_base_height: 0.4
metrics:
  window: [1.0, 5.0]
