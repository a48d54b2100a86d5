# bench_model: pb_model timings, and DART's for the same quantities when found.
# Not run by ctest; see docs/model.md ("Speed") for the command.
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE pb_model benchmark::benchmark)
target_compile_definitions(bench_model PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(DART 6.12 CONFIG QUIET COMPONENTS utils-urdf)
if(DART_FOUND)
  target_link_libraries(bench_model PRIVATE dart dart-utils-urdf)
  target_compile_definitions(bench_model PRIVATE PUSHBENCH_BENCH_DART)
endif()
