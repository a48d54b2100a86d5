# Scenario parsing/validation, --set overrides, disturbance shapes, metrics.
add_executable(test_scenario test_scenario.cpp test_metrics.cpp)
target_link_libraries(test_scenario PRIVATE pb_host_core GTest::gtest_main)
target_compile_definitions(test_scenario PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_scenario DISCOVERY_MODE PRE_TEST)
