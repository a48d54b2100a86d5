# Host side: the ODE world, scenarios, plugin loading, logging and the CLI.
foreach(sub sim host cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
