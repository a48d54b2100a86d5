# test_locomotion: pb_locomotion (footsteps, DCM plan, CoM reference, swing
# feet, contact transitions, the walking state machine and its allocation-free tick).
# malloc and friends are interposed by test/common/alloc_counter.cpp: export them.
pb_add_test(test_locomotion
  SOURCES test_config.cpp test_footsteps.cpp test_dcm.cpp test_swing.cpp test_transitions.cpp test_generator.cpp
          test_telemetry.cpp
  LIBS pb_test_alloc_counter pb_locomotion yaml-cpp EXPORTS DISCOVERY_TIMEOUT 30)

# The LIP push bound (pb_lip_bound, GLPK): closed-form cases.
pb_add_test(test_lip_bound SOURCES test_lip_bound.cpp LIBS pb_lip_bound DISCOVERY_TIMEOUT 30)
