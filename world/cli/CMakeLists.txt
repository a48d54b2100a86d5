# The `pushbench` executable (docs/cli.md), written to the top of the build
# tree so that `build/pushbench run ...` works as the README says. One file
# per subcommand (cmd_*.cpp), registered in main.cpp.
find_package(CLI11 REQUIRED)

# `pushbench model inspect` on its own, so the model tests can drive it in-process.
add_library(pb_model_inspect STATIC model_inspect.cpp)
target_include_directories(pb_model_inspect PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pb_model_inspect PUBLIC pb_model CLI11::CLI11)

add_executable(pushbench
  main.cpp
  options.cpp
  crash_report.cpp
  cmd_run.cpp
  cmd_compare.cpp
  cmd_sweep.cpp
  cmd_list.cpp
  cmd_model.cpp)
target_link_libraries(pushbench PRIVATE pb_host pb_model_inspect CLI11::CLI11)
target_compile_definitions(pushbench PRIVATE PUSHBENCH_VERSION="${PROJECT_VERSION}")
set_target_properties(pushbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The plugins are what the host runs: build them with it.
add_dependencies(pushbench joint_pd wblc_fixed wblc_adaptive)
install(TARGETS pushbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT host)
