# The `pushbench` executable (world/cli): the examples shown by `--help` and docs/cli.md,
# run (short), and the error rule (a table of bad inputs, each error naming its origin, exit 2).
pb_add_test(test_cli_examples SOURCES test_cli_examples.cpp DEPENDS pushbench joint_pd wblc_fixed wblc_adaptive TIMEOUT 300)
pb_add_test(test_cli_errors SOURCES test_cli_errors.cpp DEPENDS pushbench joint_pd wblc_fixed wblc_adaptive TIMEOUT 120)
