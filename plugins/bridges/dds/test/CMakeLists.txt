# Bridge tests: real DDS between real processes (`strata serve`, `strata send`, a pure C client).
# Plugins are configured before the top level turns testing on; do it here so these register.
enable_testing()
if(NOT COMMAND gtest_discover_tests)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
add_library(strata_dds_test_support STATIC child_process.cpp)
target_include_directories(strata_dds_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(strata_dds_test_support PRIVATE
  STRATA_DDS_TEST_CLI="$<TARGET_FILE:strata_cli>"
  STRATA_DDS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRATA_DDS_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")

strata_add_test(dds_bridge_unit_test SOURCES bridge_unit_test.cpp status_ledger_test.cpp LINK strata_dds_client TIMEOUT 60
  LABELS dds)
strata_add_test(dds_bridge_process_test SOURCES bridge_process_test.cpp
  LINK strata_dds_client strata_dds_test_support
  PLUGINS dds grid amdp brtdp strata_cli strata_dds_commands TIMEOUT 300 LABELS dds)
if(TARGET turtlebot)
  add_dependencies(dds_bridge_process_test turtlebot)  # cmd_vel for a body driving a base
endif()

# The pure C client: generated IDL code + Cyclone only (no Strata library).
add_executable(strata_c_client c_client/strata_c_client.c)
target_link_libraries(strata_c_client PRIVATE strata_idl CycloneDDS::ddsc)
strata_add_test(dds_c_client_test SOURCES c_client_test.cpp LINK strata_dds_client strata_dds_test_support
  PLUGINS dds grid amdp brtdp strata_cli strata_dds_commands strata_c_client TIMEOUT 120 LABELS dds)
target_compile_definitions(dds_c_client_test PRIVATE STRATA_C_CLIENT="$<TARGET_FILE:strata_c_client>")

strata_add_test(dds_netns_test SOURCES netns_test.cpp LINK strata_dds_test_support
  PLUGINS dds grid amdp brtdp strata_cli strata_dds_commands TIMEOUT 180 LABELS dds)

strata_add_test(dds_security_test SOURCES security_test.cpp LINK strata_dds_test_support
  PLUGINS dds grid amdp brtdp strata_cli strata_dds_commands TIMEOUT 300 LABELS dds)
target_compile_definitions(dds_security_test PRIVATE
  STRATA_DDS_TEST_SCRIPT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/security")

# A world with a trained grounder (IBM2 trains in well under a second; serve makes the model).
set(STRATA_DDS_IBM2_MODEL "${PROJECT_BINARY_DIR}/dds_models/ibm2.model")
configure_file(worlds/bridge_ibm2.yaml.in "${PROJECT_BINARY_DIR}/dds_worlds/bridge_ibm2.yaml" @ONLY)
strata_add_test(dds_language_test SOURCES language_test.cpp LINK strata_dds_client strata_dds_test_support
  PLUGINS dds grid amdp brtdp ibm2 strata_cli strata_dds_commands TIMEOUT 300 LABELS dds)

# The fault and load suite (kill -9, killed clients, 10 x 1000 commands, a client that never
# reads). Under the sanitizers the load test sends a tenth of the commands.
strata_add_test(dds_fault_test SOURCES fault_test.cpp LINK strata_dds_client strata_dds_test_support
  PLUGINS dds grid amdp brtdp strata_cli strata_dds_commands TIMEOUT 600 LABELS "dds;faults")
if(STRATA_SANITIZE OR CMAKE_CXX_FLAGS MATCHES "sanitize")
  target_compile_definitions(dds_fault_test PRIVATE STRATA_FAULTS_SANITIZED=1)
endif()

# The DDS first-status race: clients that missed a command's first statuses still show them.
strata_add_test(dds_missed_status_test SOURCES missed_status_test.cpp
  LINK strata_dds_client strata_dds_test_support nlohmann_json::nlohmann_json
  PLUGINS dds grid amdp brtdp strata_cli strata_dds_commands TIMEOUT 300 LABELS dds)
