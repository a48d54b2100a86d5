# Study (a) of docs/tune.md: the fixed-gain WBLC's QP gains K_p^h, K_d^h of eq. (5)
# and the joint PD of eq. (2), Draco2 standing in the paper configuration, tuned
# on 30 seeded random Torso pushes (5-60 N, any horizontal direction, 0.2-1.0 s)
# for survival and IAE (eq. 36), judged against the untuned controller on 100
# other pushes (another seed). The budgets are those the study of docs/results.md
# "Tuned baselines" ran on the shared 2-core machine (scripts/results_tuned).
#   pushbench tune scenarios/tunes/draco2_fixed_gains.yaml -j 2
# Cost: 20 evaluations x 30 runs = 600 runs, then 2 x 30 + 2 x 100 = 260 runs of
# the comparisons (none with --no-final); 13 s simulated per run (less after a
# fall), 0.8-1.8 s of wall time per run at -j 2 on the shared 2-core machine
# (docs/tune.md "Cost").
description: Draco2 stand (paper configuration), fixed-gain WBLC gains tuned on random Torso pushes
campaign: ../campaigns/draco2_random_pushes.yaml
controller: fixed
parameters:
  - {key: controller.qp.kp_h, bounds: [30, 1500], scale: log, initial: 150}
  - {key: controller.qp.kd_h, bounds: [1, 100], scale: log, initial: 10}
  - {key: controller.joint_pd.kp, bounds: [20, 1000], scale: log, initial: 100}
  - {key: controller.joint_pd.kd.default, bounds: [2, 100], scale: log, initial: 20}
objective: {survival: 1, mean_iae: 1}
algorithm: {name: bobyqa, seed: 1}
budget: 20
training: {samples: 30, seed: 1}
heldout: {samples: 100, seed: 2}
