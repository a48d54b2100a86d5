# Runs of the Draco2 scenarios through the whole host: hang/fall outcomes,
# determinism, fall detection reasons, controller failures and crashes.
pb_add_test(test_host SOURCES test_host.cpp LIBS pb_host DEPENDS pushbench joint_pd pb_test_plugins TIMEOUT 120)
