# wblc_adaptive for Draco2: the fixed-gain WBLC of wblc.yaml plus the online
# gain adaptation of Lee et al. 2021, Section 3. Only the adaptation keys and
# what differs from wblc.yaml live here; docs/adaptation.md documents each key
# and the source of each default.
base: wblc.yaml
adaptation:
  disturbance_frame: Torso        # r_t: the pelvis (Draco's root link), where the pushes act
  disturbance_offset: [0, 0, 0]
  eta: auto                       # eta^f = 2 / dt (reference)
  xi: 100                         # K_d^f = xi dt K_p^f = 0.1 K_p^f at 1 kHz (reference)
  wn_squared: auto                # (W_n^d)^2 = k^_p per joint (reference), so eps_p = z_p
  damping_ratio: 1.5              # zeta^d (reference's 3 sqrt(.) rule)
  eps_p_bounds: [-100, 350]       # Condition 3, the paper's Draco values
  eps_d_bounds: [-10, 60]
  zero_eps_d_joints: [lAnkle, rAnkle]  # reference: no damping adaptation at the (nearly limp) ankles
  sigma_a: false                  # reference M^-1 J_t^T; the paper's Sigma_a = S^T S gives Z = 0 for a Torso push
  z_terms: on                     # off = the honest third configuration (only the zeta^d re-tuning)
  gate_condition1: true           # Algorithm 1: adapt only if Conditions 1 and 2 hold
  gate_condition2: true
  estimate_filter_window: 0.03    # [s] displayed estimate (est.filt.*), reference 30 ms
  z_filter_window: 0.0            # [s] moving average of z before (35); off
