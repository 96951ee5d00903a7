strata_add_test(grid_body_test SOURCES grid_body_test.cpp PLUGINS grid LABELS domain)
target_compile_definitions(grid_body_test PRIVATE STRATA_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
