# pb_urdf: the raw-document URDF check shared by the controller's model
# (plugin/model) and the simulated world (world/sim), so that both find and
# word each defect the same way (docs/urdf.md).
pb_add_core_library(pb_urdf src/urdf_check.cpp)
target_link_libraries(pb_urdf PRIVATE Eigen3::Eigen PkgConfig::TINYXML)
