# `paper` configuration of the fixed-gain WBLC for Draco2: the controller of
# Lee et al. 2021, Section 2.1, with the figures of the authors' public Draco
# configuration (github.com/junhyeokahn/PnC) where the paper prints none.
# docs/wblc.md ("Configurations") says why it exists, what it costs, and how it
# differs from the `stiff` one (../wblc.yaml). Keys: docs/wblc.md.
joint_pd:
  form: plain          # eq. (2) as the reference simulator ran it (tau_ff + Kp e + Kd edot)
  kp: 100              # K_p of eq. (2), reference Draco figure
  kd: {default: 20, lAnkle: 1, rAnkle: 1}   # K_d of eq. (2); near-limp ankles, reference
qp:
  solver: goldfarb_idnani
  kp_h: 150            # K_p^h of eq. (5), reference Draco figure
  kd_h: 10             # K_d^h of eq. (5), reference Draco figure
  # Cost weights of eq. (5): the reference's Draco set (W_qdd 10, W_F 1.0 with the
  # normal component 0.001, W_xc 100). Tangential force costs 100x more, relative to
  # dqdd, than in the stiff set: the fixed robot yields ~80 mm to -12 N, as in the
  # paper's Section 4.1.1 (83.5 mm).
  w_qddot: 10          # W_qdd
  w_force: 1.0         # W_F tangential components
  w_force_normal: 0.001  # W_F normal component
  w_contact_acc: 100   # W_xc
  torque_limits: true  # |tau| <= URDF effort limit inside the QP
ik:
  pinv_threshold: 1.0e-3   # singular values <= this are zeroed (reference kinematic WBC)
  task_feedback: false     # eq. (4) as printed: reference task accelerations only
tasks:                 # Section 4.1: CoM, torso orientation, joint posture; highest priority first
  - {name: com, type: com}
  - {name: torso, type: base_orientation}   # target: orientation at reset
  - {name: posture, type: joint_posture}    # target: joints at reset
contacts:
  # Two point contacts per line foot (Draco has no ankle roll), reference model.
  defaults: {type: point, mu: 0.7, f_min: 0.0, f_max: 1000.0, pyramid: inscribed}
  list:
    - {frame: lFootFront}
    - {frame: lFootBack}
    - {frame: rFootFront}
    - {frame: rFootBack}
reference:
  com:
    xy: feet_center    # Section 4.1: CoM between the feet
    height: 0.70       # Section 4.1: 0.7 m
    move: {start: 0.0, duration: 3.0, shape: min_jerk}
  contact_ramps:
    - {frames: all, start: 0.0, duration: 2.0, from: 0.0, to: 1.0}  # reference: 2 s cap ramp when standing up
