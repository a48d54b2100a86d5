# The browser viewer: its JavaScript units (node's test runner) and the page
# in headless Chromium on real runs (skipped, exit 77, when Chromium is
# missing; PUSHBENCH_REQUIRE_CHROMIUM=1 in the environment makes that a failure).
find_program(PUSHBENCH_NODE node)
if(NOT PUSHBENCH_NODE)
  message(STATUS "viewer tests: node not found, not registered")
  return()
endif()
add_test(NAME viewer_js_unit
  COMMAND ${PUSHBENCH_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/unit/)
set_tests_properties(viewer_js_unit PROPERTIES TIMEOUT 60)

if(TARGET pb_viewer AND TARGET pushbench)
  add_test(NAME viewer_chromium
    COMMAND ${PUSHBENCH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/view_chromium.test.mjs)
  set_tests_properties(viewer_chromium PROPERTIES
    TIMEOUT 300
    SKIP_RETURN_CODE 77
    ENVIRONMENT "PB_PUSHBENCH=$<TARGET_FILE:pushbench>;PB_SOURCE_DIR=${PROJECT_SOURCE_DIR};PB_OUT_DIR=${CMAKE_BINARY_DIR}/test-output/viewer")
endif()
