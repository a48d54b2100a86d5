# wblc_adaptive for Valkyrie with the two departures that make the adaptive controller walk
# through the paper's 100 N push (docs/adaptation.md, "Estimate" and "Using the estimate"):
# the estimate read from the full dynamics with the applied torques (estimate_contacts:
# dynamics) and the walking reference leaning into it (push_lean). The gain law is the
# paper's, as in wblc_adaptive.yaml; only these two keys differ from it.
base: wblc.yaml
adaptation:
  disturbance_frame: pelvis
  zero_eps_d_joints: [leftAnklePitch, leftAnkleRoll, rightAnklePitch, rightAnkleRoll]
  estimate_contacts: dynamics
  push_lean: true
