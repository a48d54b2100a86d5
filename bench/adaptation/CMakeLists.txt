# bench_adaptation: the adaptive tick on Draco2 (docs/adaptation.md, "Timing").
add_executable(bench_adaptation bench_adaptation.cpp)
target_link_libraries(bench_adaptation PRIVATE wblc_adaptive_core pb_adaptation yaml-cpp benchmark::benchmark)
target_compile_definitions(bench_adaptation PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_adaptation PRIVATE ${PROJECT_SOURCE_DIR}/test/wblc)  # the Draco2 stand pose of the WBLC tests
