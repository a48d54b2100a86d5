# bench_locomotion: the walking generator's per-tick query and its replans (docs/locomotion.md, "Timing").
add_executable(bench_locomotion bench_locomotion.cpp)
target_link_libraries(bench_locomotion PRIVATE pb_locomotion benchmark::benchmark)
