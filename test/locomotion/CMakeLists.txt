# test_locomotion: pb_locomotion (footsteps, DCM plan, CoM reference, swing
# feet, contact transitions, the walking state machine and its allocation-free tick).
add_executable(test_locomotion
  test_config.cpp
  test_footsteps.cpp
  test_dcm.cpp
  test_swing.cpp
  test_transitions.cpp
  test_generator.cpp
  test_telemetry.cpp)
target_link_libraries(test_locomotion PRIVATE pb_test_alloc_counter pb_locomotion yaml-cpp GTest::gtest_main)
# malloc and friends are interposed by test/common/alloc_counter.cpp: export them.
set_target_properties(test_locomotion PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(test_locomotion DISCOVERY_TIMEOUT 30)

# The LIP push bound (pb_lip_bound, GLPK): closed-form cases.
add_executable(test_lip_bound test_lip_bound.cpp)
target_link_libraries(test_lip_bound PRIVATE pb_lip_bound GTest::gtest_main)
gtest_discover_tests(test_lip_bound DISCOVERY_TIMEOUT 30)
