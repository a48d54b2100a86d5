# Paper 4.3.2: Valkyrie walks five steps forward (valkyrie_walk.yaml, its `base:`:
# this file sets only the description, the push and the metrics window) while a
# 100 N lateral force pushes the pelvis during [6.5, 8.5] s. With fixed gains the
# paper's robot falls, with adaptive gains it finishes the walk (docs/results.md "Walking (paper 4.3)").
#
# The push: 100 N along world -y at the pelvis origin, constant on [6.5, 8.5) s.
# World frame, because a scripted push is a force fixed in space (as the authors'
# simulation applies it: a generalized force on the base's world-y coordinate),
# not one that turns with the pelvis as it rolls and pitches. The walk heads
# along world x (the robot starts at yaw 0 and the plan keeps its heading), so
# world -y is the robot's right side through the whole walk. The paper states
# neither sign nor frame; -y is the sign of its Draco2 pushes. With the walk
# starting at 2.5 s the window covers the second right-foot swing
# ([6.775, 7.525] s) and the fourth left-foot swing until 8.5 s, the phases the
# paper describes for the fixed-gain fall.
#   pushbench compare scenarios/valkyrie_walk_push.yaml --controller wblc_fixed --controller wblc_adaptive
# Here the paper's adaptive law does not walk through it; with the estimate from the dynamics and
# the plan leaning into it (robots/valkyrie/wblc_adaptive_lean.yaml) the adaptive controller does:
#   pushbench compare scenarios/valkyrie_walk_push.yaml --controller wblc_fixed --controller wblc_adaptive \
#     --controller wblc_adaptive@lean --set lean:controller_configs.wblc_adaptive=../robots/valkyrie/wblc_adaptive_lean.yaml
base: valkyrie_walk.yaml
description: Valkyrie - five steps forward, 100 N lateral push (world -y) on the pelvis in [6.5, 8.5] s (paper 4.3.2)
disturbances:
  - {link: pelvis, point: [0, 0, 0], force: [0, -100, 0], shape: constant, start: 6.5, duration: 2.0}
metrics:
  window: [6.5, 13.0]
