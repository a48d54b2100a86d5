# The threshold search is pure (pb_host_core): synthetic outcome functions.
add_executable(test_threshold test_threshold.cpp)
target_link_libraries(test_threshold PRIVATE pb_host_core GTest::gtest_main)
gtest_discover_tests(test_threshold DISCOVERY_MODE PRE_TEST)

# The walking metrics on synthetic walks (pb_host_core only).
add_executable(test_walking_metrics test_walking_metrics.cpp)
target_link_libraries(test_walking_metrics PRIVATE pb_host_core GTest::gtest_main)
gtest_discover_tests(test_walking_metrics DISCOVERY_MODE PRE_TEST)

# The walking metrics in closed loop: valkyrie_walk under wblc_fixed against its own log.
if(TARGET wblc_fixed)
  add_executable(test_walking_run test_walking_run.cpp)
  target_link_libraries(test_walking_run PRIVATE pb_host GTest::gtest_main)
  target_compile_definitions(test_walking_run PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_walking_run wblc_fixed)
  gtest_discover_tests(test_walking_run DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 180)
endif()

# The trajectory export of `pushbench view` and the SVG writer need only pb_host_core.
add_executable(test_trajectory test_trajectory.cpp test_svg_plot.cpp)
target_link_libraries(test_trajectory PRIVATE pb_host_core GTest::gtest_main)
gtest_discover_tests(test_trajectory DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 60)

# Runs of the Draco2 scenarios through the whole host: hang/fall outcomes,
# determinism, fall detection reasons, controller failures and crashes.
add_executable(test_host test_host.cpp)
target_link_libraries(test_host PRIVATE pb_host GTest::gtest_main)
target_compile_definitions(test_host PRIVATE
  PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PB_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins"
  PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
add_dependencies(test_host pushbench joint_pd)
if(TARGET pb_test_plugins)
  add_dependencies(test_host pb_test_plugins)
endif()
gtest_discover_tests(test_host DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

# The examples shown by `--help` and docs/cli.md, run (short) through the executable.
add_executable(test_cli_examples test_cli_examples.cpp)
target_link_libraries(test_cli_examples PRIVATE GTest::gtest_main)
target_compile_definitions(test_cli_examples PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
add_dependencies(test_cli_examples pushbench)
gtest_discover_tests(test_cli_examples DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)
