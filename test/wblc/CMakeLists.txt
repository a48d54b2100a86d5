# WBLC core tests (unit, Draco2 tick identities, no-allocation) and the
# closed-loop scenario tests through the real host.
if(NOT TARGET pb_wblc)
  return()
endif()

add_executable(test_wblc
  test_contact_wrench_cone.cpp
  test_pseudo_inverse.cpp
  test_config.cpp
  test_kinematic_wbc.cpp
  test_wblc_draco.cpp)
target_link_libraries(test_wblc PRIVATE pb_wblc GTest::gtest_main)
target_compile_definitions(test_wblc PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_wblc DISCOVERY_TIMEOUT 60)

# Separate binary: it replaces the global operator new.
add_executable(test_wblc_alloc test_wblc_alloc.cpp)
target_link_libraries(test_wblc_alloc PRIVATE pb_wblc GTest::gtest_main)
target_compile_definitions(test_wblc_alloc PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_wblc_alloc DISCOVERY_TIMEOUT 60)
