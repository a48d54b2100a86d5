# pb_host: scenario parsing, plugin loading with the ABI checks, the run loop,
# logs and metrics, compare/sweep, the threshold search. pb_host_core is everything that does not
# need the ODE world (the ABI and scenario tests link only that).
find_package(nlohmann_json 3 REQUIRED)
# The run log's default format (Debian libhdf5-dev; the C library only).
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(pb_host_core STATIC
  src/plugin.cpp
  src/scenario.cpp
  src/scenario_limits.cpp
  src/scenario_contacts.cpp
  src/scenario_controller.cpp
  src/scenario_disturbances.cpp
  src/scenario_harness.cpp
  src/scenario_initial.cpp
  src/scenario_metrics.cpp
  src/scenario_physics.cpp
  src/scenario_termination.cpp
  src/metrics.cpp
  src/walking_metrics.cpp
  src/format.cpp
  src/csv_log.cpp
  src/hdf5_log.cpp
  src/run_log.cpp
  src/run_log_files.cpp
  src/scenario_log.cpp
  src/run_record.cpp
  src/run_folder.cpp
  src/run_store.cpp
  src/log_table.cpp
  src/log_reader.cpp
  src/text_file.cpp
  src/trajectory.cpp
  src/svg_plot.cpp
  src/plot_style.cpp
  src/threshold.cpp
  src/campaign_stats.cpp
  src/sensor_model.cpp
  src/scenario_sensors.cpp
  src/scenario_model_mismatch.cpp
  src/scenario_random_pushes.cpp)
target_include_directories(pb_host_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  # world.hpp for PhysicsSettings/HarnessSettings (header only here)
  ${PROJECT_SOURCE_DIR}/world/sim/include)
target_link_libraries(pb_host_core PUBLIC pushbench_abi Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_link_libraries(pb_host_core PRIVATE HDF5::HDF5)
target_compile_definitions(pb_host_core PRIVATE
  PUSHBENCH_PLUGIN_DIR="${PUSHBENCH_PLUGIN_DIR}"
  PUSHBENCH_INSTALL_PLUGIN_DIR="${PUSHBENCH_INSTALL_PLUGIN_DIR}")

add_library(pb_host STATIC
  src/runner.cpp
  src/termination.cpp
  src/job_pool.cpp
  src/run_guard.cpp
  src/compare.cpp
  src/reports.cpp
  src/walking_report.cpp
  src/campaign.cpp
  src/campaign_exec.cpp
  src/campaign_report.cpp
  src/tune.cpp
  src/tune_driver.cpp
  src/tune_campaign.cpp
  src/model_mismatch.cpp)
target_link_libraries(pb_host PUBLIC pb_host_core pb_world_sim Threads::Threads PRIVATE PkgConfig::TINYXML NLopt::nlopt)

# The process-wide heap-allocation counter (alloc_counter.hpp): an OBJECT
# library, so that its malloc definitions land in the executable itself.
add_library(pb_alloc_counter OBJECT src/alloc_counter.cpp)
target_include_directories(pb_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
if(PUSHBENCH_SANITIZE)
  target_compile_definitions(pb_alloc_counter PRIVATE PB_ALLOC_COUNTER_DISABLED)
endif()
