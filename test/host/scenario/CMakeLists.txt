# Scenario parsing/validation, --set overrides, disturbance shapes.
pb_add_test(test_scenario SOURCES test_scenario.cpp LIBS pb_host_core)
