# pb_host: scenario parsing, plugin loading with the ABI checks, the run loop,
# logs and metrics, compare/sweep, the threshold search. pb_host_core is everything that does not
# need the ODE world (the ABI and scenario tests link only that).
find_package(nlohmann_json 3 REQUIRED)
# The run log's default format (Debian libhdf5-dev; the C library only).
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(pb_host_core STATIC
  src/run/plugin.cpp
  src/scenario/scenario.cpp
  src/scenario/scenario_limits.cpp
  src/scenario/scenario_contacts.cpp
  src/scenario/scenario_controller.cpp
  src/scenario/scenario_disturbances.cpp
  src/scenario/scenario_harness.cpp
  src/scenario/scenario_initial.cpp
  src/scenario/scenario_metrics.cpp
  src/scenario/scenario_physics.cpp
  src/scenario/scenario_termination.cpp
  src/record/metrics.cpp
  src/record/walking_metrics.cpp
  src/util/format.cpp
  src/util/signal_name.cpp
  src/record/csv_log.cpp
  src/record/hdf5_log.cpp
  src/record/run_log.cpp
  src/record/run_log_files.cpp
  src/scenario/scenario_log.cpp
  src/record/run_record.cpp
  src/record/run_folder.cpp
  src/batch/run_store.cpp
  src/record/log_table.cpp
  src/record/log_reader.cpp
  src/util/text_file.cpp
  src/report/trajectory.cpp
  src/report/svg_plot.cpp
  src/report/plot_style.cpp
  src/batch/threshold.cpp
  src/batch/campaign_stats.cpp
  src/run/sensor_model.cpp
  src/scenario/scenario_sensors.cpp
  src/scenario/scenario_model_mismatch.cpp
  src/scenario/scenario_random_pushes.cpp)
target_include_directories(pb_host_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  # pushbench/world/settings.hpp for PhysicsSettings/HarnessSettings (header only here)
  ${PROJECT_SOURCE_DIR}/world/sim/include)
target_link_libraries(pb_host_core PUBLIC pushbench_abi Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_link_libraries(pb_host_core PRIVATE HDF5::HDF5)
target_compile_definitions(pb_host_core PRIVATE
  PUSHBENCH_PLUGIN_DIR="${PUSHBENCH_PLUGIN_DIR}"
  PUSHBENCH_INSTALL_PLUGIN_DIR="${PUSHBENCH_INSTALL_PLUGIN_DIR}")

add_library(pb_host STATIC
  src/run/runner.cpp
  src/run/termination.cpp
  src/batch/job_pool.cpp
  src/run/run_guard.cpp
  src/batch/compare.cpp
  src/batch/sweep.cpp
  src/report/reports.cpp
  src/report/walking_report.cpp
  src/batch/campaign.cpp
  src/batch/campaign_exec.cpp
  src/report/campaign_report.cpp
  src/tune/tune.cpp
  src/tune/tune_driver.cpp
  src/tune/tune_campaign.cpp
  src/run/model_mismatch.cpp)
target_link_libraries(pb_host PUBLIC pb_host_core pb_world_sim Threads::Threads PRIVATE PkgConfig::TINYXML NLopt::nlopt)

# The process-wide heap-allocation counter (alloc_counter.hpp): an OBJECT
# library, so that its malloc definitions land in the executable itself.
add_library(pb_alloc_counter OBJECT src/util/alloc_counter.cpp)
target_include_directories(pb_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
if(PUSHBENCH_SANITIZE)
  target_compile_definitions(pb_alloc_counter PRIVATE PB_ALLOC_COUNTER_DISABLED)
endif()
