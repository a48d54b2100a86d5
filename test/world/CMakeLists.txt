# test_world: the ODE world (world/sim) against hand-derived references.
add_executable(test_world
  test_urdf_validation.cpp
  test_dynamics.cpp
  test_contact.cpp
  test_no_alloc.cpp)
target_link_libraries(test_world PRIVATE pb_world_sim PkgConfig::ODE GTest::gtest_main)
target_compile_definitions(test_world PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_world DISCOVERY_TIMEOUT 60)
