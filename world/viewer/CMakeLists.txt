# The browser viewer of `pushbench view` (docs/cli.md "view"): three.js,
# urdf-loader and uPlot from npm (package-lock.json), bundled by esbuild into
# one self-contained viewer.html in the build tree. Nothing is fetched when the
# page runs; `npm ci` needs the npm registry (or its cache) once, at build time.
find_program(PUSHBENCH_NODE node)
find_program(PUSHBENCH_NPM npm)
if(PUSHBENCH_NODE AND PUSHBENCH_NPM)
  set(_viewer_default ON)
else()
  set(_viewer_default OFF)
endif()
option(PUSHBENCH_BUILD_VIEWER "Build the browser viewer page (needs node and npm)" ${_viewer_default})
if(NOT PUSHBENCH_BUILD_VIEWER)
  message(STATUS "pushbench viewer: not built (node/npm not found, or PUSHBENCH_BUILD_VIEWER=OFF); "
                 "`pushbench view` will say so. Install nodejs and npm (scripts/setup) to build it.")
  return()
endif()
if(NOT PUSHBENCH_NODE OR NOT PUSHBENCH_NPM)
  message(FATAL_ERROR "PUSHBENCH_BUILD_VIEWER=ON but node or npm is missing (apt-get install nodejs npm)")
endif()

set(_out ${CMAKE_CURRENT_BINARY_DIR})
file(GLOB _viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
add_custom_command(
  OUTPUT ${_out}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${_out}
  COMMAND ${PUSHBENCH_NPM} ci --ignore-scripts --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${_out}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "viewer: npm ci (world/viewer/package-lock.json)")
add_custom_command(
  OUTPUT ${_out}/viewer.html
  COMMAND ${PUSHBENCH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --modules ${_out}/node_modules --out ${_out}/viewer.html
  DEPENDS ${_out}/node_modules/.package-lock.json ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${_viewer_sources}
  COMMENT "viewer: esbuild bundle -> viewer.html")
add_custom_target(pb_viewer ALL DEPENDS ${_out}/viewer.html)
set(PUSHBENCH_VIEWER_HTML ${_out}/viewer.html PARENT_SCOPE)
install(FILES ${_out}/viewer.html DESTINATION ${CMAKE_INSTALL_DATADIR}/pushbench/viewer COMPONENT host)
