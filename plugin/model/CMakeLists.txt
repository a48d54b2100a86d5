# pb_model: the controller's rigid-body library (docs/model.md).
add_library(pb_model STATIC
  src/model.cpp
  src/parse_urdf.cpp
  src/configuration.cpp
  src/forward_kinematics.cpp
  src/crba.cpp
  src/rnea.cpp
  src/jacobian.cpp
  src/center_of_mass.cpp
  src/centroidal.cpp)
target_include_directories(pb_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pb_model PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML)
set_target_properties(pb_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

# `pushbench model inspect`: built here (absolute paths) so that world/cli's
# CMakeLists only has to link pb_model_inspect.
set(PB_CLI_DIR ${PROJECT_SOURCE_DIR}/world/cli)
add_library(pb_model_inspect STATIC ${PB_CLI_DIR}/model_inspect.cpp ${PB_CLI_DIR}/model_inspect.hpp)
target_include_directories(pb_model_inspect PUBLIC ${PB_CLI_DIR})
target_link_libraries(pb_model_inspect PUBLIC pb_model)
