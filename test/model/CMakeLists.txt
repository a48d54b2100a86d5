# pb_model tests (docs/model.md lists what each checks and its tolerance).
add_executable(test_model_identities test_model_identities.cpp)
target_link_libraries(test_model_identities PRIVATE pb_model GTest::gtest_main)
target_compile_definitions(test_model_identities PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_model_identities)

add_executable(test_model_urdf test_model_urdf.cpp)
target_link_libraries(test_model_urdf PRIVATE pb_model GTest::gtest_main)
gtest_discover_tests(test_model_urdf)

add_executable(test_model_noalloc test_model_noalloc.cpp)
target_link_libraries(test_model_noalloc PRIVATE pb_test_alloc_counter pb_model GTest::gtest_main)
set_target_properties(test_model_noalloc PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(test_model_noalloc PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_model_noalloc)

add_executable(test_model_inspect test_model_inspect.cpp)
target_link_libraries(test_model_inspect PRIVATE pb_model_inspect yaml-cpp GTest::gtest_main)
gtest_discover_tests(test_model_inspect)

# The same function behind a tiny driver, run as a process: exit code 2 on bad input.
add_executable(model_inspect_driver model_inspect_main.cpp)
target_link_libraries(model_inspect_driver PRIVATE pb_model_inspect)
add_test(NAME model_inspect_bad_input_exit_2
  COMMAND sh -c "$<TARGET_FILE:model_inspect_driver> /nonexistent.urdf; test $? -eq 2")
add_test(NAME model_inspect_help COMMAND model_inspect_driver --help)
set_tests_properties(model_inspect_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: pushbench model inspect")

# Oracle: DART 6.12, only for tests (libdart-dev, libdart-utils-urdf-dev).
if(PUSHBENCH_ORACLE_TESTS)
  find_package(DART 6.12 CONFIG QUIET COMPONENTS utils-urdf)
  if(DART_FOUND)
    add_executable(test_model_dart test_model_dart.cpp)
    target_link_libraries(test_model_dart PRIVATE pb_model dart dart-utils-urdf GTest::gtest_main)
    target_compile_definitions(test_model_dart PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(test_model_dart)
  else()
    message(STATUS "pb_model: DART 6.12 not found, oracle tests skipped")
  endif()
endif()

# Cross-check with the simulated robot, when world/sim is part of the build.
if(TARGET pb_world_sim)
  add_executable(test_model_vs_world test_model_vs_world.cpp)
  target_link_libraries(test_model_vs_world PRIVATE pb_model pb_world_sim GTest::gtest_main)
  target_compile_definitions(test_model_vs_world PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_model_vs_world)
endif()
