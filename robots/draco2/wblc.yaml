# WBLC (fixed gains) for Draco2. Every key is documented in docs/wblc.md.
# Reference figures: the authors' Draco configuration (docs/wblc.md).
joint_pd:
  # eq. (2) form: plain = tau_ff + Kp e + Kd edot (what the reference simulator ran);
  # mass_weighted = tau_ff + S M (Kp e + Kd edot) (the paper's printed form).
  form: plain
  kp: 100
  kd: {default: 20, lAnkle: 1, rAnkle: 1}
qp:
  solver: goldfarb_idnani
  kp_h: 150            # K_p^h of eq. (5)
  kd_h: 10             # K_d^h of eq. (5)
  # Cost weights: the reference implementation's defaults (W_qdd 100, W_F 0.1,
  # W_xc 1000) with its Draco normal-force weight 0.001. Its Draco set (10 / 1.0 /
  # 100) prices tangential force 100x higher relative to dqdd: the QP then cancels
  # most commanded lateral CoM acceleration, and the CoM sinusoid of draco2_swing
  # is tracked at 43 mm RMS (2.2x amplitude, ~90 deg lag) instead of 2 mm. docs/wblc.md.
  w_qddot: 100         # W_qdd
  w_force: 0.1         # W_F tangential components
  w_force_normal: 0.001  # W_F normal component
  w_contact_acc: 1000  # W_xc
  torque_limits: true  # |tau| <= URDF effort limit inside the QP
ik:
  pinv_threshold: 1.0e-3   # singular values <= this are zeroed (the authors' reference WBC)
  # Task-space PD (tasks[].kp/kd) added to eq. (4)'s reference acceleration: a
  # departure from the paper that stiffens the stand ~10x (docs/wblc.md).
  task_feedback: true
tasks:                 # hierarchy, highest priority first (after the contact null space)
  - {name: com, type: com, kp: 100, kd: 20}                  # critically damped, w_n = 10 rad/s
  - {name: torso, type: base_orientation, kp: 100, kd: 20}   # target: orientation at reset
  - {name: posture, type: joint_posture, kp: 100, kd: 20}    # target: joints at reset
contacts:
  defaults: {type: point, mu: 0.7, f_min: 0.0, f_max: 1000.0, pyramid: inscribed}
  list:
    - {frame: lFootFront}
    - {frame: lFootBack}
    - {frame: rFootFront}
    - {frame: rFootBack}
reference:
  com:
    xy: feet_center    # centre of the four contact points at the move start
    height: 0.70       # above the mean contact-point height (paper: 0.7 m)
    move: {start: 0.0, duration: 3.0, shape: min_jerk}
  contact_ramps:
    - {frames: all, start: 0.0, duration: 2.0, from: 0.0, to: 1.0}  # reference: 2 s cap ramp when standing up
