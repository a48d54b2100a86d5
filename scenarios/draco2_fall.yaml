# Draco2 with zero joint torques (joint_pd with kp = kd = 0), released by the
# harness at t = 1 s: it drops onto the ground, the legs fold and it falls.
# The summary must say "fell", when, and why.
description: Draco2, zero torque, harness released at 1 s - must fall
robot: ../robots/draco2/draco2.urdf
controller_configs: {joint_pd: ../robots/draco2/joint_pd.yaml}   # other controllers get only `controller:`
controller:
  kp: 0
  kd: 0
duration: 4.0
initial:
  base_position: [0, 0, 1.1]
  base_orientation: [1, 0, 0, 0]
  q: {lHipPitch: -0.87, lKnee: 1.4565, lAnkle: 1.0,
      rHipPitch: -0.87, rKnee: 1.4565, rAnkle: 1.0}
harness:
  enabled: true
  release_time: 1.0
contacts:
  frames: [lFootFront, lFootBack, rFootFront, rFootBack]
termination:
  min_base_height: 0.5            # the torso origin stands ~0.9 m up in the hang pose
  non_foot_contact: true
  end_on_fall: true
metrics:
  window: [1.0, 4.0]
