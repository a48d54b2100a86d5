# Host side: the ODE world, scenarios, plugin loading, logging and the CLI.
foreach(sub sim host cli)
  add_subdirectory(${sub})
endforeach()
