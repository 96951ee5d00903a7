# The live view and recordings checked by independent implementations: the Foxglove project's
# WebSocket client and the MCAP project's readers (Node packages pinned by package-lock.json),
# against a real `strata serve --foxglove`, `strata run --record` and `strata replay`.
strata_add_test(foxglove_recording_test SOURCES recording_test.cpp
  LINK strata_foxglove_server nlohmann_json::nlohmann_json TIMEOUT 120 LABELS foxglove)
strata_add_test(foxglove_live_view_test SOURCES live_view_test.cpp
  LINK strata_foxglove_server nlohmann_json::nlohmann_json TIMEOUT 180 LABELS foxglove)

find_program(STRATA_NODE node)
find_program(STRATA_NPM npm)
if(NOT STRATA_NODE OR NOT STRATA_NPM)
  message(STATUS "foxglove tests: node or npm not found, the Node tests are not registered")
  return()
endif()
set(strata_node_plugins foxglove grid amdp dds turtlebot)
add_test(NAME foxglove_node_test
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_node_tests.sh" "${CMAKE_CURRENT_SOURCE_DIR}/node"
          "${CMAKE_CURRENT_BINARY_DIR}/node")
set(strata_node_env
  "STRATA_CLI=$<TARGET_FILE:strata_cli>"
  "STRATA_PLUGIN_PATH=${STRATA_BUILD_PLUGIN_DIR}"
  "STRATA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(STRATA_SANITIZE)
  list(APPEND strata_node_env "STRATA_TEST_TIME_SCALE=4")
endif()
set_tests_properties(foxglove_node_test PROPERTIES
  ENVIRONMENT "${strata_node_env}" TIMEOUT 900 SKIP_RETURN_CODE 77 LABELS "foxglove;node")
