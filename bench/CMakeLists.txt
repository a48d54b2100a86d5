# Google Benchmark targets (not run by ctest). See docs/benchmarks.md.
foreach(sub model qp wblc adaptation locomotion)
  add_subdirectory(${sub})
endforeach()
