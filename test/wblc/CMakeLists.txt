# WBLC core tests (unit, Draco2 tick identities, no-allocation) and the
# closed-loop scenario tests through the real host.

pb_add_test(test_wblc
  SOURCES test_contact_wrench_cone.cpp test_pseudo_inverse.cpp test_config.cpp test_kinematic_wbc.cpp test_tasks.cpp
          test_wblc_draco.cpp
  LIBS pb_wblc DISCOVERY_TIMEOUT 60)

# Separate binary: it replaces the global operator new.
pb_add_test(test_wblc_alloc SOURCES test_wblc_alloc.cpp LIBS pb_test_alloc_counter pb_wblc wblc_adaptive_core pb_host
            EXPORTS DISCOVERY_TIMEOUT 60)
target_include_directories(test_wblc_alloc PRIVATE ${PROJECT_SOURCE_DIR}/bench/wblc)

# Closed loop through the real host: needs the pushbench CLI and the plugin.
if(TARGET pushbench AND TARGET wblc_fixed)
  pb_add_test(test_wblc_closed_loop SOURCES test_wblc_closed_loop.cpp DEPENDS pushbench wblc_fixed wblc_adaptive
              DEFINES PB_PUSHBENCH_EXE="$<TARGET_FILE:pushbench>" PB_WBLC_FIXED_SO="$<TARGET_FILE:wblc_fixed>"
                      PB_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs"
              DISCOVERY_TIMEOUT 60 TIMEOUT 170 PROPERTIES LABELS closed_loop)
  if(TARGET wblc_adaptive)
    target_compile_definitions(test_wblc_closed_loop PRIVATE PB_WBLC_ADAPTIVE_SO="$<TARGET_FILE:wblc_adaptive>")
  endif()
endif()

# Valkyrie walks valkyrie_walk.yaml with both plugins, with the default CoM restart and with the
# corrected measured-DCM one (11.2 s simulated each; 36-60 s of wall time each on a loaded 2-core machine).
if(TARGET pushbench AND TARGET wblc_fixed)
  pb_add_test(test_walk_closed_loop SOURCES test_walk_closed_loop.cpp LIBS pb_wblc pb_locomotion pb_model pb_host_core DEPENDS pushbench wblc_fixed wblc_adaptive
              DEFINES PB_PUSHBENCH_EXE="$<TARGET_FILE:pushbench>" PB_WBLC_FIXED_SO="$<TARGET_FILE:wblc_fixed>"
                      PB_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs"
              DISCOVERY_TIMEOUT 60 TIMEOUT 170 PROPERTIES LABELS closed_loop)
  if(TARGET wblc_adaptive)
    target_compile_definitions(test_walk_closed_loop PRIVATE PB_WBLC_ADAPTIVE_SO="$<TARGET_FILE:wblc_adaptive>")
  endif()
endif()
