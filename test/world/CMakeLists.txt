# test_world: the ODE world (world/sim) against hand-derived references.
pb_add_test(test_world SOURCES test_urdf_validation.cpp test_dynamics.cpp test_contact.cpp test_no_alloc.cpp
            LIBS pb_test_alloc_counter pb_world_sim PkgConfig::ODE EXPORTS DISCOVERY_TIMEOUT 60)

# Oracle: the world's dynamics against DART 6.12 (tests only; libdart-dev, libdart-utils-urdf-dev).
if(PUSHBENCH_ORACLE_TESTS)
  find_package(DART 6.12 CONFIG QUIET COMPONENTS utils-urdf)
  if(DART_FOUND)
    pb_add_test(test_world_dart SOURCES test_world_dart.cpp LIBS pb_world_sim dart dart-utils-urdf DISCOVERY_TIMEOUT 60)
  else()
    message(STATUS "test/world: DART 6.12 not found, oracle test skipped")
  endif()
endif()
