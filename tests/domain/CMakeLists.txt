# Domain tests: Cleanup World dynamics, abstractions, goals, binder and world config files.
strata_add_test(domain_test
  SOURCES cleanup_dynamics_test.cpp cleanup_abstraction_test.cpp cleanup_goals_test.cpp binder_test.cpp cleanup_map_test.cpp goal_grammar_test.cpp
          world_config_test.cpp
  PLUGINS grid
  LABELS domain)
target_compile_definitions(domain_test PRIVATE STRATA_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The domain with the grid body and the planners, through a session (slip forces replanning).
strata_add_test(domain_session_test SOURCES slip_replanning_test.cpp PLUGINS grid amdp brtdp LABELS domain)
target_compile_definitions(domain_session_test PRIVATE STRATA_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
