# End-to-end: session + executor on the grid body, and the `strata run` / `strata plugins` programs.
strata_add_test(pipeline_test SOURCES session_test.cpp cli_run_test.cpp heldout_test.cpp four_rooms_test.cpp
                PLUGINS grid amdp brtdp lifted LINK nlohmann_json::nlohmann_json)
add_dependencies(pipeline_test strata_cli)
