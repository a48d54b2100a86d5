# test_adaptive: pb_adaptation maths (and, once built, the wblc_adaptive plugin).
if(NOT TARGET pb_adaptation)
  return()
endif()
add_executable(test_adaptive test_adaptation.cpp alloc_counter.cpp)
target_link_libraries(test_adaptive PRIVATE pb_adaptation pb_model yaml-cpp GTest::gtest_main)
target_compile_definitions(test_adaptive PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# malloc/calloc/realloc are interposed by alloc_counter.cpp: export them.
set_target_properties(test_adaptive PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(test_adaptive DISCOVERY_TIMEOUT 30)
