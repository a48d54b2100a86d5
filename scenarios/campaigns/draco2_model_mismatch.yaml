# Draco2 standing, the world's robot differing from the controller's model:
# torso mass -20 % / +20 %, torso CoM shifted -2 cm / +2 cm forward, ground
# friction 0.4 / 1.0 (every combination), each pushed laterally with 30 N for
# 0.5 s; fixed vs adaptive on the same worlds (docs/results.md "Robustness").
description: Draco2 stand under model mismatch (Torso mass +-20 %, Torso CoM +-2 cm, friction 0.4-1.0), 30 N 0.5 s lateral push
scenario: ../draco2_push_stand.yaml
set:
  duration: 12.0
  metrics.window: [10.0, 12.0]
  disturbances.0.force: [0, -30, 0]
  disturbances.0.duration: 0.5
controllers:
  - {plugin: wblc_fixed, label: fixed}
  - {plugin: wblc_adaptive, label: adaptive}
grid:
  - {key: model_mismatch.links.Torso.mass_scale, values: [0.8, 1.2]}
  - {key: model_mismatch.links.Torso.com_offset, values: [[-0.02, 0, 0], [0.02, 0, 0]]}
  - {key: physics.friction, values: [0.4, 1.0]}
magnitude: model_mismatch.links.Torso.mass_scale
timeout: 300
executor: {kind: local, jobs: 2}
