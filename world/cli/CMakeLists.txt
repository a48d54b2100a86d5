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
  cmd_model.cpp
  cmd_threshold.cpp
  cmd_export.cpp
  cmd_view.cpp
  cmd_campaign.cpp
  cmd_bound.cpp
  cmd_tune.cpp)
# `pushbench bound` reads the walking and contacts sections with the WBLC's parser.
target_link_libraries(pushbench PRIVATE pb_host pb_model_inspect pb_lip_bound pb_wblc yaml-cpp CLI11::CLI11 pb_alloc_counter)
target_compile_definitions(pushbench PRIVATE PUSHBENCH_VERSION="${PROJECT_VERSION}")
# `pushbench view` serves its page with cpp-httplib if present (else --static only).
pkg_check_modules(CPPHTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
if(CPPHTTPLIB_FOUND)
  target_link_libraries(pushbench PRIVATE PkgConfig::CPPHTTPLIB)
  target_compile_definitions(pushbench PRIVATE PUSHBENCH_HAVE_HTTPLIB=1)
else()
  message(STATUS "pushbench view: libcpp-httplib-dev not found, no server (view --static only)")
endif()
if(PUSHBENCH_VIEWER_HTML)
  target_compile_definitions(pushbench PRIVATE PUSHBENCH_VIEWER_HTML="${PUSHBENCH_VIEWER_HTML}")
endif()
set_target_properties(pushbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The plugins are what the host runs: build them with it.
add_dependencies(pushbench joint_pd wblc_fixed wblc_adaptive)
install(TARGETS pushbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT host)
