# `paper` configuration of wblc_adaptive for Draco2: wblc.yaml beside this file
# plus the gain adaptation of Lee et al. 2021, Section 3 (Algorithm 1). The
# paper's figures where it prints them (the Condition 3 bounds, Section 4.1);
# the authors' public implementation (github.com/junhyeokahn/PnC, AWBC) where the
# paper is silent. docs/adaptation.md documents each key.
base: wblc.yaml
adaptation:
  disturbance_frame: Torso        # r_t of eq. (17): the pelvis, where Section 4.1 pushes
  disturbance_offset: [0, 0, 0]
  eta: auto                       # eta^f = 2 / dt in (20): reference (the paper gives no figure)
  xi: 200                         # xi^f of (20), K_d^f = xi dt K_p^f: reference figure (paper silent)
  wn_squared: auto                # (W_n^d)^2 = k^_p per joint in (35): reference (paper silent)
  damping_ratio: 1.5              # zeta^d of (35): reference's 3 sqrt(.) rule (paper silent)
  eps_p_bounds: [-100, 350]       # Condition 3: the paper's Draco bounds (Section 4.1)
  eps_d_bounds: [-10, 60]         # Condition 3: the paper's Draco bounds (Section 4.1)
  clamp_inside_sqrt: true         # the clamped eps_p enters (35)'s square root: reference (paper silent on the order)
  zero_eps_d_joints: [lAnkle, rAnkle]  # reference: no damping adaptation at the near-limp ankles
  sigma_a: false                  # reference M^-1 J_t^T in (28); the printed Sigma_a = S^T S gives Z = 0 for a pelvis push
  z_terms: on
  gate_condition1: true           # Algorithm 1: adapt only if Conditions 1 and 2 hold
  gate_condition2: true
  estimate_filter_window: 0.03    # [s] displayed estimate only, reference 30 ms
  z_filter_window: 0.0
