# Robot-model checks: the URDFs in robots/ parsed with urdfdom and checked against the
# documented figures (docs/robots.md) with an independent FK; pb_model is compared with
# that FK when it is part of the build.
pb_add_test(test_robots
  SOURCES robot_checks.cpp test_urdf_common.cpp test_geometry_checks.cpp test_draco2.cpp test_valkyrie.cpp
  LIBS Eigen3::Eigen PkgConfig::URDFDOM PkgConfig::TINYXML)
if(TARGET pb_model)
  target_link_libraries(test_robots PRIVATE pb_model)
  target_compile_definitions(test_robots PRIVATE PUSHBENCH_HAVE_PB_MODEL=1)
endif()
