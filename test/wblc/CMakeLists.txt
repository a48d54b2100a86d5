# WBLC core tests (unit, Draco2 tick identities, no-allocation) and the
# closed-loop scenario tests through the real host.

add_executable(test_wblc
  test_contact_wrench_cone.cpp
  test_pseudo_inverse.cpp
  test_config.cpp
  test_kinematic_wbc.cpp
  test_tasks.cpp
  test_wblc_draco.cpp)
target_link_libraries(test_wblc PRIVATE pb_wblc GTest::gtest_main)
target_compile_definitions(test_wblc PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_wblc PRIVATE ${PROJECT_SOURCE_DIR}/test/common)
gtest_discover_tests(test_wblc DISCOVERY_TIMEOUT 60)

# Separate binary: it replaces the global operator new.
add_executable(test_wblc_alloc test_wblc_alloc.cpp)
target_link_libraries(test_wblc_alloc PRIVATE pb_test_alloc_counter pb_wblc wblc_adaptive_core pb_host GTest::gtest_main)
target_include_directories(test_wblc_alloc PRIVATE ${PROJECT_SOURCE_DIR}/bench/wblc)
set_target_properties(test_wblc_alloc PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(test_wblc_alloc PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_wblc_alloc DISCOVERY_TIMEOUT 60)

# Closed loop through the real host: needs the pushbench CLI and the plugin.
if(TARGET pushbench AND TARGET wblc_fixed)
  add_executable(test_wblc_closed_loop test_wblc_closed_loop.cpp)
  target_link_libraries(test_wblc_closed_loop PRIVATE GTest::gtest_main)
  target_compile_definitions(test_wblc_closed_loop PRIVATE
    PB_PUSHBENCH_EXE="$<TARGET_FILE:pushbench>"
    PB_WBLC_FIXED_SO="$<TARGET_FILE:wblc_fixed>"
    PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PB_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
  add_dependencies(test_wblc_closed_loop pushbench wblc_fixed)
  if(TARGET wblc_adaptive)
    target_compile_definitions(test_wblc_closed_loop PRIVATE PB_WBLC_ADAPTIVE_SO="$<TARGET_FILE:wblc_adaptive>")
    add_dependencies(test_wblc_closed_loop wblc_adaptive)
  endif()
  gtest_discover_tests(test_wblc_closed_loop DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 170 LABELS closed_loop)
endif()

# Valkyrie walks valkyrie_walk.yaml with both plugins, with the default CoM restart and with the
# corrected measured-DCM one (11.2 s simulated each; 36-60 s of wall time each on a loaded 2-core machine).
if(TARGET pushbench AND TARGET wblc_fixed)
  add_executable(test_walk_closed_loop test_walk_closed_loop.cpp)
  target_link_libraries(test_walk_closed_loop PRIVATE pb_wblc pb_locomotion pb_model pb_host_core pb_test_common GTest::gtest_main)
  target_compile_definitions(test_walk_closed_loop PRIVATE
    PB_PUSHBENCH_EXE="$<TARGET_FILE:pushbench>"
    PB_WBLC_FIXED_SO="$<TARGET_FILE:wblc_fixed>"
    PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PB_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
  add_dependencies(test_walk_closed_loop pushbench wblc_fixed)
  if(TARGET wblc_adaptive)
    target_compile_definitions(test_walk_closed_loop PRIVATE PB_WBLC_ADAPTIVE_SO="$<TARGET_FILE:wblc_adaptive>")
    add_dependencies(test_walk_closed_loop wblc_adaptive)
  endif()
  gtest_discover_tests(test_walk_closed_loop DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 170 LABELS closed_loop)
endif()
