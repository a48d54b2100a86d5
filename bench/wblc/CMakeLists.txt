# bench_wblc (Google Benchmark) and the wblc_record_qps tool; both drive the
# Draco2 stand-up closed loop directly (pb_host scenario + pb_world_sim + pb_wblc).
add_executable(bench_wblc bench_wblc.cpp)
target_link_libraries(bench_wblc PRIVATE pb_wblc pb_host benchmark::benchmark)
target_compile_definitions(bench_wblc PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_wblc PRIVATE ${PROJECT_SOURCE_DIR}/test/common)  # header-only test helpers

add_executable(wblc_record_qps record_qps.cpp)
target_link_libraries(wblc_record_qps PRIVATE pb_wblc pb_host)

# bench_walk: Valkyrie walking tick and real-time factor, both WBLC plugins (docs/benchmarks.md "Walking").
add_executable(bench_walk bench_walk.cpp)
target_link_libraries(bench_walk PRIVATE pb_wblc wblc_adaptive_core pb_host benchmark::benchmark)
target_compile_definitions(bench_walk PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
