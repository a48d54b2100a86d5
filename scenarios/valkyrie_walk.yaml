# Valkyrie walks five steps forward (paper 4.3, no push) under wblc_fixed or
# wblc_adaptive: the valkyrie_stand start (nominal pose, harness until 1.5 s), then
# pb_locomotion's walking generator (docs/locomotion.md) drives the CoM, pelvis
# and 6-D foot tasks, both feet's normal-force caps, W_xc (eq. 39) and the
# kinematic contact set (docs/wblc.md "Walking"). Measured (docs/locomotion.md
# "Closed loop"): both plugins complete the six swings; every foot lands within
# 2 mm of its planned position, stance slip <= 2 mm, final CoM within 1 mm (xy)
# and 4 mm (z) of the planned one, no torque clamp (test WblcWalking.*Walks*).
description: Valkyrie - five steps forward from the nominal stand, walk starts at 2.5 s
robot: ../robots/valkyrie/valkyrie.urdf
controller_config: ../robots/valkyrie/wblc.yaml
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
metrics:
  window: [2.5, 13.0]
