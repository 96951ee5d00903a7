# Installs the SDK into a fresh prefix, builds examples/keyword_grounder out of tree against it
# with find_package(strata), and uses the result through the installed `strata` program.
add_test(NAME sdk_out_of_tree_plugin
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin_test.sh"
          "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(sdk_out_of_tree_plugin PROPERTIES TIMEOUT 900 LABELS "install")
