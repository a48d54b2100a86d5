# pb_wblc: the WBLC core (config, tasks, kinematic + dynamic WBC, plugin glue).

pb_add_core_library(pb_wblc
  src/config.cpp
  src/contact_wrench_cone.cpp
  src/pseudo_inverse.cpp
  src/trajectory.cpp
  src/reference.cpp
  src/task.cpp
  src/task_com.cpp
  src/task_frame.cpp
  src/task_joint_posture.cpp
  src/task_angular_momentum.cpp
  src/kinematic_wbc.cpp
  src/dynamic_wbc.cpp
  src/wblc.cpp)
target_link_libraries(pb_wblc PUBLIC pb_model pb_qp pb_locomotion pushbench_abi Eigen3::Eigen PRIVATE yaml-cpp)

# The wblc_fixed plugin itself is built by plugin/controllers/wblc_fixed.
