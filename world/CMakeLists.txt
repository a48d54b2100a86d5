# Host side: the ODE world, scenarios, plugin loading, logging and the CLI.
# The viewer page first: the CLI compiles in where it is built.
foreach(sub viewer sim host cli)
  add_subdirectory(${sub})
endforeach()
