# Scenario parsing/validation, --set overrides, disturbance shapes, metrics.
add_executable(test_scenario test_scenario.cpp test_metrics.cpp)
target_link_libraries(test_scenario PRIVATE pb_host_core GTest::gtest_main)
gtest_discover_tests(test_scenario DISCOVERY_MODE PRE_TEST)
