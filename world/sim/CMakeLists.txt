# pb_world_sim: URDF -> ODE world (docs/world.md).
add_library(pb_world_sim STATIC
  src/sim_model.cpp
  src/ode_runtime.cpp
  src/world.cpp)
target_include_directories(pb_world_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pb_world_sim PUBLIC Eigen3::Eigen pushbench_abi
                                   PRIVATE pb_urdf PkgConfig::ODE PkgConfig::URDFDOM)
