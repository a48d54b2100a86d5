# libFuzzer targets for the input readers (docs/reliability.md, "Fuzzing").
# Built only with PUSHBENCH_FUZZ=ON and clang; scripts/fuzz configures, builds
# and runs them. The libraries they link are compiled with
# -fsanitize=fuzzer-no-link (coverage) plus the sanitizers scripts/fuzz sets;
# the targets themselves link -fsanitize=fuzzer (libFuzzer's main).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PUSHBENCH_FUZZ=ON needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()

function(pushbench_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

pushbench_fuzz_target(fuzz_scenario pb_host_core)
target_compile_definitions(fuzz_scenario PRIVATE PUSHBENCH_FUZZ_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
pushbench_fuzz_target(fuzz_world_urdf pb_world_sim)
pushbench_fuzz_target(fuzz_model_urdf pb_model)
pushbench_fuzz_target(fuzz_config pb_wblc pb_locomotion pb_adaptation yaml-cpp)
add_custom_target(pushbench_fuzz DEPENDS fuzz_scenario fuzz_world_urdf fuzz_model_urdf fuzz_config)
