# wblc_adaptive for Valkyrie with the departures that make the adaptive controller walk through
# the paper's 100 N push (docs/adaptation.md, "Estimate" and "Using the estimate"): the estimate
# read from the full dynamics with the applied torques, the walking reference leaning into it
# (bounded by the stance sole in single support, docs/locomotion.md "Lean"), and no (35)
# re-tuning of the nominal damping (damping_ratio: nominal), so that without a push it tracks as
# the fixed controller does. The gain law is the paper's, as in wblc_adaptive.yaml.
base: wblc_adaptive.yaml
adaptation:
  estimate_contacts: dynamics
  push_lean: true
  damping_ratio: nominal
