# pb_model: the controller's rigid-body library (docs/model.md).
pb_add_core_library(pb_model
  src/model.cpp
  src/parse_urdf.cpp
  src/configuration.cpp
  src/forward_kinematics.cpp
  src/crba.cpp
  src/rnea.cpp
  src/jacobian.cpp
  src/center_of_mass.cpp
  src/centroidal.cpp)
target_link_libraries(pb_model PUBLIC Eigen3::Eigen PRIVATE pushbench_abi pb_urdf PkgConfig::URDFDOM)
