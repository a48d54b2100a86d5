# The trajectory export of `pushbench view` and the SVG writer need only pb_host_core.
pb_add_test(test_trajectory SOURCES test_trajectory.cpp test_svg_plot.cpp LIBS pb_host_core TIMEOUT 60)
