# Controller plugins: every sub-folder with a CMakeLists.txt is one plugin,
# built with pushbench_add_controller() into ${PUSHBENCH_PLUGIN_DIR}/<name>.so.
include(${PROJECT_SOURCE_DIR}/cmake/PushbenchController.cmake)
include(${PROJECT_SOURCE_DIR}/cmake/PushbenchInstall.cmake)
# The same target name in-tree as the installed SDK gives out of tree.
if(NOT TARGET pushbench::abi)
  add_library(pushbench::abi ALIAS pushbench_abi)
endif()

file(GLOB _pb_controller_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _pb_controller_dirs)
foreach(dir ${_pb_controller_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
