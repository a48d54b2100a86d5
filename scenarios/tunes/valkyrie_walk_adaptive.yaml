# Study (b) of docs/tune.md on Valkyrie walking: the adaptive WBLC that walks
# through the paper's 100 N push (robots/valkyrie/wblc_adaptive_lean.yaml: the
# paper's gain law, the estimate from the dynamics, the reference leaning into the
# push, nominal damping), its eta^f and xi^f of eq. (20) and the upper Condition 3
# bounds on eps_p and eps_d tuned on the pushes of valkyrie_walk_fixed_gains.yaml
# (same training and held-out seeds and samples). zeta^d of eq. (35) is not tuned:
# this configuration's `damping_ratio: nominal` is what keeps the unpushed walk's
# tracking that of the fixed controller (docs/adaptation.md), and a number would
# replace it.
#   pushbench tune scenarios/tunes/valkyrie_walk_adaptive.yaml -j 2
# Cost: as valkyrie_walk_fixed_gains.yaml per evaluation: 12 x 14 = 168 runs, about 25 minutes
# at -j 2 on a shared 2-core machine (docs/tune.md "Cost"); docs/results.md "Tuned baselines"
# holds its result (scripts/results_tuned).
description: Valkyrie walk, adaptive WBLC (lean) figures tuned on random pelvis pushes during the walk
campaign:
  description: Valkyrie walk, random pelvis pushes (40-140 N, any direction, [6.5, 8.5] s)
  scenario: ../valkyrie_walk_push.yaml
  controllers:
    - plugin: wblc_adaptive
      label: lean
      set: {controller_configs.wblc_adaptive: ../robots/valkyrie/wblc_adaptive_lean.yaml}
  random:
    samples: 100
    seed: 43
    axes:
      - {key: disturbances.0.force, push: {magnitude: [40, 140], direction: [0, 360]}}
  timeout: 600
  executor: {kind: local, jobs: 2}
controller: lean
parameters:
  - {key: controller.adaptation.eta, bounds: [100, 8000], scale: log, initial: 2000}
  - {key: controller.adaptation.xi, bounds: [20, 2000], scale: log, initial: 100}
  - {key: controller.adaptation.eps_p_bounds, form: "[-100, {}]", bounds: [50, 1000], scale: log, initial: 350}
  - {key: controller.adaptation.eps_d_bounds, form: "[-10, {}]", bounds: [5, 200], scale: log, initial: 60}
objective: {survival: 1, mean_iae: 1}
algorithm: {name: bobyqa, seed: 1}
budget: 12
training: {samples: 14, seed: 1}
heldout: {samples: 40, seed: 2}
