# The shared URDF check (plugin/urdf): its rules, and that the world and the
# controller's model report each defect in the same words.
pb_add_test(test_urdf_check SOURCES test_urdf_check.cpp LIBS pb_urdf pb_model pb_world_sim)
