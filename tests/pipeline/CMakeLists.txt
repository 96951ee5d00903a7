# End-to-end: session + executor on the grid body, the `strata run` / `strata plugins` programs and
# external `strata-<name>` commands.
strata_add_test(pipeline_test SOURCES session_test.cpp cli_run_test.cpp cli_external_command_test.cpp
                cli_robustness_test.cpp executor_failure_test.cpp
                PLUGINS grid amdp brtdp ibm2 LINK nlohmann_json::nlohmann_json)
add_dependencies(pipeline_test strata_cli)
