# The host's tests, one folder per layer of world/host (docs/architecture.md "Host layers").
foreach(layer scenario record run batch report tune)
  add_subdirectory(${layer})
endforeach()
