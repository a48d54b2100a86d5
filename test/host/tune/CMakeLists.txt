# `pushbench tune`: its file, the scaling, the NLopt driver and resume through a stub
# evaluator, and one small real tune through the executable.
pb_add_test(test_tune SOURCES test_tune.cpp LIBS pb_host DEPENDS pushbench joint_pd TIMEOUT 120)
