# The strict configuration reader of the SDK (pushbench/sdk/config.hpp), alone.
add_executable(test_config_reader test_config_reader.cpp)
target_link_libraries(test_config_reader PRIVATE pushbench_abi yaml-cpp GTest::gtest_main)
gtest_discover_tests(test_config_reader DISCOVERY_MODE PRE_TEST)
