# pb_model tests (docs/model.md lists what each checks and its tolerance).
pb_add_test(test_model_identities SOURCES test_model_identities.cpp LIBS pb_model)

pb_add_test(test_model_urdf SOURCES test_model_urdf.cpp LIBS pb_model)

pb_add_test(test_model_noalloc SOURCES test_model_noalloc.cpp LIBS pb_test_alloc_counter pb_model EXPORTS)

pb_add_test(test_model_inspect SOURCES test_model_inspect.cpp LIBS pb_model_inspect yaml-cpp)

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
    pb_add_test(test_model_dart SOURCES test_model_dart.cpp LIBS pb_model dart dart-utils-urdf)
  else()
    message(STATUS "pb_model: DART 6.12 not found, oracle tests skipped")
  endif()
endif()

# Cross-check with the simulated robot, when world/sim is part of the build.
if(TARGET pb_world_sim)
  pb_add_test(test_model_vs_world SOURCES test_model_vs_world.cpp LIBS pb_model pb_world_sim)
endif()
