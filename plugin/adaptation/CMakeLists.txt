# pb_adaptation: the paper's disturbance estimate and online gain adaptation
# (Section 3, Algorithm 1), a pure library on top of pb_model.
pb_add_core_library(pb_adaptation
  src/config.cpp
  src/adaptation_model.cpp
  src/snapshot.cpp
  src/adaptation_data.cpp
  src/moving_average.cpp
  src/disturbance_estimate.cpp
  src/dynamics_estimate.cpp
  src/closed_loop_terms.cpp
  src/invariant_law.cpp
  src/stiffness_law.cpp
  src/support_weight.cpp
  src/gain_update.cpp
  src/adapt_gains.cpp)
target_link_libraries(pb_adaptation PUBLIC pb_model Eigen3::Eigen pushbench_abi PRIVATE yaml-cpp)  # pushbench_abi: sdk/config_error.hpp in adaptation.hpp
