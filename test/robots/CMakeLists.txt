# Robot-model checks: the URDFs in robots/ parsed with urdfdom and checked against the
# documented figures (docs/robots.md) with an independent FK; pb_model is compared with
# that FK when it is part of the build.
add_executable(test_robots
  robot_checks.cpp
  test_urdf_common.cpp
  test_geometry_checks.cpp
  test_draco2.cpp
  test_valkyrie.cpp)
target_link_libraries(test_robots PRIVATE
  GTest::gtest_main Eigen3::Eigen PkgConfig::URDFDOM PkgConfig::TINYXML)
target_compile_definitions(test_robots PRIVATE PUSHBENCH_SOURCE_DIR="${pushbench_SOURCE_DIR}")
if(TARGET pb_model)
  target_link_libraries(test_robots PRIVATE pb_model)
  target_compile_definitions(test_robots PRIVATE PUSHBENCH_HAVE_PB_MODEL=1)
endif()
gtest_discover_tests(test_robots)
