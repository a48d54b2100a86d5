# Draco2 standing (paper 4.1.1 set-up: released at 6 s, CoM to 0.70 m over [6, 9] s),
# one push on the Torso per run with a seeded random magnitude, horizontal
# direction, start and duration; the fixed-gain WBLC against the adaptive one
# on the same 500 pushes (docs/campaigns.md, results in docs/results.md "Robustness").
description: Draco2 stand, 500 random Torso pushes (5-60 N, any horizontal direction, 0.2-1.0 s), fixed vs adaptive
scenario: ../draco2_push_stand.yaml
set:
  duration: 13.0              # the push ends by 11.5 s; 1.5 s to fall or recover
  metrics.window: [10.0, 13.0]
controllers:
  - {plugin: wblc_fixed, label: fixed}
  - {plugin: wblc_adaptive, label: adaptive}
random:
  samples: 500
  seed: 2021
  axes:
    - {key: disturbances.0.force, push: {magnitude: [5, 60], direction: [0, 360]}}
    - {key: disturbances.0.start, uniform: [10.0, 10.5]}
    - {key: disturbances.0.duration, uniform: [0.2, 1.0]}
timeout: 300
keep: summary
executor: {kind: local, jobs: 2}
