# Study (b) of docs/tune.md: the adaptive WBLC's own figures (eta^f and xi^f of
# eq. (20), zeta^d of eq. (35), the upper Condition 3 bounds on eps_p and eps_d),
# tuned the same way as draco2_fixed_gains.yaml, on the same pushes.
#   pushbench tune scenarios/tunes/draco2_adaptive.yaml -j 2
# eta^f's upper bound is 4 x the untuned 2 / dt, so that the untuned value is the
# first evaluation (BOBYQA moves a start nearer a bound than its first step inside).
# Cost: 20 evaluations x 30 runs = 600 runs, then 260 runs of the comparisons
# (docs/tune.md "Cost").
description: Draco2 stand (paper configuration), adaptive WBLC figures tuned on random Torso pushes
campaign: ../campaigns/draco2_random_pushes.yaml
controller: adaptive
parameters:
  - {key: controller.adaptation.eta, bounds: [100, 8000], scale: log, initial: 2000}
  - {key: controller.adaptation.xi, bounds: [20, 2000], scale: log, initial: 200}
  - {key: controller.adaptation.damping_ratio, bounds: [0.5, 3], initial: 1.5}
  - {key: controller.adaptation.eps_p_bounds, form: "[-100, {}]", bounds: [50, 1000], scale: log, initial: 350}
  - {key: controller.adaptation.eps_d_bounds, form: "[-10, {}]", bounds: [5, 200], scale: log, initial: 60}
objective: {survival: 1, mean_iae: 1}
algorithm: {name: bobyqa, seed: 1}
budget: 20
training: {samples: 30, seed: 1}
heldout: {samples: 100, seed: 2}
