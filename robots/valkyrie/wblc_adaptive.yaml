# wblc_adaptive for Valkyrie: the fixed-gain WBLC of wblc.yaml plus the online
# gain adaptation of Lee et al. 2021, Section 3. Only what differs from the
# adaptation defaults lives here; docs/adaptation.md documents each key.
base: wblc.yaml
adaptation:
  disturbance_frame: pelvis       # r_t: the root link, where the paper's walking push acts (4.3.2)
  # No damping adaptation at the ankles, as the reference does for Draco's: with
  # (35)'s zeta^d re-tuning a swing ankle (joint kd 4 / 8 while walking) gets
  # k_d^h ~ 43 instead of 10, and the walk falls in the second swing (docs/locomotion.md).
  zero_eps_d_joints: [leftAnklePitch, leftAnkleRoll, rightAnklePitch, rightAnkleRoll]
