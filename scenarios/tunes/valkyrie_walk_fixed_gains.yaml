# Study (a) of docs/tune.md on Valkyrie walking: the fixed-gain WBLC's QP gains
# K_p^h, K_d^h of eq. (5) and the joint PD of eq. (2) (default kd; the forearm and
# ankle exceptions of robots/valkyrie/wblc.yaml stay), tuned on 14 seeded random
# pelvis pushes during the walk (40-140 N, any horizontal direction, 2 s from
# 6.5 s, as valkyrie_walk_push.yaml) for survival and IAE, judged on 40 others.
# The budgets are those the study of docs/results.md "Tuned baselines" ran.
#   pushbench tune scenarios/tunes/valkyrie_walk_fixed_gains.yaml -j 2
# Cost: 14 evaluations x 14 runs = 196 runs, then 2 x 14 + 2 x 40 = 108 runs
# of the comparisons, 13 s simulated each (docs/tune.md "Cost"). Survival here is
# the run's `completed`; the walking checks (placement, slip) are not in the cost.
description: Valkyrie walk, fixed-gain WBLC gains tuned on random pelvis pushes during the walk
campaign:
  description: Valkyrie walk, random pelvis pushes (40-140 N, any direction, [6.5, 8.5] s)
  scenario: ../valkyrie_walk_push.yaml
  controllers:
    - {plugin: wblc_fixed, label: fixed}
  random:
    samples: 100
    seed: 43
    axes:
      - {key: disturbances.0.force, push: {magnitude: [40, 140], direction: [0, 360]}}
  timeout: 600
  executor: {kind: local, jobs: 2}
controller: fixed
parameters:
  - {key: controller.qp.kp_h, bounds: [30, 1500], scale: log, initial: 150}
  - {key: controller.qp.kd_h, bounds: [1, 100], scale: log, initial: 10}
  - {key: controller.joint_pd.kp, bounds: [20, 1000], scale: log, initial: 100}
  - {key: controller.joint_pd.kd.default, bounds: [2, 100], scale: log, initial: 20}
objective: {survival: 1, mean_iae: 1}
algorithm: {name: bobyqa, seed: 1}
budget: 14
training: {samples: 14, seed: 1}
heldout: {samples: 40, seed: 2}
