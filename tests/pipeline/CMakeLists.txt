# End-to-end: session + executor on the grid body, the `strata run` / `strata plugins` programs,
# external `strata-<name>` commands, the held-out set and the four-rooms commands.
strata_add_test(pipeline_test SOURCES session_test.cpp cli_run_test.cpp cli_external_command_test.cpp
                cli_robustness_test.cpp executor_failure_test.cpp heldout_test.cpp four_rooms_test.cpp
                PLUGINS grid amdp brtdp ibm2 lifted LINK nlohmann_json::nlohmann_json)
add_dependencies(pipeline_test strata_cli)
