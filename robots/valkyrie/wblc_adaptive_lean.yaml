# wblc_adaptive for Valkyrie with the two departures that make the adaptive controller walk
# through the paper's 100 N push (docs/adaptation.md, "Estimate" and "Using the estimate"):
# the estimate read from the full dynamics with the applied torques, and the walking reference
# leaning into it. The gain law is the paper's, as in wblc_adaptive.yaml.
base: wblc_adaptive.yaml
adaptation:
  estimate_contacts: dynamics
  push_lean: true
