# bench_adaptation: the adaptive tick on Draco2 (docs/adaptation.md, "Timing").
add_executable(bench_adaptation bench_adaptation.cpp)
target_link_libraries(bench_adaptation PRIVATE wblc_adaptive_core pb_adaptation yaml-cpp benchmark::benchmark)
target_compile_definitions(bench_adaptation PRIVATE PUSHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
