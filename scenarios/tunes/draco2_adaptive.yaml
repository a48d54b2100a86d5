# Study (b) of docs/tune.md: the adaptive WBLC's own figures (eta^f and xi^f of
# eq. (20), zeta^d of eq. (35), the upper Condition 3 bounds on eps_p and eps_d),
# tuned the same way as draco2_fixed_gains.yaml, on the same pushes.
#   pushbench tune scenarios/tunes/draco2_adaptive.yaml -j 2
# Cost: 40 evaluations x 40 runs = 1600 runs, then 480 runs of the comparisons;
# about 20-25 minutes at -j 2 on 2 cores (docs/tune.md "Cost").
description: Draco2 stand (paper configuration), adaptive WBLC figures tuned on random Torso pushes
campaign: ../campaigns/draco2_random_pushes.yaml
controller: adaptive
parameters:
  - {key: controller.adaptation.eta, bounds: [100, 4000], scale: log, initial: 2000}
  - {key: controller.adaptation.xi, bounds: [20, 2000], scale: log, initial: 200}
  - {key: controller.adaptation.damping_ratio, bounds: [0.5, 3], initial: 1.5}
  - {key: controller.adaptation.eps_p_bounds, form: "[-100, {}]", bounds: [50, 1000], scale: log, initial: 350}
  - {key: controller.adaptation.eps_d_bounds, form: "[-10, {}]", bounds: [5, 200], scale: log, initial: 60}
objective: {survival: 1, mean_iae: 1}
algorithm: {name: bobyqa, seed: 1}
budget: 40
training: {samples: 40, seed: 1}
heldout: {samples: 200, seed: 2}
