# test_world: the ODE world (world/sim) against hand-derived references.
add_executable(test_world
  test_urdf_validation.cpp
  test_dynamics.cpp
  test_contact.cpp
  test_no_alloc.cpp)
target_link_libraries(test_world PRIVATE pb_test_alloc_counter pb_world_sim PkgConfig::ODE GTest::gtest_main)
set_target_properties(test_world PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(test_world PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_world DISCOVERY_TIMEOUT 60)

# Oracle: the world's dynamics against DART 6.12 (tests only; libdart-dev, libdart-utils-urdf-dev).
if(PUSHBENCH_ORACLE_TESTS)
  find_package(DART 6.12 CONFIG QUIET COMPONENTS utils-urdf)
  if(DART_FOUND)
    add_executable(test_world_dart test_world_dart.cpp)
    target_link_libraries(test_world_dart PRIVATE pb_world_sim dart dart-utils-urdf GTest::gtest_main)
    target_compile_definitions(test_world_dart PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(test_world_dart DISCOVERY_TIMEOUT 60)
  else()
    message(STATUS "test/world: DART 6.12 not found, oracle test skipped")
  endif()
endif()
