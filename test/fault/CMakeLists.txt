# Fault injection: purpose-built faulty plugins (plugins/fault_plugin.cpp),
# run through the pushbench executable and through compare/sweep; the tests
# assert exit codes, messages, kept data and bounded wall-clock time.
set(PB_FAULT_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test-plugins)
set(_pb_fault_kinds loop sleep leak exit0 throw throw_create tau_overflow alloc stack load_segv load_hang load_exit
    forge_state chdir destroy_exit0 tau_underflow name_uaf destroy_hang destroy_segv error_overrun dup_names bad_utf8 fork write_info fill many_names)
foreach(kind ${_pb_fault_kinds})
  set(target fault_${kind})
  add_library(${target} MODULE plugins/fault_plugin.cpp)
  string(TOUPPER ${kind} KIND)
  target_compile_definitions(${target} PRIVATE PB_FAULT_${KIND} PB_FAULT_NAME="fault_${kind}")
  target_link_libraries(${target} PRIVATE pushbench_abi)
  # -O0 keeps the endless recursion and the endless loop what they say.
  target_compile_options(${target} PRIVATE -O0 -Wno-infinite-recursion)
  set_target_properties(${target} PROPERTIES PREFIX "" SUFFIX ".so" LIBRARY_OUTPUT_DIRECTORY ${PB_FAULT_PLUGIN_DIR})
  list(APPEND _pb_fault_targets ${target})
endforeach()
add_custom_target(pb_fault_plugins DEPENDS ${_pb_fault_targets})

pb_add_test(test_fault SOURCES test_fault.cpp LIBS pb_host DEPENDS pushbench joint_pd pb_fault_plugins pb_test_plugins
            DEFINES PB_FAULT_PLUGIN_DIR="${PB_FAULT_PLUGIN_DIR}" PB_FAULT_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work"
            TIMEOUT 120)
