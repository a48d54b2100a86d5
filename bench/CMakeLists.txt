# Google Benchmark targets (not run by ctest). See docs/benchmarks.md.
foreach(sub model qp wblc adaptation locomotion)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
