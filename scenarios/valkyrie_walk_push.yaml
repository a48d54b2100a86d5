# Paper 4.3.2: Valkyrie walks five steps forward (valkyrie_walk.yaml, identical
# apart from this header, the description, the push and the metrics window; a
# test checks that) while a 100 N lateral force pushes the pelvis during
# [6.5, 8.5] s. With fixed gains the paper's robot falls, with adaptive gains it
# finishes the walk (docs/results.md "Walking (paper 4.3)").
#
# The push: 100 N along world -y at the pelvis origin, constant on [6.5, 8.5) s.
# World frame, because a scripted push is a force fixed in space (as the authors'
# simulation applies it: a generalized force on the base's world-y coordinate),
# not one that turns with the pelvis as it rolls and pitches. The walk heads
# along world x (the robot starts at yaw 0 and the plan keeps its heading), so
# world -y is the robot's right side through the whole walk. The paper states
# neither sign nor frame; -y is the sign of its Draco2 pushes. With the walk
# starting at 2.5 s the window covers the second right-foot swing
# ([6.775, 7.525] s) and the fourth left-foot swing until 8.5 s, the phases the
# paper describes for the fixed-gain fall.
#   pushbench compare scenarios/valkyrie_walk_push.yaml --controller wblc_fixed --controller wblc_adaptive
# Here the paper's adaptive law does not walk through it; with the estimate from the dynamics and
# the plan leaning into it (robots/valkyrie/wblc_adaptive_lean.yaml) the adaptive controller does:
#   pushbench compare scenarios/valkyrie_walk_push.yaml --controller wblc_fixed --controller wblc_adaptive \
#     --controller wblc_adaptive@lean --set lean:controller_configs.wblc_adaptive=../robots/valkyrie/wblc_adaptive_lean.yaml
description: Valkyrie - five steps forward, 100 N lateral push (world -y) on the pelvis in [6.5, 8.5] s (paper 4.3.2)
robot: ../robots/valkyrie/valkyrie.urdf
controller_config: ../robots/valkyrie/wblc.yaml
controller_configs: {wblc_adaptive: ../robots/valkyrie/wblc_adaptive.yaml}   # wblc.yaml + the adaptation section
controller:
  joint_pd:
    # A swing foot's ankle has little inertia about its axes (roll 0.012, pitch
    # 0.027 kg m^2): kd 20 at 1 kHz gives kd dt / I = 1.65 / 0.74, and the unloaded
    # roll joint chatters into its limit; 4 / 8 give 0.33 / 0.30 (docs/wblc.md).
    kd: {default: 20, leftForearmYaw: 2, rightForearmYaw: 2, leftAnkleRoll: 4, rightAnkleRoll: 4,
         leftAnklePitch: 8, rightAnklePitch: 8}
  tasks:
    - {name: lfoot, type: frame_pose, frame: leftCOP_Frame, kp: 400, kd: 40}
    - {name: rfoot, type: frame_pose, frame: rightCOP_Frame, kp: 400, kd: 40}
    - {name: com, type: com, kp: 100, kd: 20}
    - {name: pelvis, type: base_orientation, kp: 100, kd: 20}
    - {name: posture, type: joint_posture, kp: 100, kd: 20}
  walking:
    com_height: 0.9665   # the nominal pose's CoM height above the COP frames
    start_time: 2.5
    stand_time: 1.0
  walking_map:
    contacts: [leftCOP_Frame, rightCOP_Frame]
    foot_tasks: [lfoot, rfoot]
    pelvis_task: pelvis
duration: 13.0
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
disturbances:
  - {link: pelvis, point: [0, 0, 0], force: [0, -100, 0], shape: constant, start: 6.5, duration: 2.0}
metrics:
  window: [6.5, 13.0]
