# test_adaptive: pb_adaptation maths (and, once built, the wblc_adaptive plugin).
add_executable(test_adaptive test_adaptation.cpp test_invariance.cpp)
target_link_libraries(test_adaptive PRIVATE pb_test_alloc_counter pb_adaptation pb_model yaml-cpp GTest::gtest_main)
target_compile_definitions(test_adaptive PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# malloc and friends are interposed by test/common/alloc_counter.cpp: export them.
set_target_properties(test_adaptive PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(test_adaptive DISCOVERY_TIMEOUT 30)

# The plugin beside wblc_fixed in one process, in a short Draco2 world run.
if(TARGET wblc_adaptive AND TARGET wblc_fixed AND TARGET pb_world_sim)
  add_executable(test_adaptive_plugin test_adaptive_plugin.cpp)
  target_link_libraries(test_adaptive_plugin PRIVATE pb_test_alloc_counter pb_world_sim pb_adaptation pb_model pushbench_abi yaml-cpp GTest::gtest_main ${CMAKE_DL_LIBS})
  target_compile_definitions(test_adaptive_plugin PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             PUSHBENCH_PLUGIN_DIR="${PUSHBENCH_PLUGIN_DIR}")
  set_target_properties(test_adaptive_plugin PROPERTIES ENABLE_EXPORTS ON)
  add_dependencies(test_adaptive_plugin wblc_adaptive wblc_fixed)
  gtest_discover_tests(test_adaptive_plugin DISCOVERY_TIMEOUT 30)
endif()
