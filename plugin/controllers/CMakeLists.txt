# Controller plugins: every sub-folder is one plugin,
# built with pushbench_add_controller() into ${PUSHBENCH_PLUGIN_DIR}/<name>.so.
file(GLOB _pb_controller_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _pb_controller_dirs)
foreach(dir ${_pb_controller_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    add_subdirectory(${dir})
  endif()
endforeach()
