# The strict configuration reader of the SDK (pushbench/sdk/config.hpp), alone.
pb_add_test(test_config_reader SOURCES test_config_reader.cpp LIBS pushbench_abi yaml-cpp)
