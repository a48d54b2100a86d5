# Shared test utilities. alloc_counter is an OBJECT library so that its malloc
# definitions always land in the test executable (and so interpose glibc's).
add_library(pb_test_alloc_counter OBJECT alloc_counter.cpp)
target_include_directories(pb_test_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
